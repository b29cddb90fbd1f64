/**
 * A bit-exact fingerprint of a shot's final state, for replay checks and the golden test.
 *
 * The fields are serialized in a fixed order into little-endian bytes (DataView, so the
 * platform's byte order never matters): the doubles x, y, vx, vy, t and restTime (NaN when
 * null, written as one fixed bit pattern), then the integers steps, the outcome's index and
 * the number of contacts. Two 32-bit FNV-1a hashes with different offset bases run over the
 * bytes, and the result is their 16 hex digits. Any difference in any bit of any field
 * changes it; Math.imul keeps the arithmetic exact in every engine.
 */
// Bound once: a global lookup per call is slow in VM contexts such as the test runner's.
const { imul } = Math;

const OUTCOME_INDEX = Object.freeze({ timeout: 0, rest: 1, holed: 2, water: 3, out: 4 });

const bytes = new Uint8Array(72);
const view = new DataView(bytes.buffer);

/**
 * @param {{ x: number, y: number, vx: number, vy: number, t: number, steps: number,
 *   outcome: string, restTime: number | null, contacts: ArrayLike<unknown> }} state
 * @returns {string} 16 lowercase hex digits
 */
export function hashState(state) {
  view.setFloat64(0, state.x, true);
  view.setFloat64(8, state.y, true);
  view.setFloat64(16, state.vx, true);
  view.setFloat64(24, state.vy, true);
  view.setFloat64(32, state.t, true);
  if (state.restTime === null) {
    view.setUint32(40, 0x7ff80000, true);
    view.setUint32(44, 0, true);
  } else {
    view.setFloat64(40, state.restTime, true);
  }
  view.setFloat64(48, state.steps, true);
  const outcome = OUTCOME_INDEX[/** @type {keyof typeof OUTCOME_INDEX} */ (state.outcome)];
  view.setUint32(56, outcome === undefined ? 0xffffffff : outcome, true);
  view.setUint32(60, state.contacts.length, true);
  view.setUint32(64, 0x666c6167, true); // "flag": a fixed trailer
  view.setUint32(68, 0x73746963, true); // "stic"
  let h1 = 0x811c9dc5;
  let h2 = 0x01000193 ^ 0x9e3779b9;
  for (let i = 0; i < bytes.length; i++) {
    h1 = imul(h1 ^ bytes[i], 0x01000193);
    h2 = imul(h2 ^ bytes[i], 0x01000193);
  }
  return hex8(h1) + hex8(h2);
}

/** @param {number} v */
function hex8(v) {
  return (v >>> 0).toString(16).padStart(8, '0');
}
