/**
 * A cluster at work (issue 12), on real processes and a real redis-server: players of one
 * room on three nodes hear the same game (no sticky sessions: every node relays to the
 * owner), a level uploaded to one node is played in a room on another, a room that ends
 * frees its code and its stream, and /metrics and /healthz say what each node does.
 */
import { jest } from '@jest/globals';
import Redis from 'ioredis';
import { connect, ask } from './helpers/ws-client.js';
import { uploadLevel, readMetric } from './helpers/http.js';
import { holeSvg } from './helpers/svg.js';
import { aimAt } from './helpers/game.js';
import { startCluster, until } from '../helpers/cluster.js';

jest.setTimeout(60_000);

/** @type {Awaited<ReturnType<typeof startCluster>>} */
let cluster;
/** @type {Redis} */
let redis;
beforeAll(async () => {
  cluster = await startCluster({ nodes: 3, env: { EMPTY_ROOM_TTL_MS: '1500' } });
  redis = new Redis(cluster.redis.url);
});
afterAll(async () => {
  redis?.disconnect();
  await cluster?.close();
});

/** The game a client heard, as types (and shot ids), from its welcome on (not who joined). */
const heard = (client) =>
  client.messages
    .slice(client.messages.findIndex((m) => m.type === 'welcome') + 1)
    .filter((m) => !['pong', 'playerJoined', 'spectators'].includes(m.type))
    .map((m) => `${m.type}${m.shotId ?? m.shot?.shotId ?? ''}`);

test('players of one room on three nodes hear one game, in the same order', async () => {
  const [n0, n1, n2] = cluster.nodes;
  const ada = await connect(n0.url);
  const made = await ask(ada, { type: 'create', name: 'Ada' }, 'welcome');
  const code = made.room.code;
  const bob = await connect(n1.url);
  const cy = await connect(n2.url);
  // A relayed request the owner refuses leaves the socket free to try again.
  const refused = await ask(bob, { type: 'resume', token: `${code}.not-a-secret` }, 'welcome');
  expect(refused.code).toBe('TOKEN_INVALID');
  await ask(bob, { type: 'join', code, name: 'Bob' }, 'welcome');
  const spectator = await ask(cy, { type: 'join', code, name: 'Cy', spectator: true }, 'welcome');
  expect(spectator.you.role).toBe('spectator');
  expect((await ask(ada, { type: 'start' }, 'holeStart')).type).toBe('holeStart');
  for (const shooter of [bob, ada, bob]) {
    const shot = await ask(shooter, { type: 'shot', vx: 0.3, vy: 0.05 }, 'shot');
    expect(shot.type).toBe('shot');
    for (const c of [ada, bob, cy])
      await c.next('shotResult', (m) => m.shotId === shot.shot.shotId);
  }
  // A relayed request is answered with its ref; a relayed sync gets the whole room.
  const synced = await ask(bob, { type: 'sync' }, 'snapshot');
  expect(synced.room.players.map((p) => p.strokes)).toEqual([1, 2]);
  const seq = heard(ada).filter((t) => !t.startsWith('snapshot'));
  expect(heard(bob).filter((t) => !t.startsWith('snapshot'))).toEqual(seq);
  expect(heard(cy)).toEqual(seq);
  expect(seq.filter((t) => t.startsWith('shotResult'))).toEqual([
    'shotResult1',
    'shotResult2',
    'shotResult3',
  ]);
  // A relayed player leaves: answered, and the socket closed as `leave` closes it.
  const left = await ask(bob, { type: 'leave' }, 'left');
  expect(left.type).toBe('left');
  expect((await bob.closed).code).toBe(1000);

  // Each node reports its part: the owner its room, the edges their relayed sockets.
  expect(await readMetric(n0.url, 'flagstick_cluster_rooms_owned')).toBeGreaterThanOrEqual(1);
  expect(await readMetric(n2.url, 'flagstick_cluster_relayed_sockets')).toBe(1);
  expect(await readMetric(n2.url, 'flagstick_cluster_relayed_messages_total')).toBeGreaterThan(3);
  expect(await readMetric(n0.url, 'flagstick_cluster_redis_up')).toBe(1);
  const rtt = await until('a round trip measured', () =>
    readMetric(n1.url, 'flagstick_cluster_redis_rtt_seconds').then((v) => (v >= 0 ? v : null)),
  );
  expect(rtt).toBeLessThan(1);
  const health = await (await fetch(`${n1.url}/healthz`)).json();
  expect(health).toMatchObject({ status: 'ok', node: 'node2', redis: 'up' });
  ada.close();
  cy.close();
});

test('codes are unique across the cluster, and a room that ends frees its code and its stream', async () => {
  const codes = [];
  const clients = [];
  for (let k = 0; k < 12; k += 1) {
    const c = await connect(cluster.nodes[k % 3].url);
    codes.push((await ask(c, { type: 'create', name: `P${k}` }, 'welcome')).room.code);
    clients.push(c);
  }
  expect(new Set(codes).size).toBe(codes.length);
  const [code] = codes;
  expect(await redis.hexists('flagstick:rooms', code)).toBe(1);
  expect(await redis.keys(`flagstick:log:${code}-*`)).toHaveLength(1);
  for (const c of clients) await c.close();
  // EMPTY_ROOM_TTL_MS later the rooms end: directory entry and stream gone.
  await until(
    'the room released',
    async () => (await redis.hexists('flagstick:rooms', code)) === 0,
  );
  await until(
    'its stream removed',
    async () => (await redis.keys(`flagstick:log:${code}-*`)).length === 0,
  );
  expect(await redis.get(`flagstick:room:${code}`)).toBeNull();
  const late = await connect(cluster.nodes[1].url);
  const gone = await ask(late, { type: 'join', code, name: 'Late' }, 'welcome');
  expect(gone.code).toBe('ROOM_NOT_FOUND');
  late.close();
});

test('a level uploaded to one node is listed by every node and played in a room on another, whose replay and record any node serves', async () => {
  const [n0, n1, n2] = cluster.nodes;
  const res = await uploadLevel(n0.url, holeSvg({ title: 'Shared hole' }));
  expect(res.status).toBe(201);
  const { id } = await res.json();
  for (const node of [n1, n2]) {
    const list = await (await fetch(`${node.url}/api/levels`)).json();
    expect(list.levels.map((l) => l.id)).toContain(id);
  }
  const host = await connect(n1.url);
  const code = (await ask(host, { type: 'create', name: 'Host' }, 'welcome')).room.code;
  const guest = await connect(n2.url);
  await ask(guest, { type: 'join', code, name: 'Guest' }, 'welcome');
  const options = await ask(
    host,
    { type: 'configure', course: { holes: [id] }, maxStrokes: 1 },
    'options',
  );
  expect(options.type).toBe('options');
  const start = await ask(host, { type: 'start' }, 'holeStart');
  expect(start.hole.name).toBe('Shared hole');
  const guestStart = await guest.next('holeStart');
  expect(guestStart.hole.levelId).toBe(id);
  // One stroke each ends the hole (the host's in the cup); its replay is kept in Redis, so
  // any node serves it, and its record is in every node's tables.
  await ask(host, { type: 'shot', ...aimAt(start.hole.tee, start.hole) }, 'shot');
  await ask(guest, { type: 'shot', vx: 0.2, vy: 0.1 }, 'shot');
  const end = await guest.next('holeEnd', () => true, 15_000);
  expect(end.results.map((r) => r.status)).toEqual(['holed', 'capped']);
  expect(end.records).toEqual([{ playerId: 'p1', record: 'allTime', personalBest: false }]);
  const served = await fetch(`${n0.url}/api/replays/${end.replayId}`);
  expect(served.status).toBe(200);
  expect((await served.json()).shots).toHaveLength(2);
  const records = await (await fetch(`${n2.url}/api/levels/${id}/records`)).json();
  expect(records.allTime).toEqual([
    { name: 'Host', strokes: 1, at: expect.any(Number), replayId: end.replayId },
  ]);
  expect(records.day).toEqual(records.allTime);
  host.close();
  guest.close();
});
