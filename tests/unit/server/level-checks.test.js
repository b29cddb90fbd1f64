/**
 * Uploads are checked on worker threads: a check that takes long holds up nothing else, is
 * stopped at its time limit, and a burst of them is refused with 503. The checks here are
 * held by a gate file (workers/gate-jobs.js), so what is asserted is an order of events,
 * never a duration.
 */
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startInProcess } from './in-process-server.js';
import { connect, ask } from '../../integration/helpers/ws-client.js';
import { uploadLevel as upload, readMetric as metric } from '../../integration/helpers/http.js';

const GATED = new URL('./workers/gate-jobs.js', import.meta.url);

let gates;
beforeAll(() => {
  gates = mkdtempSync(join(tmpdir(), 'flagstick-gates-'));
});
afterAll(() => rmSync(gates, { recursive: true, force: true }));

/** @param {string} name  a fresh gate; `open()` lets its checks finish */
function gate(name) {
  const path = join(gates, name);
  return { comment: `<!--gate:${path}-->`, open: () => writeFileSync(path, '') };
}

/** @param {() => Promise<boolean>} check @param {string} what */
async function until(check, what) {
  for (let i = 0; i < 500; i += 1) {
    if (await check()) return;
    await new Promise((resolve) => setTimeout(resolve, 10));
  }
  throw new Error(`timed out waiting for ${what}`);
}

/** Tracks whether a promise has settled yet. */
function watch(promise) {
  const state = { settled: false, promise };
  promise.then(
    () => (state.settled = true),
    () => (state.settled = true),
  );
  return state;
}

describe('level checks on worker threads', () => {
  let server;
  afterEach(() => server?.stop());

  test('a check that takes long holds up neither /healthz nor a running game', async () => {
    server = await startInProcess(
      { LEVEL_WORKERS: '1', UPLOADS_PER_IP_PER_HOUR: '0', WS_MAX_PER_IP: '0' },
      {},
      { levelWorkerUrl: GATED },
    );
    const host = await connect(server.url);
    const { room } = await ask(host, { type: 'create', name: 'Ada' }, 'welcome');
    const guest = await connect(server.url);
    const { you } = await ask(guest, { type: 'join', code: room.code, name: 'Grace' }, 'welcome');
    host.send({ type: 'start' });
    await Promise.all([host.next('holeStart'), guest.next('holeStart')]);

    const slow = gate('slow');
    const uploading = watch(upload(server.url, `<svg><title>Slow</title>${slow.comment}</svg>`));
    await until(
      async () => (await metric(server.url, 'flagstick_level_jobs_running')) === 1,
      'the check to start',
    );

    // While the worker is busy with the check, the event loop serves everything else.
    const health = await fetch(`${server.url}/healthz`);
    expect(health.status).toBe(200);
    expect((await ask(host, { type: 'ping', t: 1 }, 'pong')).t).toBe(1);
    guest.send({ type: 'shot', vx: 0.3, vy: 0 });
    const seen = await host.next('shot');
    expect(seen.shot.playerId).toBe(you.id);
    const result = await host.next('shotResult');
    expect(result.shotId).toBe(seen.shot.shotId);
    expect(uploading.settled).toBe(false);
    expect(await metric(server.url, 'flagstick_level_jobs_running')).toBe(1);

    slow.open();
    const res = await uploading.promise;
    expect(res.status).toBe(201);
    expect((await res.json()).name).toBe('Slow');
    expect(await metric(server.url, 'flagstick_level_jobs_running')).toBe(0);
    await Promise.all([host.close(), guest.close()]);
  });

  test('with every worker busy and the queue full, an upload is 503 SERVER_BUSY with Retry-After', async () => {
    server = await startInProcess(
      {
        LEVEL_WORKERS: '1',
        LEVEL_QUEUE_MAX: '1',
        LEVEL_JOB_TIMEOUT_MS: '7000',
        UPLOADS_PER_IP_PER_HOUR: '0',
      },
      {},
      { levelWorkerUrl: GATED },
    );
    const held = gate('held');
    const first = watch(upload(server.url, `<svg><title>One</title>${held.comment}</svg>`));
    await until(
      async () => (await metric(server.url, 'flagstick_level_jobs_running')) === 1,
      'the first check to start',
    );
    const second = watch(upload(server.url, `<svg><title>Two</title>${held.comment}</svg>`));
    await until(
      async () => (await metric(server.url, 'flagstick_level_jobs_queued')) === 1,
      'the second check to wait',
    );
    const refused = await upload(server.url, '<svg><title>Three</title></svg>');
    expect(refused.status).toBe(503);
    expect(refused.headers.get('retry-after')).toBe('7');
    expect(await refused.json()).toMatchObject({
      error: { code: 'SERVER_BUSY', message: expect.stringMatching(/try again/), element: null },
      retryAfterMs: 7000,
    });
    expect(await metric(server.url, 'flagstick_level_jobs_total{result="busy"}')).toBe(1);
    expect(await metric(server.url, 'flagstick_level_uploads_total{result="busy"}')).toBe(1);

    held.open();
    expect((await first.promise).status).toBe(201);
    expect((await second.promise).status).toBe(201);
    expect((await upload(server.url, '<svg><title>Three</title></svg>')).status).toBe(201);
  });

  test('the time limit stops a check with 422 LEVEL_TOO_COMPLEX; nothing is stored and the next upload works', async () => {
    server = await startInProcess(
      { LEVEL_WORKERS: '1', LEVEL_JOB_TIMEOUT_MS: '100', UPLOADS_PER_IP_PER_HOUR: '0' },
      {},
      { levelWorkerUrl: GATED },
    );
    const res = await upload(server.url, '<svg><title>Endless</title><!--gate:never--></svg>');
    expect(res.status).toBe(422);
    expect((await res.json()).error).toEqual({
      code: 'LEVEL_TOO_COMPLEX',
      message: expect.stringMatching(/took longer than this server allows \(0\.1 s\)/),
      element: null,
    });
    expect(await server.store.size()).toBe(0);
    expect(await metric(server.url, 'flagstick_level_jobs_total{result="timeout"}')).toBe(1);
    expect(await metric(server.url, 'flagstick_level_uploads_total{result="too_complex"}')).toBe(1);
    expect((await upload(server.url, '<svg><title>Quick</title></svg>')).status).toBe(201);
    expect(await server.store.size()).toBe(1);
  });
});
