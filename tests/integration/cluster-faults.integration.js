/**
 * A cluster's faults, on real processes and a real redis-server (issue 12): a node killed
 * with SIGKILL mid-hole and mid-shot, a rolling restart with SIGTERM, bad data in Redis.
 * Players sit on different nodes (a round-robin balancer's spread), clients reconnect to any
 * live node and `resume`, and the rooms' streams are read to prove that no accepted shot is
 * lost and none is applied twice. Redis going away is cluster-redis.integration.js.
 */
import { jest } from '@jest/globals';
import Redis from 'ioredis';
import { connect, ask } from './helpers/ws-client.js';
import { readMetric } from './helpers/http.js';
import { startCluster, until } from '../helpers/cluster.js';

jest.setTimeout(60_000);

/** @type {Awaited<ReturnType<typeof startCluster>>} */
let cluster;
/** @type {Redis} */
let redis;
beforeEach(async () => {
  // No limit on sync: the tests ask for the room's state as often as they check it.
  cluster = await startCluster({ nodes: 3, env: { WS_SYNC_INTERVAL_MS: '0' } });
  redis = new Redis(cluster.redis.url);
});
afterEach(async () => {
  redis?.disconnect();
  await cluster?.close();
});

/** @typedef {Awaited<ReturnType<typeof connect>>} Client */

/**
 * The events of a room's stream.
 * @param {string} code
 */
async function streamOf(code) {
  const [key] = await redis.keys(`flagstick:log:${code}-*`);
  const entries = await redis.xrange(key, '-', '+');
  return entries.map(([, fields]) => JSON.parse(fields[1]));
}

/**
 * A room of three, one player on each node, playing in turns; the hole has begun.
 * @returns {Promise<{ code: string, clients: Client[], tokens: string[] }>}
 */
async function roomOfThree() {
  const [n0, n1, n2] = cluster.nodes;
  const ada = await connect(n0.url);
  const made = await ask(ada, { type: 'create', name: 'Ada' }, 'welcome');
  const code = made.room.code;
  expect((await ask(ada, { type: 'configure', mode: 'turns' }, 'options')).type).toBe('options');
  const bob = await connect(n1.url);
  const cy = await connect(n2.url);
  const joined = [
    await ask(bob, { type: 'join', code, name: 'Bob' }, 'welcome'),
    await ask(cy, { type: 'join', code, name: 'Cy' }, 'welcome'),
  ];
  expect(joined.map((w) => w.type)).toEqual(['welcome', 'welcome']);
  expect((await ask(ada, { type: 'start' }, 'holeStart')).type).toBe('holeStart');
  return { code, clients: [ada, bob, cy], tokens: [made, ...joined].map((w) => w.you.token) };
}

/**
 * One shot, seen to its end by every client.
 * @param {Client} shooter
 * @param {Client[]} everyone
 * @param {number} vx
 */
async function shootToRest(shooter, everyone, vx = 0.3) {
  const shot = await ask(shooter, { type: 'shot', vx, vy: 0.05 }, 'shot');
  expect(shot.type).toBe('shot');
  for (const c of everyone)
    await c.next('shotResult', (m) => m.shotId === shot.shot.shotId, 15_000);
  return shot;
}

/**
 * The welcome a client gets on its open socket once its node has taken its seat back (after
 * the first `since` messages it had).
 * @param {Client} client
 * @param {number} since
 */
function reseatWelcome(client, since) {
  return client.next('welcome', (m) => client.messages.indexOf(m) >= since, 15_000);
}

/**
 * @param {Client} client
 */
async function snapshot(client) {
  return (await ask(client, { type: 'sync' }, 'snapshot')).room;
}

/** What a resume must give back: seat, strokes and ball of each player, and the turn. */
function seats(room) {
  return {
    players: room.players.map((p) => ({
      id: p.id,
      seat: p.seat,
      strokes: p.strokes,
      ball: p.ball,
    })),
    turn: room.turn?.playerId ?? null,
  };
}

test('a node killed mid-hole: its room is adopted within 5 s and every player resumes seat, strokes, ball and turn', async () => {
  const [, n1, n2] = cluster.nodes;
  const { code, clients, tokens } = await roomOfThree();
  const [ada, bob, cy] = clients;
  await shootToRest(ada, clients);
  await shootToRest(bob, clients);
  const before = seats(await snapshot(cy));
  expect(before.turn).toBe('p3');

  const seen = clients.map((c) => c.messages.length);
  cluster.nodes[0].child.kill('SIGKILL'); // it owns the room
  const killedAt = Date.now();
  // Ada's socket dies with it. Bob's and Cy's sockets are on live nodes, which take their
  // seats back where the room goes: a fresh welcome on the same socket, never closed.
  expect((await ada.closed).code).toBe(1006);
  const reseated = [await reseatWelcome(bob, seen[1]), await reseatWelcome(cy, seen[2])];
  expect(reseated.map((w) => w.you.id)).toEqual(['p2', 'p3']);
  expect(seats(reseated[1].room)).toEqual(before);
  expect([bob.ws.readyState, cy.ws.readyState]).toEqual([bob.ws.OPEN, cy.ws.OPEN]);
  const reseats = await Promise.all(
    [n1, n2].map((n) => readMetric(n.url, 'flagstick_cluster_reseats_total')),
  );
  expect(reseats).toEqual([1, 1]);
  const owner = await until('adopted', async () => {
    const who = await redis.get(`flagstick:room:${code}`);
    return who && who !== 'node1' ? who : null;
  });
  const recoveredMs = Date.now() - killedAt;
  expect(['node2', 'node3']).toContain(owner);
  expect(recoveredMs).toBeLessThanOrEqual(5000);

  // Ada's client reconnects to some live node and resumes.
  const adaAgain = await connect([n1, n2][Date.now() % 2].url);
  const welcome = await ask(adaAgain, { type: 'resume', token: tokens[0] }, 'welcome');
  expect([welcome.type, welcome.you?.id]).toEqual(['welcome', 'p1']);
  expect(seats(welcome.room)).toEqual(before);
  const again = [adaAgain, bob, cy];

  // Play goes on where it stood: Cy's turn, then Ada's.
  await shootToRest(again[2], again);
  await shootToRest(again[0], again);
  const events = await streamOf(code);
  const shots = events.filter((e) => e.type === 'shot');
  expect(shots.map((e) => e.playerId)).toEqual(['p1', 'p2', 'p3', 'p1']);
  expect(events.filter((e) => e.type === 'create')).toHaveLength(1);
  const after = seats(await snapshot(again[1]));
  expect(after.players.map((p) => p.strokes)).toEqual([2, 1, 1]);
});

test('a node killed mid-shot: the rolling shot ends once, and a shot never answered is applied once or refused', async () => {
  const [, n1, n2] = cluster.nodes;
  const { code, clients, tokens } = await roomOfThree();
  const [ada] = clients;
  // Ada's shot is accepted and rolling (its end is due later) when the owner dies.
  const rolling = await ask(ada, { type: 'shot', vx: 0.6, vy: 0.05 }, 'shot');
  expect(rolling.type).toBe('shot');
  const seen = clients.map((c) => c.messages.length);
  cluster.nodes[0].child.kill('SIGKILL');
  await ada.closed;
  // Bob and Cy are taken back by their nodes; Ada's client resumes by itself.
  for (const k of [1, 2]) await reseatWelcome(clients[k], seen[k]);
  const adaAgain = await connect(n2.url);
  expect((await ask(adaAgain, { type: 'resume', token: tokens[0] }, 'welcome')).type).toBe(
    'welcome',
  );
  const again = [adaAgain, ...clients.slice(1)];
  // The adopted room ends Ada's shot at its time, once: where the logged simulation put it.
  // (Its shotResult may have gone out before a client was back: its welcome then shows it.)
  const [rolled] = (await streamOf(code)).filter((e) => e.type === 'shot');
  expect([rolled.playerId, rolled.vx, rolled.result.outcome]).toEqual(['p1', 0.6, 'rest']);
  for (const c of again) {
    const ended = await until('the shot ended', async () => {
      const ada = (await snapshot(c)).players.find((p) => p.id === 'p1');
      return ada.shot ? null : ada;
    });
    expect([ended.strokes, ended.ball]).toEqual([1, { x: rolled.result.x, y: rolled.result.y }]);
  }
  // Bob's shot is sent through his node and the owner is killed before any answer.
  await until('Bob to play', async () => (await snapshot(again[1])).turn?.playerId === 'p2');
  const owner = await redis.get(`flagstick:room:${code}`);
  const ownerNode = cluster.all.find((n) => n.logs.some((l) => l.node === owner));
  const bobsNode = ownerNode === cluster.nodes[1] ? n2 : n1;
  const bob2 = await connect(bobsNode.url);
  again[1].close();
  expect((await ask(bob2, { type: 'resume', token: tokens[1] }, 'welcome')).type).toBe('welcome');
  bob2.send({ type: 'shot', vx: 0.3, vy: 0.05, ref: 'unanswered' });
  const bobSeen = bob2.messages.length;
  ownerNode.child.kill('SIGKILL');
  // His node takes his seat back where the room goes: a welcome on the same socket.
  const back = await reseatWelcome(bob2, bobSeen);
  expect(bob2.ws.readyState).toBe(bob2.ws.OPEN);
  const answer = bob2.messages.find((m) => m.ref === 'unanswered');
  // Answered (the shot, or a clear refusal), or not at all: never anything else.
  if (answer) expect(['shot', 'error']).toContain(answer.type);
  if (answer?.type === 'error') expect(answer.code).toBe('SERVICE_UNAVAILABLE');
  const bob3 = bob2;
  const bobBack = back.room.players.find((p) => p.id === 'p2');
  const logged = (await streamOf(code)).filter((e) => e.type === 'shot' && e.playerId === 'p2');
  // Applied once (in the log, counted once), or not applied, and then sent again.
  expect(logged.length).toBe(bobBack.strokes);
  expect(logged.length).toBeLessThanOrEqual(1);
  if (logged.length === 0) {
    expect((await ask(bob3, { type: 'shot', vx: 0.3, vy: 0.05 }, 'shot')).type).toBe('shot');
    const shots = (await streamOf(code)).filter((e) => e.type === 'shot' && e.playerId === 'p2');
    expect(shots).toHaveLength(1);
  }
  const shots = (await streamOf(code)).filter((e) => e.type === 'shot');
  expect(shots.map((e) => e.playerId)).toEqual(['p1', 'p2']);
});

test('a leave sent while the owner is dead gives the seat up once the room is adopted, never back', async () => {
  const { code, clients } = await roomOfThree();
  const [ada, bob, cy] = clients;
  const seen = cy.messages.length;
  cluster.nodes[0].child.kill('SIGKILL'); // it owns the room
  await ada.closed;
  // Bob gives his seat up before his node knows the owner is gone: the relayed leave is
  // heard by nobody. It is carried out once his seat is taken back, and he hears `left`.
  bob.send({ type: 'leave', ref: 'bye' });
  const left = await bob.next('left', () => true, 15_000);
  expect(left.type).toBe('left');
  expect((await bob.closed).code).toBe(1000);
  expect(bob.messages.filter((m) => m.type === 'error')).toEqual([]);
  // Cy, taken back on his own socket, sees Bob leave (or is welcomed back after it), and
  // the room has two players.
  const back = await reseatWelcome(cy, seen);
  if (back.room.players.some((p) => p.id === 'p2')) {
    const gone = await cy.next('playerLeft', (m) => m.playerId === 'p2', 15_000);
    expect(gone.reason).toBe('left');
  }
  const room = await snapshot(cy);
  expect(room.players.map((p) => p.id)).toEqual(['p1', 'p3']);
  const events = await streamOf(code);
  expect(events.filter((e) => e.type === 'leave').map((e) => e.memberId)).toEqual(['p2']);
});

test('a leave sent while the seat is being taken back waits for it, then gives the seat up', async () => {
  const [, , n2] = cluster.nodes;
  const { code, clients } = await roomOfThree();
  const [ada, , cy] = clients;
  // The room is taken by a node that is alive (its lease) and never answers (nothing
  // listens on its channel): its owner hands it over, and Cy's node, taking his seat back,
  // looks for it again and again.
  await redis
    .multi()
    .set('flagstick:node:ghost', '1', 'PX', 30_000)
    .sadd('flagstick:nodes', 'ghost')
    .sadd('flagstick:owned:ghost', code)
    .set(`flagstick:room:${code}`, 'ghost')
    .exec();
  expect((await ada.closed).code).toBe(1001);
  await until('Cy re-seated', async () =>
    (await readMetric(n2.url, 'flagstick_cluster_reseats_total')) >= 1 ? true : null,
  );
  cy.send({ type: 'leave', ref: 'bye' });
  await new Promise((resolve) => setTimeout(resolve, 300));
  expect(cy.messages.filter((m) => m.type === 'error' || m.type === 'left')).toEqual([]);
  // The ghost dies: its room is adopted, Cy's seat is taken back, and his leave carried out.
  await redis.del('flagstick:node:ghost');
  expect((await cy.next('left', () => true, 15_000)).type).toBe('left');
  expect((await cy.closed).code).toBe(1000);
  expect(cy.messages.filter((m) => m.type === 'error')).toEqual([]);
  const events = await streamOf(code);
  expect(events.filter((e) => e.type === 'leave').map((e) => e.memberId)).toEqual(['p3']);
});

test('a rolling restart (SIGTERM each node in turn during play) loses no game and restarts none', async () => {
  const { code, clients, tokens } = await roomOfThree();
  let players = clients;
  /** The node each player's socket is on. */
  let where = [...cluster.nodes];
  for (let k = 0; k < 3; k += 1) {
    // Node k drains and exits 0; a new node takes its place (as a deploy would).
    const seen = players.map((c) => c.messages.length);
    const stopping = cluster.nodes[k];
    expect(await stopping.stop('SIGTERM')).toBe(0);
    await new Promise((resolve) => setTimeout(resolve, 300));
    await cluster.startNode();
    const live = cluster.all.filter((n) => n.child.exitCode === null);
    const next = [];
    const nextWhere = [];
    for (const [i, c] of players.entries()) {
      if (where[i] !== stopping) {
        // A socket on a live node stays open; if the room it was relayed to moved, its node
        // took its seat back there (a fresh welcome).
        expect(c.ws.readyState).toBe(c.ws.OPEN);
        if (k === 0) expect((await reseatWelcome(c, seen[i])).you.id).toBe(`p${i + 1}`);
        next.push(c);
        nextWhere.push(where[i]);
        continue;
      }
      // The clients of the stopped node were told to go (1001): they resume at a live node.
      expect((await c.closed).code).toBe(1001);
      const node = live[(i + k) % live.length];
      const again = await connect(node.url);
      const w = await ask(again, { type: 'resume', token: tokens[i] }, 'welcome');
      expect([w.type, w.code]).toEqual(['welcome', undefined]);
      next.push(again);
      nextWhere.push(node);
    }
    players = next;
    where = nextWhere;
    await shootToRest(players[k], players);
  }
  const events = await streamOf(code);
  expect(events.filter((e) => e.type === 'create')).toHaveLength(1);
  expect(events.filter((e) => e.type === 'start')).toHaveLength(1);
  expect(events.filter((e) => e.type === 'shot').map((e) => e.playerId)).toEqual([
    'p1',
    'p2',
    'p3',
  ]);
  const room = await snapshot(players[0]);
  expect(room.players.map((p) => p.strokes)).toEqual([1, 1, 1]);
  expect(room.hole.index).toBe(0);
});

test('bad data in Redis: a log that does not parse and an entry for a dead node close that room only, naming the key', async () => {
  const [n0, n1] = cluster.nodes;
  // Two rooms on node1; one's log gets an entry that is not an event.
  const ada = await connect(n0.url);
  const good = (await ask(ada, { type: 'create', name: 'Ada' }, 'welcome')).room.code;
  const eve = await connect(n0.url);
  const badMade = await ask(eve, { type: 'create', name: 'Eve' }, 'welcome');
  const bad = badMade.room.code;
  const fay = await connect(n1.url); // relayed to node1
  const faysJoin = await ask(fay, { type: 'join', code: bad, name: 'Fay' }, 'welcome');
  expect(faysJoin.type).toBe('welcome');
  const [badKey] = await redis.keys(`flagstick:log:${bad}-*`);
  await redis.xadd(badKey, '*', 'e', '{not json');
  // A room entry whose owner never lived, and whose log is missing.
  await redis.hset('flagstick:rooms', 'GHQST2', '1700000000000');
  await redis.set('flagstick:room:GHQST2', 'node-that-never-was');

  n0.child.kill('SIGKILL');
  await Promise.all([ada.closed, eve.closed]);
  const adaAgain = await connect(n1.url);
  const adopter = await until('the good room adopted', async () => {
    const who = await redis.get(`flagstick:room:${good}`);
    return who && who !== 'node1' ? who : null;
  });
  expect(['node2', 'node3']).toContain(adopter);
  const logs = () => cluster.all.flatMap((n) => n.logs);
  const lost = await until('the bad room reported', () =>
    logs().find((l) => l.event === 'room_unrecoverable' && l.room === bad),
  );
  expect(lost.key).toBe(badKey);
  expect(lost.msg).toMatch(/not a JSON event/);
  expect(await redis.hexists('flagstick:rooms', bad)).toBe(0);
  const eveAgain = await connect(n1.url);
  const refused = await ask(eveAgain, { type: 'resume', token: badMade.you.token }, 'welcome');
  expect(refused.code).toBe('TOKEN_INVALID');
  // Fay's node could not take her seat back (the room is gone): it closes her socket, and her
  // client's own resume hears why. The refusal of the node's re-seat never reached her.
  expect((await fay.closed).code).toBe(1001);
  expect(fay.messages.filter((m) => m.type === 'error')).toEqual([]);
  const fayAgain = await connect(n1.url);
  const fayRefused = await ask(fayAgain, { type: 'resume', token: faysJoin.you.token }, 'welcome');
  expect(fayRefused.code).toBe('TOKEN_INVALID');

  const ghost = await ask(adaAgain, { type: 'join', code: 'GHQST2', name: 'Gus' }, 'welcome');
  expect(ghost.code).toBe('ROOM_NOT_FOUND');
  const ghostLog = logs().find((l) => l.event === 'room_unrecoverable' && l.room === 'GHQST2');
  expect(ghostLog.key).toMatch(/^flagstick:log:GHQST2-1700000000000$/);
  // Every node is alive and serves the good room.
  expect(cluster.nodes.slice(1).map((n) => n.child.exitCode)).toEqual([null, null]);
  const joined = await ask(adaAgain, { type: 'join', code: good, name: 'Bob' }, 'welcome');
  expect(joined.type).toBe('welcome');
});

test('a node killed and started again at once under the same NODE_ID (a container restart) rebuilds its own rooms', async () => {
  const [n0, n1] = cluster.nodes;
  const ada = await connect(n0.url);
  const made = await ask(ada, { type: 'create', name: 'Ada' }, 'welcome');
  const code = made.room.code;
  const bob = await connect(n1.url); // relayed to node1
  const bobs = await ask(bob, { type: 'join', code, name: 'Bob' }, 'welcome');
  expect((await ask(ada, { type: 'start' }, 'holeStart')).type).toBe('holeStart');
  await shootToRest(ada, [ada, bob]);
  n0.child.kill('SIGKILL');
  await ada.closed;
  const again = await cluster.startNode({ NODE_ID: 'node1' }); // its lease has not run out
  await until('rebuilt by itself', () =>
    again.logs.find((l) => l.event === 'room_adopted' && l.room === code),
  );
  expect(await redis.get(`flagstick:room:${code}`)).toBe('node1');
  const back = await connect(n1.url); // any node: relayed to node1
  const w = await ask(back, { type: 'resume', token: made.you.token }, 'welcome');
  expect([w.type, w.room.players[0].strokes]).toEqual(['welcome', 1]);
  // Bob's socket was relayed to node1's previous life: his next message is refused there
  // (1001), and his node takes his seat back at node1 now, on the same socket.
  const bobSeen = bob.messages.length;
  bob.send({ type: 'sync' });
  const bobBack = await reseatWelcome(bob, bobSeen);
  expect([bobBack.you.id, bob.ws.readyState]).toEqual([bobs.you.id, bob.ws.OPEN]);
  await shootToRest(back, [back, bob]);
  expect((await streamOf(code)).filter((e) => e.type === 'shot')).toHaveLength(2);
});
