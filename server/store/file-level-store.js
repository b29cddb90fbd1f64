/**
 * The embedded level store: files in DATA_DIR/levels, per level one `<id>.json` (the level
 * and its versions: server/store/level-doc.js) and one SVG file per version, named by the
 * version's address: `<id>.svg` (version 1, the bytes as first uploaded), `<id>-v2.svg`, …
 * A level uploaded before levels had versions is exactly such a pair in the older layout of
 * its `.json`, and is read as it is. Every file is written to a temporary name, flushed to
 * disk and renamed into place, and the `.json` goes last: a version exists once the `.json`
 * names it, so a crash at any moment leaves a level as it was or with the whole new version
 * (a stray `.svg` or temporary file is cleaned up at the next start).
 *
 * One process owns a data directory; the writes to one level are queued in order.
 */
import { mkdir, open, readdir, readFile, rename, rm } from 'node:fs/promises';
import { join } from 'node:path';
import { randomBytes } from 'node:crypto';
import { parseVersionAddress, versionAddress } from '../../shared/protocol.js';
import { byAge } from './level-store.js';
import {
  isStorableLevelId,
  levelMeta,
  newLevelDoc,
  readLevelDoc,
  withDeleted,
  withVersion,
} from './level-doc.js';

const TEMP = /\.tmp-[0-9a-f]+$/;

/**
 * Where an uploaded level version's bytes are kept (tools read them there too).
 * @param {string} dataDir
 * @param {string} id  a version's address (a level id: its first version)
 */
export const uploadedLevelFile = (dataDir, id) => join(dataDir, 'levels', `${id}.svg`);

/**
 * @param {string} dataDir
 * @param {{ log?: { warn: Function, info: Function } }} [options]
 * @returns {Promise<import('./level-store.js').LevelStore>}
 */
export async function openFileLevelStore(dataDir, { log } = {}) {
  const dir = join(dataDir, 'levels');
  await mkdir(dir, { recursive: true });
  /** Every level's document, deleted ones too (their versions stay readable). */
  /** @type {Map<string, import('./level-doc.js').LevelDoc>} */
  const index = new Map();
  const names = await readdir(dir);
  const present = new Set(names);
  for (const name of names) {
    if (TEMP.test(name)) {
      await rm(join(dir, name), { force: true });
      present.delete(name);
      continue;
    }
    if (!name.endsWith('.json')) continue;
    const id = name.slice(0, -'.json'.length);
    try {
      if (!isStorableLevelId(id)) throw new Error('not a level id');
      const doc = readLevelDoc(id, JSON.parse(await readFile(join(dir, name), 'utf8')));
      const missing = doc.versions.find(
        (v) => !present.has(`${versionAddress(id, v.version)}.svg`),
      );
      if (missing) throw new Error(`the file of version ${missing.version} is missing`);
      index.set(id, doc);
    } catch (err) {
      // Never crash, never delete: a damaged entry is skipped and reported.
      log?.warn(
        { event: 'store_skipped', file: name, err: String(err) },
        'unreadable level skipped',
      );
    }
  }
  for (const name of present) {
    if (!name.endsWith('.svg')) continue;
    const { levelId, version } = parseVersionAddress(name.slice(0, -'.svg'.length));
    const doc = index.get(levelId);
    // Bytes no `.json` names: an upload or a replace interrupted before its metadata. The
    // bytes of a level whose `.json` cannot be read are kept, for its owner to mend.
    const orphan = doc ? version > doc.versions.length : !present.has(`${levelId}.json`);
    if (orphan) await rm(join(dir, name), { force: true });
  }
  log?.info({ event: 'store_opened', dir, levels: index.size }, 'level store opened');

  /** @type {Map<string, Promise<unknown>>} the last write queued for each level */
  const queues = new Map();
  /**
   * Runs `work` after every write queued before it for this level (one level's writes in
   * order, others' alongside).
   * @template T
   * @param {string} id
   * @param {() => Promise<T>} work
   * @returns {Promise<T>}
   */
  function exclusive(id, work) {
    const run = (queues.get(id) ?? Promise.resolve()).then(work);
    const tail = run.catch(() => {});
    queues.set(id, tail);
    void tail.then(() => queues.get(id) === tail && queues.delete(id));
    return run;
  }

  /**
   * Writes a level's document (after the bytes it names), then takes it as the level.
   * @param {import('./level-doc.js').LevelDoc} doc
   */
  async function writeDoc(doc) {
    await writeAtomically(join(dir, `${doc.id}.json`), Buffer.from(JSON.stringify(doc, null, 2)));
    index.set(doc.id, doc);
  }

  const live = () => [...index.values()].filter((doc) => doc.deletedAt === null);

  /** @type {import('./level-store.js').LevelStore} */
  const store = {
    kind: 'files',
    list: async () =>
      live()
        .map((doc) => /** @type {import('./level-store.js').LevelMeta} */ (levelMeta(doc)))
        .sort(byAge),
    has: async (id) => index.get(id)?.deletedAt === null,
    async get(id, version) {
      const doc = index.get(id);
      const meta = doc ? levelMeta(doc, version) : null;
      if (!meta) return null;
      const svg = await readFile(join(dir, `${versionAddress(id, meta.version)}.svg`));
      return { meta, svg };
    },
    put(meta, svg) {
      if (!isStorableLevelId(meta.id))
        return Promise.reject(new Error(`bad level id "${meta.id}"`));
      return exclusive(meta.id, async () => {
        if (index.has(meta.id)) return { created: false };
        await writeAtomically(join(dir, `${meta.id}.svg`), svg);
        await writeDoc(newLevelDoc(meta));
        return { created: true };
      });
    },
    replace(id, content, svg, options) {
      return exclusive(id, async () => {
        const before = index.get(id);
        const doc = before ? withVersion(before, content, options) : null;
        if (!doc) return null;
        const version = doc.versions.length;
        await writeAtomically(join(dir, `${versionAddress(id, version)}.svg`), svg);
        await writeDoc(doc);
        return { version };
      });
    },
    remove(id, at = new Date().toISOString()) {
      return exclusive(id, async () => {
        const before = index.get(id);
        const doc = before ? withDeleted(before, at) : null;
        if (!doc) return false;
        await writeDoc(doc);
        return true;
      });
    },
    size: async () => live().length,
  };
  return store;
}

/**
 * Temp file in the same directory (so rename is atomic), fsync, rename, fsync the directory
 * so the rename itself survives a power cut.
 * @param {string} path
 * @param {Uint8Array} bytes
 */
export async function writeAtomically(path, bytes) {
  const temp = `${path}.tmp-${randomBytes(6).toString('hex')}`;
  const handle = await open(temp, 'wx', 0o644);
  try {
    await handle.writeFile(bytes);
    await handle.sync();
  } finally {
    await handle.close();
  }
  try {
    await rename(temp, path);
  } catch (err) {
    await rm(temp, { force: true });
    throw err;
  }
  const dirHandle = await open(join(path, '..'), 'r');
  try {
    await dirHandle.sync();
  } catch {
    // Some file systems do not support syncing a directory; the rename stands regardless.
  } finally {
    await dirHandle.close();
  }
}
