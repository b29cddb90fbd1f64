/**
 * A fair par and a difficulty, from the modelled player's expected strokes (player.js) and the
 * fewest strokes found (fewest.js). docs/levels.md, "Hole analysis", states both rules.
 */

/**
 * The least par suggested: a hole in one is an event, so it is never merely par (the
 * announcements name a score by its strokes against par: shared/game/announcements.js).
 */
export const MIN_PAR = 2;

/**
 * The suggested par: the modelled player's expected strokes rounded to the nearest whole
 * stroke (halves up), never below MIN_PAR or the fewest strokes found, and never above the
 * cap. Without the expected strokes, the fewest found, at least MIN_PAR (or null when neither
 * is known).
 * @param {number | null} mean
 * @param {number | null} fewest
 * @param {number} maxStrokes
 * @returns {number | null}
 */
export function suggestPar(mean, fewest, maxStrokes) {
  if (mean === null)
    return fewest === null ? null : Math.min(maxStrokes, Math.max(MIN_PAR, fewest));
  const par = Math.max(MIN_PAR, Math.floor(mean + 0.5), fewest ?? 1);
  return Math.min(par, maxStrokes);
}

/**
 * The difficulty, 1 (easy) to 5 (hard): how many strokes the modelled player loses against the
 * fewest possible, in half strokes. Losing under half a stroke on average is 1; half to one, 2;
 * and so on; two strokes or more is 5. Null when either number is unknown.
 * @param {number | null} mean
 * @param {number | null} fewest
 * @returns {number | null}
 */
export function rateDifficulty(mean, fewest) {
  if (mean === null || fewest === null) return null;
  const lost = Math.max(0, mean - fewest);
  return Math.min(5, 1 + Math.floor(2 * lost));
}

/**
 * Whether a par is unfair beyond doubt: more than one stroke from the par suggested by every
 * value of the expected strokes' 95 % interval (a par of 4 against an interval of 2.3 to 2.6).
 * A par more than one from the suggestion but not beyond doubt is flagged too (PAR_UNFAIR),
 * saying that the interval is wide.
 * @param {number} par
 * @param {{ low: number | null, high: number | null }} expected
 * @param {number | null} fewest
 * @param {number} maxStrokes
 */
export function parOutsideInterval(par, expected, fewest, maxStrokes) {
  if (expected.low === null || expected.high === null) return false;
  const low = /** @type {number} */ (suggestPar(expected.low, fewest, maxStrokes));
  const high = /** @type {number} */ (suggestPar(expected.high, fewest, maxStrokes));
  return par + 1 < low || par - 1 > high;
}
