/**
 * The replay page's route (server/http/replay-page.js, in the real express app): the page for
 * a replay the store has, a 404 page naming REPLAY_NOT_FOUND for any other id (a JSON error
 * for programs), a 503 page when the store cannot be read; the page's modules under
 * /replay/ are still files, and its import map is allowed by the CSP.
 */
import { readFileSync } from 'node:fs';
import { createApp } from '../../../server/http/app.js';
import { scriptHash } from '../../../server/http/security.js';

const ID = 'r-3f9c2a7d41e0b6c5';
const html = { Accept: 'text/html,application/xhtml+xml' };

/** @param {(id: string) => Promise<any>} get */
async function serve(get) {
  const logged = [];
  const asked = [];
  const app = createApp({
    version: 'test',
    startedAt: Date.now(),
    replays: {
      get: (id) => {
        asked.push(id);
        return get(id);
      },
    },
    logger: /** @type {any} */ ({ error: (...args) => logged.push(args), warn: () => {} }),
  });
  const server = await new Promise((resolve) => {
    const s = app.listen(0, '127.0.0.1', () => resolve(s));
  });
  const url = `http://127.0.0.1:${server.address().port}`;
  return {
    logged,
    asked,
    /** @param {string} path @param {Record<string, string>} [headers] */
    get: (path, headers = html) => fetch(`${url}${path}`, { headers }),
    close: () => new Promise((resolve) => server.close(resolve)),
  };
}

let app;
afterEach(async () => app?.close());

test('serves the replay page for a replay the store has', async () => {
  app = await serve(async (id) => (id === ID ? { id } : null));
  const res = await app.get(`/replay/${ID}`);
  expect(res.status).toBe(200);
  expect(res.headers.get('content-type')).toMatch(/^text\/html/);
  expect(res.headers.get('cache-control')).toBe('no-cache');
  const body = await res.text();
  expect(body).toContain('data-testid="replay"');
  expect(body).toContain('src="/replay/replay-page.js"');
  expect(app.asked).toEqual([ID]);
});

test('answers an id the store does not have with a 404 page naming REPLAY_NOT_FOUND', async () => {
  app = await serve(async () => null);
  const res = await app.get('/replay/r-0000000000000000');
  expect(res.status).toBe(404);
  expect(res.headers.get('content-type')).toMatch(/^text\/html/);
  const body = await res.text();
  expect(body).toContain('<code>REPLAY_NOT_FOUND</code>');
  expect(body).toContain('This server has no replay <code>r-0000000000000000</code>');
  expect(body).toContain('<a href="/">');
});

test('answers an address that is no replay id with a 404 page, without asking the store', async () => {
  app = await serve(async () => ({ id: 'never' }));
  const res = await app.get('/replay/%3Cimg%20src%3Dx%3E');
  expect(res.status).toBe(404);
  const body = await res.text();
  expect(body).toContain('REPLAY_NOT_FOUND');
  expect(body).toContain('&lt;img src=x&gt;');
  expect(body).not.toContain('<img src=x>');
  expect(app.asked).toEqual([]);
});

test('answers programs with the API error, as JSON', async () => {
  app = await serve(async () => null);
  const res = await app.get('/replay/r-0000000000000000', { Accept: '*/*' });
  expect(res.status).toBe(404);
  expect((await res.json()).error.code).toBe('REPLAY_NOT_FOUND');
});

test('answers a store that cannot be read with a 503 page, and logs it', async () => {
  app = await serve(async () => {
    throw new Error('disk on fire');
  });
  const res = await app.get(`/replay/${ID}`);
  expect(res.status).toBe(503);
  expect(res.headers.get('retry-after')).toBe('5');
  expect(await res.text()).toContain('<code>SERVER_BUSY</code>');
  expect(app.logged[0][0]).toMatchObject({ event: 'replay_read_failed', replay: ID });
  const json = await app.get(`/replay/${ID}`, { Accept: 'application/json' });
  expect([json.status, (await json.json()).error.code]).toEqual([503, 'SERVER_BUSY']);
});

test('leaves the page modules under /replay/ to the static files', async () => {
  app = await serve(async () => null);
  const res = await app.get('/replay/timeline.js', { Accept: '*/*' });
  expect(res.status).toBe(200);
  expect(res.headers.get('content-type')).toMatch(/javascript/);
  expect(await res.text()).toContain('export function buildTimeline');
});

test("allows the replay page's import map by its hash in the CSP", async () => {
  app = await serve(async (id) => ({ id }));
  const page = readFileSync(new URL('../../../client/replay.html', import.meta.url), 'utf8');
  const map = /<script type="importmap">([\s\S]*?)<\/script>/.exec(page)?.[1];
  expect(map).toBeDefined();
  const res = await app.get(`/replay/${ID}`);
  expect(res.headers.get('content-security-policy')).toContain(
    scriptHash(/** @type {string} */ (map)),
  );
});
