/**
 * Words for scores (pure): the name of a hole's result, the short word a scoreboard cell
 * shows for a hole not holed out, and the toast lines shown when a hole ends. The score
 * names themselves are the game's (shared/game/announcements.js: `scoreName`), so the
 * scoreboard, the toasts and everyone's announcements say the same.
 */
import { scoreName, BIG_SCORES } from '@shared/game/announcements.js';
import { HOLE_STATUS } from '@shared/protocol.js';

/** How a score name reads at the start of a sentence ("double bogey" → "Double bogey"). */
const capitalised = (/** @type {string} */ name) => name[0].toUpperCase() + name.slice(1);

/**
 * The words for a hole not holed out, short enough for a scoreboard cell: the score alone
 * does not say whether a 10 was ten strokes or the cap for running out of time.
 * @type {Readonly<Record<string, string>>}
 */
const STATUS_LABELS = Object.freeze({
  [HOLE_STATUS.CAPPED]: 'capped',
  [HOLE_STATUS.TIMEOUT]: 'out of time',
  [HOLE_STATUS.MISSED]: 'missed',
  [HOLE_STATUS.ABSENT]: 'absent',
});

/**
 * @param {string | null} status  a hole status (HOLE_STATUS) or null
 * @returns {string | null}  null for a hole holed out, or not finished
 */
export function statusLabel(status) {
  return (status && STATUS_LABELS[status]) ?? null;
}

/**
 * @param {number} strokes
 * @param {number | null} par
 * @param {string | null} status  a hole status (HOLE_STATUS) or null
 */
export function resultName(strokes, par, status) {
  switch (status) {
    case HOLE_STATUS.CAPPED:
      return `Capped at ${strokes}`;
    case HOLE_STATUS.TIMEOUT:
      return 'Out of time';
    case HOLE_STATUS.MISSED:
      return 'Missed (joined late)';
    case HOLE_STATUS.ABSENT:
      return 'Absent (away when the hole ended)';
  }
  const name = scoreName(strokes, par);
  if (name === 'ace') return 'Hole in one!';
  if (name) return capitalised(name);
  if (typeof par !== 'number') return `${strokes} ${strokes === 1 ? 'stroke' : 'strokes'}`;
  const diff = strokes - par;
  return diff < 0 ? `${-diff} under par` : `${diff} over par`;
}

/**
 * Whether a score deserves the big treatment (an ace, an albatross, an eagle …).
 * @param {string | null | undefined} name  a scoreName
 */
export function isBigScore(name) {
  return typeof name === 'string' && BIG_SCORES.includes(name);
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
 * A scoreboard row's total and strokes to par as shown. A row that has finished no hole and
 * is not playing one (a player who left during the first hole) has no total: a dash, not a
 * total of 0 that reads as even par.
 * @param {{ scores: Array<number | null>, total: number, toPar: number, live?: unknown }} row
 * @returns {{ total: string, toPar: string }}
 */
export function totalText(row) {
  if (!row.live && row.scores.every((s) => s === null)) return { total: '–', toPar: '–' };
  return { total: String(row.total), toPar: formatToPar(row.toPar) };
}

/** What leading a record table is called (server/records: `holeEnd.records[].record`). */
const RECORD_WORDS = Object.freeze({
  allTime: 'New hole record',
  week: 'Best this week',
  day: 'Best today',
});

/**
 * The badges a player's finish earned (docs/protocol.md, `holeEnd`'s `records`).
 * @param {{ record?: string | null, personalBest?: boolean } | undefined} news
 * @returns {string[]}
 */
export function recordBadges(news) {
  if (!news) return [];
  const badges = [];
  const word = news.record
    ? RECORD_WORDS[/** @type {keyof typeof RECORD_WORDS} */ (news.record)]
    : null;
  if (word) badges.push(word);
  if (news.personalBest) badges.push('New personal best');
  return badges;
}

/**
 * The lines of the toast at a hole's end, best first, with the records each set.
 * @param {Array<{ playerId: string, strokes: number, status: string | null }>} results
 * @param {Map<string, string> | Record<string, string>} names  player id -> name
 * @param {number | null} par
 * @param {Array<{ playerId: string, record: string | null, personalBest: boolean }>} [records]
 * @returns {Array<{ playerId: string, name: string, strokes: number, text: string,
 *   badges: string[] }>}
 */
export function holeToastLines(results, names, par, records = []) {
  const nameOf = (id) => (names instanceof Map ? names.get(id) : names[id]) ?? 'Someone';
  return [...results]
    .sort((a, b) => a.strokes - b.strokes)
    .map((r) => ({
      playerId: r.playerId,
      name: nameOf(r.playerId),
      strokes: r.strokes,
      text: resultName(r.strokes, par, r.status),
      badges: recordBadges(records.find((n) => n.playerId === r.playerId)),
    }));
}

/**
 * What a shot's end means to the player who made it, or null when it needs no toast (a
 * hole-out is announced to the whole room, the player included: client/game/announcements.js).
 * @param {string} outcome  'rest' | 'holed' | 'water' | 'out' | 'timeout'
 */
export function shotOutcomeText(outcome) {
  switch (outcome) {
    case 'water':
      return 'Splash! Back to where you shot from, +1 stroke.';
    case 'out':
      return 'Out of bounds! Back to where you shot from, +1 stroke.';
    default:
      return null;
  }
}
