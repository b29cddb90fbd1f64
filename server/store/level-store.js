/**
 * Where uploaded levels live. The game needs only this small interface, so a shared
 * store (PostgreSQL, an S3-compatible bucket) can replace the embedded one when one host
 * is not enough:
 *
 *   list(): LevelMeta[]                          every stored level, oldest first
 *   has(id): boolean
 *   get(id): Promise<{ meta, svg: Uint8Array } | null>
 *   put(meta, svg): Promise<{ created: boolean }>  idempotent: an existing id is kept as is
 *   size: number
 *
 * Ids are content addresses (see server/levels/catalog.js), so `put` of an id already
 * stored is a no-op and two stores can never disagree about what an id holds.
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
 * @property {() => LevelMeta[]} list
 * @property {(id: string) => boolean} has
 * @property {(id: string) => Promise<{ meta: LevelMeta, svg: Uint8Array } | null>} get
 * @property {(meta: LevelMeta, svg: Uint8Array) => Promise<{ created: boolean }>} put
 * @property {number} size
 */

/** An in-memory store: for tests, and the model of the interface. */
export function createMemoryLevelStore() {
  /** @type {Map<string, { meta: LevelMeta, svg: Uint8Array }>} */
  const levels = new Map();
  /** @type {LevelStore} */
  const store = {
    kind: 'memory',
    list: () =>
      [...levels.values()]
        .map((l) => ({ ...l.meta }))
        .sort((a, b) => a.createdAt.localeCompare(b.createdAt) || a.id.localeCompare(b.id)),
    has: (id) => levels.has(id),
    get: async (id) => levels.get(id) ?? null,
    put: async (meta, svg) => {
      if (levels.has(meta.id)) return { created: false };
      levels.set(meta.id, { meta: { ...meta }, svg: Uint8Array.from(svg) });
      return { created: true };
    },
    get size() {
      return levels.size;
    },
  };
  return store;
}
