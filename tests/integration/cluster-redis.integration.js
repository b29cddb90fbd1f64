/**
 * A cluster while its Redis is away (issue 12): redis-server really stopped for 10 s and
 * started again from its append-only file. No process crashes or restarts, /healthz answers
 * 503 naming Redis, shots and new rooms are refused with SERVICE_UNAVAILABLE (never taken
 * without being logged), and play resumes by itself once Redis is back.
 */
import { jest } from '@jest/globals';
import Redis from 'ioredis';
import { connect, ask } from './helpers/ws-client.js';
import { startCluster, until } from '../helpers/cluster.js';

jest.setTimeout(90_000);

/** @type {Awaited<ReturnType<typeof startCluster>>} */
let cluster;
beforeAll(async () => {
  cluster = await startCluster({ nodes: 2, persist: true });
});
afterAll(async () => {
  await cluster?.close();
});

/** @param {string} url */
async function health(url) {
  const res = await fetch(`${url}/healthz`);
  return { status: res.status, body: await res.json() };
}

test('Redis stopped for 10 s: nothing crashes, /healthz says 503 naming Redis, shots and rooms are refused, and play resumes by itself', async () => {
  const [n0, n1] = cluster.nodes;
  const pids = cluster.nodes.map((n) => n.child.pid);
  const ada = await connect(n0.url);
  const made = await ask(ada, { type: 'create', name: 'Ada' }, 'welcome');
  const code = made.room.code;
  const bob = await connect(n1.url); // relayed to the node that owns the room
  const joined = await ask(bob, { type: 'join', code, name: 'Bob' }, 'welcome');
  expect((await ask(ada, { type: 'start' }, 'holeStart')).type).toBe('holeStart');
  const first = await ask(ada, { type: 'shot', vx: 0.3, vy: 0.05 }, 'shot');
  await bob.next('shotResult', (m) => m.shotId === first.shot.shotId, 10_000);
  expect((await health(n0.url)).status).toBe(200);

  await cluster.redis.stop();
  const stoppedAt = Date.now();
  for (const node of cluster.nodes) {
    const down = await until('503', async () => {
      const h = await health(node.url);
      return h.status === 503 ? h : null;
    });
    expect(down.body).toMatchObject({ status: 'unavailable', redis: 'down' });
    expect(down.body.message).toMatch(/Redis/);
  }
  // A shot on the owner's node, and a new room on either: refused, with the code to retry.
  const shot = await ask(ada, { type: 'shot', vx: 0.3, vy: 0.05 }, 'shot');
  expect([shot.type, shot.code]).toEqual(['error', 'SERVICE_UNAVAILABLE']);
  for (const node of cluster.nodes) {
    const c = await connect(node.url);
    const refused = await ask(c, { type: 'create', name: 'Cy' }, 'welcome');
    expect([refused.type, refused.code]).toEqual(['error', 'SERVICE_UNAVAILABLE']);
    c.close();
  }
  await new Promise((resolve) =>
    setTimeout(resolve, Math.max(0, 10_000 - (Date.now() - stoppedAt))),
  );
  expect(cluster.nodes.map((n) => n.child.exitCode)).toEqual([null, null]);

  await cluster.redis.start();
  for (const node of cluster.nodes) {
    await until('healthy again', async () => (await health(node.url)).status === 200, 15_000);
  }
  // The players' clients resume (Bob's relayed socket was closed: messages may have been
  // lost while Redis was away) and the game goes on from where it stood.
  const bobAgain = bob.ws.readyState === bob.ws.OPEN ? bob : await connect(n1.url);
  if (bobAgain !== bob) {
    const back = await ask(bobAgain, { type: 'resume', token: joined.you.token }, 'welcome');
    expect(back.type).toBe('welcome');
    expect(back.room.players.map((p) => p.strokes)).toEqual([1, 0]);
  }
  const adaAgain = ada.ws.readyState === ada.ws.OPEN ? ada : await connect(n0.url);
  if (adaAgain !== ada) {
    expect((await ask(adaAgain, { type: 'resume', token: made.you.token }, 'welcome')).type).toBe(
      'welcome',
    );
  }
  const next = await until('a shot accepted', async () => {
    const answer = await ask(bobAgain, { type: 'shot', vx: 0.3, vy: 0.05 }, 'shot');
    return answer.type === 'shot' ? answer : null;
  });
  await adaAgain.next('shotResult', (m) => m.shotId === next.shot.shotId, 10_000);
  const redis = new Redis(cluster.redis.url);
  try {
    const [key] = await redis.keys(`flagstick:log:${code}-*`);
    const events = (await redis.xrange(key, '-', '+')).map(([, f]) => JSON.parse(f[1]));
    expect(events.filter((e) => e.type === 'shot').map((e) => e.playerId)).toEqual(['p1', 'p2']);
  } finally {
    redis.disconnect();
  }
  // Same processes throughout.
  expect(cluster.nodes.map((n) => [n.child.pid, n.child.exitCode])).toEqual(
    pids.map((pid) => [pid, null]),
  );
});
