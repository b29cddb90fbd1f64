/**
 * The embedded level store: files in DATA_DIR/levels, two per level: `<id>.svg` (the bytes
 * as uploaded) and `<id>.json` (its metadata). Every file is written to a temporary name,
 * flushed to disk and renamed into place, and the metadata goes last: a level exists once
 * its `.json` does, so a crash at any moment leaves either the whole level or none of it
 * (a stray `.svg` or temporary file is cleaned up at the next start).
 *
 * One process owns a data directory.
 */
import { mkdir, open, readdir, readFile, rename, rm } from 'node:fs/promises';
import { join } from 'node:path';
import { randomBytes } from 'node:crypto';
import { LEVEL_ID_PATTERN } from '../../shared/protocol.js';
import { byAge } from './level-store.js';

const TEMP = /\.tmp-[0-9a-f]+$/;

/**
 * Where an uploaded level's bytes are kept (tools read them there too).
 * @param {string} dataDir
 * @param {string} id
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
  /** @type {Map<string, import('./level-store.js').LevelMeta>} */
  const index = new Map();
  const names = await readdir(dir);
  for (const name of names) {
    if (TEMP.test(name)) {
      await rm(join(dir, name), { force: true });
      continue;
    }
    if (!name.endsWith('.json')) continue;
    const id = name.slice(0, -'.json'.length);
    try {
      const meta = JSON.parse(await readFile(join(dir, name), 'utf8'));
      if (meta.id !== id || !LEVEL_ID_PATTERN.test(id) || !names.includes(`${id}.svg`)) {
        throw new Error('metadata does not match its file');
      }
      index.set(id, meta);
    } catch (err) {
      // Never crash, never delete: a damaged entry is skipped and reported.
      log?.warn(
        { event: 'store_skipped', file: name, err: String(err) },
        'unreadable level skipped',
      );
    }
  }
  for (const name of names) {
    if (
      name.endsWith('.svg') &&
      !index.has(name.slice(0, -4)) &&
      !names.includes(`${name.slice(0, -4)}.json`)
    ) {
      await rm(join(dir, name), { force: true }); // an upload interrupted before its metadata
    }
  }
  log?.info({ event: 'store_opened', dir, levels: index.size }, 'level store opened');
  /** @type {Map<string, Promise<void>>} ids being written */
  const inFlight = new Map();

  /** @type {import('./level-store.js').LevelStore} */
  const store = {
    kind: 'files',
    list: async () => [...index.values()].sort(byAge).map((m) => ({ ...m })),
    has: async (id) => index.has(id),
    async get(id) {
      const meta = index.get(id);
      if (!meta) return null;
      const svg = await readFile(join(dir, `${id}.svg`));
      return { meta: { ...meta }, svg };
    },
    async put(meta, svg) {
      if (!LEVEL_ID_PATTERN.test(meta.id)) throw new Error(`bad level id "${meta.id}"`);
      // A put of an id already being written waits for that one, and creates nothing.
      for (let writing; (writing = inFlight.get(meta.id));) await writing.catch(() => {});
      if (index.has(meta.id)) return { created: false };
      const write = (async () => {
        await writeAtomically(join(dir, `${meta.id}.svg`), svg);
        await writeAtomically(
          join(dir, `${meta.id}.json`),
          Buffer.from(JSON.stringify(meta, null, 2)),
        );
        index.set(meta.id, { ...meta });
      })();
      inFlight.set(meta.id, write);
      try {
        await write;
      } finally {
        inFlight.delete(meta.id);
      }
      return { created: true };
    },
    size: async () => index.size,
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
