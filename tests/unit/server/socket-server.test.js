import { startInProcess } from './in-process-server.js';
import { connect, ask } from '../../integration/helpers/ws-client.js';
import { readMetric as metric } from '../../integration/helpers/http.js';

describe('the WebSocket endpoint', () => {
  let server;
  beforeAll(async () => {
    server = await startInProcess({ WS_MAX_PER_IP: '0', ROOMS_PER_IP_PER_MIN: '0' });
  });
  afterAll(() => server.stop());

  test('create gives a code and share link; join by code in any case seats the next player', async () => {
    const host = await connect(server.url);
    const welcome = await ask(host, { type: 'create', name: 'Ada' }, 'welcome');
    expect(welcome.type).toBe('welcome');
    expect(welcome.v).toBe(1);
    expect(welcome.room.code).toMatch(/^[23456789ABCDEFGHJKMNPQRSTVWXYZ]{6}$/);
    expect(welcome.room.shareUrl).toBe(`${server.url}/join/${welcome.room.code}`);
    expect(welcome.room.course).toMatchObject({ id: 'mini', name: 'Mini' });
    expect(welcome.room.course.holes.map((h) => [h.name, h.par])).toEqual([
      ['One', 2],
      ['Two', 3],
    ]);
    const guest = await connect(server.url);
    const joined = await ask(
      guest,
      { type: 'join', code: welcome.room.code.toLowerCase(), name: 'Grace' },
      'welcome',
    );
    expect(joined.you).toMatchObject({ id: 'p2', role: 'player', name: 'Grace' });
    expect((await host.next('playerJoined')).player.name).toBe('Grace');
    const page = await fetch(`${server.url}${welcome.room.sharePath}`);
    expect(page.status).toBe(200);
    expect(await page.text()).toContain('<title>Flagstick</title>');
    await host.close();
    await guest.close();
  });

  test('malformed messages get stable error codes and the connection stays open', async () => {
    const c = await connect(server.url);
    const cases = [
      ['{not json', 'BAD_JSON'],
      ['[1,2]', 'BAD_JSON'],
      ['{"v":1,"type":"shot","vx":NaN,"vy":0}', 'BAD_JSON'],
      ['{"v":2,"type":"ping"}', 'UNSUPPORTED_VERSION'],
      ['{"type":"ping"}', 'UNSUPPORTED_VERSION'],
      ['{"v":1,"type":"teleport"}', 'UNKNOWN_TYPE'],
      ['{"v":1,"type":"create","name":"A","admin":true}', 'BAD_MESSAGE'],
      ['{"v":1,"type":"create","name":"   "}', 'BAD_MESSAGE'],
      ['{"v":1,"type":"create","name":"a\\u0007b"}', 'BAD_MESSAGE'],
      ['{"v":1,"type":"join","code":"ABC","name":"A"}', 'BAD_MESSAGE'],
      ['{"v":1,"type":"shot","vx":null,"vy":0}', 'BAD_MESSAGE'],
      ['{"v":1,"type":"shot","vx":0.1,"vy":0}', 'NOT_IN_ROOM'],
      ['{"v":1,"type":"join","code":"ZZZZZZ","name":"A"}', 'ROOM_NOT_FOUND'],
      ['{"v":1,"type":"resume","token":"nope"}', 'TOKEN_INVALID'],
    ];
    for (const [raw, code] of cases) {
      c.sendRaw(raw);
      const error = await c.next('error');
      expect([raw, error.code]).toEqual([raw, code]);
    }
    c.send({ type: 'shot', vx: null, vy: 0, ref: 7 });
    expect(await c.next('error')).toMatchObject({ code: 'BAD_MESSAGE', field: 'vx', ref: 7 });
    c.sendRaw(Buffer.from([1, 2, 3]));
    expect((await c.next('error')).code).toBe('BAD_MESSAGE');
    const pong = await ask(c, { type: 'ping', t: 42 }, 'pong');
    expect(pong).toMatchObject({ type: 'pong', t: 42 });
    expect(typeof pong.serverTime).toBe('number');
    await c.close();
  });

  test('a frame above 16 KiB closes the connection with 1009', async () => {
    const c = await connect(server.url);
    c.sendRaw(JSON.stringify({ v: 1, type: 'ping', pad: 'x'.repeat(17 * 1024) }));
    expect((await c.closed).code).toBe(1009);
  });

  test('a frame just under the limit is still read', async () => {
    const c = await connect(server.url);
    c.sendRaw(JSON.stringify({ v: 1, type: 'ping', pad: 'x'.repeat(16 * 1024 - 100) }));
    expect((await c.next('error')).code).toBe('BAD_MESSAGE');
    await c.close();
  });

  test('more than 20 messages in a second closes the connection with 4008', async () => {
    const before = (await metric(server.url, 'flagstick_ws_closed_total{reason="flooding"}')) ?? 0;
    const c = await connect(server.url);
    for (let i = 0; i < 20; i += 1) c.send({ type: 'ping', t: i });
    await c.next('pong', (m) => m.t === 19);
    c.send({ type: 'ping', t: 20 });
    c.send({ type: 'ping', t: 21 });
    expect(await c.closed).toMatchObject({ code: 4008 });
    expect(c.all('pong')).toHaveLength(20);
    expect(await metric(server.url, 'flagstick_ws_closed_total{reason="flooding"}')).toBe(
      before + 1,
    );
  });

  test('two players joining the last seat at the same instant: one gets it', async () => {
    const host = await connect(server.url);
    const { room } = await ask(host, { type: 'create', name: 'Host' }, 'welcome');
    await ask(host, { type: 'configure', maxPlayers: 2 }, 'options');
    const [a, b] = await Promise.all([connect(server.url), connect(server.url)]);
    a.send({ type: 'join', code: room.code, name: 'A' });
    b.send({ type: 'join', code: room.code, name: 'B' });
    const answers = await Promise.all(
      [a, b].map((c) => c.next(['welcome', 'error']).then((m) => m.type + (m.code ?? ''))),
    );
    expect(answers.sort()).toEqual(['errorROOM_FULL', 'welcome']);
    await Promise.all([host.close(), a.close(), b.close()]);
  });

  test('many players joining at once get distinct seats and colours', async () => {
    const host = await connect(server.url);
    const { room } = await ask(host, { type: 'create', name: 'Host' }, 'welcome');
    const clients = await Promise.all(Array.from({ length: 7 }, () => connect(server.url)));
    clients.forEach((c) => c.send({ type: 'join', code: room.code, name: 'Same' }));
    const welcomes = await Promise.all(clients.map((c) => c.next('welcome')));
    const last = welcomes.reduce((a, b) => (a.room.players.length > b.room.players.length ? a : b));
    expect(new Set(last.room.players.map((p) => p.seat)).size).toBe(8);
    expect(new Set(last.room.players.map((p) => p.color)).size).toBe(8);
    expect(new Set(last.room.players.map((p) => p.name)).size).toBe(8);
    await Promise.all([host, ...clients].map((c) => c.close()));
  });

  test('a slow reader is closed once its send buffer overflows; others are not slowed', async () => {
    const slow = await startInProcess(
      { WS_SLOW_READER_BYTES: '65536', WS_MAX_MESSAGES_PER_S: '100000', WS_SYNC_INTERVAL_MS: '0' },
      { segmentCount: 3000 },
    );
    try {
      const reader = await connect(slow.url);
      const { room } = await ask(reader, { type: 'create', name: 'Slow' }, 'welcome');
      const friend = await connect(slow.url);
      await ask(friend, { type: 'join', code: room.code, name: 'Quick' }, 'welcome');
      await ask(reader, { type: 'start' }, 'holeStart'); // snapshots now carry the hole's world
      reader.ws.pause(); // reads nothing from here on
      for (let i = 0; i < 400; i += 1) reader.send({ type: 'sync' }); // ~100 KB answer each
      const deadline = Date.now() + 10000;
      let closed;
      while (Date.now() < deadline) {
        closed = await metric(slow.url, 'flagstick_ws_closed_total{reason="slow_reader"}');
        if (closed === 1) break;
        await new Promise((r) => setTimeout(r, 50));
      }
      expect(closed).toBe(1);
      const t0 = Date.now();
      await ask(friend, { type: 'ping' }, 'pong');
      expect(Date.now() - t0).toBeLessThan(2000);
      expect((await friend.next('playerConnection')).connected).toBe(false);
      reader.ws.resume();
      await reader.closed;
      await friend.close();
    } finally {
      await slow.stop();
    }
  }, 20000);
});

describe('limits of one address', () => {
  test('unknown codes are throttled after 10 tries a minute, even for a code that exists', async () => {
    const server = await startInProcess({ JOIN_FAILURES_PER_IP_PER_MIN: '10' });
    try {
      const host = await connect(server.url);
      const { room } = await ask(host, { type: 'create', name: 'Host' }, 'welcome');
      const guesser = await connect(server.url);
      for (let i = 0; i < 10; i += 1) {
        const code = `${'ZZZZZ'}${'23456789AB'[i]}`;
        expect((await ask(guesser, { type: 'join', code, name: 'G' }, 'welcome')).code).toBe(
          'ROOM_NOT_FOUND',
        );
      }
      await new Promise((r) => setTimeout(r, 1000)); // stay under the flood limit
      const limited = await ask(guesser, { type: 'join', code: room.code, name: 'G' }, 'welcome');
      expect(limited.code).toBe('RATE_LIMITED');
      expect(limited.retryAfterMs).toBeGreaterThan(0);
      expect(limited.retryAfterMs).toBeLessThanOrEqual(6000);
      await Promise.all([host.close(), guesser.close()]);
    } finally {
      await server.stop();
    }
  });

  test('room creation is rate-limited per address', async () => {
    const server = await startInProcess({ ROOMS_PER_IP_PER_MIN: '2' });
    try {
      const answers = [];
      for (let i = 0; i < 3; i += 1) {
        const c = await connect(server.url);
        answers.push((await ask(c, { type: 'create', name: 'H' }, 'welcome')).type);
        await c.close();
      }
      expect(answers).toEqual(['welcome', 'welcome', 'error']);
    } finally {
      await server.stop();
    }
  });

  test('connections per address are capped, closing the extra one with 4003', async () => {
    const server = await startInProcess({ WS_MAX_PER_IP: '2' });
    try {
      const a = await connect(server.url);
      const b = await connect(server.url);
      const c = await connect(server.url);
      expect((await c.closed).code).toBe(4003);
      await Promise.all([a.close(), b.close()]);
    } finally {
      await server.stop();
    }
  });

  test('an Origin outside ALLOWED_ORIGINS is refused with 4003', async () => {
    const server = await startInProcess({ ALLOWED_ORIGINS: 'https://golf.example.org' });
    try {
      const bad = await connect(server.url, { origin: 'https://evil.example' });
      expect((await bad.closed).code).toBe(4003);
      const good = await connect(server.url, { origin: 'https://golf.example.org' });
      expect((await ask(good, { type: 'ping' }, 'pong')).type).toBe('pong');
      await good.close();
    } finally {
      await server.stop();
    }
  });
});

describe('the heartbeat', () => {
  test('drops a peer that stops answering pings, keeping its seat for resume', async () => {
    const server = await startInProcess({ WS_HEARTBEAT_MS: '400' });
    try {
      const mute = await connect(server.url, { autoPong: false });
      const { you, room } = await ask(mute, { type: 'create', name: 'Mute' }, 'welcome');
      const alive = await connect(server.url);
      await ask(alive, { type: 'join', code: room.code, name: 'Alive' }, 'welcome');
      expect((await mute.closed).code).toBe(1006);
      await new Promise((r) => setTimeout(r, 1300)); // several heartbeats: alive answers them
      expect(alive.ws.readyState).toBe(1);
      const back = await connect(server.url);
      const resumed = await ask(back, { type: 'resume', token: you.token }, 'welcome');
      expect(resumed.you.id).toBe(you.id);
      await Promise.all([alive.close(), back.close()]);
    } finally {
      await server.stop();
    }
  });
});

describe('sync', () => {
  test('is answered WS_SYNC_BURST times at once, then RATE_LIMITED with retryAfterMs; the connection stays open', async () => {
    const server = await startInProcess({ WS_SYNC_BURST: '3', WS_SYNC_INTERVAL_MS: '60000' });
    try {
      const c = await connect(server.url);
      expect((await ask(c, { type: 'sync' }, 'snapshot')).code).toBe('NOT_IN_ROOM'); // not counted
      await ask(c, { type: 'create', name: 'Ada' }, 'welcome');
      for (let i = 0; i < 3; i += 1) {
        expect((await ask(c, { type: 'sync' }, 'snapshot')).type).toBe('snapshot');
      }
      const refused = await ask(c, { type: 'sync' }, 'snapshot');
      expect(refused).toMatchObject({ type: 'error', code: 'RATE_LIMITED' });
      expect(refused.message).toMatch(/sync: at most 3 at once, then one every 60000 ms/);
      expect(refused.retryAfterMs).toBeGreaterThan(50000);
      expect((await ask(c, { type: 'ping' }, 'pong')).type).toBe('pong');
      await c.close();
    } finally {
      await server.stop();
    }
  });
});
