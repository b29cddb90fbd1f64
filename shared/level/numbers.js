/**
 * SVG number, length and number-list syntax. Strict: "NaN", "Infinity", hex
 * and empty strings are not numbers (Number() would accept some of them).
 * A syntactically valid number can still be infinite ("1e999"): callers check
 * the range where it matters.
 */

const NUMBER_SOURCE = '[+-]?(?:\\d+(?:\\.\\d*)?|\\.\\d+)(?:[eE][+-]?\\d+)?';
const NUMBER = new RegExp(`^${NUMBER_SOURCE}$`);
const LENGTH = new RegExp(`^(${NUMBER_SOURCE})([A-Za-z%]*)$`);

/** CSS absolute units in px (user units): 1in = 96px = 2.54cm = 72pt = 6pc. */
export const UNIT_PX = Object.freeze({
  '': 1,
  px: 1,
  in: 96,
  cm: 96 / 2.54,
  mm: 96 / 25.4,
  q: 96 / 101.6,
  pt: 96 / 72,
  pc: 16,
});

/**
 * @param {string | null} text
 * @returns {number}  NaN when it is not an SVG number
 */
export function parseNumber(text) {
  if (text === null) return NaN;
  const t = text.trim();
  return NUMBER.test(t) ? Number(t) : NaN;
}

/**
 * A length in user units.
 * @param {string} text
 * @returns {{ value: number } | { error: 'number' | 'unit', unit?: string }}
 */
export function parseLength(text) {
  const m = LENGTH.exec(text.trim());
  if (!m) return { error: 'number' };
  const unit = m[2].toLowerCase();
  const scale = UNIT_PX[/** @type {keyof typeof UNIT_PX} */ (unit)];
  if (scale === undefined) return { error: 'unit', unit: m[2] };
  return { value: Number(m[1]) * scale };
}

const LIST_NUMBER = new RegExp(NUMBER_SOURCE, 'y');
const LIST_SEPARATOR = /[\s,]*/y;

/**
 * A whitespace- or comma-separated list of numbers ("10,20 -5.5e1-3" is
 * 10, 20, -55, -3, as SVG's grammar reads it).
 * @param {string} text
 * @returns {number[] | null}  null when something in it is not a number
 */
export function parseNumberList(text) {
  const out = [];
  const n = text.length;
  /** @param {number} at */
  const skip = (at) => {
    LIST_SEPARATOR.lastIndex = at;
    LIST_SEPARATOR.exec(text);
    return LIST_SEPARATOR.lastIndex;
  };
  let i = skip(0);
  while (i < n) {
    LIST_NUMBER.lastIndex = i;
    const m = LIST_NUMBER.exec(text);
    if (!m) return null;
    out.push(Number(m[0]));
    i = skip(LIST_NUMBER.lastIndex);
  }
  return out;
}
