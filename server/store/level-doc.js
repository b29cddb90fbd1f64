/**
 * A stored level and its versions as one JSON document: what every level store keeps per
 * level (the file store in DATA_DIR/levels/<id>.json, the Redis store in level:<id>:meta,
 * the memory store in a map), so that the rules of versions live here once:
 *
 *   { "id", "createdAt",            the level: its id and its first upload (ISO 8601)
 *     "editTokenHash",              SHA-256 (hex) of its edit token, or null: nobody may edit it
 *     "deletedAt",                  null, or when its designer deleted it
 *     "versions": [ { "version", "sha256", "name", "par", "bytes", "createdAt",
 *                     "analysis"? }, … ] }
 *
 * A version's `analysis` is the hole analysis made when it was uploaded (shared/analysis, the
 * `analysis` of level-check --json); versions stored before the analysis existed have none.
 *
 * Versions are numbered from 1 without gaps and are never changed once written; a replace
 * appends one, a delete sets `deletedAt` and keeps them all (rooms playing the level, and
 * its replays, still read them by their addresses). A document in the layout written before
 * levels had versions, `{ id, sha256, name, par, bytes, createdAt }`, reads as version 1
 * with no edit token: such a data directory or Redis loads as it is, and is never rewritten.
 */
import { LEVEL_ID_PATTERN, MAX_LEVEL_VERSION, parseVersionAddress } from '../../shared/protocol.js';

/**
 * @typedef {object} LevelVersion  one version's content, as stored
 * @property {number} version
 * @property {string} sha256     of its bytes as uploaded
 * @property {string} name
 * @property {number | null} par
 * @property {number} bytes
 * @property {string} createdAt  when this version was uploaded
 * @property {object} [analysis]  the hole analysis made at its upload
 *
 * @typedef {object} LevelDoc
 * @property {string} id
 * @property {string} createdAt
 * @property {string | null} editTokenHash
 * @property {string | null} deletedAt
 * @property {LevelVersion[]} versions
 */

/**
 * A level id a store may hold: the syntax of ids, and never one that reads as another
 * level's version address (`u-…-v2`), so that every address names one version only.
 * @param {string} id
 */
export function isStorableLevelId(id) {
  return (
    typeof id === 'string' && LEVEL_ID_PATTERN.test(id) && parseVersionAddress(id).levelId === id
  );
}

/**
 * A new level's document, at version 1.
 * @param {import('./level-store.js').NewLevel} meta
 * @returns {LevelDoc}
 */
export function newLevelDoc(meta) {
  return {
    id: meta.id,
    createdAt: meta.createdAt,
    editTokenHash: meta.editTokenHash ?? null,
    deletedAt: null,
    versions: [versionOf(meta, 1)],
  };
}

/**
 * @param {{ sha256: string, name: string, par: number | null, bytes: number, createdAt: string,
 *   analysis?: object }} fields
 * @param {number} version
 * @returns {LevelVersion}
 */
function versionOf({ sha256, name, par, bytes, createdAt, analysis }, version) {
  return {
    version,
    sha256,
    name,
    par,
    bytes,
    createdAt,
    ...(analysis && typeof analysis === 'object' ? { analysis } : {}),
  };
}

/** @param {any} v */
const isVersion = (v, k) =>
  v?.version === k + 1 &&
  typeof v.sha256 === 'string' &&
  typeof v.name === 'string' &&
  (v.par === null || typeof v.par === 'number') &&
  typeof v.bytes === 'number' &&
  typeof v.createdAt === 'string';

/**
 * The document stored for `id`, in either layout; throws, naming the problem, when it is
 * not a level document or names another id (the stores skip and log it).
 * @param {string} id
 * @param {any} stored  the parsed JSON
 * @returns {LevelDoc}
 */
export function readLevelDoc(id, stored) {
  if (stored?.id !== id) throw new Error('the metadata does not match its key');
  if (typeof stored.createdAt !== 'string') throw new Error('the metadata has no createdAt');
  if (stored.versions === undefined) {
    // The layout before versions: the level is its one upload.
    const only = versionOf(stored, 1);
    if (!isVersion(only, 0)) throw new Error('the metadata is not a level');
    return {
      id,
      createdAt: stored.createdAt,
      editTokenHash: null,
      deletedAt: null,
      versions: [only],
    };
  }
  const { versions, editTokenHash = null, deletedAt = null } = stored;
  if (!Array.isArray(versions) || versions.length === 0 || !versions.every(isVersion)) {
    throw new Error('the metadata has no readable versions');
  }
  if (editTokenHash !== null && !/^[0-9a-f]{64}$/.test(editTokenHash)) {
    throw new Error('the edit token hash is not a SHA-256');
  }
  if (deletedAt !== null && typeof deletedAt !== 'string') throw new Error('bad deletedAt');
  return {
    id,
    createdAt: stored.createdAt,
    editTokenHash,
    deletedAt,
    versions: versions.map((v) => versionOf(v, v.version)),
  };
}

/**
 * A version of the level as the stores answer it (the latest when `version` is left out);
 * null when the level has no such version.
 * @param {LevelDoc} doc
 * @param {number} [version]
 * @returns {import('./level-store.js').LevelMeta | null}
 */
export function levelMeta(doc, version = doc.versions.length) {
  const v = doc.versions[version - 1];
  if (!v) return null;
  return {
    id: doc.id,
    version: v.version,
    sha256: v.sha256,
    name: v.name,
    par: v.par,
    bytes: v.bytes,
    createdAt: doc.createdAt,
    updatedAt: v.createdAt,
    editTokenHash: doc.editTokenHash,
    deleted: doc.deletedAt !== null,
    analysis: v.analysis ?? null,
  };
}

/**
 * The document with one more version; null when it may not have one: deleted (unless
 * `revive`, which takes a deleted level back, as a re-upload of its first file does), or
 * at the last version number an address can carry.
 * @param {LevelDoc} doc
 * @param {import('./level-store.js').NewVersion} content
 * @param {{ editTokenHash?: string, revive?: boolean }} [options]
 * @returns {LevelDoc | null}
 */
export function withVersion(doc, content, { editTokenHash, revive = false } = {}) {
  if (doc.deletedAt !== null && !revive) return null;
  const version = doc.versions.length + 1;
  if (version > MAX_LEVEL_VERSION) return null;
  return {
    ...doc,
    editTokenHash: editTokenHash ?? doc.editTokenHash,
    deletedAt: null,
    versions: [...doc.versions, versionOf(content, version)],
  };
}

/**
 * The document deleted at `at`; null when it already is.
 * @param {LevelDoc} doc
 * @param {string} at  ISO 8601
 * @returns {LevelDoc | null}
 */
export function withDeleted(doc, at) {
  return doc.deletedAt === null ? { ...doc, deletedAt: at } : null;
}
