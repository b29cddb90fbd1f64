/**
 * A process's connection to Redis (server/cluster/redis.js) while the real redis-server is
 * stopped and started again: commands fail at once instead of waiting, `ready()` says so,
 * the outage is logged once each way, and the connection comes back by itself. And a burst of
 * commands made in `inOneWrite` goes out in one socket write, each answered in order.
 */
import { connectRedis, inOneWrite } from '../../server/cluster/redis.js';
import { startRedis } from '../helpers/redis-server.js';

/** @type {Awaited<ReturnType<typeof startRedis>>} */
let server;
beforeAll(async () => {
  server = await startRedis();
});
afterAll(async () => {
  await server?.close();
});

/** Polls until `check` is true, or fails naming what was awaited. */
async function until(what, check, timeoutMs = 5000) {
  const start = Date.now();
  while (!(await check())) {
    if (Date.now() - start > timeoutMs) throw new Error(`not ${what} after ${timeoutMs} ms`);
    await new Promise((resolve) => setTimeout(resolve, 20));
  }
  return Date.now() - start;
}

test('commands made in inOneWrite go out in one socket write, in order, each answered', async () => {
  const conn = connectRedis(server.url, { pingEveryMs: 0 });
  try {
    await conn.whenReady();
    const stream = /** @type {any} */ (conn.redis).stream;
    const writes = { one: 0, many: 0 };
    const write = stream._write.bind(stream);
    const writev = stream._writev.bind(stream);
    stream._write = (...args) => ((writes.one += 1), write(...args));
    stream._writev = (...args) => ((writes.many += 1), writev(...args));
    const replies = inOneWrite(conn.redis, () =>
      Array.from({ length: 5 }, (_, k) => conn.redis.rpush('burst', String(k))),
    );
    expect(await Promise.all(replies)).toEqual([1, 2, 3, 4, 5]);
    expect(writes).toEqual({ one: 0, many: 1 });
    expect(await conn.redis.lrange('burst', 0, -1)).toEqual(['0', '1', '2', '3', '4']);
    // Made one by one, each is a write of its own.
    writes.one = 0;
    writes.many = 0;
    await Promise.all([conn.redis.del('burst'), conn.redis.del('other')]);
    expect(writes).toEqual({ one: 2, many: 0 });
  } finally {
    await conn.close();
  }
});

test('while Redis is away commands fail at once; it comes back by itself', async () => {
  const events = [];
  const log = {
    info: (o) => events.push(o.event),
    warn: (o) => events.push(o.event),
  };
  const conn = connectRedis(server.url, { log, pingEveryMs: 50 });
  try {
    await until('ready', () => conn.ready());
    await conn.redis.set('k', 'v');
    await until('measured', () => conn.rttMs() !== null);
    expect(conn.rttMs()).toBeGreaterThanOrEqual(0);

    await server.stop();
    await until('seen as down', () => !conn.ready());
    for (let i = 0; i < 3; i += 1) {
      const start = Date.now();
      await expect(conn.redis.get('k')).rejects.toThrow();
      expect(Date.now() - start).toBeLessThan(1000); // refused, not queued until Redis returns
      await new Promise((resolve) => setTimeout(resolve, 300)); // reconnect attempts meanwhile
    }

    await server.start(); // empty: no persistence
    await until('back', () => conn.ready(), 5000);
    await conn.redis.set('k', 'again');
    expect(await conn.redis.get('k')).toBe('again');
    expect(events).toEqual(['redis_down', 'redis_back']);
  } finally {
    await conn.close();
  }
});
