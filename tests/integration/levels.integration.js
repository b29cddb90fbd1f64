/**
 * The levels API and storage against the real server process.
 */
import { readdirSync, readFileSync, writeFileSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startGameServer } from './helpers/game.js';
import { holeSvg, holeWithoutTee, multipart } from './helpers/svg.js';
import { connect, ask } from './helpers/ws-client.js';
import { uploadLevel as upload } from './helpers/http.js';

describe('the levels API', () => {
  let server;
  beforeAll(async () => {
    server = await startGameServer({ UPLOADS_PER_IP_PER_HOUR: '0' });
  });
  afterAll(() => server.stop());

  test('lists the built-in course with names and par', async () => {
    const res = await fetch(`${server.url}/api/levels`);
    expect(res.status).toBe(200);
    const body = await res.json();
    expect(body.courses).toEqual([
      { id: 'fixture', name: 'Fixture', holes: ['fixture-straight', 'fixture-pond'] },
    ]);
    // The fixture course has no analysis.json (levels/<course>/analysis.json): no analysis.
    expect(body.levels.slice(0, 2)).toEqual([
      {
        id: 'fixture-straight',
        name: 'Straight',
        par: 2,
        builtin: true,
        course: 'fixture',
        analysis: null,
      },
      {
        id: 'fixture-pond',
        name: 'Pond',
        par: 3,
        builtin: true,
        course: 'fixture',
        analysis: null,
      },
    ]);
  });

  test('gives a level geometry and the physics world it is played with', async () => {
    const res = await fetch(`${server.url}/api/levels/fixture-pond`);
    expect(res.status).toBe(200);
    const level = await res.json();
    expect(level).toMatchObject({
      id: 'fixture-pond',
      name: 'Pond',
      par: 3,
      viewBox: [0, 0, 400, 200],
      ball: { x: 60, y: 100, r: 5 },
      cup: { x: 200, y: 100, r: 9 },
      zones: [{ kind: 'water', id: 'pond' }],
    });
    expect(level.walls[0].id).toBe('border');
    expect(level.physics.world.segments).toHaveLength(4);
    expect(level.physics.maxShotSpeed).toBe(750);
    for (const id of ['nope', '..%2F..%2Fpackage.json', 'UPPER']) {
      const missing = await fetch(`${server.url}/api/levels/${id}`);
      expect(missing.status).toBe(404);
      expect((await missing.json()).error.code).toBe('LEVEL_NOT_FOUND');
    }
  });

  test('serves the sanitized artwork as image/svg+xml under a sandboxing CSP', async () => {
    const res = await fetch(`${server.url}/api/levels/fixture-straight/svg`);
    expect(res.status).toBe(200);
    expect(res.headers.get('content-type')).toBe('image/svg+xml; charset=utf-8');
    expect(res.headers.get('x-content-type-options')).toBe('nosniff');
    const csp = res.headers.get('content-security-policy');
    expect(csp).toContain("default-src 'none'");
    expect(csp).toContain('sandbox');
    const svg = await res.text();
    expect(svg).toMatch(/^<svg[\s>]/);
    expect(svg).toContain('id="felt"');
    expect(svg).not.toContain('inkscape:');
  });

  test('accepts a raw upload with 201, and the same bytes again as a duplicate', async () => {
    const svg = holeSvg({ title: 'Raw hole' });
    const first = await upload(server.url, svg);
    expect(first.status).toBe(201);
    const created = await first.json();
    expect(created).toMatchObject({ name: 'Raw hole', par: 3, duplicate: false });
    expect(created.id).toMatch(/^u-[0-9a-f]{16}$/);
    // Played by the hole analysis on the level workers, as level-check plays it.
    expect(created.analysis).toMatchObject({ solvable: 'yes', holeInOne: { possible: true } });
    expect(created.analysis.budget.shotsSimulated).toBeGreaterThan(1000);
    const again = await upload(server.url, svg);
    expect(again.status).toBe(200);
    expect(await again.json()).toMatchObject({ id: created.id, duplicate: true });
    const list = await (await fetch(`${server.url}/api/levels`)).json();
    expect(list.levels.filter((l) => l.id === created.id)).toEqual([
      {
        id: created.id,
        name: 'Raw hole',
        par: 3,
        builtin: false,
        course: null,
        version: 1,
        versionId: created.id,
        createdAt: created.createdAt,
        updatedAt: created.createdAt,
        analysis: created.analysis,
      },
    ]);
    const files = readdirSync(join(server.dataDir, 'levels'));
    expect(files.sort()).toEqual(
      expect.arrayContaining([`${created.id}.json`, `${created.id}.svg`]),
    );
    expect(files.some((f) => f.includes('.tmp-'))).toBe(false);
  });

  test('accepts a multipart upload', async () => {
    const { body, contentType } = multipart(holeSvg({ title: 'Multipart hole' }));
    const res = await upload(server.url, body, contentType);
    expect(res.status).toBe(201);
    expect((await res.json()).name).toBe('Multipart hole');
  });

  test('refuses an invalid level with 400 naming the code, the problem and the element', async () => {
    const res = await upload(server.url, holeWithoutTee());
    expect(res.status).toBe(400);
    const body = await res.json();
    expect(body.error).toEqual({
      code: expect.stringMatching(/^[A-Z_]+$/),
      message: expect.stringMatching(/tee/i),
      element: expect.anything(),
    });
    expect(body.errors.length).toBeGreaterThan(0);
  });

  test.each([
    ['not UTF-8', Buffer.from([0x3c, 0x73, 0x76, 0x67, 0xff, 0xfe, 0x3e]), 'NOT_UTF8'],
    [
      'a DOCTYPE',
      `<!DOCTYPE svg [<!ENTITY x "y">]>${holeSvg().replace(/^<\?xml[^>]*>\s*/, '')}`,
      null,
    ],
    ['not XML', 'hello', null],
  ])('refuses %s with 400', async (_what, body, code) => {
    const res = await upload(server.url, body);
    expect(res.status).toBe(400);
    const json = await res.json();
    if (code) expect(json.error.code).toBe(code);
    expect(typeof json.error.message).toBe('string');
  });

  test('refuses a PNG or a PDF sent as the SVG with 400, saying in plain words what it is', async () => {
    const notSvg = (name) => readFileSync(new URL(`../fixtures/not-svg/${name}`, import.meta.url));
    const raw = await upload(server.url, notSvg('hole.png'));
    expect(raw.status).toBe(400);
    const png = await raw.json();
    expect(png.error).toEqual({
      code: 'FILE_NOT_SVG',
      message: 'This is a PNG image, not an SVG drawing. Fix: Save your hole from Inkscape as SVG.',
      element: null,
    });
    expect(png.errors).toEqual([png.error]);
    // A form whose file is named .svg reaches the loader too.
    const { body, contentType } = multipart(notSvg('hole.pdf'));
    const form = await upload(server.url, body, contentType);
    expect(form.status).toBe(400);
    expect((await form.json()).error.message).toMatch(
      /^This is a PDF document, not an SVG drawing\./,
    );
  });

  test('never serves script from a hostile upload', async () => {
    const hostile = holeSvg({
      title: 'Hostile',
      extra:
        '<script>alert(1)</script><a href="javascript:alert(2)"><rect id="bait" width="5" height="5" onload="alert(3)"/></a>',
    });
    const res = await upload(server.url, hostile);
    expect(res.status).toBe(201); // the artwork is cleaned, the gameplay layers are fine
    const { id, warnings } = await res.json();
    expect(warnings.length).toBeGreaterThanOrEqual(3); // each removal is reported
    const svg = await (await fetch(`${server.url}/api/levels/${id}/svg`)).text();
    expect(svg).not.toMatch(/<script|onload|javascript:/i);
  });

  test('refuses a file above the size limit with 413', async () => {
    const big = holeSvg({ extra: `<!--${'x'.repeat(600 * 1024)}-->` });
    const res = await upload(server.url, big);
    expect(res.status).toBe(413);
    // The loader's code for it, as level-check gives (the body is not read to its end).
    expect((await res.json()).error).toMatchObject({
      code: 'FILE_TOO_LARGE',
      message: expect.stringMatching(/limit of 512 KB \(524288 bytes\)[\s\S]*Fix: /),
    });
    const { body, contentType } = multipart(big);
    expect((await upload(server.url, body, contentType)).status).toBe(413);
  });

  test('refuses other media types with 415', async () => {
    const res = await upload(server.url, holeSvg(), 'text/plain');
    expect(res.status).toBe(415);
    expect((await res.json()).error).toMatchObject({
      code: 'UNSUPPORTED_MEDIA_TYPE',
      element: null,
    });
    const { body, contentType } = multipart('PNG', { filename: 'hole.png', type: 'image/png' });
    const png = await upload(server.url, body, contentType);
    expect(png.status).toBe(415);
    expect((await png.json()).error.message).toBe(
      'the file "hole.png" must be an SVG file (.svg, image/svg+xml), not "image/png"',
    );
  });

  test('a multipart form without a file is 400 NO_FILE, naming the fields it has', async () => {
    const boundary = 'no-file-boundary';
    const form = (parts) =>
      Buffer.from(`${parts.map((p) => `--${boundary}\r\n${p}\r\n`).join('')}--${boundary}--\r\n`);
    const type = `multipart/form-data; boundary=${boundary}`;
    for (const parts of [
      ['Content-Disposition: form-data; name="note"\r\n\r\nhello'],
      // An empty file input, as a browser sends it.
      [
        'Content-Disposition: form-data; name="level"; filename=""\r\nContent-Type: application/octet-stream\r\n\r\n',
      ],
    ]) {
      const res = await upload(server.url, form(parts), type);
      expect(res.status).toBe(400);
      expect((await res.json()).error).toEqual({
        code: 'NO_FILE',
        message: expect.stringMatching(
          /no file.*send the SVG as a file field, for example "level"/,
        ),
        element: null,
      });
    }
    const res = await upload(
      server.url,
      form(['Content-Disposition: form-data; name="note"\r\n\r\nx']),
      type,
    );
    expect((await res.json()).error.message).toMatch(/its fields \("note"\) hold no file part/);
    // A body that is not multipart at all is told apart.
    const broken = await upload(server.url, Buffer.from('not multipart'), type);
    expect(broken.status).toBe(400);
    expect((await broken.json()).error.code).toBe('MULTIPART_INVALID');
  });

  test('an uploaded level can be played as a custom course', async () => {
    const { id } = await (await upload(server.url, holeSvg({ title: 'Played' }))).json();
    const host = await connect(server.url);
    await ask(host, { type: 'create', name: 'Ada' }, 'welcome');
    const options = await ask(
      host,
      { type: 'configure', course: { holes: [id, 'fixture-straight'] } },
      'options',
    );
    expect(options.course).toEqual({
      id: null,
      name: 'Custom course',
      holes: [
        { levelId: id, name: 'Played', par: 3 },
        { levelId: 'fixture-straight', name: 'Straight', par: 2 },
      ],
    });
    const bad = await ask(
      host,
      { type: 'configure', course: { holes: [id, 'u-0000'] } },
      'options',
    );
    expect(bad).toMatchObject({ code: 'UNKNOWN_LEVEL', field: 'course.holes[1]' });
    const start = await ask(host, { type: 'start' }, 'holeStart');
    expect(start.hole).toMatchObject({ levelId: id, name: 'Played', count: 2 });
    await host.close();
  });
});

describe('upload limits', () => {
  test('uploads can be switched off', async () => {
    const server = await startGameServer({ UPLOADS_ENABLED: 'false' });
    try {
      const res = await upload(server.url, holeSvg());
      expect(res.status).toBe(403);
      expect((await res.json()).error.code).toBe('UPLOADS_DISABLED');
    } finally {
      await server.stop();
    }
  });

  test('uploads are rate-limited per address', async () => {
    const server = await startGameServer({ UPLOADS_PER_IP_PER_HOUR: '2' });
    try {
      const statuses = [];
      for (let i = 0; i < 3; i += 1) {
        statuses.push((await upload(server.url, holeSvg({ title: `H${i}` }))).status);
      }
      expect(statuses).toEqual([201, 201, 429]);
      const res = await upload(server.url, holeSvg());
      expect(Number(res.headers.get('retry-after'))).toBeGreaterThan(0);
      expect((await res.json()).error.code).toBe('RATE_LIMITED');
    } finally {
      await server.stop();
    }
  });
});

describe('a restart', () => {
  test('keeps the uploads, and cleans what an interrupted write left', async () => {
    const dataDir = mkdtempSync(join(tmpdir(), 'flagstick-restart-'));
    try {
      const first = await startGameServer({}, { dataDir });
      const { id } = await (await upload(first.url, holeSvg({ title: 'Kept' }))).json();
      expect(await first.stop()).toBe(0);
      // What a crash in the middle of another upload leaves: a temp file and a lone .svg.
      writeFileSync(join(dataDir, 'levels', 'u-1234567890abcdef.svg.tmp-abc123'), '<svg');
      writeFileSync(join(dataDir, 'levels', 'u-fedcba0987654321.svg'), '<svg/>');
      writeFileSync(join(dataDir, 'levels', 'u-0000000000000000.json'), '{ not json');

      const second = await startGameServer({}, { dataDir });
      try {
        const list = await (await fetch(`${second.url}/api/levels`)).json();
        expect(list.levels.filter((l) => !l.builtin)).toEqual([
          expect.objectContaining({ id, name: 'Kept', par: 3, builtin: false, course: null }),
        ]);
        expect((await fetch(`${second.url}/api/levels/${id}/svg`)).status).toBe(200);
        expect(second.logs.some((l) => l.event === 'store_skipped')).toBe(true);
        const files = readdirSync(join(dataDir, 'levels')).sort();
        expect(files).toEqual([`${id}.json`, `${id}.svg`, 'u-0000000000000000.json'].sort());
      } finally {
        await second.stop();
      }
    } finally {
      rmSync(dataDir, { recursive: true, force: true });
    }
  }, 30000);
});
