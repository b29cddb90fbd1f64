/**
 * "Race the record" (the room option `raceRecord`): the hole's record holder plays beside
 * you as a translucent ghost ball. The ghost is the record's replay (client/replay/
 * timeline.js, simulated here with the hole's own physics), so it costs the server nothing
 * per frame. It waits on the tee until you take your first shot, then plays the holder's
 * shots at their own pace: each one as long after their first as it was hit in their hole.
 * On a hole with movers it plays on the hole clock instead, each shot at the hole time it was
 * hit in the record's hole, so the ghost meets the blades where they are.
 */
import { buildTimeline } from '../replay/timeline.js';

/**
 * @typedef {object} Ghost
 * @property {string} name      the record holder
 * @property {number} strokes   their record
 * @property {number} durationS from their first shot to their ball's rest in the cup
 * @property {number} firstS    the hole time of their first shot
 * @property {(elapsedS: number) => { x: number, y: number, moving: boolean, holed: boolean }} positionAt
 *   where their ball is `elapsedS` after your first shot (on the tee before it)
 */

/**
 * The ghost of a record (pure).
 * @param {import('@shared/game/replay/replay.js').HoleReplay} replay  the record's replay
 * @param {{ name: string, strokes: number }} record  its entry in the tables
 * @param {import('../replay/timeline.js').Simulate} simulate  the hole's physics, recording
 * @returns {Ghost | null}  null when the replay has no such player
 */
export function ghostOf(replay, record, simulate) {
  // Names are unique within a room, and a record keeps the name its holder played with.
  const index = replay.players.findIndex((p) => p.name === record.name);
  if (index < 0) return null;
  const holder = replay.players[index];
  const timeline = buildTimeline(replay, simulate);
  const own = timeline.shots.filter((s) => s.playerId === holder.id);
  if (own.length === 0) return null;
  const firstS = own[0].startS;
  const lastS = own.reduce((end, s) => Math.max(end, s.endS), firstS);
  return {
    name: holder.name,
    strokes: record.strokes,
    durationS: lastS - firstS,
    firstS,
    positionAt(elapsedS) {
      const at = timeline.positionsAt(firstS + Math.max(0, elapsedS))[index];
      return { x: at.x, y: at.y, moving: at.moving, holed: at.holed };
    },
  };
}

/**
 * The ghost of a level's record of all time, or null (no record yet, or its replay is gone
 * or no longer of this hole: loadReplay checks the level's content hash).
 * @param {string} levelId
 * @param {import('../replay/timeline.js').Simulate} simulate
 * @param {object} deps
 * @param {(id: string) => Promise<any>} deps.getRecords
 * @param {(id: string) => Promise<any>} deps.loadReplay
 * @returns {Promise<Ghost | null>}
 */
export async function loadGhost(levelId, simulate, { getRecords, loadReplay }) {
  const tables = await getRecords(levelId);
  const record = tables?.allTime?.[0];
  if (!record) return null;
  const loaded = await loadReplay(record.replayId);
  if (!loaded.ok || loaded.replay.levelId !== levelId) return null;
  return ghostOf(loaded.replay, record, simulate);
}
