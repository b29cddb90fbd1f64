/**
 * The Redis replay store holds to the replay-store contract, against a real redis-server.
 */
import Redis from 'ioredis';
import { createRedisReplayStore } from '../../server/store/redis-replay-store.js';
import { replayStoreContract } from '../helpers/replay-store-contract.js';
import { startRedis } from '../helpers/redis-server.js';

/** @type {Awaited<ReturnType<typeof startRedis>>} */
let server;
/** @type {Redis} */
let redis;
beforeAll(async () => {
  server = await startRedis();
  redis = new Redis(server.url);
});
afterAll(async () => {
  redis?.disconnect();
  await server?.close();
});

let runs = 0;
replayStoreContract('redis', {
  setup: async () => `replays${(runs += 1)}:`,
  open: async (prefix, retention) => createRedisReplayStore({ redis, retention, prefix }),
  persists: true,
  teardown: async () => {},
});
