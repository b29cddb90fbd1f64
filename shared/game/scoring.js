/**
 * Strokes, penalties, caps and the end of a hole and of a course: the rules the server
 * decides with and a client may show, as pure functions.
 */
import { HOLE_STATUS } from '../protocol.js';
import { ZONE_KIND } from '../zone-kinds.js';

/** @typedef {'holed' | 'capped' | 'timeout' | 'missed' | 'absent'} HoleStatus */

/**
 * Outcomes that put the ball back where the shot started, with their penalty strokes: the
 * zones' (shared/zone-kinds.js), and leaving the page, 1.
 */
const PENALTIES = new Map([
  ...Object.values(ZONE_KIND).flatMap((k) =>
    k.outcome === null ? [] : [/** @type {[string, number]} */ ([k.outcome, k.penalty])],
  ),
  ['out', 1],
]);

/**
 * Scores the end of one shot.
 * @param {{ strokes: number, maxStrokes: number, outcome: string }} shot
 *   `strokes` already counts this shot (it is counted when accepted).
 * @returns {{ strokes: number, penalty: number, status: HoleStatus | null, backToStart: boolean }}
 *   Strokes include the penalty and never exceed maxStrokes. Holing out on the last allowed
 *   stroke is "holed", not "capped".
 */
export function scoreShot({ strokes, maxStrokes, outcome }) {
  const penalty = PENALTIES.get(outcome) ?? 0;
  const total = Math.min(strokes + penalty, maxStrokes);
  /** @type {HoleStatus | null} */
  let status = null;
  if (outcome === 'holed') status = HOLE_STATUS.HOLED;
  else if (total >= maxStrokes) status = HOLE_STATUS.CAPPED;
  return {
    strokes: total,
    penalty,
    status,
    backToStart: penalty > 0,
  };
}

/**
 * What a player still playing scores when the hole time limit has run out: the cap, so
 * that stalling never pays.
 * @param {number} maxStrokes
 */
export function timeoutScore(maxStrokes) {
  return { strokes: maxStrokes, status: /** @type {HoleStatus} */ (HOLE_STATUS.TIMEOUT) };
}

/**
 * What a player who joined late scores for a hole played before they came.
 * @param {number} maxStrokes
 */
export function missedScore(maxStrokes) {
  return { strokes: maxStrokes, status: /** @type {HoleStatus} */ (HOLE_STATUS.MISSED) };
}

/**
 * What a player still away when the hole ends scores for it: the cap, as for any hole not
 * finished (status "absent").
 * @param {number} maxStrokes
 */
export function absentScore(maxStrokes) {
  return { strokes: maxStrokes, status: /** @type {HoleStatus} */ (HOLE_STATUS.ABSENT) };
}

/**
 * A hole ends when every player the game still waits for (connected, or dropped only a
 * moment ago: a reload) is done with it (holed, capped, timed out) and no ball is rolling,
 * anyone's. Nobody waits for a player who stays away. A hole with no one to wait for never
 * ends by itself: it waits for someone to come back, or for the seats to expire.
 * @param {Array<{ status: HoleStatus | string | null, moving: boolean, waitedFor: boolean }>} players
 */
export function isHoleOver(players) {
  let waited = 0;
  for (const p of players) {
    if (p.moving) return false;
    if (!p.waitedFor) continue;
    if (p.status === null) return false;
    waited += 1;
  }
  return waited > 0;
}

/**
 * The course ends after its last hole.
 * @param {number} holeIndex  the hole just finished, 0-based
 * @param {number} holeCount
 */
export function isCourseOver(holeIndex, holeCount) {
  return holeIndex + 1 >= holeCount;
}

/**
 * @typedef {object} ScoreRow
 * @property {string} playerId
 * @property {string} name
 * @property {string} color
 * @property {Array<number | null>} scores     per hole; null = not finished
 * @property {Array<HoleStatus | null>} statuses
 * @property {boolean} [left]  left the room: kept, and ranked after the rest when it left
 *   before the course was over (a hole it did not finish)
 */

/**
 * The scoreboard: totals, strokes to par and competition ranks (equal totals share a rank:
 * 1, 1, 3). Rows keep the given order among equals (seat order). Players who left keep
 * their rows, marked `left`. One who left before the course was over (a hole left without
 * a score) is ranked after everyone who stayed: a low total over fewer holes is no win. One
 * who left after the last hole keeps their place.
 * @param {Array<{ levelId: string, name: string, par: number | null }>} holes
 * @param {ScoreRow[]} rows
 */
export function buildScoreboard(holes, rows) {
  const unfinished = (/** @type {{ left: boolean, scores: Array<number | null> }} */ row) =>
    row.left && row.scores.some((s) => s === null);
  const scored = rows.map((row) => {
    let total = 0;
    let toPar = 0;
    row.scores.forEach((score, i) => {
      if (score === null) return;
      total += score;
      const par = holes[i]?.par;
      if (typeof par === 'number') toPar += score - par;
    });
    return {
      ...row,
      scores: [...row.scores],
      statuses: [...row.statuses],
      left: row.left === true,
      total,
      toPar,
      rank: 0,
    };
  });
  const ranked = scored
    .map((row, order) => ({ row, order }))
    .sort(
      (a, b) =>
        Number(unfinished(a.row)) - Number(unfinished(b.row)) ||
        a.row.total - b.row.total ||
        a.order - b.order,
    )
    .map(({ row }) => row);
  ranked.forEach((row, i) => {
    const prev = ranked[i - 1];
    const tied = prev && prev.total === row.total && unfinished(prev) === unfinished(row);
    row.rank = tied ? prev.rank : i + 1;
  });
  return {
    holes: holes.map((hole, index) => ({
      index,
      levelId: hole.levelId,
      name: hole.name,
      par: hole.par,
    })),
    rows: ranked,
  };
}
