/**
 * Strokes, penalties, caps and the end of a hole and of a course: the rules the server
 * decides with and a client may show, as pure functions.
 */
import { HOLE_STATUS } from '../protocol.js';

/** @typedef {'holed' | 'capped' | 'timeout' | 'missed'} HoleStatus */

/** Outcomes that put the ball back where the shot started, with 1 penalty stroke. */
const PENALTY_OUTCOMES = new Set(['water', 'out']);

/**
 * Scores the end of one shot.
 * @param {{ strokes: number, maxStrokes: number, outcome: string }} shot
 *   `strokes` already counts this shot (it is counted when accepted).
 * @returns {{ strokes: number, penalty: 0 | 1, status: HoleStatus | null, backToStart: boolean }}
 *   Strokes include the penalty and never exceed maxStrokes. Holing out on the last allowed
 *   stroke is "holed", not "capped".
 */
export function scoreShot({ strokes, maxStrokes, outcome }) {
  const penalty = PENALTY_OUTCOMES.has(outcome) ? 1 : 0;
  const total = Math.min(strokes + penalty, maxStrokes);
  /** @type {HoleStatus | null} */
  let status = null;
  if (outcome === 'holed') status = HOLE_STATUS.HOLED;
  else if (total >= maxStrokes) status = HOLE_STATUS.CAPPED;
  return {
    strokes: total,
    penalty: /** @type {0 | 1} */ (penalty),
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
 * A hole ends when every seated player is done with it (holed, capped, timed out) and no
 * ball is rolling. A hole with no players never ends by itself.
 * @param {Array<{ status: HoleStatus | null, moving: boolean }>} players
 */
export function isHoleOver(players) {
  return players.length > 0 && players.every((p) => p.status !== null && !p.moving);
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
 * The next player to shoot in turn-based mode: seat order, starting after `afterSeat` and
 * wrapping round (so the same player again when no one else can shoot).
 * @param {Array<{ seat: number, canShoot: boolean }>} players
 * @param {number} afterSeat  -1 to start from the lowest seat
 * @returns {number | null}  the seat, or null when no one can shoot
 */
export function nextTurnSeat(players, afterSeat) {
  const eligible = players
    .filter((p) => p.canShoot)
    .map((p) => p.seat)
    .sort((a, b) => a - b);
  if (eligible.length === 0) return null;
  return eligible.find((seat) => seat > afterSeat) ?? eligible[0];
}

/**
 * @typedef {object} ScoreRow
 * @property {string} playerId
 * @property {string} name
 * @property {string} color
 * @property {Array<number | null>} scores     per hole; null = not finished
 * @property {Array<HoleStatus | null>} statuses
 */

/**
 * The scoreboard: totals, strokes to par and competition ranks (equal totals share a rank:
 * 1, 1, 3). Rows keep the given order among equals (seat order).
 * @param {Array<{ levelId: string, name: string, par: number | null }>} holes
 * @param {ScoreRow[]} rows
 */
export function buildScoreboard(holes, rows) {
  const scored = rows.map((row) => {
    let total = 0;
    let toPar = 0;
    row.scores.forEach((score, i) => {
      if (score === null) return;
      total += score;
      const par = holes[i]?.par;
      if (typeof par === 'number') toPar += score - par;
    });
    return { ...row, scores: [...row.scores], statuses: [...row.statuses], total, toPar, rank: 0 };
  });
  const ranked = scored
    .map((row, order) => ({ row, order }))
    .sort((a, b) => a.row.total - b.row.total || a.order - b.order)
    .map(({ row }) => row);
  ranked.forEach((row, i) => {
    row.rank = i > 0 && ranked[i - 1].total === row.total ? ranked[i - 1].rank : i + 1;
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
