/**
 * Words for scores (pure): the name of a hole's result against par, and the toast
 * lines shown when a hole ends.
 */

const UNDER = ['Par', 'Birdie', 'Eagle', 'Albatross', 'Condor'];
const OVER = ['Par', 'Bogey', 'Double bogey', 'Triple bogey'];

/**
 * @param {number} strokes
 * @param {number | null} par
 * @param {string | null} status  'holed', 'capped', 'timeout', 'missed' or null
 */
export function resultName(strokes, par, status) {
  if (status === 'capped') return `Capped at ${strokes}`;
  if (status === 'timeout') return 'Out of time';
  if (status === 'missed') return 'Missed (joined late)';
  if (status === 'holed' && strokes === 1) return 'Hole in one!';
  if (typeof par !== 'number') return `${strokes} ${strokes === 1 ? 'stroke' : 'strokes'}`;
  const diff = strokes - par;
  if (diff < 0) return UNDER[-diff] ?? `${-diff} under par`;
  return OVER[diff] ?? `${diff} over par`;
}

/**
 * Strokes relative to par as golfers write it: E (even), -2, +3.
 * @param {number} toPar
 */
export function formatToPar(toPar) {
  if (toPar === 0) return 'E';
  return toPar > 0 ? `+${toPar}` : String(toPar);
}

/**
 * The lines of the toast at a hole's end, best first.
 * @param {Array<{ playerId: string, strokes: number, status: string | null }>} results
 * @param {Map<string, string> | Record<string, string>} names  player id -> name
 * @param {number | null} par
 * @returns {Array<{ playerId: string, name: string, strokes: number, text: string }>}
 */
export function holeToastLines(results, names, par) {
  const nameOf = (id) => (names instanceof Map ? names.get(id) : names[id]) ?? 'Someone';
  return [...results]
    .sort((a, b) => a.strokes - b.strokes)
    .map((r) => ({
      playerId: r.playerId,
      name: nameOf(r.playerId),
      strokes: r.strokes,
      text: resultName(r.strokes, par, r.status),
    }));
}

/**
 * What a shot's end means to the player who made it, or null when it needs no toast.
 * @param {string} outcome  'rest' | 'holed' | 'water' | 'out' | 'timeout'
 * @param {number} strokes  strokes on the hole after it
 */
export function shotOutcomeText(outcome, strokes) {
  switch (outcome) {
    case 'holed':
      return strokes === 1 ? 'Hole in one!' : `In the cup in ${strokes}!`;
    case 'water':
      return 'Splash! Back to where you shot from, +1 stroke.';
    case 'out':
      return 'Out of bounds! Back to where you shot from, +1 stroke.';
    default:
      return null;
  }
}
