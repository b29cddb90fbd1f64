/**
 * Announcements: the moments everyone in a room is told of, by name. The match sends them
 * (`announcement` messages, docs/protocol.md) and the client shows them; both take the
 * words from here, so a bot and a browser read the same sentence.
 *
 * Score names are golf's: an ace is a hole in one; then strokes against par, from a condor
 * (4 under) to a triple bogey (3 over).
 */

/** What happened. */
export const ANNOUNCE = Object.freeze({
  DISCONNECTED: 'disconnected',
  BACK: 'back',
  LEFT: 'left',
  HOLED: 'holed',
});

/** Score names, by strokes minus par, from 4 under. */
const UNDER_PAR = ['par', 'birdie', 'eagle', 'albatross', 'condor'];
const OVER_PAR = ['par', 'bogey', 'double bogey', 'triple bogey'];

/** The score names big enough to be celebrated (the client gives them a moment). */
export const BIG_SCORES = Object.freeze(['ace', 'condor', 'albatross', 'eagle']);

/**
 * The name of holing out in `strokes` on a hole of this par: 'ace' for a hole in one,
 * else 'birdie', 'par', 'bogey' …, or null when the hole has no par or the score is
 * further from it than golf names.
 * @param {number} strokes  penalties included
 * @param {number | null} par
 * @returns {string | null}
 */
export function scoreName(strokes, par) {
  if (strokes === 1) return 'ace';
  if (typeof par !== 'number') return null;
  const diff = strokes - par;
  return (diff < 0 ? UNDER_PAR[-diff] : OVER_PAR[diff]) ?? null;
}

/**
 * @typedef {object} Announcement
 * @property {string} kind       ANNOUNCE
 * @property {string} playerId
 * @property {string} name       the player's name when it happened
 * @property {string} [reason]   with `left`: 'left' or 'expired'
 * @property {number} [strokes]  with `holed`
 * @property {string | null} [score]  with `holed`: scoreName
 */

/**
 * The sentence for people.
 * @param {Announcement} a
 */
export function announcementText(a) {
  switch (a.kind) {
    case ANNOUNCE.DISCONNECTED:
      return `${a.name} disconnected`;
    case ANNOUNCE.BACK:
      return `${a.name} is back`;
    case ANNOUNCE.LEFT:
      return a.reason === 'expired' ? `${a.name} left (did not come back)` : `${a.name} left`;
    case ANNOUNCE.HOLED: {
      if (a.score === 'ace') return `${a.name}: hole in one!`;
      const big = a.score !== null && a.score !== undefined && BIG_SCORES.includes(a.score);
      if (a.score) return `${a.name}: ${a.score}${big ? '!' : ''}`;
      return `${a.name} holed out in ${a.strokes}`;
    }
    default:
      return a.name;
  }
}
