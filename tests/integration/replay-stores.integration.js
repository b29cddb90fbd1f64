/**
 * The Redis replay store holds to the replay-store contract, against a real redis-server.
 */
import { createRedisReplayStore } from '../../server/store/redis-replay-store.js';
import { replayStoreContract, storedReplay } from '../helpers/replay-store-contract.js';
import { useRedis } from '../helpers/use-redis.js';

/** This file's redis-server and a client of it. */
const db = useRedis();

let runs = 0;
replayStoreContract('redis', {
  setup: async () => `replays${(runs += 1)}:`,
  open: async (prefix, retention) => createRedisReplayStore({ redis: db.redis, retention, prefix }),
  persists: true,
  teardown: async () => {},
});

test('a burst of puts prunes in shared passes: each surplus replay is forgotten once, not once per put', async () => {
  const store = createRedisReplayStore({
    redis: db.redis,
    retention: { perLevel: 10, maxBytes: 1e9 },
    prefix: 'burst:',
  });
  await db.redis.config('RESETSTAT');
  // A hole ends in 200 rooms at once, then one more.
  await Promise.all(
    Array.from({ length: 200 }, (_, k) => store.put(storedReplay(k + 1, 'windmill', k + 1))),
  );
  await store.put(storedReplay(201, 'windmill', 201));
  expect((await store.stats()).count).toBe(10);
  // The removals (each one DEL inside the script): 191, where a prune per put made each of
  // the 200 forget the oldest surplus again, one after the other (thousands).
  const stats = /** @type {string} */ (await db.redis.info('commandstats'));
  const dels = Number(/cmdstat_del:calls=(\d+)/.exec(stats)?.[1] ?? 0);
  expect(dels).toBeGreaterThanOrEqual(191);
  expect(dels).toBeLessThanOrEqual(2 * 191);
});
