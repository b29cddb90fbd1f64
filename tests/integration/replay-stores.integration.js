/**
 * The Redis replay store holds to the replay-store contract, against a real redis-server.
 */
import { createRedisReplayStore } from '../../server/store/redis-replay-store.js';
import { replayStoreContract } from '../helpers/replay-store-contract.js';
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
