/**
 * A room whose event log is a Redis stream (server/cluster/stream-event-log.js), through a
 * real outage: redis-server stopped mid-hole and started again. While it is away the shot is
 * refused with SERVICE_UNAVAILABLE and the shot's end is held; once it is back the game goes
 * on, and the stream rebuilds the room to the live room's state hash, every event once.
 */
import Redis from 'ioredis';
import { ERROR } from '../../shared/protocol.js';
import { stateHash } from '../../shared/game/match/index.js';
import { rebuild } from '../../shared/game/match/rebuild.js';
import { createStreamEventLogs } from '../../server/cluster/stream-event-log.js';
import { RETRY_MS } from '../../server/game/log-gate.js';
import { makeRoom, fakeConnection } from '../unit/server/fake-room-deps.js';
import { startRedis } from '../helpers/redis-server.js';

/** @type {Awaited<ReturnType<typeof startRedis>>} */
let server;
/** @type {Redis} */
let redis;
beforeAll(async () => {
  server = await startRedis({ persist: true });
  redis = new Redis(server.url, {
    enableOfflineQueue: false,
    maxRetriesPerRequest: 0,
    retryStrategy: () => 50,
  });
  redis.on('error', () => {}); // the outage is the test
  await new Promise((resolve) => redis.once('ready', resolve));
});
afterAll(async () => {
  redis?.disconnect();
  await server?.close();
});

async function until(what, check, timeoutMs = 5000) {
  const start = Date.now();
  while (!check()) {
    if (Date.now() - start > timeoutMs) throw new Error(`not ${what} after ${timeoutMs} ms`);
    await new Promise((resolve) => setTimeout(resolve, 20));
  }
}

test('a room plays through a Redis outage and its stream rebuilds it', async () => {
  const logs = createStreamEventLogs({ redis, prefix: 'outage:' });
  const log = logs.open('ABC234', 1);
  const { room, clock } = makeRoom({ eventLog: log });
  const settle = () => room.effects.idle();
  const a = fakeConnection('a');
  const b = fakeConnection('b');
  room.join(a, { name: 'Ada' });
  room.join(b, { name: 'Bob' });
  room.handle(a, { type: 'start' });
  room.handle(a, { type: 'shot', vx: 0.2, vy: 0 }); // rests after 1 s
  await settle();
  expect(a.of('shot')).toHaveLength(1); // broadcast once Redis had it

  await server.stop();
  await until('Redis seen as away', () => !log.ready());
  expect(() => room.handle(b, { type: 'shot', vx: 0.2, vy: 0 })).toThrow(
    expect.objectContaining({ code: ERROR.SERVICE_UNAVAILABLE }),
  );
  clock.advance(1500); // Ada's shot ends while Redis is away: held
  expect(a.of('shotResult')).toEqual([]);

  await server.start(); // its append-only file brings the stream back
  await until('Redis back', () => log.ready());
  clock.advance(RETRY_MS);
  await settle();
  expect(a.of('shotResult')).toHaveLength(1);
  room.handle(b, { type: 'shot', vx: 0.2, vy: 0 });
  await settle();
  expect(b.of('shot')).toHaveLength(2);

  const events = (await logs.read('ABC234', 1)).map((r) => r.event);
  expect(events.map((e) => e.type)).toEqual([
    'create',
    'join',
    'join',
    'start',
    'shot',
    'shotEnd',
    'shot',
  ]);
  expect(stateHash(rebuild(events))).toBe(room.stateHash());
});
