/**
 * A fingerprint of a match state: the state's canonical JSON (keys sorted at every level,
 * so the order fields were set in never matters), hashed to 64 bits as two 32-bit lanes
 * (FNV-1a over UTF-16 code units, each lane with its own offset basis, then mixed). Only
 * integer arithmetic through Math.imul, so every engine gives the same hash. Not a secret
 * and not a defence: it says whether two rebuilds of a room agree.
 */

/**
 * @param {unknown} value  plain JSON data
 * @returns {string}
 */
export function canonicalJson(value) {
  if (value === null || typeof value !== 'object') return JSON.stringify(value) ?? 'null';
  if (Array.isArray(value)) return `[${value.map(canonicalJson).join(',')}]`;
  const obj = /** @type {Record<string, unknown>} */ (value);
  const parts = [];
  for (const key of Object.keys(obj).sort()) {
    if (obj[key] === undefined) continue;
    parts.push(`${JSON.stringify(key)}:${canonicalJson(obj[key])}`);
  }
  return `{${parts.join(',')}}`;
}

/**
 * @param {string} text
 * @returns {string}  16 hex digits
 */
export function hash64(text) {
  let a = 0x811c9dc5;
  let b = 0x01000193 ^ 0x5bd1e995;
  for (let i = 0; i < text.length; i += 1) {
    const c = text.charCodeAt(i);
    a = Math.imul(a ^ c, 0x01000193);
    b = Math.imul(b ^ c, 0x5bd1e995);
    b ^= b >>> 15;
  }
  a = Math.imul(a ^ (a >>> 16), 0x85ebca6b) ^ Math.imul(b ^ (b >>> 13), 0xc2b2ae35);
  b = Math.imul(b ^ (b >>> 16), 0x85ebca6b) ^ Math.imul(a ^ (a >>> 13), 0xc2b2ae35);
  const hex = (/** @type {number} */ n) => (n >>> 0).toString(16).padStart(8, '0');
  return hex(a) + hex(b);
}

/**
 * @param {unknown} state
 */
export function stateHash(state) {
  return hash64(canonicalJson(state));
}
