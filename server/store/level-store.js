/**
 * Where uploaded levels live. The game needs only this small interface, asynchronous
 * throughout, so that a shared store can replace the embedded one: the files of one data
 * directory (file-level-store.js), or Redis for a cluster (redis-level-store.js).
 *
 *   list(): Promise<LevelMeta[]>                   every stored level, oldest first
 *   has(id): Promise<boolean>
 *   get(id): Promise<{ meta, svg: Uint8Array } | null>
 *   put(meta, svg): Promise<{ created: boolean }>  idempotent: an existing id is kept as is
 *   size(): Promise<number>
 *   close?(): Promise<void>
 *
 * Ids are content addresses (see server/levels/catalog.js), so `put` of an id already
 * stored is a no-op and two stores can never disagree about what an id holds. A damaged
 * entry is skipped (and logged) by `list`, `has` and `get`, never thrown: one bad level must
 * not take the others with it (`size` may still count it). tests/unit/server/level-store-contract.js holds every store to this.
 *
 * @typedef {object} LevelMeta
 * @property {string} id
 * @property {string} sha256     of the uploaded bytes
 * @property {string} name
 * @property {number | null} par
 * @property {number} bytes
 * @property {string} createdAt  ISO 8601
 *
 * @typedef {object} LevelStore
 * @property {string} kind
 * @property {() => Promise<LevelMeta[]>} list
 * @property {(id: string) => Promise<boolean>} has
 * @property {(id: string) => Promise<{ meta: LevelMeta, svg: Uint8Array } | null>} get
 * @property {(meta: LevelMeta, svg: Uint8Array) => Promise<{ created: boolean }>} put
 * @property {() => Promise<number>} size
 * @property {() => Promise<void>} [close]
 */

import { LEVEL_ID_PATTERN } from '../../shared/protocol.js';

/**
 * The order of `list`: oldest first, ties by id.
 * @param {LevelMeta} a
 * @param {LevelMeta} b
 */
export const byAge = (a, b) => a.createdAt.localeCompare(b.createdAt) || a.id.localeCompare(b.id);

/** An in-memory store: for tests, and the model of the interface. */
export function createMemoryLevelStore() {
  /** @type {Map<string, { meta: LevelMeta, svg: Uint8Array }>} */
  const levels = new Map();
  /** @type {LevelStore} */
  const store = {
    kind: 'memory',
    list: async () => [...levels.values()].map((l) => ({ ...l.meta })).sort(byAge),
    has: async (id) => levels.has(id),
    get: async (id) => {
      const level = levels.get(id);
      return level ? { meta: { ...level.meta }, svg: Uint8Array.from(level.svg) } : null;
    },
    put: async (meta, svg) => {
      if (!LEVEL_ID_PATTERN.test(meta.id)) throw new Error(`bad level id "${meta.id}"`);
      if (levels.has(meta.id)) return { created: false };
      levels.set(meta.id, { meta: { ...meta }, svg: Uint8Array.from(svg) });
      return { created: true };
    },
    size: async () => levels.size,
  };
  return store;
}
