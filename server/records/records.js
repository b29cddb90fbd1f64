/**
 * The records as the server keeps them: every hole a room played, once its replay is stored,
 * counts each finish (a ball holed) in the level's tables of all time, this week and today,
 * and in the player's personal best (the rules: tables.js). They come from the rooms only:
 * no endpoint takes a score, so a record is always a hole the server itself simulated, with
 * its replay to prove it. `GET /api/levels/:id/records` shows the tables
 * (server/http/records-api.js); the hole's end tells its players what they set.
 */
import { HOLE_STATUS } from '../../shared/protocol.js';
import { withFinish, recordKind, tablesAt, betterBest } from './tables.js';

/**
 * What a finish set, as the hole's end names it (docs/protocol.md `holeEnd`).
 * @typedef {{ playerId: string, record: 'allTime' | 'week' | 'day' | null,
 *   personalBest: boolean }} RecordNews
 */

/**
 * @param {object} deps
 * @param {import('../store/record-store.js').RecordStore} deps.store
 * @param {() => number} [deps.now]  the clock the day's and week's tables are read at
 * @param {{ warn: Function }} [deps.log]
 */
export function createRecords({ store, now = Date.now, log }) {
  return {
    store,
    /**
     * Counts a stored hole's finishes. Never fails: a store that cannot be reached is logged
     * and the hole's end names no records.
     * @param {import('../../shared/game/replay/replay.js').HoleReplay} replay
     * @param {string} replayId
     * @param {number} at  when the hole ended
     * @param {Record<string, string | null>} identities  player id: identity hash
     * @returns {Promise<RecordNews[]>}  for the players who set something
     */
    async record(replay, replayId, at, identities) {
      const names = new Map(replay.players.map((p) => [p.id, p.name]));
      const finishes = replay.results
        .filter((r) => r.status === HOLE_STATUS.HOLED)
        .map((r) => ({
          playerId: r.playerId,
          entry: {
            name: /** @type {string} */ (names.get(r.playerId)),
            strokes: r.strokes,
            at,
            replayId,
            who: identities[r.playerId] ?? null,
          },
        }));
      if (finishes.length === 0) return [];
      try {
        /** @type {Map<string, ReturnType<typeof recordKind>>} */
        let kinds = new Map();
        await store.updateTables(replay.levelId, (doc) => {
          kinds = new Map();
          let tables = doc;
          for (const { playerId, entry } of finishes) {
            const placed = withFinish(tables, entry);
            tables = placed.doc;
            kinds.set(playerId, recordKind(placed.ranks));
          }
          return /** @type {NonNullable<typeof tables>} */ (tables);
        });
        const news = await Promise.all(
          finishes.map(async ({ playerId, entry }) => {
            let personalBest = false;
            if (entry.who !== null) {
              const finish = { strokes: entry.strokes, at, replayId };
              const { before } = await store.updateBest(replay.levelId, entry.who, (best) =>
                betterBest(best, finish),
              );
              personalBest = before !== null && entry.strokes < before.strokes;
            }
            return { playerId, record: kinds.get(playerId) ?? null, personalBest };
          }),
        );
        return news.filter((n) => n.record !== null || n.personalBest);
      } catch (err) {
        log?.warn(
          { event: 'records_failed', level: replay.levelId, replay: replayId, err },
          'records not counted',
        );
        return [];
      }
    },
    /**
     * A level's tables as shown now.
     * @param {string} levelId
     */
    async tables(levelId) {
      return tablesAt(await store.tables(levelId), now());
    },
    /** The replay retention's `kept`: the replays a table points at. */
    kept: (/** @type {string[]} */ ids) => store.keptAmong(ids),
  };
}
