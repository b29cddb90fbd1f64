/**
 * The Redis record store holds to the record-store contract, against a real redis-server:
 * each store on a connection of its own, as two nodes of a cluster would be.
 */
import Redis from 'ioredis';
import { createRedisRecordStore } from '../../server/store/redis-record-store.js';
import { recordStoreContract } from '../helpers/record-store-contract.js';
import { useRedis } from '../helpers/use-redis.js';

const db = useRedis();

let runs = 0;
recordStoreContract('redis', {
  setup: async () => `records${(runs += 1)}:`,
  open: async (prefix) => {
    const redis = new Redis(db.server.url);
    const store = createRedisRecordStore({ redis, prefix });
    return { ...store, close: async () => redis.disconnect() };
  },
  persists: true,
  // Redis counts every write to its data (the one server is this file's alone).
  writes: async () =>
    Number(/rdb_changes_since_last_save:(\d+)/.exec(await db.redis.info('persistence'))?.[1]),
  teardown: async () => {},
});
