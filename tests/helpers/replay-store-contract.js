/**
 * The replay-store contract (server/store/replay-store.js), one suite for every store: the
 * memory and file stores run it as unit tests (tests/unit/server/replay-stores.test.js), the
 * Redis store against a real redis-server (tests/integration/replay-stores.integration.js).
 *
 * A kind of store is given as:
 *   setup(): a fresh, empty backing for one test
 *   open(backing, retention): a store on it (called again for a reopen: the same backing)
 *   persists: whether a reopened store still has what was put
 *   teardown(backing)
 */
import { PHYSICS_VERSION } from '../../shared/game/replay/replay.js';

/**
 * A replay of `levelId` whose hole started at `at`, about `size` bytes as JSON.
 * @param {number} n
 * @param {string} levelId
 * @param {number} at
 */
export function storedReplay(n, levelId, at) {
  return {
    id: `r-${n.toString(16).padStart(16, '0')}`,
    v: 1,
    physics: PHYSICS_VERSION,
    levelId,
    levelName: 'Hole',
    par: 3,
    startedAt: at,
    hole: { tee: { x: 1, y: 2 }, dtS: 1 / 120, maxTimeS: 30, maxShotSpeed: 750 },
    maxStrokes: 10,
    players: [{ id: 'p1', name: 'Ada', color: '#e11d48' }],
    shots: [{ playerId: 'p1', tick: 0, vx: 100, vy: 0, outcome: 'rest', hash: 'ab12' }],
    results: [{ playerId: 'p1', strokes: 1, status: 'capped' }],
    levelHash: 'cd'.repeat(32),
  };
}

/**
 * @param {string} name
 * @param {{ setup: () => Promise<any>, open: (backing: any, retention: any) => Promise<any>,
 *   persists: boolean, teardown: (backing: any) => Promise<void> }} kind
 */
export function replayStoreContract(name, kind) {
  describe(`the replay-store contract: ${name}`, () => {
    /** @type {any} */
    let backing;
    beforeEach(async () => {
      backing = await kind.setup();
    });
    afterEach(async () => {
      await kind.teardown(backing);
    });
    const roomy = { perLevel: 100, maxBytes: 1e9 };

    test('a put replay reads back as it was; a second put of its id changes nothing', async () => {
      const store = await kind.open(backing, roomy);
      const replay = storedReplay(1, 'classic-1', 1000);
      expect(await store.put(replay)).toEqual({ created: true });
      expect(await store.get(replay.id)).toEqual(replay);
      expect(await store.put({ ...replay, levelName: 'Other' })).toEqual({ created: false });
      expect((await store.get(replay.id)).levelName).toBe('Hole');
      expect(await store.get('r-ffffffffffffffff')).toBeNull();
      expect(await store.get('../../etc/passwd')).toBeNull();
      await expect(store.put({ ...replay, id: 'x' })).rejects.toThrow('bad replay id "x"');
      const stats = await store.stats();
      expect(stats.count).toBe(1);
      expect(stats.bytes).toBe(Buffer.byteLength(JSON.stringify(replay)));
    });

    test('at most perLevel replays of one level: the oldest of that level go first', async () => {
      const store = await kind.open(backing, { perLevel: 2, maxBytes: 1e9 });
      await store.put(storedReplay(1, 'a', 300));
      await store.put(storedReplay(2, 'a', 100));
      await store.put(storedReplay(3, 'b', 50));
      await store.put(storedReplay(4, 'a', 200));
      expect(await store.get(storedReplay(2, 'a', 100).id)).toBeNull(); // a's oldest
      for (const n of [1, 3, 4]) expect(await store.get(storedReplay(n, 'x', 0).id)).not.toBeNull();
      expect((await store.stats()).count).toBe(3);
    });

    test('a put never forgets its own replay (the records see it next); the next put may', async () => {
      const kept = new Set([storedReplay(1, 'a', 1).id]);
      const store = await kind.open(backing, {
        perLevel: 1,
        maxBytes: 1e9,
        kept: async (ids) => new Set(ids.filter((id) => kept.has(id))),
      });
      const left = async () => {
        const found = [];
        for (const n of [1, 2, 3]) if (await store.get(storedReplay(n, '', 0).id)) found.push(n);
        return found;
      };
      await store.put(storedReplay(1, 'a', 1));
      await store.put(storedReplay(2, 'a', 2));
      expect(await left()).toEqual([1, 2]); // 1 is kept, 2 was just put
      await store.put(storedReplay(3, 'a', 3));
      expect(await left()).toEqual([1, 3]); // no record took 2
    });

    test('a burst of puts at once (a hole ends in many rooms) is back to perLevel, the kept one included, after the next put', async () => {
      const kept = new Set([storedReplay(3, 'a', 3).id]);
      const store = await kind.open(backing, {
        perLevel: 5,
        maxBytes: 1e9,
        kept: async (ids) => new Set(ids.filter((id) => kept.has(id))),
      });
      // 40 replays of one level, put at once and in no order of age.
      const burst = Array.from({ length: 40 }, (_, k) => ((k * 17) % 40) + 1);
      const answers = await Promise.all(burst.map((n) => store.put(storedReplay(n, 'a', n))));
      expect(answers.every((a) => a.created)).toBe(true);
      await store.put(storedReplay(41, 'a', 41));
      const left = [];
      for (let n = 1; n <= 41; n += 1) if (await store.get(storedReplay(n, '', 0).id)) left.push(n);
      // Which of the burst stay depends on which puts shared a prune (each keeps what was
      // just put, which the records have not seen yet); the count, the kept one and the
      // last put do not.
      expect(left).toHaveLength(5);
      expect(left).toContain(3);
      expect(left).toContain(41);
      expect((await store.stats()).count).toBe(5);
    });

    test('many kept replays at the front of a level (more than a store reads at once) are stepped over: the oldest others go', async () => {
      // 150 kept (the oldest), then 4 more: a level of perLevel 100 keeps the 150 and the
      // last put, whatever the store reads at a time.
      const keptCount = 150;
      const store = await kind.open(backing, {
        perLevel: 100,
        maxBytes: 1e9,
        kept: async (ids) => new Set(ids.filter((id) => parseInt(id.slice(2), 16) <= keptCount)),
      });
      for (let n = 1; n <= keptCount + 4; n += 1) await store.put(storedReplay(n, 'a', n));
      const left = [];
      for (let n = 1; n <= keptCount + 4; n += 1) {
        if (await store.get(storedReplay(n, '', 0).id)) left.push(n);
      }
      expect(left).toEqual([...Array.from({ length: keptCount }, (_, k) => k + 1), 154]);
      expect((await store.stats()).count).toBe(keptCount + 1);
    });

    test('at most maxBytes in all: the oldest go first, whatever their level; kept ones stay', async () => {
      const one = Buffer.byteLength(JSON.stringify(storedReplay(1, 'a', 10)));
      const kept = new Set([storedReplay(1, 'a', 1).id]);
      const store = await kind.open(backing, {
        perLevel: 100,
        maxBytes: 2 * one + 10,
        kept: async (ids) => new Set(ids.filter((id) => kept.has(id))),
      });
      for (const [n, level, at] of [
        [1, 'a', 10],
        [2, 'b', 20],
        [3, 'a', 30],
        [4, 'c', 40],
      ]) {
        await store.put(storedReplay(n, level, at));
      }
      const left = [];
      for (const n of [1, 2, 3, 4]) if (await store.get(storedReplay(n, '', 0).id)) left.push(n);
      expect(left).toEqual([1, 4]); // 1 is kept (a record points at it), 2 and 3 were oldest
      const stats = await store.stats();
      const bytes = [storedReplay(1, 'a', 10), storedReplay(4, 'c', 40)].reduce(
        (sum, r) => sum + Buffer.byteLength(JSON.stringify(r)),
        0,
      );
      expect(stats).toEqual({ count: 2, bytes });
    });

    test('a reopened store has what was put', async () => {
      const store = await kind.open(backing, roomy);
      await store.put(storedReplay(7, 'a', 1));
      await store.close?.();
      const again = await kind.open(backing, roomy);
      expect(await again.get(storedReplay(7, 'a', 1).id)).toEqual(
        kind.persists ? storedReplay(7, 'a', 1) : null,
      );
    });
  });
}
