/**
 * Heavy uploads against the real server process, with the real loader and physics on its
 * level workers: they never hold up the event loop, the time limit refuses them, a restart
 * keeps them (loading them again on a worker), and hostile files are refused with a stable
 * code while the server keeps serving.
 */
import { mkdtempSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startGameServer, SHORT } from './helpers/game.js';
import { holeSvg, zigzag } from './helpers/svg.js';
import { connect, ask } from './helpers/ws-client.js';
import { uploadLevel as upload, readMetric as metric } from './helpers/http.js';

/** A valid hole of about 220 KB whose wall has 19,000 segments: a long check. */
const heavy = (title) => holeSvg({ title, extraWalls: zigzag(19000) });

test('heavy uploads are checked off the event loop: /healthz and a game keep answering', async () => {
  const server = await startGameServer({ LEVEL_WORKERS: '1', UPLOADS_PER_IP_PER_HOUR: '0' });
  try {
    const host = await connect(server.url);
    const { room } = await ask(host, { type: 'create', name: 'Ada' }, 'welcome');
    const guest = await connect(server.url);
    const { you } = await ask(guest, { type: 'join', code: room.code, name: 'Grace' }, 'welcome');
    host.send({ type: 'start' });
    await Promise.all([host.next('holeStart'), guest.next('holeStart')]);

    // Two distinct heavy files, checked one after the other on the one worker: seconds of
    // work during which the server must keep answering.
    let done = 0;
    const uploads = ['H1', 'H2'].map((t) =>
      upload(server.url, heavy(t)).then((res) => {
        done += 1;
        return res;
      }),
    );
    for (let i = 0; (await metric(server.url, 'flagstick_level_jobs_running')) !== 1; i += 1) {
      if (i > 500) throw new Error('no level check started');
      await new Promise((resolve) => setTimeout(resolve, 5));
    }
    expect((await fetch(`${server.url}/healthz`)).status).toBe(200);
    expect((await ask(host, { type: 'ping', t: 7 }, 'pong')).t).toBe(7);
    guest.send({ type: 'shot', ...SHORT });
    expect((await host.next('shot')).shot.playerId).toBe(you.id);
    // Everything above was answered while the checks were still running.
    expect(await metric(server.url, 'flagstick_level_jobs_running')).toBe(1);
    expect(done).toBeLessThan(2);

    const answers = await Promise.all(uploads);
    expect(answers.map((r) => r.status)).toEqual([201, 201]);
    await Promise.all([host.close(), guest.close()]);
  } finally {
    await server.stop();
  }
}, 60000);

test('a level that takes longer than LEVEL_JOB_TIMEOUT_MS is refused with 422 LEVEL_TOO_COMPLEX', async () => {
  const server = await startGameServer({ LEVEL_JOB_TIMEOUT_MS: '50' });
  try {
    const res = await upload(server.url, heavy('Too heavy'));
    expect(res.status).toBe(422);
    const body = await res.json();
    expect(body.error).toEqual({
      code: 'LEVEL_TOO_COMPLEX',
      message: expect.stringMatching(/took longer than this server allows \(0\.05 s\)/),
      element: null,
    });
    expect((await fetch(`${server.url}/healthz`)).status).toBe(200);
    const list = await (await fetch(`${server.url}/api/levels`)).json();
    expect(list.levels.filter((l) => !l.builtin)).toEqual([]);
  } finally {
    await server.stop();
  }
}, 30000);

test('a restart keeps a heavy upload: loaded again on a worker, refused while over the limit, never lost', async () => {
  const dataDir = mkdtempSync(join(tmpdir(), 'flagstick-heavy-restart-'));
  try {
    const first = await startGameServer({ UPLOADS_PER_IP_PER_HOUR: '0' }, { dataDir });
    let id;
    try {
      const res = await upload(first.url, heavy('Kept heavy'));
      expect(res.status).toBe(201);
      ({ id } = await res.json());
    } finally {
      // Stopped on a failure too: a server left running keeps jest from exiting.
      expect(await first.stop()).toBe(0);
    }

    // Restarted with a time limit the level no longer fits in: listed, refused, kept.
    const strict = await startGameServer({ LEVEL_JOB_TIMEOUT_MS: '20' }, { dataDir });
    try {
      const list = await (await fetch(`${strict.url}/api/levels`)).json();
      expect(list.levels.filter((l) => !l.builtin).map((l) => l.id)).toEqual([id]);
      const refused = await fetch(`${strict.url}/api/levels/${id}`);
      expect(refused.status).toBe(422);
      expect((await refused.json()).error.code).toBe('LEVEL_TOO_COMPLEX');
      const host = await connect(strict.url);
      await ask(host, { type: 'create', name: 'Ada' }, 'welcome');
      const error = await ask(host, { type: 'configure', course: { holes: [id] } }, 'error');
      expect(error).toMatchObject({ code: 'LEVEL_TOO_COMPLEX', field: 'course.holes[0]' });
      expect((await fetch(`${strict.url}/healthz`)).status).toBe(200);
      await host.close();
    } finally {
      await strict.stop();
    }
    expect(readdirSync(join(dataDir, 'levels')).sort()).toEqual([`${id}.json`, `${id}.svg`]);

    // With the default limit it loads again, geometry and all, and can be played.
    const third = await startGameServer({}, { dataDir });
    try {
      const level = await (await fetch(`${third.url}/api/levels/${id}`)).json();
      expect(level.name).toBe('Kept heavy');
      expect(level.physics.world.segments.length).toBeGreaterThan(19000);
      const host = await connect(third.url);
      await ask(host, { type: 'create', name: 'Ada' }, 'welcome');
      await ask(host, { type: 'configure', course: { holes: [id] } }, 'options');
      host.send({ type: 'start' });
      const { hole } = await host.next('holeStart');
      expect(hole.levelId).toBe(id);
      await host.close();
    } finally {
      await third.stop();
    }
  } finally {
    rmSync(dataDir, { recursive: true, force: true });
  }
}, 60000);

test('hostile uploads are refused with a stable code while the server keeps serving', async () => {
  const server = await startGameServer({ UPLOADS_PER_IP_PER_HOUR: '0' });
  try {
    const host = await connect(server.url);
    await ask(host, { type: 'create', name: 'Ada' }, 'welcome');
    const laughs = `<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY a "lol"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;"><!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;"><!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;"><!ENTITY e "&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;">]><svg xmlns="http://www.w3.org/2000/svg"><title>&e;&e;&e;&e;&e;&e;</title></svg>`;
    const deep = holeSvg({ extraWalls: `${'<g>'.repeat(20000)}${'</g>'.repeat(20000)}` });
    const hostile = [
      ['DOCTYPE_FORBIDDEN', laughs],
      ['TOO_DEEP', deep],
      ['XML_MALFORMED', '<svg'.repeat(1000)],
      ['NOT_UTF8', Buffer.from([0x3c, 0x73, 0x76, 0x67, 0xff, 0xfe, 0x3e])],
      [
        'COORDINATE_OUT_OF_RANGE',
        holeSvg({ extraWalls: '<rect id="r" x="1e308" y="-1e308" width="1e308" height="1e999"/>' }),
      ],
    ];
    // An entity bomb, a nesting bomb, broken XML, broken UTF-8, overflowing numbers.
    for (const [code, body] of hostile) {
      const res = await upload(server.url, body);
      expect([code, res.status]).toEqual([code, 400]);
      const { error } = await res.json();
      expect(Object.keys(error).sort()).toEqual(['code', 'element', 'message']);
      expect([error.code, error.message.length > 10]).toEqual([code, true]);
      expect((await ask(host, { type: 'ping', t: 1 }, 'pong')).t).toBe(1);
    }
    expect((await fetch(`${server.url}/healthz`)).status).toBe(200);
    const list = await (await fetch(`${server.url}/api/levels`)).json();
    expect(list.levels.filter((l) => !l.builtin)).toEqual([]);
    await host.close();
  } finally {
    await server.stop();
  }
}, 60000);

test('with the one worker busy and no queue, another upload is 503 SERVER_BUSY with Retry-After', async () => {
  const server = await startGameServer({
    LEVEL_WORKERS: '1',
    LEVEL_QUEUE_MAX: '0',
    UPLOADS_PER_IP_PER_HOUR: '0',
  });
  try {
    const first = upload(server.url, heavy('Busy 1'));
    for (let i = 0; (await metric(server.url, 'flagstick_level_jobs_running')) !== 1; i += 1) {
      if (i > 500) throw new Error('no level check started');
      await new Promise((resolve) => setTimeout(resolve, 5));
    }
    const refused = await upload(server.url, holeSvg({ title: 'Busy 2' }));
    expect(refused.status).toBe(503);
    expect(Number(refused.headers.get('retry-after'))).toBeGreaterThanOrEqual(1);
    expect((await refused.json()).error.code).toBe('SERVER_BUSY');
    expect((await first).status).toBe(201);
    // Once the worker is free, the same file is accepted.
    expect((await upload(server.url, holeSvg({ title: 'Busy 2' }))).status).toBe(201);
    expect(await metric(server.url, 'flagstick_level_jobs_queued')).toBe(0);
  } finally {
    await server.stop();
  }
}, 30000);
