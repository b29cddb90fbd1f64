/**
 * The embedded replay store: one JSON file per replay in DATA_DIR/replays (`<id>.json`),
 * written whole and renamed into place (file-level-store.js `writeAtomically`), indexed in
 * memory at open. A file that does not read back as its replay is skipped and logged, and
 * removed by the retention like any other; a stray temporary file is removed at open.
 */
import { mkdir, readdir, readFile, rm } from 'node:fs/promises';
import { join } from 'node:path';
import { writeAtomically } from './file-level-store.js';
import { checkReplayId, forgottenInPass, prunePasses } from './replay-store.js';
import { REPLAY_ID_PATTERN } from '../../shared/protocol.js';

/**
 * @param {string} dataDir
 * @param {import('./replay-store.js').Retention} retention
 * @param {{ log?: { warn: Function } }} [options]
 * @returns {Promise<import('./replay-store.js').ReplayStore>}
 */
export async function openFileReplayStore(dataDir, retention, { log } = {}) {
  const dir = join(dataDir, 'replays');
  await mkdir(dir, { recursive: true });
  /** @type {Map<string, import('./replay-store.js').ReplayEntry>} */
  const index = new Map();
  for (const name of await readdir(dir)) {
    const path = join(dir, name);
    const id = name.endsWith('.json') ? name.slice(0, -5) : '';
    if (!REPLAY_ID_PATTERN.test(id)) {
      if (/\.tmp-[0-9a-f]+$/.test(name)) await rm(path, { force: true });
      continue;
    }
    try {
      const text = await readFile(path, 'utf8');
      const replay = JSON.parse(text);
      if (replay.id !== id || typeof replay.levelId !== 'string')
        throw new Error('not this replay');
      index.set(id, {
        id,
        levelId: replay.levelId,
        at: Number(replay.startedAt) || 0,
        bytes: Buffer.byteLength(text),
      });
    } catch (err) {
      log?.warn({ event: 'replay_unreadable', path, err }, 'stored replay skipped');
      index.set(id, { id, levelId: '', at: 0, bytes: 0 }); // the oldest: the first to go
    }
  }
  const file = (/** @type {string} */ id) => join(dir, `${id}.json`);

  /** @param {Map<string, Set<string>>} puts  the replays put since the last pass */
  async function pass(puts) {
    for (const id of await forgottenInPass([...index.values()], retention, puts)) {
      index.delete(id);
      await rm(file(id), { force: true });
    }
  }
  await pass(new Map());
  const prune = prunePasses(pass, log);

  return {
    kind: 'file',
    async put(replay) {
      checkReplayId(replay.id);
      if (index.has(replay.id)) return { created: false };
      const text = JSON.stringify(replay);
      await writeAtomically(file(replay.id), Buffer.from(text));
      index.set(replay.id, {
        id: replay.id,
        levelId: replay.levelId,
        at: replay.startedAt,
        bytes: Buffer.byteLength(text),
      });
      await prune(replay.levelId, replay.id);
      return { created: true };
    },
    async get(id) {
      if (!REPLAY_ID_PATTERN.test(id) || !index.has(id)) return null;
      try {
        const replay = JSON.parse(await readFile(file(id), 'utf8'));
        return replay.id === id ? replay : null;
      } catch (err) {
        log?.warn({ event: 'replay_unreadable', id, err }, 'stored replay skipped');
        return null;
      }
    },
    async stats() {
      let bytes = 0;
      for (const e of index.values()) bytes += e.bytes;
      return { count: index.size, bytes };
    },
  };
}
