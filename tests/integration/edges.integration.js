/**
 * The socket's edge limits against the real server process: malformed, oversized and
 * flooding messages, two joins at the same instant, and a slow reader.
 */
import { connect, ask } from './helpers/ws-client.js';
import { startGameServer } from './helpers/game.js';
import { holeSvg, zigzag } from './helpers/svg.js';
import { readMetric } from './helpers/http.js';

let server;
beforeAll(async () => {
  // WS_SYNC_INTERVAL_MS=0: the slow-reader test needs a stream of snapshots nobody reads.
  server = await startGameServer({ WS_SLOW_READER_BYTES: '262144', WS_SYNC_INTERVAL_MS: '0' });
});
afterAll(() => server.stop());

/** @param {string} sample  a counter, 0 until it is first exported */
const metric = async (sample) => (await readMetric(server.url, sample)) ?? 0;

test('malformed messages are answered with stable codes on a connection that stays open', async () => {
  const c = await connect(server.url);
  const cases = [
    ['{"v":1,"type":"join"', 'BAD_JSON'],
    ['"just a string"', 'BAD_JSON'],
    ['{"v":"1","type":"ping"}', 'UNSUPPORTED_VERSION'],
    ['{"v":1,"type":"fly"}', 'UNKNOWN_TYPE'],
    ['{"v":1,"type":"join","code":"K7M2QX"}', 'BAD_MESSAGE'],
    ['{"v":1,"type":"configure","maxStrokes":"many"}', 'BAD_MESSAGE'],
    ['{"v":1,"type":"start"}', 'NOT_IN_ROOM'],
  ];
  for (const [raw, code] of cases) {
    c.sendRaw(raw);
    expect([raw, (await c.next('error')).code]).toEqual([raw, code]);
  }
  expect((await ask(c, { type: 'create', name: 'Still here' }, 'welcome')).type).toBe('welcome');
  // In a room, an option out of its range is the game's rule: BAD_OPTIONS, naming it.
  c.send({ type: 'configure', maxStrokes: 99, ref: 'opt' });
  expect(await c.next('error')).toMatchObject({
    code: 'BAD_OPTIONS',
    field: 'maxStrokes',
    message: 'maxStrokes: an integer from 1 to 20',
    ref: 'opt',
  });
  await c.close();
});

test('an oversized frame closes the connection with 1009; the seat can be resumed', async () => {
  const c = await connect(server.url);
  const { you } = await ask(c, { type: 'create', name: 'Big' }, 'welcome');
  c.sendRaw('x'.repeat(16 * 1024 + 1));
  expect((await c.closed).code).toBe(1009);
  const back = await connect(server.url);
  expect((await ask(back, { type: 'resume', token: you.token }, 'welcome')).you.id).toBe(you.id);
  await back.close();
});

test('sync is rate-limited per connection with RATE_LIMITED; the connection stays open', async () => {
  const limited = await startGameServer({ WS_SYNC_BURST: '2', WS_SYNC_INTERVAL_MS: '300' });
  try {
    const c = await connect(limited.url);
    await ask(c, { type: 'create', name: 'Syncer' }, 'welcome');
    expect((await ask(c, { type: 'sync' }, 'snapshot')).type).toBe('snapshot');
    expect((await ask(c, { type: 'sync' }, 'snapshot')).type).toBe('snapshot');
    const refused = await ask(c, { type: 'sync' }, 'snapshot');
    expect(refused).toMatchObject({ type: 'error', code: 'RATE_LIMITED' });
    expect(refused.retryAfterMs).toBeGreaterThan(0);
    expect(refused.retryAfterMs).toBeLessThanOrEqual(300);
    // Another connection has its own allowance.
    const other = await connect(limited.url);
    await ask(other, { type: 'join', code: c.all('welcome')[0].room.code, name: 'B' }, 'welcome');
    expect((await ask(other, { type: 'sync' }, 'snapshot')).type).toBe('snapshot');
    await new Promise((resolve) => setTimeout(resolve, refused.retryAfterMs + 20));
    expect((await ask(c, { type: 'sync' }, 'snapshot')).type).toBe('snapshot');
    expect(c.ws.readyState).toBe(1);
    await Promise.all([c.close(), other.close()]);
  } finally {
    await limited.stop();
  }
});

test('a flood closes the connection with 4008', async () => {
  const before = await metric('flagstick_ws_closed_total{reason="flooding"}');
  const c = await connect(server.url);
  for (let i = 0; i < 50; i += 1) c.send({ type: 'ping', t: i });
  expect((await c.closed).code).toBe(4008);
  expect(c.all('pong').length).toBeLessThanOrEqual(20);
  expect(await metric('flagstick_ws_closed_total{reason="flooding"}')).toBe(before + 1);
});

test('a stall of the server never closes clients that keep to the limit; a flood still closes', async () => {
  // The probe: 40 clients sending 15 messages a second, and the server process
  // stopped (SIGSTOP) for 400 ms and then for 1.5 s, as a long garbage collection would.
  const stalled = await startGameServer();
  try {
    const clients = await Promise.all(Array.from({ length: 40 }, () => connect(stalled.url)));
    let ticks = 0;
    const timer = setInterval(() => {
      ticks += 1;
      for (const c of clients) c.send({ type: 'ping', t: ticks });
    }, 1000 / 15);
    const pause = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
    await pause(800);
    for (const stallMs of [400, 1500]) {
      stalled.child.kill('SIGSTOP');
      await pause(stallMs);
      stalled.child.kill('SIGCONT');
      await pause(1200);
    }
    clearInterval(timer);
    const flooder = await connect(stalled.url);
    for (let i = 0; i < 30; i += 1) flooder.send({ type: 'ping', t: i });
    expect((await flooder.closed).code).toBe(4008);
    await pause(300);
    const closed = await Promise.all(
      clients.filter((c) => c.ws.readyState !== c.ws.OPEN).map(async (c) => (await c.closed).code),
    );
    expect(closed).toEqual([]);
    // Every ping was answered: nothing was dropped either.
    for (const c of clients) await c.next('pong', (m) => m.t === ticks, 5000);
    expect(clients.map((c) => c.all('pong').length)).toEqual(clients.map(() => ticks));
    await Promise.all(clients.map((c) => c.close()));
  } finally {
    await stalled.stop();
  }
}, 30_000);

test('two players joining at the same instant get different seats; the last seat goes to one', async () => {
  const host = await connect(server.url);
  const { room } = await ask(host, { type: 'create', name: 'Host' }, 'welcome');
  await ask(host, { type: 'configure', maxPlayers: 3 }, 'options');
  const clients = await Promise.all([0, 1, 2].map(() => connect(server.url)));
  // One write each, back to back: the server sees them in the same tick.
  for (const c of clients) c.send({ type: 'join', code: room.code, name: 'Twin' });
  const answers = await Promise.all(clients.map((c) => c.next(['welcome', 'error'])));
  const welcomes = answers.filter((a) => a.type === 'welcome');
  expect(welcomes).toHaveLength(2);
  expect(answers.filter((a) => a.type === 'error').map((a) => a.code)).toEqual(['ROOM_FULL']);
  const seats = welcomes.map((w) => w.room.players.find((p) => p.id === w.you.id).seat);
  expect(seats.sort()).toEqual([1, 2]);
  expect(welcomes.map((w) => w.you.name).sort()).toEqual(['Twin', 'Twin (2)']);
  const snapshot = await ask(host, { type: 'sync' }, 'snapshot');
  expect(snapshot.room.players.map((p) => p.seat)).toEqual([0, 1, 2]);
  await Promise.all([host, ...clients].map((c) => c.close()));
});

test('a slow reader is cut off at its buffer limit while the room plays on for the others', async () => {
  // A hole with 3000 wall segments: every snapshot carries ~150 KB of world.
  const res = await fetch(`${server.url}/api/levels`, {
    method: 'POST',
    headers: { 'content-type': 'image/svg+xml' },
    body: holeSvg({ title: 'Zigzag', extraWalls: zigzag(3000) }),
  });
  expect(res.status).toBe(201);
  const { id } = await res.json();
  const slow = await connect(server.url);
  const { room } = await ask(slow, { type: 'create', name: 'Slow' }, 'welcome');
  await ask(slow, { type: 'configure', course: { holes: [id] } }, 'options');
  const quick = await connect(server.url);
  await ask(quick, { type: 'join', code: room.code, name: 'Quick' }, 'welcome');
  await ask(slow, { type: 'start' }, 'holeStart');
  slow.ws.pause(); // stops reading; the kernel buffers fill, then the server's queue grows
  const before = await metric('flagstick_ws_closed_total{reason="slow_reader"}');
  // 15 snapshots a second (under the flood limit): about 1 MB/s that nobody reads.
  for (let round = 0; round < 20; round += 1) {
    for (let i = 0; i < 15; i += 1) slow.send({ type: 'sync' });
    await new Promise((r) => setTimeout(r, 1000));
    if ((await metric('flagstick_ws_closed_total{reason="slow_reader"}')) > before) break;
  }
  expect(await metric('flagstick_ws_closed_total{reason="slow_reader"}')).toBe(before + 1);
  expect((await quick.next('playerConnection')).connected).toBe(false);
  expect((await ask(quick, { type: 'shot', vx: 0.2, vy: 0 }, 'shot')).type).toBe('shot');
  slow.ws.resume();
  await slow.closed;
  await quick.close();
}, 30000);
