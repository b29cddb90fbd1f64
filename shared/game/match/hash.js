/**
 * A fingerprint of a match state: its canonical JSON (keys sorted at every level, so the
 * order fields were set in never matters) hashed to 64 bits as two 32-bit lanes (FNV-1a
 * over its UTF-8 bytes, each lane with its own prime, then mixed). Only integer
 * arithmetic through Math.imul, so every engine gives the same hash. Not a secret and not a
 * defence: it says whether two rebuilds of a room agree.
 */

/*
 * The built-ins the walk uses, read once: a global looked up in a hot loop is slow where
 * the global object is a proxy (Node's vm contexts, where the test runner runs this; the
 * 10,000-game property test hashes after every event), several times slower in all.
 */
const { isArray } = Array;
const { isFrozen, keys: ownKeys } = Object;
const { isFinite } = Number;
const { stringify } = JSON;
const imul = Math.imul;

/** Keys that JSON writes as they are, between quotes (every key of a match state). */
const PLAIN_KEY = /^[A-Za-z0-9_$]*$/;

/** Each object shape's keys in sorted order, by the shape's keys in their own order. */
const sortedKeys = new Map();

/** @param {Record<string, unknown>} obj */
function keysOf(obj) {
  const keys = ownKeys(obj);
  const shape = keys.join(',');
  let sorted = sortedKeys.get(shape);
  if (sorted === undefined) {
    sorted = [...keys].sort();
    if (sortedKeys.size < 4096) sortedKeys.set(shape, sorted);
  }
  return sorted;
}

/** The text of frozen objects (the courses a match holds never change), made once. */
const frozenText = new WeakMap();

/**
 * JSON.stringify's text, with the keys of every object in sorted order (the property tests
 * hash after every event of 10,000 games, so it is built in one pass, with each object
 * shape's key order sorted once, and a frozen object's text made once).
 * @param {unknown} value  plain JSON data
 * @returns {string}
 */
export function canonicalJson(value) {
  switch (typeof value) {
    case 'number':
      return isFinite(value) ? String(value) : 'null';
    case 'string':
      return stringify(value);
    case 'boolean':
      return value ? 'true' : 'false';
    case 'object':
      break;
    default:
      return 'null';
  }
  if (value === null) return 'null';
  if (isFrozen(value)) {
    let text = frozenText.get(value);
    if (text === undefined) {
      text = objectText(value);
      frozenText.set(value, text);
    }
    return text;
  }
  return objectText(value);
}

/** @param {object} value */
function objectText(value) {
  if (isArray(value)) {
    let out = '[';
    for (let i = 0; i < value.length; i += 1) {
      if (i > 0) out += ',';
      out += canonicalJson(value[i]);
    }
    return `${out}]`;
  }
  const obj = /** @type {Record<string, unknown>} */ (value);
  let out = '{';
  for (const key of keysOf(obj)) {
    const v = obj[key];
    if (v === undefined) continue;
    if (out.length > 1) out += ',';
    out += PLAIN_KEY.test(key) ? `"${key}":` : `${stringify(key)}:`;
    out += canonicalJson(v);
  }
  return `${out}}`;
}

/** @type {TextEncoder | null} */
let encoder = null;

/**
 * FNV-1a over the text's UTF-8 bytes, in two lanes, then mixed.
 * @param {string} text
 * @returns {string}  16 hex digits
 */
export function hash64(text) {
  encoder ??= new TextEncoder();
  const bytes = encoder.encode(text);
  let a = 0x811c9dc5;
  let b = 0x01000193 ^ 0x5bd1e995;
  for (let i = 0; i < bytes.length; i += 1) {
    const c = bytes[i];
    a = imul(a ^ c, 0x01000193);
    b = imul(b ^ c, 0x5bd1e995);
    b ^= b >>> 15;
  }
  a = imul(a ^ (a >>> 16), 0x85ebca6b) ^ imul(b ^ (b >>> 13), 0xc2b2ae35);
  b = imul(b ^ (b >>> 16), 0x85ebca6b) ^ imul(a ^ (a >>> 13), 0xc2b2ae35);
  const hex = (/** @type {number} */ n) => (n >>> 0).toString(16).padStart(8, '0');
  return hex(a) + hex(b);
}

/**
 * @param {unknown} state
 */
export function stateHash(state) {
  return hash64(canonicalJson(state));
}
