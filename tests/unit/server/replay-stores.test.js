/**
 * The memory and file replay stores hold to the replay-store contract; the file store also
 * skips a file that does not read back, and the retention's rule is checked on its own.
 */
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createMemoryReplayStore, replaysToForget } from '../../../server/store/replay-store.js';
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
