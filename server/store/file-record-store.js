/**
 * The embedded record store: the records in memory (record-store.js), and every change
 * appended to DATA_DIR/records.jsonl as one JSON line before it is answered, so a change is
 * one small write however many records there are, and a process killed at any moment loses
 * nothing it answered. At open the lines are read in order (the last change of a key wins);
 * a line that does not read back (a write cut short by a crash) is skipped and logged. When
 * the file holds more than twice the lines it needs, it is rewritten with one line per key
 * and renamed into place (file-level-store.js `writeAtomically`).
 *
 *   {"tables":"<levelId>","doc":{…}}          a level's tables (server/records/tables.js)
 *   {"best":["<levelId>","<who>"],"doc":{…}}  a personal best
 */
import { appendFile, mkdir, readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { writeAtomically } from './file-level-store.js';
import { createMemoryRecordStore, BESTS_KEPT } from './record-store.js';
import { readTables, readBest } from '../records/tables.js';
import { LEVEL_ID_PATTERN } from '../../shared/protocol.js';

/** Lines beyond those needed that start a compaction at the least. */
const COMPACT_SLACK_LINES = 1000;

/**
 * @param {string} dataDir
 * @param {{ log?: { warn: Function }, bestsKept?: number }} [options]
 * @returns {Promise<import('./record-store.js').RecordStore>}
 */
export async function openFileRecordStore(dataDir, { log, bestsKept = BESTS_KEPT } = {}) {
  await mkdir(dataDir, { recursive: true });
  const path = join(dataDir, 'records.jsonl');
  let lines = 0;
  /** Appends (and compactions) one at a time, in order. */
  let queue = Promise.resolve();
  const memory = createMemoryRecordStore({
    bestsKept,
    persist: (change) => {
      const line = JSON.stringify(
        change.tables
          ? { tables: change.tables[0], doc: change.tables[1] }
          : {
              best: [change.best?.[0], change.best?.[1]],
              doc: change.best?.[2],
            },
      );
      const written = queue.then(async () => {
        await appendFile(path, `${line}\n`);
        lines += 1;
        if (lines > 2 * memory.size() + COMPACT_SLACK_LINES) await compact();
      });
      queue = written.catch(() => {});
      return written;
    },
  });

  async function compact() {
    const { tables, bests } = memory.entries();
    const text = [
      ...tables.map(([levelId, doc]) => JSON.stringify({ tables: levelId, doc })),
      ...bests.map(([levelId, who, doc]) => JSON.stringify({ best: [levelId, who], doc })),
    ].join('\n');
    await writeAtomically(path, Buffer.from(text ? `${text}\n` : ''));
    lines = tables.length + bests.length; // what was written (later changes append after it)
  }

  let text = '';
  try {
    text = await readFile(path, 'utf8');
  } catch (err) {
    if (/** @type {NodeJS.ErrnoException} */ (err).code !== 'ENOENT') throw err;
  }
  let lineNumber = 0;
  for (const line of text.split('\n')) {
    lineNumber += 1;
    if (line === '') continue;
    lines += 1;
    let entry = null;
    try {
      entry = JSON.parse(line);
    } catch {
      // reported below
    }
    const levelId = entry?.tables ?? entry?.best?.[0];
    const ok = typeof levelId === 'string' && LEVEL_ID_PATTERN.test(levelId);
    const doc = !ok ? null : entry.tables ? readTables(entry.doc) : readBest(entry.doc);
    const who = entry?.best?.[1];
    if (doc && entry.tables) memory.load.tables(levelId, /** @type {any} */ (doc));
    else if (doc && typeof who === 'string')
      memory.load.best(levelId, who, /** @type {any} */ (doc));
    else log?.warn({ event: 'record_unreadable', path, line: lineNumber }, 'stored record skipped');
  }

  // A line cut short by a crash is ended, so that the next change starts a line of its own.
  if (text !== '' && !text.endsWith('\n')) await appendFile(path, '\n');

  return {
    kind: 'file',
    tables: memory.tables,
    updateTables: memory.updateTables,
    updateBest: memory.updateBest,
    keptAmong: memory.keptAmong,
    async close() {
      await queue;
    },
  };
}
