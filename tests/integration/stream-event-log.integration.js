/**
 * Rooms' event logs in Redis Streams (server/cluster/stream-event-log.js) against a real
 * redis-server: a played room's log reads back event for event and rebuilds the room to the
 * live room's state hash; appends not awaited one by one keep their order; a damaged entry
 * is an error naming the key and the entry; messages riding on an append are published only
 * once it is stored.
 */
import { createStreamEventLogs, RoomLogError } from '../../server/cluster/stream-event-log.js';
import { createRoomDirectory } from '../../server/cluster/room-directory.js';
import { memoryEventLog } from '../../server/game/event-log.js';
import { rebuild } from '../../shared/game/match/rebuild.js';
import { stateHash } from '../../shared/game/match/index.js';
import { makeRoom, fakeConnection } from '../unit/server/fake-room-deps.js';
import Redis from 'ioredis';
import { useRedis } from '../helpers/use-redis.js';
import { until } from '../helpers/cluster.js';

/** This file's redis-server and a client of it. */
const db = useRedis();

test("a played room's log reads back event for event and rebuilds the live room", async () => {
  const logs = createStreamEventLogs({ redis: db.redis, prefix: 'played:' });
  const stream = logs.open('ABC234', 1);
  const memory = memoryEventLog();
  /** @type {Promise<string>[]} */
  const appended = [];
  const eventLog = {
    append(/** @type {Record<string, any>} */ event) {
      memory.append(event);
      appended.push(stream.append(event));
    },
  };
  const { room, clock } = makeRoom({ eventLog });
  const a = fakeConnection();
  const b = fakeConnection();
  room.join(a, { name: 'Ada' });
  room.join(b, { name: 'Bob' });
  room.handle(a, { type: 'start' });
  room.handle(a, { type: 'shot', vx: 1, vy: 0 });
  room.handle(b, { type: 'shot', vx: 0.2, vy: 0 });
  room.disconnect(b);
  clock.advance(1500);
  room.resume(fakeConnection(), 'ABC234.secret2');
  clock.advance(6000);
  const ids = await Promise.all(appended);
  expect(new Set(ids).size).toBe(ids.length);

  const read = await logs.read('ABC234', 1);
  expect(read.map((r) => r.entry)).toEqual(ids);
  expect(read.map((r) => JSON.stringify(r.event))).toEqual(memory.lines);
  const state = rebuild(read.map((r) => r.event));
  expect(stateHash(state)).toBe(room.stateHash());
});

test('appends not awaited one by one are stored in order, across pages', async () => {
  const logs = createStreamEventLogs({ redis: db.redis, prefix: 'order:' });
  const log = logs.open('K7M2QX', 2);
  const events = Array.from({ length: 2500 }, (_, k) => ({ type: 'tick', at: k }));
  await Promise.all(events.map((e) => log.append(e)));
  const read = await logs.read('K7M2QX', 2);
  expect(read.map((r) => r.event.at)).toEqual(events.map((e) => e.at));
  // Another room of the same code (made after the first ended) is another log.
  expect(await logs.read('K7M2QX', 3)).toEqual([]);
  await logs.remove('K7M2QX', 2);
  expect(await logs.read('K7M2QX', 2)).toEqual([]);
});

test('a damaged entry is an error naming the key and the entry', async () => {
  const logs = createStreamEventLogs({ redis: db.redis, prefix: 'bad:' });
  const key = logs.keyOf('ROOM22', 4);
  for (const [field, value, why] of [
    ['x', '{}', /no event/],
    ['e', '{"type":"join"', /not a JSON event/],
    ['e', '[1,2]', /not a JSON object/],
  ]) {
    await db.redis.del(key);
    await logs.open('ROOM22', 4).append({ type: 'create' });
    const entry = await db.redis.xadd(key, '*', field, value);
    const error = await logs.read('ROOM22', 4).catch((e) => e);
    expect(error).toBeInstanceOf(RoomLogError);
    expect([error.key, error.entry]).toEqual([key, entry]);
    expect(error.message).toMatch(why);
    expect(error.message).toContain(key);
  }
});

test('a node appends only to the logs of rooms it owns: one that lost a room cannot', async () => {
  const prefix = 'fenced:';
  const dirOf = (nodeId) => createRoomDirectory({ redis: db.redis, prefix, nodeId, leaseMs: 5000 });
  const [a, b] = [dirOf('node-a'), dirOf('node-b')];
  const logsOf = (nodeId) =>
    createStreamEventLogs({ redis: db.redis, prefix, owner: { nodeId, leaseMs: 5000 } });
  await a.renew([]);
  await b.renew([]);
  await a.claim('FENCE1', 9);
  const logA = logsOf('node-a').open('FENCE1', 9);
  await logA.append({ type: 'create', n: 1 });
  await expect(logsOf('node-b').open('FENCE1', 9).append({ type: 'x' })).rejects.toThrow(
    'NOTOWNER room FENCE1 is not owned by node-b',
  );
  await a.leave(); // node-a is taken for dead; node-b adopts the room
  expect(await b.locate('FENCE1', true)).toEqual({ status: 'adopted', createdAt: 9 });
  await expect(logA.append({ type: 'late' })).rejects.toThrow('NOTOWNER');
  await logsOf('node-b').open('FENCE1', 9).append({ type: 'next', n: 2 });
  const events = (await logsOf('node-b').read('FENCE1', 9)).map((e) => e.event);
  expect(events).toEqual([
    { type: 'create', n: 1 },
    { type: 'next', n: 2 },
  ]);
});

/**
 * A subscriber of its own on this file's redis-server, and what it heard by channel.
 * @param {string[]} channels
 */
async function listener(channels) {
  const sub = new Redis(db.server.url);
  /** @type {Array<[string, string]>} */
  const heard = [];
  sub.on('message', (channel, text) => heard.push([channel, text]));
  await sub.subscribe(...channels);
  return {
    heard,
    /** @param {number} count  waits until it heard that many */
    hears: (count) => until(`${count} message(s) heard`, () => heard.length >= count),
    close: () => sub.disconnect(),
  };
}

/**
 * A room claimed by `owner`, and its log as `writer` appends to it.
 * @param {string} prefix
 * @param {string} code
 * @param {number} createdAt
 * @param {string} owner
 * @param {string} writer
 */
async function claimedLog(prefix, code, createdAt, owner, writer) {
  const dir = createRoomDirectory({ redis: db.redis, prefix, nodeId: owner, leaseMs: 5000 });
  await dir.renew([]);
  await dir.claim(code, createdAt);
  return createStreamEventLogs({
    redis: db.redis,
    prefix,
    owner: { nodeId: writer, leaseMs: 5000 },
  }).open(code, createdAt);
}

test('messages riding on an append are published once the event is stored, in order', async () => {
  const prefix = 'riders:';
  const log = await claimedLog(prefix, 'RIDE22', 5, 'node-r', 'node-r');
  const sub = await listener(['to:a', 'to:b']);
  /** @type {Array<[string, number]>} */
  const counts = [];
  const rider = (/** @type {string} */ channel, /** @type {string} */ text) => ({
    channel,
    text,
    heard: (/** @type {number} */ n) => counts.push([text, n]),
  });
  const id = await log.append({ type: 'shot', n: 1 }, [
    rider('to:a', 'one'),
    rider('to:nobody', 'two'),
    rider('to:b', 'three'),
  ]);
  // The id is the stored entry's; each rider heard how many subscribers got it.
  const read = await createStreamEventLogs({ redis: db.redis, prefix }).read('RIDE22', 5);
  expect(read.map((r) => [r.entry, r.event])).toEqual([[id, { type: 'shot', n: 1 }]]);
  expect(counts).toEqual([
    ['one', 1],
    ['two', 0],
    ['three', 1],
  ]);
  await log.append({ type: 'shot', n: 2 }, [rider('to:a', 'four')]);
  await sub.hears(3);
  expect(sub.heard).toEqual([
    ['to:a', 'one'],
    ['to:b', 'three'],
    ['to:a', 'four'],
  ]);
  sub.close();
});

test('an append refused (not the owner) publishes nothing that rides on it', async () => {
  const prefix = 'refused:';
  const intruder = await claimedLog(prefix, 'RIDE33', 6, 'node-x', 'node-y');
  const sub = await listener(['to:c']);
  let heardCalled = false;
  await expect(
    intruder.append({ type: 'shot' }, [
      { channel: 'to:c', text: 'never', heard: () => (heardCalled = true) },
    ]),
  ).rejects.toThrow('NOTOWNER');
  // A message published after it arrives alone: the refused one never went out.
  await db.redis.publish('to:c', 'after');
  await sub.hears(1);
  expect(sub.heard).toEqual([['to:c', 'after']]);
  expect(heardCalled).toBe(false);
  expect(await createStreamEventLogs({ redis: db.redis, prefix }).read('RIDE33', 6)).toEqual([]);
  sub.close();
});

test('a log with no owner carries riders too', async () => {
  const log = createStreamEventLogs({ redis: db.redis, prefix: 'plainriders:' }).open('RIDE44', 7);
  const sub = await listener(['to:d']);
  let count = -1;
  await log.append({ type: 'create' }, [
    { channel: 'to:d', text: 'hi', heard: (n) => (count = n) },
  ]);
  await sub.hears(1);
  expect([sub.heard, count]).toEqual([[['to:d', 'hi']], 1]);
  sub.close();
});
