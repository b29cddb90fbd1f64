import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { spawnServer as spawn } from '../helpers/spawn-server.js';
import { connect, ask } from './helpers/ws-client.js';

// Each server gets its own data directory, never the repository's ./data.
const dirs = [];
const spawnServer = (env = {}) => {
  const dir = mkdtempSync(join(tmpdir(), 'flagstick-server-'));
  dirs.push(dir);
  return spawn({ DATA_DIR: dir, ...env });
};
afterAll(() => dirs.forEach((dir) => rmSync(dir, { recursive: true, force: true })));

describe('npm start (server/index.js)', () => {
  test('answers GET /healthz with 200 and JSON', async () => {
    const server = await spawnServer();
    try {
      const res = await fetch(`${server.url}/healthz`);
      expect(res.status).toBe(200);
      expect(res.headers.get('content-type')).toMatch(/^application\/json/);
      const body = await res.json();
      expect(body.status).toBe('ok');
      expect(typeof body.version).toBe('string');
    } finally {
      await server.stop();
    }
  });

  test('answers GET /metrics in Prometheus text with the game counters', async () => {
    const server = await spawnServer();
    try {
      const res = await fetch(`${server.url}/metrics`);
      expect(res.status).toBe(200);
      expect(res.headers.get('content-type')).toMatch(/^text\/plain; version=0\.0\.4/);
      const text = await res.text();
      for (const name of [
        'flagstick_rooms',
        'flagstick_rooms_created_total',
        'flagstick_players',
        'flagstick_shots_total',
        'flagstick_simulation_seconds_count',
        'flagstick_replay_mismatches_total',
      ]) {
        expect(text).toMatch(new RegExp(`^# TYPE ${name.replace(/_count$/, '')} `, 'm'));
      }
    } finally {
      await server.stop();
    }
  });

  test('puts the security headers on every response, API and errors included', async () => {
    const server = await spawnServer();
    try {
      for (const path of ['/healthz', '/api/levels', '/no/such/thing', '/join/K7M2QX']) {
        const res = await fetch(`${server.url}${path}`);
        expect([path, res.headers.get('x-content-type-options')]).toEqual([path, 'nosniff']);
        expect(res.headers.get('x-frame-options')).toBe('DENY');
        expect(res.headers.get('content-security-policy')).toContain("frame-ancestors 'none'");
      }
    } finally {
      await server.stop();
    }
  });

  test('serves the home page with a strict CSP and security headers', async () => {
    const server = await spawnServer();
    try {
      const res = await fetch(`${server.url}/`);
      expect(res.status).toBe(200);
      expect(await res.text()).toContain('<title>Flagstick</title>');
      const csp = res.headers.get('content-security-policy');
      expect(csp).toContain("default-src 'self'");
      expect(csp).not.toContain('unsafe-inline');
      expect(res.headers.get('x-content-type-options')).toBe('nosniff');
      expect(res.headers.get('x-powered-by')).toBeNull();
    } finally {
      await server.stop();
    }
  });

  test('answers unknown paths with a JSON 404', async () => {
    const server = await spawnServer();
    try {
      const res = await fetch(`${server.url}/no/such/thing`);
      expect(res.status).toBe(404);
      expect((await res.json()).error.code).toBe('NOT_FOUND');
    } finally {
      await server.stop();
    }
  });

  test('share links: any code-like /join/ path opens the client; other /join/ paths are a 404 page', async () => {
    const server = await spawnServer();
    try {
      const html = { headers: { accept: 'text/html,application/xhtml+xml' } };
      for (const path of ['/join/K7M2QX', '/join/k7m2qx/', '/join/UNKNOWN', '/join/K7M2Q0']) {
        const res = await fetch(`${server.url}${path}`, html);
        expect([path, res.status]).toEqual([path, 200]);
        expect(await res.text()).toContain('<title>Flagstick</title>');
      }
      for (const path of ['/join/K7M2QX/more', '/join/%3Cb%3E', `/join/${'A'.repeat(40)}`]) {
        const page = await fetch(`${server.url}${path}`, html);
        expect([path, page.status]).toEqual([path, 404]);
        expect(page.headers.get('content-type')).toMatch(/^text\/html/);
        const text = await page.text();
        expect(text).toContain('This is not a room link');
        expect(text).not.toContain('<b>');
        expect(text).not.toMatch(/<script/);
        // Programs asking for anything get JSON.
        const api = await fetch(`${server.url}${path}`);
        expect((await api.json()).error.code).toBe('NOT_FOUND');
      }
    } finally {
      await server.stop();
    }
  });

  test('serves the hole template as a download and the level guide as a page without script', async () => {
    const server = await spawnServer();
    try {
      const template = await fetch(`${server.url}/levels/template.svg`);
      expect(template.status).toBe(200);
      expect(template.headers.get('content-type')).toBe('image/svg+xml; charset=utf-8');
      expect(template.headers.get('content-disposition')).toBe(
        'attachment; filename="flagstick-template.svg"',
      );
      expect(template.headers.get('content-security-policy')).toContain('sandbox');
      expect(await template.text()).toBe(
        readFileSync(new URL('../../levels/template.svg', import.meta.url), 'utf8'),
      );

      const guide = await fetch(`${server.url}/help/levels`);
      expect(guide.status).toBe(200);
      expect(guide.headers.get('content-type')).toBe('text/html; charset=utf-8');
      expect(guide.headers.get('content-security-policy')).toContain("default-src 'self'");
      const html = await guide.text();
      expect(html).toContain('<h1 id="making-holes-for-flagstick">Making holes for Flagstick</h1>');
      expect(html).toContain('href="/levels/template.svg" download');
      expect(html).not.toMatch(/<script|<[^>]*\s(on[a-z]+|style)=/i);
      const css = await fetch(`${server.url}/help/help.css`);
      expect(css.headers.get('content-type')).toBe('text/css; charset=utf-8');

      const source = await fetch(`${server.url}/help/levels.md`);
      expect(source.headers.get('content-type')).toBe('text/markdown; charset=utf-8');
      expect(await source.text()).toBe(
        readFileSync(new URL('../../docs/levels.md', import.meta.url), 'utf8'),
      );
    } finally {
      await server.stop();
    }
  });

  test.each(['SIGTERM', 'SIGINT'])('shuts down cleanly on %s with exit code 0', async (signal) => {
    const server = await spawnServer();
    const code = await server.stop(signal);
    expect(code).toBe(0);
    expect(server.logs.map((l) => l.event)).toEqual(
      expect.arrayContaining(['listening', 'shutdown', 'closed']),
    );
  });

  test('closes game sockets with 1001 on shutdown and still exits with 0', async () => {
    const server = await spawnServer();
    const client = await connect(server.url);
    await ask(client, { type: 'create', name: 'Ada' }, 'welcome');
    const [code, closed] = await Promise.all([server.stop('SIGTERM'), client.closed]);
    expect(code).toBe(0);
    expect(closed.code).toBe(1001);
  });

  test('exits with code 2 and names the variable for a bad PORT', async () => {
    await expect(spawnServer({ PORT: 'nope' })).rejects.toThrow(
      /code 2.*PORT: expected an integer/s,
    );
  });
});
