/**
 * The memory and file record stores hold to the record-store contract; the file store also
 * survives a line cut short, compacts its log, and the personal bests are bounded.
 */
import { mkdtempSync, rmSync, appendFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createMemoryRecordStore } from '../../../server/store/record-store.js';
import { openFileRecordStore } from '../../../server/store/file-record-store.js';
import { withFinish } from '../../../server/records/tables.js';
import { recordStoreContract, finish } from '../../helpers/record-store-contract.js';

/** Memory stores "on one backing" are one store: the backing is the store itself. */
recordStoreContract('memory', {
  setup: async () => ({ store: null, writes: 0 }),
  open: async (backing) =>
    (backing.store ??= createMemoryRecordStore({
      persist: async () => {
        backing.writes += 1;
      },
    })),
  persists: true,
  writes: async (backing) => backing.writes,
  teardown: async () => {},
});

/** File stores on one backing are one store opened once (one process owns DATA_DIR). */
recordStoreContract('file', {
  setup: async () => ({ dir: mkdtempSync(join(tmpdir(), 'flagstick-records-')), open: null }),
  open: async (backing) => {
    if (backing.open && !backing.open.closed) return backing.open.store;
    const store = await openFileRecordStore(backing.dir);
    const close = store.close;
    backing.open = { store, closed: false };
    store.close = async () => {
      backing.open.closed = true;
      await close();
    };
    return store;
  },
  persists: true,
  // Every change is a line appended to the log (a compaction rewrites it smaller).
  writes: async (backing) => readFileSync(join(backing.dir, 'records.jsonl')).length,
  teardown: async (backing) => rmSync(backing.dir, { recursive: true, force: true }),
});

const placing = (entry) => (doc) => withFinish(doc, entry).doc;

test('the file store skips a line a crash cut short, logs it, and keeps the rest', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'flagstick-records-'));
  try {
    const store = await openFileRecordStore(dir);
    const doc = await store.updateTables('a', placing(finish('Ada', 3, 1000)));
    await store.close();
    appendFileSync(join(dir, 'records.jsonl'), '{"tables":"a","doc":{"v":1,"allTi');
    const warned = [];
    const again = await openFileRecordStore(dir, { log: { warn: (e) => warned.push(e) } });
    expect(await again.tables('a')).toEqual(doc);
    expect(warned).toEqual([expect.objectContaining({ event: 'record_unreadable', line: 2 })]);
    // The next change is a line of its own after the broken one, and reads back.
    const next = await again.updateTables('a', placing(finish('Bob', 2, 2000)));
    await again.close();
    expect(await (await openFileRecordStore(dir, { log: { warn() {} } })).tables('a')).toEqual(
      next,
    );
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('the file store rewrites its log once it holds far more lines than it needs', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'flagstick-records-'));
  try {
    const store = await openFileRecordStore(dir);
    let doc = null;
    for (let i = 0; i < 1500; i += 1) {
      doc = await store.updateTables('a', placing(finish(`P${i % 20}`, 30 - (i % 25), i)));
    }
    await store.updateBest('a', 'who-1', () => ({ strokes: 3, at: 1, replayId: 'r-1' }));
    await store.close();
    const lines = readFileSync(join(dir, 'records.jsonl'), 'utf8').trim().split('\n');
    expect(lines.length).toBeLessThan(1100); // compacted: 1,501 changes of 2 keys
    const again = await openFileRecordStore(dir);
    expect(await again.tables('a')).toEqual(doc);
    expect((await again.updateBest('a', 'who-1', (b) => b)).before).toEqual({
      strokes: 3,
      at: 1,
      replayId: 'r-1',
    });
    await again.close();
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('personal bests are bounded: those changed least recently go first', async () => {
  const store = createMemoryRecordStore({ bestsKept: 3 });
  const best = { strokes: 2, at: 1, replayId: 'r-1' };
  for (const who of ['w1', 'w2', 'w3']) await store.updateBest('a', who, () => best);
  await store.updateBest('a', 'w1', (b) => b); // w1 seen again
  await store.updateBest('a', 'w4', () => best); // w2 goes
  const before = async (who) => (await store.updateBest('a', who, (b) => b ?? best)).before;
  expect(await before('w1')).toEqual(best);
  expect(await before('w2')).toBeNull();
});
