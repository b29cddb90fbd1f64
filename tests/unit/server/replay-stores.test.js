/**
 * The memory and file replay stores hold to the replay-store contract; the file store also
 * skips a file that does not read back, and the retention's rule is checked on its own.
 */
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import {
  createMemoryReplayStore,
  prunePasses,
  replaysToForget,
} from '../../../server/store/replay-store.js';
import { openFileReplayStore } from '../../../server/store/file-replay-store.js';
import { replayStoreContract, storedReplay } from '../../helpers/replay-store-contract.js';

replayStoreContract('memory', {
  setup: async () => null,
  open: async (_backing, retention) => createMemoryReplayStore(retention),
  persists: false,
  teardown: async () => {},
});

replayStoreContract('file', {
  setup: async () => mkdtempSync(join(tmpdir(), 'flagstick-replays-')),
  open: (dir, retention) => openFileReplayStore(dir, retention),
  persists: true,
  teardown: async (dir) => rmSync(dir, { recursive: true, force: true }),
});

test('the file store skips a replay file that does not read back, and logs it', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'flagstick-replays-'));
  const warned = [];
  const log = { warn: (entry) => warned.push(entry) };
  const store = await openFileReplayStore(dir, { perLevel: 10, maxBytes: 1e9 }, { log });
  const good = storedReplay(1, 'a', 1);
  await store.put(good);
  writeFileSync(join(dir, 'replays', 'r-0000000000000002.json'), '{ broken');
  const again = await openFileReplayStore(dir, { perLevel: 10, maxBytes: 1e9 }, { log });
  expect(await again.get(good.id)).toEqual(good);
  expect(await again.get('r-0000000000000002')).toBeNull();
  expect(warned.map((w) => w.event)).toContain('replay_unreadable');
  rmSync(dir, { recursive: true, force: true });
});

test('the retention forgets per level, then by size, the oldest first, never a kept one', () => {
  const e = (id, levelId, at, bytes = 10) => ({ id, levelId, at, bytes });
  const entries = [e('a1', 'a', 1), e('a2', 'a', 2), e('a3', 'a', 3), e('b1', 'b', 0)];
  expect(replaysToForget(entries, { perLevel: 2, maxBytes: 1e9 })).toEqual(['a1']);
  expect(replaysToForget(entries, { perLevel: 9, maxBytes: 25 })).toEqual(['b1', 'a1']);
  expect(replaysToForget(entries, { perLevel: 9, maxBytes: 25 }, new Set(['b1']))).toEqual([
    'a1',
    'a2',
  ]);
  // a1 is kept: its level is still over, so both others go.
  expect(replaysToForget(entries, { perLevel: 1, maxBytes: 1e9 }, new Set(['a1']))).toEqual([
    'a2',
    'a3',
  ]);
});

describe('prunePasses: the puts of a burst share passes', () => {
  test('a thousand puts at once prune in two passes, and each waits for one that covered it', async () => {
    /** @type {Array<Map<string, Set<string>>>} */
    const passes = [];
    let release = () => {};
    const prune = prunePasses(async (puts) => {
      passes.push(puts);
      // The first pass is slow (Redis under load): the rest of the burst comes meanwhile.
      if (passes.length === 1) await new Promise((resolve) => (release = resolve));
    });
    /** @type {number[]} */
    const done = [];
    const first = prune('a', 'r0').then(() => done.push(0));
    await new Promise((resolve) => setImmediate(resolve));
    expect(passes.map((p) => [...(p.get('a') ?? [])])).toEqual([['r0']]);
    const rest = Array.from({ length: 999 }, (_, k) =>
      prune(k % 2 ? 'a' : 'b', `r${k + 1}`).then(() => done.push(k + 1)),
    );
    expect(done).toEqual([]);
    release();
    await Promise.all([first, ...rest]);
    expect(passes).toHaveLength(2);
    expect(passes[1].get('a')?.size).toBe(499);
    expect(passes[1].get('b')?.size).toBe(500);
    expect(done[0]).toBe(0);
    expect(done).toHaveLength(1000);
  });

  test('a pass that fails is logged, the put still resolves, and the next put prunes again', async () => {
    const warnings = [];
    let calls = 0;
    const prune = prunePasses(
      async () => {
        calls += 1;
        if (calls === 1) throw new Error('Redis is away');
      },
      { warn: (fields) => warnings.push(fields.event) },
    );
    await prune('a', 'r1');
    await prune('a', 'r2');
    expect(calls).toBe(2);
    expect(warnings).toEqual(['replay_prune_failed']);
  });
});
