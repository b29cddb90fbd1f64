/**
 * Heavy uploads against the real server process, with the real loader and physics on its
 * level workers: they never hold up the event loop, and the time limit refuses them.
 */
import { startGameServer, SHORT } from './helpers/game.js';
import { holeSvg, zigzag } from './helpers/svg.js';
import { connect, ask } from './helpers/ws-client.js';

/** A valid hole of about 220 KB whose wall has 19,000 segments: a long check. */
const heavy = (title) => holeSvg({ title, extraWalls: zigzag(19000) });

/** @param {string} url @param {string} svg */
const upload = (url, svg) =>
  fetch(`${url}/api/levels`, {
    method: 'POST',
    headers: { 'content-type': 'image/svg+xml' },
    body: svg,
  });

/** @param {string} url @param {string} name */
async function metric(url, name) {
  const text = await (await fetch(`${url}/metrics`)).text();
  const line = text.split('\n').find((l) => l.startsWith(`${name} `));
  return Number(line?.split(' ')[1]);
}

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
