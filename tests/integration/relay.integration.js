/**
 * The relay between cluster processes (server/cluster/relay.js) on a real redis-server:
 * items queued for a node go out as one message at the end of the task; items captured for
 * an append's ride are returned, not published, after what was queued before them; a ride
 * nobody heard is reported undelivered.
 */
import Redis from 'ioredis';
import { createRelay } from '../../server/cluster/relay.js';
import { useRedis } from '../helpers/use-redis.js';
import { until } from '../helpers/cluster.js';

const db = useRedis();

/** @type {Redis[]} */
let clients = [];
afterEach(() => {
  for (const c of clients) c.disconnect();
  clients = [];
});

/**
 * A relay for `nodeId` with its own publisher and subscriber connections.
 * @param {string} nodeId
 */
async function relayOf(nodeId) {
  const [redis, subscriber] = [new Redis(db.server.url), new Redis(db.server.url)];
  clients.push(redis, subscriber);
  /** @type {Array<{ from: string, items: any[][], texts: string[] }>} */
  const received = [];
  /** @type {Array<{ node: string, items: any[][] }>} */
  const undelivered = [];
  const relay = createRelay({
    redis,
    subscriber,
    nodeId,
    prefix: 'relaytest:',
    onItems: (from, items, texts) => received.push({ from, items, texts }),
    onUndelivered: (node, items) => undelivered.push({ node, items }),
  });
  await relay.listen();
  return { relay, redis, received, undelivered };
}

test('captured items come back as rides, after what was queued, and are not published', async () => {
  const a = await relayOf('node-a');
  const b = await relayOf('node-b');
  a.relay.send('node-b', ['out', 'c1'], 'queued first');
  const rides = a.relay.capture(() => {
    a.relay.send('node-b', ['out', 'c1'], 'rides');
    a.relay.send('node-b', ['out', 'c2'], 'rides');
    a.relay.send('node-c', ['out', 'c9'], 'to nobody');
  });
  expect(rides.map((r) => r.channel)).toEqual(['relaytest:relay:node-b', 'relaytest:relay:node-c']);
  // The text both connections get travels once.
  expect(JSON.parse(rides[0].text)).toEqual({
    from: 'node-a',
    t: ['rides'],
    m: [
      ['out', 'c1', 0],
      ['out', 'c2', 0],
    ],
  });
  // What was queued went out already; the rides go only when their caller publishes them.
  await until('1 batch(es) received', () => b.received.length >= 1);
  await new Promise((r) => setTimeout(r, 50));
  expect(b.received).toEqual([
    { from: 'node-a', items: [['out', 'c1', 0]], texts: ['queued first'] },
  ]);
  for (const ride of rides) ride.heard(await a.redis.publish(ride.channel, ride.text));
  await until('2 batch(es) received', () => b.received.length >= 2);
  expect(b.received[1].items).toEqual([
    ['out', 'c1', 0],
    ['out', 'c2', 0],
  ]);
  // Nobody listens on node-c: that ride is reported, as an unheard batch is.
  expect(a.undelivered).toEqual([{ node: 'node-c', items: [['out', 'c9', 0]] }]);
  // Items sent after the capture are queued (and flushed) again as before.
  a.relay.send('node-b', ['close', 'c2', 1000, 'bye']);
  await until('3 batch(es) received', () => b.received.length >= 3);
  expect(b.received[2].items).toEqual([['close', 'c2', 1000, 'bye']]);
  expect(b.received).toHaveLength(3);
});

test('a capture that throws leaves nothing behind', async () => {
  const a = await relayOf('node-d');
  const b = await relayOf('node-e');
  expect(() =>
    a.relay.capture(() => {
      a.relay.send('node-e', ['out', 'x'], 'lost with its event');
      throw new Error('effect failed');
    }),
  ).toThrow('effect failed');
  a.relay.send('node-e', ['out', 'y'], 'next');
  await until('1 batch(es) received', () => b.received.length >= 1);
  await new Promise((r) => setTimeout(r, 50));
  expect(b.received).toEqual([{ from: 'node-d', items: [['out', 'y', 0]], texts: ['next'] }]);
});
