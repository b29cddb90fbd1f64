/**
 * Where replays live (shared/game/replay): files in DATA_DIR/replays by default
 * (file-replay-store.js), Redis in a cluster (redis-replay-store.js), memory in tests. The
 * interface, asynchronous throughout:
 *
 *   put(replay): Promise<{ created: boolean }>  idempotent: ids are content addresses
 *   get(id): Promise<HoleReplay | null>
 *   stats(): Promise<{ count: number, bytes: number }>
 *   close?(): Promise<void>
 *
 * Kept and bounded: after each put, the store forgets replays by `replaysToForget` (at most
 * `perLevel` replays of one level and `maxBytes` in all, the oldest first), never one that
 * a record points at (`kept(ids)` answers which of the ids: server/store/record-store.js). tests/helpers/replay-store-contract.js holds every
 * store to this.
 *
 * @typedef {import('../../shared/game/replay/replay.js').HoleReplay & { id: string }} StoredReplay
 * @typedef {{ id: string, levelId: string, at: number, bytes: number }} ReplayEntry
 * @typedef {{ perLevel: number, maxBytes: number,
 *   kept?: (ids: string[]) => Promise<ReadonlySet<string>> }} Retention
 *
 * @typedef {object} ReplayStore
 * @property {string} kind
 * @property {(replay: StoredReplay) => Promise<{ created: boolean }>} put
 * @property {(id: string) => Promise<StoredReplay | null>} get
 * @property {() => Promise<{ count: number, bytes: number }>} stats
 * @property {() => Promise<void>} [close]
 */
import { REPLAY_ID_PATTERN } from '../../shared/protocol.js';

/**
 * The replays to forget so that the rest fit the retention: per level, then in all, the
 * oldest first (ties by id); never a kept one.
 * @param {ReplayEntry[]} entries
 * @param {{ perLevel: number, maxBytes: number }} retention
 * @param {ReadonlySet<string>} [keptIds]  those a record points at
 * @returns {string[]}
 */
export function replaysToForget(entries, { perLevel, maxBytes }, keptIds = new Set()) {
  const kept = (/** @type {string} */ id) => keptIds.has(id);
  const oldestFirst = [...entries].sort((a, b) => a.at - b.at || a.id.localeCompare(b.id));
  const forget = new Set();
  /** @type {Map<string, number>} */
  const left = new Map();
  for (const e of oldestFirst) left.set(e.levelId, (left.get(e.levelId) ?? 0) + 1);
  for (const e of oldestFirst) {
    const count = /** @type {number} */ (left.get(e.levelId));
    if (count > perLevel && !kept(e.id)) {
      forget.add(e.id);
      left.set(e.levelId, count - 1);
    }
  }
  let bytes = oldestFirst.reduce((sum, e) => (forget.has(e.id) ? sum : sum + e.bytes), 0);
  for (const e of oldestFirst) {
    if (bytes <= maxBytes) break;
    if (forget.has(e.id) || kept(e.id)) continue;
    forget.add(e.id);
    bytes -= e.bytes;
  }
  return [...forget];
}

/**
 * The kept ones among `ids` (none without a `kept`), and the replays just put: a put never
 * forgets its own replay, which the records have not seen yet (they count a hole once its
 * replay is stored); a later put forgets it if no record points at it by then.
 * @param {Retention} retention
 * @param {string[]} ids
 * @param {Iterable<string>} [justPut]
 * @returns {Promise<Set<string>>}
 */
export async function keptOf(retention, ids, justPut = []) {
  const kept = new Set(retention.kept ? await retention.kept(ids) : []);
  for (const id of justPut) kept.add(id);
  return kept;
}

/**
 * When a store prunes: after its puts, in passes, one at a time, each for every put made
 * since the last pass began. A hole ends in a thousand rooms at once, and their puts come
 * together: they share a pass or two instead of pruning a thousand times over (each prune
 * reading the whole index, or forgetting the same oldest replays again). A put's promise
 * waits for the pass after it, so that the retention holds once a put has resolved; a pass
 * that fails is logged and the next put's catches up, and the put still counts.
 * @param {(justPut: Map<string, Set<string>>) => Promise<void>} pass  prunes, given the
 *   replays put since the last pass (never forgotten by it), by level
 * @param {{ warn: Function }} [log]
 * @returns {(levelId: string, id: string) => Promise<void>}  the prune after a put
 */
export function prunePasses(pass, log) {
  /** @type {Map<string, Set<string>>} */
  let due = new Map();
  /** @type {Promise<void>} */
  let tail = Promise.resolve();
  const next = () => {
    if (due.size === 0) return undefined;
    const puts = due;
    due = new Map();
    return pass(puts);
  };
  return (levelId, id) => {
    const ids = due.get(levelId) ?? new Set();
    ids.add(id);
    due.set(levelId, ids);
    tail = tail.then(next).catch((err) => {
      log?.warn({ event: 'replay_prune_failed', err }, 'replays not pruned');
    });
    return tail;
  };
}

/** @param {Map<string, Set<string>>} puts  a pass's puts, by level: their ids */
export const idsOf = (puts) => [...puts.values()].flatMap((ids) => [...ids]);

/**
 * A pass over a whole index (the memory and file stores): the ids it forgets, never one that
 * is kept or was put since the last pass.
 * @param {ReplayEntry[]} entries
 * @param {Retention} retention
 * @param {Map<string, Set<string>>} puts
 */
export async function forgottenInPass(entries, retention, puts) {
  const kept = await keptOf(
    retention,
    entries.map((e) => e.id),
    idsOf(puts),
  );
  return replaysToForget(entries, retention, kept);
}

/** @param {string} id */
export function checkReplayId(id) {
  if (!REPLAY_ID_PATTERN.test(id)) throw new Error(`bad replay id "${id}"`);
}

/**
 * An in-memory store: for tests, and the model of the interface.
 * @param {Retention} retention
 * @returns {ReplayStore}
 */
export function createMemoryReplayStore(retention) {
  /** @type {Map<string, { text: string, entry: ReplayEntry }>} */
  const replays = new Map();
  const prune = prunePasses(async (puts) => {
    const entries = [...replays.values()].map((r) => r.entry);
    for (const id of await forgottenInPass(entries, retention, puts)) replays.delete(id);
  });
  return {
    kind: 'memory',
    async put(replay) {
      checkReplayId(replay.id);
      if (replays.has(replay.id)) return { created: false };
      const text = JSON.stringify(replay);
      const entry = {
        id: replay.id,
        levelId: replay.levelId,
        at: replay.startedAt,
        bytes: Buffer.byteLength(text),
      };
      replays.set(replay.id, { text, entry });
      await prune(replay.levelId, replay.id);
      return { created: true };
    },
    async get(id) {
      const found = replays.get(id);
      return found ? JSON.parse(found.text) : null;
    },
    async stats() {
      let bytes = 0;
      for (const r of replays.values()) bytes += r.entry.bytes;
      return { count: replays.size, bytes };
    },
  };
}
