/**
 * Where uploaded levels live. The game needs only this small interface, asynchronous
 * throughout, so that a shared store can replace the embedded one: the files of one data
 * directory (file-level-store.js), or Redis for a cluster (redis-level-store.js).
 *
 *   list(): Promise<LevelMeta[]>            every level not deleted, at its latest version,
 *                                           oldest first (its first upload; a replace never moves it)
 *   has(id): Promise<boolean>               a level that is not deleted
 *   get(id, version?): Promise<{ meta, svg: Uint8Array } | null>
 *                                           a version (the latest by default), deleted or not
 *   put(meta, svg): Promise<{ created: boolean }>
 *                                           a new level at version 1; idempotent: an existing id,
 *                                           deleted or not, is kept as is
 *   replace(id, content, svg, options?): Promise<{ version: number } | null>
 *                                           appends the next version; null when there is no such
 *                                           level, or it is deleted (unless options.revive)
 *   remove(id, at?): Promise<boolean>       deletes the level: out of list, has and size, its
 *                                           versions still readable by get; false when none
 *   size(): Promise<number>                 levels not deleted
 *   close?(): Promise<void>
 *
 * A level's id is the content address of its first upload (server/levels/catalog.js) and
 * stays its id across versions; a version, once written, never changes, so what an address
 * (shared/protocol.js `versionAddress`) names is the same in every store and forever.
 * Replaces and removes of one level are atomic and in order: of two replaces at once each
 * gets its own version. The format of what is kept per level is server/store/level-doc.js.
 * A damaged entry is skipped (and logged) by every method, never thrown: one bad level must
 * not take the others with it (`size` may still count it). tests/helpers/level-store-contract.js
 * holds every store to this.
 *
 * @typedef {object} NewLevel  what `put` is given
 * @property {string} id
 * @property {string} sha256     of the uploaded bytes
 * @property {string} name
 * @property {number | null} par
 * @property {number} bytes
 * @property {string} createdAt  ISO 8601
 * @property {string | null} [editTokenHash]  SHA-256 (hex) of its edit token; none: not editable
 * @property {object} [analysis]  the hole analysis of this file (shared/analysis)
 *
 * @typedef {object} NewVersion  what `replace` is given
 * @property {string} sha256
 * @property {string} name
 * @property {number | null} par
 * @property {number} bytes
 * @property {string} createdAt  ISO 8601: when this version was uploaded
 * @property {object} [analysis]  the hole analysis of this file
 *
 * @typedef {object} LevelMeta  one version of a level, as the stores answer it
 * @property {string} id
 * @property {number} version    from 1
 * @property {string} sha256     of this version's bytes
 * @property {string} name
 * @property {number | null} par
 * @property {number} bytes
 * @property {string} createdAt  the level's first upload
 * @property {string} updatedAt  this version's upload
 * @property {string | null} editTokenHash
 * @property {boolean} deleted
 * @property {object | null} analysis  this version's, made at its upload (null: none)
 *
 * @typedef {object} LevelStore
 * @property {string} kind
 * @property {() => Promise<LevelMeta[]>} list
 * @property {(id: string) => Promise<boolean>} has
 * @property {(id: string, version?: number) => Promise<{ meta: LevelMeta, svg: Uint8Array } | null>} get
 * @property {(meta: NewLevel, svg: Uint8Array) => Promise<{ created: boolean }>} put
 * @property {(id: string, content: NewVersion, svg: Uint8Array,
 *   options?: { editTokenHash?: string, revive?: boolean }) => Promise<{ version: number } | null>} replace
 * @property {(id: string, at?: string) => Promise<boolean>} remove
 * @property {() => Promise<number>} size
 * @property {() => Promise<void>} [close]
 */

import {
  isStorableLevelId,
  levelMeta,
  newLevelDoc,
  withDeleted,
  withVersion,
} from './level-doc.js';

/**
 * The order of `list`: oldest first (the level's first upload), ties by id.
 * @param {LevelMeta} a
 * @param {LevelMeta} b
 */
export const byAge = (a, b) => a.createdAt.localeCompare(b.createdAt) || a.id.localeCompare(b.id);

/** An in-memory store: for tests, and the model of the interface. */
export function createMemoryLevelStore() {
  /** @type {Map<string, { doc: import('./level-doc.js').LevelDoc, svgs: Uint8Array[] }>} */
  const levels = new Map();
  /** @param {string} id */
  const live = (id) => {
    const level = levels.get(id);
    return level && level.doc.deletedAt === null ? level : null;
  };
  /** @type {LevelStore} */
  const store = {
    kind: 'memory',
    list: async () =>
      [...levels.values()]
        .filter((l) => l.doc.deletedAt === null)
        .map((l) => /** @type {LevelMeta} */ (levelMeta(l.doc)))
        .sort(byAge),
    has: async (id) => live(id) !== null,
    get: async (id, version) => {
      const level = levels.get(id);
      const meta = level ? levelMeta(level.doc, version) : null;
      return level && meta ? { meta, svg: Uint8Array.from(level.svgs[meta.version - 1]) } : null;
    },
    put: async (meta, svg) => {
      if (!isStorableLevelId(meta.id)) throw new Error(`bad level id "${meta.id}"`);
      if (levels.has(meta.id)) return { created: false };
      levels.set(meta.id, { doc: newLevelDoc(meta), svgs: [Uint8Array.from(svg)] });
      return { created: true };
    },
    replace: async (id, content, svg, options) => {
      const level = levels.get(id);
      const doc = level ? withVersion(level.doc, content, options) : null;
      if (!level || !doc) return null;
      level.doc = doc;
      level.svgs.push(Uint8Array.from(svg));
      return { version: doc.versions.length };
    },
    remove: async (id, at = new Date().toISOString()) => {
      const level = levels.get(id);
      const doc = level ? withDeleted(level.doc, at) : null;
      if (!level || !doc) return false;
      level.doc = doc;
      return true;
    },
    size: async () => [...levels.values()].filter((l) => l.doc.deletedAt === null).length,
  };
  return store;
}
