/**
 * Where the records live (server/records/): a log file in DATA_DIR by default
 * (file-record-store.js), Redis in a cluster (redis-record-store.js), memory in tests. Each
 * level has one tables document, and each player (identity hash) one personal best per
 * level. The interface, asynchronous throughout:
 *
 *   tables(levelId): Promise<TablesDoc | null>
 *   updateTables(levelId, change): Promise<TablesDoc>    change(doc | null) -> doc, atomic:
 *       a change made meanwhile elsewhere (another node) is never lost; `change` may run
 *       again on the newer document, so it is pure; a change that changes nothing (most
 *       finishes, once a level's tables are full) writes nothing
 *   updateBest(levelId, who, change): Promise<{ before: Best | null, after: Best }>  the same
 *   keptAmong(replayIds): Promise<Set<string>>   those a stored table points at: the replay
 *       retention (replay-store.js) never forgets them
 *   close?(): Promise<void>
 *
 * Bounded: the tables are RECORD_TABLE_SIZE entries each, and at most BESTS_KEPT personal
 * bests are kept (those of the players seen least recently go first; Redis lets them expire
 * after BEST_TTL_S). tests/helpers/record-store-contract.js holds every store to this.
 *
 * @typedef {import('../records/tables.js').TablesDoc} TablesDoc
 * @typedef {import('../records/tables.js').Best} Best
 *
 * @typedef {object} RecordStore
 * @property {string} kind
 * @property {(levelId: string) => Promise<TablesDoc | null>} tables
 * @property {(levelId: string, change: (doc: TablesDoc | null) => TablesDoc) => Promise<TablesDoc>} updateTables
 * @property {(levelId: string, who: string, change: (best: Best | null) => Best) =>
 *   Promise<{ before: Best | null, after: Best }>} updateBest
 * @property {(replayIds: string[]) => Promise<Set<string>>} keptAmong
 * @property {() => Promise<void>} [close]
 */
import { replayIdsOf } from '../records/tables.js';

/** Personal bests kept by a file or memory store, in all. */
export const BESTS_KEPT = 100_000;

/** How long Redis keeps a personal best nobody improved or renewed, in seconds (400 days). */
export const BEST_TTL_S = 400 * 86_400;

/**
 * The records in memory: for tests, the model of the interface, and the file store's
 * working copy.
 * @param {object} [options]
 * @param {(change: { tables?: [string, TablesDoc], best?: [string, string, Best] }) => Promise<void>} [options.persist]
 *   called with every change before it is answered (the file store appends it)
 * @param {number} [options.bestsKept]
 */
export function createMemoryRecordStore({ persist = async () => {}, bestsKept = BESTS_KEPT } = {}) {
  /** @type {Map<string, TablesDoc>} */
  const tables = new Map();
  /** @type {Map<string, Best>} by `levelId who`, the least recently changed first */
  const bests = new Map();
  /** Every replay a table points at (a replay is of one level: one document names it). */
  const refs = new Set();

  /**
   * @param {string} levelId
   * @param {TablesDoc} doc
   */
  function setTables(levelId, doc) {
    const before = replayIdsOf(tables.get(levelId) ?? null);
    const after = replayIdsOf(doc);
    for (const id of before) if (!after.has(id)) refs.delete(id);
    for (const id of after) refs.add(id);
    tables.set(levelId, doc);
  }

  /**
   * @param {string} levelId
   * @param {string} who
   * @param {Best} best
   */
  function setBest(levelId, who, best) {
    const key = `${levelId} ${who}`;
    bests.delete(key);
    bests.set(key, best);
    while (bests.size > bestsKept) bests.delete(/** @type {string} */ (bests.keys().next().value));
  }

  return {
    kind: 'memory',
    /** Loads a stored change without persisting it again (the file store's replay). */
    load: { tables: setTables, best: setBest },
    /** How many documents are kept: the lines a compacted log holds. */
    size: () => tables.size + bests.size,
    /** Everything kept, for a compaction: [levelId, doc] and [levelId, who, best]. */
    entries: () => ({
      tables: [...tables],
      bests: [...bests].map(([key, best]) => [...key.split(' '), best]),
    }),
    async tables(levelId) {
      return tables.get(levelId) ?? null;
    },
    async updateTables(levelId, change) {
      const before = tables.get(levelId) ?? null;
      const doc = change(before);
      // A change that changes nothing (a finish that places in no table) is not written.
      if (before !== null && JSON.stringify(doc) === JSON.stringify(before)) return doc;
      setTables(levelId, doc);
      await persist({ tables: [levelId, doc] });
      return doc;
    },
    async updateBest(levelId, who, change) {
      const before = bests.get(`${levelId} ${who}`) ?? null;
      const after = change(before);
      setBest(levelId, who, after);
      await persist({ best: [levelId, who, after] });
      return { before, after };
    },
    async keptAmong(replayIds) {
      return new Set(replayIds.filter((id) => refs.has(id)));
    },
  };
}
