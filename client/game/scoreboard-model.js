/**
 * The scoreboard as shown (pure): the server's scoreboard (from the last holeEnd or
 * courseEnd) with the hole being played filled in live from each player's strokes, and
 * with the room's current players (a late joiner appears at once, a player who left is
 * gone). Before any hole has ended there is no server scoreboard yet; one is built with
 * the same shared/game rule the server uses (`buildScoreboard`, injected).
 */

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
 * @property {{ strokes: number, status: string | null } | null} live  the current hole, in play
 */

/**
 * @param {any} room  the room snapshot (room-state.js)
 * @param {(holes: any[], rows: any[]) => { holes: any[], rows: any[] }} buildScoreboard
 * @returns {{ holes: Array<{ index: number, name: string, par: number | null }>, rows: ShownRow[],
 *   currentHole: number | null, final: boolean }}
 */
export function shownScoreboard(room, buildScoreboard) {
  const courseHoles = room.course?.holes ?? [];
  const holeCount = room.scoreboard?.holes.length ?? courseHoles.length;
  const base =
    room.scoreboard ??
    buildScoreboard(
      courseHoles,
      room.players.map((p) => ({
        playerId: p.id,
        name: p.name,
        color: p.color,
        scores: padScores(p.scores, holeCount),
        statuses: new Array(holeCount).fill(null),
      })),
    );
  const playing = room.phase === 'playing' && room.hole;
  const currentHole = playing || room.phase === 'between' ? (room.hole?.index ?? null) : null;
  const byId = new Map(base.rows.map((r) => [r.playerId, r]));
  /** @type {ShownRow[]} */
  const rows = [];
  for (const row of base.rows) {
    const player = room.players.find((p) => p.id === row.playerId);
    if (!player) continue;
    rows.push({ ...row, name: player.name, color: player.color, live: null });
  }
  for (const player of room.players) {
    if (byId.has(player.id)) continue;
    const scores = padScores(player.scores, holeCount);
    rows.push({
      playerId: player.id,
      name: player.name,
      color: player.color,
      scores,
      statuses: new Array(holeCount).fill(null),
      total: scores.reduce((sum, s) => sum + (s ?? 0), 0),
      toPar: 0,
      rank: rows.length + 1,
      live: null,
    });
  }
  if (playing) {
    for (const row of rows) {
      const player = room.players.find((p) => p.id === row.playerId);
      if (player && row.scores[room.hole.index] === null) {
        row.live = { strokes: player.strokes, status: player.holeStatus ?? null };
      }
    }
  }
  return {
    holes: base.holes.map((h, i) => ({ index: i, name: h.name, par: h.par ?? null })),
    rows,
    currentHole,
    final: room.phase === 'finished',
  };
}

/** @param {Array<number | null> | undefined} scores @param {number} count */
function padScores(scores, count) {
  const out = new Array(count).fill(null);
  (scores ?? []).slice(0, count).forEach((s, i) => (out[i] = s ?? null));
  return out;
}
