/**
 * A Jest test file's redis-server (redis-server.js) and a client connected to it, started
 * before the file's tests and stopped after them. Jest only: the browser tests start their
 * Redis through redis-server.js.
 */
import { beforeAll, afterAll } from '@jest/globals';
import Redis from 'ioredis';
import { startRedis } from './redis-server.js';

/**
 * A redis-server for one test file and a client connected to it: started before its tests,
 * stopped after them. `redis` and `server` are read inside the tests (they exist only then).
 * @returns {{ readonly redis: import('ioredis').Redis,
 *   readonly server: Awaited<ReturnType<typeof startRedis>> }}
 */
export function useRedis() {
  /** @type {Awaited<ReturnType<typeof startRedis>> | null} */
  let server = null;
  /** @type {import('ioredis').Redis | null} */
  let redis = null;
  beforeAll(async () => {
    server = await startRedis();
    redis = new Redis(server.url, { lazyConnect: true });
    await redis.connect();
  });
  afterAll(async () => {
    redis?.disconnect();
    await server?.close();
  });
  return {
    get redis() {
      return /** @type {import('ioredis').Redis} */ (redis);
    },
    get server() {
      return /** @type {Awaited<ReturnType<typeof startRedis>>} */ (server);
    },
  };
}
