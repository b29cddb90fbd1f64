/**
 * The room directory (server/cluster/room-directory.js) against a real redis-server: leases
 * that two nodes never share, renewals that only the owner makes, and rooms of a dead node
 * taken over before their own leases run out.
 */
import Redis from 'ioredis';
import { createRoomDirectory } from '../../server/cluster/room-directory.js';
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
/** Two nodes on one fresh prefix. */
function nodes(leaseMs = 5000) {
  const prefix = `dir${(runs += 1)}:`;
  return [
    createRoomDirectory({ redis, prefix, nodeId: 'node-a', leaseMs }),
    createRoomDirectory({ redis, prefix, nodeId: 'node-b', leaseMs }),
  ];
}
const pause = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

test('a code has one owner across the cluster; of two claims at once exactly one wins', async () => {
  const [a, b] = nodes();
  const claims = await Promise.all([a.claim('K7M2QX'), b.claim('K7M2QX')]);
  expect(claims.filter(Boolean)).toHaveLength(1);
  const winner = claims[0] ? 'node-a' : 'node-b';
  expect(await a.owner('K7M2QX')).toBe(winner);
  expect(await b.claim('K7M2QX')).toBe(false);
  expect(await a.owner('ZZZZZZ')).toBeNull();
});

test('only the owner renews or releases; renew names the codes it has lost', async () => {
  const [a, b] = nodes();
  await a.claim('AAAAAA');
  await b.claim('BBBBBB');
  expect(await a.renew(['AAAAAA', 'BBBBBB', 'CCCCCC'])).toEqual(['BBBBBB', 'CCCCCC']);
  expect(await b.release('AAAAAA')).toBe(false);
  expect(await a.owner('AAAAAA')).toBe('node-a');
  expect(await a.release('AAAAAA')).toBe(true);
  expect(await a.owner('AAAAAA')).toBeNull();
  expect(await b.claim('AAAAAA')).toBe(true);
  expect(await a.renew([])).toEqual([]);
});

test('a lease that is not renewed runs out; one that is renewed does not', async () => {
  const [a, b] = nodes(1000);
  await a.claim('AAAAAA');
  await a.claim('BBBBBB');
  for (let i = 0; i < 4; i += 1) {
    await pause(200);
    expect(await a.renew(['AAAAAA'])).toEqual([]);
  }
  await pause(400);
  // 1.2 s on: AAAAAA was renewed 0.4 s ago, BBBBBB ran out at 1 s.
  expect(await b.claim('AAAAAA')).toBe(false);
  expect(await b.claim('BBBBBB')).toBe(true);
  expect(await a.renew(['BBBBBB'])).toEqual(['BBBBBB']);
});

test("a dead node's rooms are taken over at once; a live node's are not", async () => {
  const [a, b] = nodes(5000);
  await a.heartbeat();
  await b.heartbeat();
  await a.claim('AAAAAA');
  expect([await b.alive('node-a'), await b.takeOver('AAAAAA')]).toEqual([true, false]);
  expect(await a.owner('AAAAAA')).toBe('node-a');
  // node-a dies: its node lease ends (as when it expires), its room lease is still 5 s.
  await a.leave();
  expect(await b.alive('node-a')).toBe(false);
  expect(await b.takeOver('AAAAAA')).toBe(true);
  expect(await b.owner('AAAAAA')).toBe('node-b');
  // node-a comes back: it has lost the room, and cannot take it back from a live node.
  await a.heartbeat();
  expect(await a.renew(['AAAAAA'])).toEqual(['AAAAAA']);
  expect(await a.takeOver('AAAAAA')).toBe(false);
  // A code nobody owns can be taken over too (its owner's lease ran out first).
  expect(await b.takeOver('NOBODY')).toBe(true);
});

test('a directory entry for a node that never had a lease is a dead node', async () => {
  const [, b] = nodes();
  const prefix = `dir${runs}:`;
  await redis.set(`${prefix}room:GHOST1`, 'node-gone', 'PX', 60_000);
  expect(await b.owner('GHOST1')).toBe('node-gone');
  expect(await b.takeOver('GHOST1')).toBe(true);
  expect(await b.owner('GHOST1')).toBe('node-b');
});
