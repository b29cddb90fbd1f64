/**
 * The scoreboard as shown (pure): the server's scoreboard (from the last snapshot, holeEnd
 * or courseEnd) with the room as it is now: a late joiner appears at once, a player who
 * left keeps their row and scores, marked `left` (docs/protocol.md, "Scoreboard"), and the
 * hole being played is filled in live from each player's strokes. Rows are ranked by the
 * same shared/game rule the server ranks with (`buildScoreboard`, injected), so a player
 * who leaves drops below everyone who stayed at once, as in the server's next scoreboard.
 */
import { PHASE } from '@shared/protocol.js';

/**
 * @typedef {object} ShownRow
 * @property {string} playerId
 * @property {string} name
 * @property {string} color
 * @property {Array<number | null>} scores
 * @property {Array<string | null>} statuses
 * @property {number} total
 * @property {number} toPar
 * @property {number} rank
 * @property {boolean} left  left the room during the course (or their seat expired)
 * @property {{ strokes: number, status: string | null } | null} live  the current hole, in play
 */

/**
 * @param {any} room  the room snapshot (room-state.js)
 * @param {(holes: any[], rows: any[]) => { holes: any[], rows: any[] }} buildScoreboard
 * @returns {{ holes: Array<{ index: number, name: string, par: number | null }>, rows: ShownRow[],
 *   currentHole: number | null, final: boolean }}
 */
export function shownScoreboard(room, buildScoreboard) {
  const holes = room.scoreboard?.holes ?? room.course?.holes ?? [];
  const holeCount = holes.length;
  const players = new Map(room.players.map((p) => [p.id, p]));
  const departed = new Map((room.departed ?? []).map((d) => [d.playerId, d]));
  const rows = [];
  const listed = new Set();
  for (const row of room.scoreboard?.rows ?? []) {
    const player = players.get(row.playerId);
    if (player) rows.push({ ...row, name: player.name, color: player.color, left: false });
    else if (row.left || departed.has(row.playerId)) rows.push({ ...row, left: true });
    else continue; // not in this room's course (a stale row): nothing to show
    listed.add(row.playerId);
  }
  // Who left before the server's scoreboard had them (during the first hole), then who
  // joined since it was sent.
  for (const d of departed.values()) {
    if (!listed.has(d.playerId)) rows.push(newRow(d.playerId, d, holeCount, true));
  }
  for (const player of room.players) {
    if (!listed.has(player.id)) rows.push(newRow(player.id, player, holeCount, false));
  }
  const board = buildScoreboard(holes, rows);
  const playing = room.phase === PHASE.PLAYING && room.hole;
  const currentHole = playing || room.phase === PHASE.BETWEEN ? (room.hole?.index ?? null) : null;
  return {
    holes: board.holes.map((h, i) => ({ index: i, name: h.name, par: h.par ?? null })),
    rows: board.rows.map((row) => {
      const player = row.left ? null : players.get(row.playerId);
      const live =
        playing && player && row.scores[room.hole.index] === null
          ? { strokes: player.strokes, status: player.holeStatus ?? null }
          : null;
      return { ...row, live };
    }),
    currentHole,
    final: room.phase === PHASE.FINISHED,
  };
}

/**
 * A row for someone the server's scoreboard does not list yet.
 * @param {string} playerId
 * @param {{ name: string, color: string, scores?: Array<number | null>,
 *   statuses?: Array<string | null> }} who
 * @param {number} count  holes in the course
 * @param {boolean} left
 */
function newRow(playerId, who, count, left) {
  return {
    playerId,
    name: who.name,
    color: who.color,
    scores: pad(who.scores, count),
    statuses: pad(who.statuses, count),
    left,
  };
}

/**
 * @template T
 * @param {Array<T | null> | undefined} values
 * @param {number} count
 * @returns {Array<T | null>}
 */
function pad(values, count) {
  const out = new Array(count).fill(null);
  (values ?? []).slice(0, count).forEach((v, i) => (out[i] = v ?? null));
  return out;
}
