/**
 * The room directory (server/cluster/room-directory.js) against a real redis-server: leases
 * that two nodes never share, renewals that only the owner makes, codes never reused while
 * their room lives, and rooms of a dead node adopted, by one node, before their own leases
 * run out.
 */
import { createRoomDirectory } from '../../server/cluster/room-directory.js';
import { useRedis } from '../helpers/use-redis.js';

/** This file's redis-server and a client of it. */
const db = useRedis();

let runs = 0;
/** Two nodes on one fresh prefix. */
function nodes(leaseMs = 5000) {
  const prefix = `dir${(runs += 1)}:`;
  return [
    createRoomDirectory({ redis: db.redis, prefix, nodeId: 'node-a', leaseMs }),
    createRoomDirectory({ redis: db.redis, prefix, nodeId: 'node-b', leaseMs }),
  ];
}
const pause = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

test('a code has one owner across the cluster; of two claims at once exactly one wins', async () => {
  const [a, b] = nodes();
  const claims = await Promise.all([a.claim('K7M2QX', 1), b.claim('K7M2QX', 2)]);
  expect(claims.filter(Boolean)).toHaveLength(1);
  const winner = claims[0] ? 'node-a' : 'node-b';
  expect(await a.owner('K7M2QX')).toBe(winner);
  expect(await b.claim('K7M2QX', 3)).toBe(false);
  expect(await a.owner('ZZZZZZ')).toBeNull();
  expect(await a.locate('ZZZZZZ', true)).toEqual({ status: 'none' });
});

test('a code is not claimed again while its room lives, even with its lease run out', async () => {
  const [a, b] = nodes(300);
  expect(await a.claim('AAAAAA', 11)).toBe(true);
  await pause(400); // the lease ran out (Redis away, say) but the room was never released
  expect(await a.owner('AAAAAA')).toBeNull();
  expect(await b.claim('AAAAAA', 12)).toBe(false);
  // The owner renews it again, since nobody else took it, and its own lease in the same beat.
  expect(await b.alive('node-a')).toBe(false);
  expect(await a.renew(['AAAAAA'])).toEqual({ lost: [], unheld: [] });
  expect(await a.owner('AAAAAA')).toBe('node-a');
  expect(await b.alive('node-a')).toBe(true);
  expect(await a.release('AAAAAA')).toBe(true);
  expect(await b.claim('AAAAAA', 13)).toBe(true);
});

test('only the owner renews or releases; renew names the codes it has lost', async () => {
  const [a, b] = nodes();
  await a.claim('AAAAAA', 1);
  await b.claim('BBBBBB', 1);
  expect(await a.renew(['AAAAAA', 'BBBBBB', 'CCCCCC'])).toEqual({
    lost: ['BBBBBB', 'CCCCCC'],
    unheld: [],
  });
  expect(await b.release('AAAAAA')).toBe(false);
  expect(await a.owner('AAAAAA')).toBe('node-a');
  expect(await a.release('AAAAAA')).toBe(true);
  expect(await a.owner('AAAAAA')).toBeNull();
  expect(await b.claim('AAAAAA', 2)).toBe(true);
  expect(await a.renew([])).toEqual({ lost: [], unheld: [] });
});

test('a room lease that is renewed does not run out', async () => {
  const [a, b] = nodes(1000);
  await a.renew([]);
  await a.claim('AAAAAA', 1);
  for (let i = 0; i < 6; i += 1) {
    await pause(200);
    await a.renew([]);
    expect(await a.renew(['AAAAAA'])).toEqual({ lost: [], unheld: [] });
  }
  expect(await b.locate('AAAAAA', true)).toEqual({
    status: 'remote',
    createdAt: 1,
    owner: 'node-a',
  });
});

test("a dead node's rooms are adopted at once, by one node; a live node's are not", async () => {
  const [a, b] = nodes(5000);
  const prefix = `dir${runs}:`;
  const c = createRoomDirectory({ redis: db.redis, prefix, nodeId: 'node-c', leaseMs: 5000 });
  await Promise.all([a.renew([]), b.renew([]), c.renew([])]);
  await a.claim('AAAAAA', 7);
  await a.claim('AAAAA2', 8);
  expect(await b.locate('AAAAAA', true)).toMatchObject({ status: 'remote', owner: 'node-a' });
  expect(await b.deadNodes()).toEqual(new Map());
  // node-a dies: its node lease ends (as when it expires); its room leases are still 5 s.
  await a.leave();
  expect(await b.alive('node-a')).toBe(false);
  expect(await b.deadNodes()).toEqual(new Map([['node-a', 2]]));
  expect(await b.locate('AAAAAA', false)).toEqual({ status: 'orphan', createdAt: 7 });
  const both = await Promise.all([b.locate('AAAAAA', true), c.locate('AAAAAA', true)]);
  expect(both.map((w) => w.status).sort()).toEqual(['adopted', 'remote']);
  const adopter = both[0].status === 'adopted' ? 'node-b' : 'node-c';
  expect(await a.owner('AAAAAA')).toBe(adopter);
  await b.locate('AAAAA2', true);
  // Once every room of node-a is adopted, it is forgotten.
  expect(await b.deadNodes()).toEqual(new Map());
  // node-a comes back: it has lost the rooms, and cannot take them back from a live node.
  await a.renew([]);
  expect(await a.renew(['AAAAAA', 'AAAAA2'])).toEqual({ lost: ['AAAAAA', 'AAAAA2'], unheld: [] });
  expect(await a.locate('AAAAAA', true)).toMatchObject({ status: 'remote', owner: adopter });
});

test("a dead node's rooms are taken in bulk, each by one node, with their creation times", async () => {
  const [a, b] = nodes(5000);
  const prefix = `dir${runs}:`;
  const c = createRoomDirectory({ redis: db.redis, prefix, nodeId: 'node-c', leaseMs: 5000 });
  await Promise.all([a.renew([]), b.renew([]), c.renew([])]);
  const codes = Array.from({ length: 40 }, (_, k) => `ROOM${String(k).padStart(2, '0')}`);
  for (const [k, code] of codes.entries()) await a.claim(code, 1000 + k);
  // While node-a lives, nothing is taken.
  expect(await b.adoptFrom('node-a', 10)).toEqual([]);
  await a.leave();
  // A resume adopted one room meanwhile: it stays with the node that took it.
  expect(await c.locate('ROOM00', true)).toEqual({ status: 'adopted', createdAt: 1000 });
  // An ended room's leftovers are dropped, not adopted.
  await db.redis.hdel(`${prefix}rooms`, 'ROOM01');
  const takes = [];
  for (;;) {
    const [byB, byC] = await Promise.all([b.adoptFrom('node-a', 7), c.adoptFrom('node-a', 7)]);
    if (byB.length + byC.length === 0) break;
    takes.push(
      ...byB.map((r) => ({ ...r, by: 'node-b' })),
      ...byC.map((r) => ({ ...r, by: 'node-c' })),
    );
  }
  const taken = takes.map((t) => t.code).sort();
  expect(taken).toEqual(codes.slice(2));
  for (const t of takes) {
    expect(t.createdAt).toBe(1000 + Number(t.code.slice(4)));
    expect(await a.owner(t.code)).toBe(t.by);
  }
  expect(await a.owner('ROOM00')).toBe('node-c');
  expect(await a.owner('ROOM01')).toBeNull();
  expect(await b.deadNodes()).toEqual(new Map());
  // Each adopter renews what it took as rooms it owns and does not hold yet: to rebuild.
  const { unheld } = await b.renew([]);
  expect(unheld.map((r) => r.code).sort()).toEqual(
    takes
      .filter((t) => t.by === 'node-b')
      .map((t) => t.code)
      .sort(),
  );
  expect((await b.renew(unheld.map((r) => r.code))).unheld).toEqual([]);
});

test('renew keeps every room the node owns, and names those it does not hold', async () => {
  const [a, b] = nodes(400);
  await a.claim('HELD01', 5);
  await a.claim('ASLEEP', 6);
  await a.claim('ENDED1', 7);
  await db.redis.hdel(`dir${runs}:rooms`, 'ENDED1'); // its room has ended (leftovers)
  // Held or not, a room this node owns does not run out while it beats.
  for (let i = 0; i < 4; i += 1) {
    await pause(200);
    const { lost, unheld } = await a.renew(['HELD01']);
    expect(lost).toEqual([]);
    expect(unheld).toEqual([{ code: 'ASLEEP', createdAt: 6 }]);
  }
  expect(await b.locate('ASLEEP', true)).toMatchObject({ status: 'remote', owner: 'node-a' });
  // An entry whose time does not read as one is named, with its field.
  await db.redis.hset(`dir${runs}:rooms`, 'ASLEEP', 'soon');
  const [broken] = (await a.renew(['HELD01'])).unheld;
  expect(broken.code).toBe('ASLEEP');
  expect(broken.error?.message).toBe(
    `dir${runs}:rooms field ASLEEP: the room's creation time "soon" is not a time in ms`,
  );
});

test('a directory entry for a node that never had a lease is a dead node', async () => {
  const [, b] = nodes();
  const prefix = `dir${runs}:`;
  await db.redis.hset(`${prefix}rooms`, 'GHOST1', '5');
  await db.redis.set(`${prefix}room:GHOST1`, 'node-gone', 'PX', 60_000);
  expect(await b.owner('GHOST1')).toBe('node-gone');
  expect(await b.locate('GHOST1', true)).toEqual({ status: 'adopted', createdAt: 5 });
  expect(await b.owner('GHOST1')).toBe('node-b');
});

test('a rooms entry that is not a time is an error naming the key', async () => {
  const [, b] = nodes();
  const prefix = `dir${runs}:`;
  await db.redis.hset(`${prefix}rooms`, 'BROKEN', 'yesterday');
  await expect(b.locate('BROKEN', true)).rejects.toThrow(
    `${prefix}rooms field BROKEN: the room's creation time "yesterday" is not a time in ms`,
  );
  await b.forget('BROKEN');
  expect(await b.locate('BROKEN', true)).toEqual({ status: 'none' });
});
