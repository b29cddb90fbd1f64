/**
 * The record-store contract (server/store/record-store.js), one suite for every store: the
 * memory and file stores run it as unit tests (tests/unit/server/record-stores.test.js), the
 * Redis store against a real redis-server (tests/integration/record-stores.integration.js).
 *
 * A kind of store is given as:
 *   setup(): a fresh, empty backing for one test
 *   open(backing): a store on it (called again for a second store or a reopen: the same
 *     backing; for Redis, on a connection of its own, as another node would be)
 *   persists: whether a reopened store still has what was stored
 *   writes(backing): a count that grows with every write the store makes to its backing
 *   teardown(backing)
 */
import { withFinish } from '../../server/records/tables.js';

/**
 * @param {string} name
 * @param {number} strokes
 * @param {number} at
 */
export function finish(name, strokes, at) {
  return { name, strokes, at, replayId: `r-${name}-${strokes}-${at}`, who: `who-${name}` };
}

/** A change that places `entry` (the rules of server/records/tables.js). */
const placing = (entry) => (doc) => withFinish(doc, entry).doc;

/**
 * @param {string} name
 * @param {{ setup: () => Promise<any>, open: (backing: any) => Promise<any>,
 *   persists: boolean, writes: (backing: any) => Promise<number>,
 *   teardown: (backing: any) => Promise<void> }} kind
 */
export function recordStoreContract(name, kind) {
  describe(`the record-store contract: ${name}`, () => {
    /** @type {any} */
    let backing;
    /** @type {any[]} */
    let opened;
    const open = async () => {
      const store = await kind.open(backing);
      opened.push(store);
      return store;
    };
    beforeEach(async () => {
      backing = await kind.setup();
      opened = [];
    });
    afterEach(async () => {
      for (const store of opened) await store.close?.();
      await kind.teardown(backing);
    });

    test('tables read back as changed; a level without any reads as none', async () => {
      const store = await open();
      expect(await store.tables('classic-1')).toBeNull();
      const doc = await store.updateTables('classic-1', placing(finish('Ada', 3, 1000)));
      expect(doc.allTime.map((e) => e.name)).toEqual(['Ada']);
      expect(await store.tables('classic-1')).toEqual(doc);
      expect(await store.tables('classic-2')).toBeNull();
    });

    test('the replays a table points at are kept, and no longer once pushed out', async () => {
      const store = await open();
      const first = finish('Ada', 3, 1000);
      await store.updateTables('a', placing(first));
      const other = finish('Bob', 2, 2000);
      expect(await store.keptAmong([first.replayId, other.replayId, 'r-nothing'])).toEqual(
        new Set([first.replayId]),
      );
      // Ada's better finish replaces her line in every table: her first replay is free.
      const better = finish('Ada', 2, 3000);
      await store.updateTables('a', placing(better));
      expect(await store.keptAmong([first.replayId, better.replayId])).toEqual(
        new Set([better.replayId]),
      );
      expect(await store.keptAmong([])).toEqual(new Set());
    });

    test('a change that changes nothing (a finish placing in no table) writes nothing', async () => {
      const store = await open();
      for (let k = 0; k < 10; k += 1) {
        await store.updateTables('full', placing(finish(`P${k}`, 2, 1000 + k)));
      }
      const full = await store.tables('full');
      const writes = await kind.writes(backing);
      const doc = await store.updateTables('full', placing(finish('Slow', 7, 2000)));
      expect(doc).toEqual(full);
      expect(await kind.writes(backing)).toBe(writes);
      // One that places is written, as ever.
      const ace = await store.updateTables('full', placing(finish('Ace', 1, 3000)));
      expect(ace.allTime[0].name).toBe('Ace');
      expect(await kind.writes(backing)).toBeGreaterThan(writes);
      expect(await store.tables('full')).toEqual(ace);
    });

    test('changes made at once, by two stores on one backing, are all kept', async () => {
      const one = await open();
      const two = await open();
      const finishes = Array.from({ length: 8 }, (_, i) => finish(`P${i}`, 2 + i, 1000 + i));
      await Promise.all(
        finishes.map((f, i) => (i % 2 ? one : two).updateTables('busy', placing(f))),
      );
      const doc = await one.tables('busy');
      expect(doc.allTime.map((e) => e.name)).toEqual(finishes.map((f) => f.name));
      expect(await two.keptAmong(finishes.map((f) => f.replayId))).toEqual(
        new Set(finishes.map((f) => f.replayId)),
      );
    });

    test('a personal best answers the one before it', async () => {
      const store = await open();
      const best = (strokes, at) => ({ strokes, at, replayId: `r-${strokes}` });
      const keep = (next) => (old) => (old === null || next.strokes < old.strokes ? next : old);
      expect(await store.updateBest('a', 'who-1', keep(best(4, 1)))).toEqual({
        before: null,
        after: best(4, 1),
      });
      expect(await store.updateBest('a', 'who-1', keep(best(5, 2)))).toEqual({
        before: best(4, 1),
        after: best(4, 1),
      });
      expect(await store.updateBest('a', 'who-1', keep(best(3, 3)))).toEqual({
        before: best(4, 1),
        after: best(3, 3),
      });
      // Another level, another player: their own.
      expect((await store.updateBest('b', 'who-1', keep(best(6, 4)))).before).toBeNull();
      expect((await store.updateBest('a', 'who-2', keep(best(6, 5)))).before).toBeNull();
    });

    test('a reopened store has what was stored', async () => {
      const store = await open();
      const doc = await store.updateTables('a', placing(finish('Ada', 3, 1000)));
      await store.updateBest('a', 'who-1', () => ({ strokes: 3, at: 1000, replayId: 'r-1' }));
      await store.close?.();
      const again = await open();
      expect(await again.tables('a')).toEqual(kind.persists ? doc : null);
      const { before } = await again.updateBest(
        'a',
        'who-1',
        (b) => b ?? { strokes: 9, at: 1, replayId: 'r-9' },
      );
      expect(before).toEqual(kind.persists ? { strokes: 3, at: 1000, replayId: 'r-1' } : null);
      expect(await again.keptAmong(doc.allTime.map((e) => e.replayId))).toEqual(
        kind.persists ? new Set(doc.allTime.map((e) => e.replayId)) : new Set(),
      );
    });
  });
}
