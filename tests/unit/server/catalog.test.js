import { mkdtempSync, mkdirSync, readFileSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createHash } from 'node:crypto';
import { createCatalog, LevelError } from '../../../server/levels/catalog.js';
import { createMemoryLevelStore } from '../../../server/store/level-store.js';
import { fakeEngines } from './fake-engines.js';
import { JobError } from '../../../server/levels/worker-pool.js';
import { checkLevel, sanitizeLevel } from '../../../server/levels/prepare.js';
import { engines } from '../../../server/levels/engines.js';

let dir;
const logs = [];
const log = {
  info: () => {},
  warn: (o) => logs.push(o),
  error: (o) => logs.push(o),
};

beforeEach(() => {
  logs.length = 0;
  dir = mkdtempSync(join(tmpdir(), 'flagstick-catalog-'));
  mkdirSync(join(dir, 'Classic Course'));
  writeFileSync(
    join(dir, 'Classic Course', 'course.json'),
    JSON.stringify({
      name: 'Classic',
      holes: ['01 Start.svg', { file: '02.svg', par: 4, name: 'Second' }, 'missing.svg', 'bad.svg'],
    }),
  );
  writeFileSync(join(dir, 'Classic Course', '01 Start.svg'), '<svg><title>Start</title></svg>');
  writeFileSync(join(dir, 'Classic Course', '02.svg'), '<svg/>');
  writeFileSync(join(dir, 'Classic Course', 'bad.svg'), '<svg>BAD</svg>');
  mkdirSync(join(dir, 'empty'));
});
afterEach(() => rmSync(dir, { recursive: true, force: true }));

const open = (store = createMemoryLevelStore(), maxStoredLevels = 100) =>
  createCatalog({ levelsDir: dir, store, engines: fakeEngines(), maxStoredLevels, log });

describe('the built-in courses', () => {
  test('load in course.json order, with par and name overrides; broken holes are left out and logged', async () => {
    const catalog = await open();
    expect(catalog.courses()).toEqual([
      {
        id: 'classic-course',
        name: 'Classic',
        holes: ['classic-course-01-start', 'classic-course-02'],
      },
    ]);
    expect(await catalog.listLevels()).toEqual([
      {
        id: 'classic-course-01-start',
        name: 'Start',
        par: 2,
        builtin: true,
        course: 'classic-course',
        analysis: null,
      },
      {
        id: 'classic-course-02',
        name: 'Second',
        par: 4,
        builtin: true,
        course: 'classic-course',
        analysis: null,
      },
    ]);
    expect(logs.map((l) => l.event).sort()).toEqual([
      'builtin_invalid',
      'builtin_not_analysed',
      'builtin_not_analysed',
      'builtin_unreadable',
    ]);
    const course = catalog.defaultCourse();
    expect(course?.holes.map((h) => h.levelId)).toEqual([
      'classic-course-01-start',
      'classic-course-02',
    ]);
    expect(course?.holes[0].physics.tee).toEqual({ x: 50, y: 100 });
  });

  test("a hole's analysis comes from its course's analysis.json, only for the file it was made of", async () => {
    const analysis = { solvable: 'yes', suggestedPar: 3, difficulty: 2 };
    const sha = createHash('sha256').update('<svg><title>Start</title></svg>').digest('hex');
    writeFileSync(
      join(dir, 'Classic Course', 'analysis.json'),
      JSON.stringify({
        holes: {
          '01 Start.svg': { sha256: sha, analysis },
          // Made of another file: stale, so not shown.
          '02.svg': { sha256: 'ab'.repeat(32), analysis: { ...analysis, suggestedPar: 9 } },
        },
      }),
    );
    const catalog = await open();
    const list = await catalog.listLevels();
    expect(list.map((l) => l.analysis)).toEqual([analysis, null]);
    expect(logs.filter((l) => l.event === 'builtin_not_analysed')).toEqual([
      expect.objectContaining({ path: join(dir, 'Classic Course', '02.svg') }),
    ]);
  });

  test('an unreadable analysis.json is logged, and the holes play without an analysis', async () => {
    writeFileSync(join(dir, 'Classic Course', 'analysis.json'), '{ not json');
    const catalog = await open();
    expect((await catalog.listLevels()).map((l) => l.analysis)).toEqual([null, null]);
    expect(logs.map((l) => l.event)).toContain('analysis_unreadable');
  });

  test('a missing levels folder gives no course and no crash', async () => {
    const catalog = await createCatalog({
      levelsDir: join(dir, 'nope'),
      store: createMemoryLevelStore(),
      engines: fakeEngines(),
      maxStoredLevels: 1,
      log,
    });
    expect(catalog.courses()).toEqual([]);
    expect(catalog.defaultCourse()).toBeNull();
  });
});

describe('resolveCourse', () => {
  test('takes a built-in id or a list of any levels in any order', async () => {
    const catalog = await open();
    expect((await catalog.resolveCourse({ id: 'classic-course' })).holes).toHaveLength(2);
    const custom = await catalog.resolveCourse({
      holes: ['classic-course-02', 'classic-course-02', 'classic-course-01-start'],
    });
    expect(custom.id).toBeNull();
    expect(custom.holes.map((h) => h.name)).toEqual(['Second', 'Second', 'Start']);
  });

  test.each([
    [{}, 'BAD_OPTIONS', 'course'],
    [{ id: 'classic-course', holes: [] }, 'BAD_OPTIONS', 'course'],
    [{ holes: [] }, 'BAD_OPTIONS', 'course.holes'],
    [{ holes: new Array(37).fill('classic-course-02') }, 'BAD_OPTIONS', 'course.holes'],
    [{ id: 'nope' }, 'UNKNOWN_COURSE', 'course.id'],
    [{ holes: ['classic-course-02', 'u-missing'] }, 'UNKNOWN_LEVEL', 'course.holes[1]'],
  ])('refuses %j with %s on %s', async (spec, code, field) => {
    const catalog = await open();
    await expect(catalog.resolveCourse(spec)).rejects.toMatchObject({ code, field });
  });
});

describe('upload', () => {
  test('stores a valid level under its content address, once', async () => {
    const store = createMemoryLevelStore();
    const catalog = await open(store);
    const bytes = Buffer.from('<svg><title>Mine</title></svg>');
    const first = await catalog.upload(bytes);
    expect(first).toMatchObject({ created: true, name: 'Mine', par: 2 });
    expect(first.id).toMatch(/^u-[0-9a-f]{16}$/);
    expect(await catalog.upload(Buffer.from(bytes))).toMatchObject({
      created: false,
      id: first.id,
    });
    expect(await store.size()).toBe(1);
    expect((await catalog.getHole(first.id))?.name).toBe('Mine');
    expect((await catalog.listLevels()).at(-1)).toMatchObject({ id: first.id, builtin: false });
    expect(await catalog.sanitizedSvg(first.id)).toMatch(/^<svg/);
  });

  test("stores each version's analysis and its warnings; a check answers them and stores nothing", async () => {
    const store = createMemoryLevelStore();
    const calls = [];
    const engines = {
      ...fakeEngines(),
      analyzeHole: (level, options) => {
        calls.push({ name: level.name, options });
        return {
          analysis: { solvable: 'yes', suggestedPar: level.name === 'Two' ? 4 : 2 },
          problems: [{ code: 'PAR_UNFAIR', message: `par of ${level.name}`, element: null }],
        };
      },
    };
    const catalog = await createCatalog({
      levelsDir: dir,
      store,
      engines,
      maxStoredLevels: 9,
      log,
    });
    const checked = await catalog.upload(Buffer.from('<svg><title>One</title></svg>'), {
      check: true,
    });
    expect(checked).toMatchObject({ checked: true, analysis: { suggestedPar: 2 } });
    expect(checked.warnings.map((w) => w.code)).toEqual(['PAR_UNFAIR']);
    expect(await store.size()).toBe(0);
    const first = await catalog.upload(Buffer.from('<svg><title>One</title></svg>'));
    expect(first.analysis).toEqual({ solvable: 'yes', suggestedPar: 2 });
    const second = await catalog.replace(
      first.id,
      first.editToken,
      Buffer.from('<svg><title>Two</title></svg>'),
    );
    expect(second.analysis).toEqual({ solvable: 'yes', suggestedPar: 4 });
    expect((await catalog.listLevels()).at(-1)?.analysis).toEqual({
      solvable: 'yes',
      suggestedPar: 4,
    });
    expect((await store.get(first.id, 1))?.meta.analysis).toEqual({
      solvable: 'yes',
      suggestedPar: 2,
    });
    // Uploads and checks are analysed; loading a stored version to play it is not.
    const reopened = await createCatalog({
      levelsDir: dir,
      store,
      engines,
      maxStoredLevels: 9,
      log,
    });
    expect((await reopened.getHole(`${first.id}-v2`))?.name).toBe('Two');
    expect((await reopened.listLevels()).at(-1)?.analysis).toEqual(second.analysis);
    expect(calls.map((c) => c.name)).toEqual(['One', 'One', 'Two']);
  });

  test('refuses an invalid level with 400 and the loader first error', async () => {
    const catalog = await open();
    const err = await catalog.upload(Buffer.from('<svg>BAD</svg>')).catch((e) => e);
    expect(err).toBeInstanceOf(LevelError);
    expect(err).toMatchObject({ code: 'TEE_MISSING', element: 'layer1' });
    expect(err.errors).toHaveLength(1);
  });

  test('refuses a level the physics rejects', async () => {
    const engines = fakeEngines();
    engines.createWorld = () => {
      throw Object.assign(new Error('radius must be positive'), { code: 'PHYSICS_DEFINITION' });
    };
    const catalog = await createCatalog({
      levelsDir: join(dir, 'none'),
      store: createMemoryLevelStore(),
      engines,
      maxStoredLevels: 10,
      log,
    });
    await expect(catalog.upload(Buffer.from('<svg/>'))).rejects.toMatchObject({
      code: 'PHYSICS_DEFINITION',
    });
  });

  test('answers 507 once the store holds its maximum', async () => {
    const catalog = await open(createMemoryLevelStore(), 1);
    await catalog.upload(Buffer.from('<svg>1</svg>'));
    await expect(catalog.upload(Buffer.from('<svg>2</svg>'))).rejects.toMatchObject({
      code: 'STORE_FULL',
    });
  });
});

describe('level jobs (checks of uploads, off the main thread)', () => {
  /** Jobs that answer with the fake engines, or with a scripted failure. */
  function scriptedJobs() {
    const engines = fakeEngines();
    const jobs = {
      calls: 0,
      /** @type {any} */
      failWith: null,
      /** @type {Promise<void> | null} */
      gate: null,
      async prepare(bytes, fileName) {
        jobs.calls += 1;
        if (jobs.gate) await jobs.gate;
        if (jobs.failWith) throw jobs.failWith;
        return checkLevel(engines, bytes, fileName);
      },
      async sanitize(bytes) {
        return sanitizeLevel(engines, bytes);
      },
      stats: () => ({ workers: 1, running: 0, queued: 0 }),
      close: async () => {},
      limits: { timeoutMs: 2500, memoryMb: 128 },
    };
    return jobs;
  }
  const timeout = (progress) =>
    Object.assign(new JobError('timeout', 'too long', { progress }), {});

  async function openWith(jobs, store = createMemoryLevelStore(), now = () => 0) {
    return createCatalog({
      levelsDir: dir,
      store,
      engines: fakeEngines(),
      jobs,
      maxStoredLevels: 100,
      log,
      now,
    });
  }

  test('an upload too heavy to check is 422 LEVEL_TOO_COMPLEX, naming what took too long', async () => {
    const jobs = scriptedJobs();
    const catalog = await openWith(jobs);
    jobs.failWith = timeout({ stage: 'world', segments: 19900 });
    await expect(catalog.upload(Buffer.from('<svg/>'))).rejects.toMatchObject({
      code: 'LEVEL_TOO_COMPLEX',
      message: expect.stringMatching(/19900 wall segments.*2\.5 s/),
    });
    jobs.failWith = timeout({ stage: 'level', bytes: 300 * 1024 });
    await expect(catalog.upload(Buffer.alloc(300 * 1024, 32))).rejects.toMatchObject({
      code: 'LEVEL_TOO_COMPLEX',
      message: expect.stringMatching(/reading this 300 KB level/),
    });
    jobs.failWith = new JobError('memory', 'heap');
    await expect(catalog.upload(Buffer.from('<svg>2</svg>'))).rejects.toMatchObject({
      code: 'LEVEL_TOO_COMPLEX',
      message: expect.stringMatching(/more memory than this server allows \(128 MB\)/),
    });
  });

  test('a full queue of checks is 503 SERVER_BUSY with when to retry', async () => {
    const jobs = scriptedJobs();
    const catalog = await openWith(jobs);
    jobs.failWith = new JobError('busy', 'full', { retryAfterMs: 2500 });
    await expect(catalog.upload(Buffer.from('<svg/>'))).rejects.toMatchObject({
      code: 'SERVER_BUSY',
      retryAfterMs: 2500,
    });
  });

  test('a stored level too heavy to load is refused, kept on disk, and retried only after a minute', async () => {
    const jobs = scriptedJobs();
    const store = createMemoryLevelStore();
    let now = 0;
    const first = await openWith(jobs, store);
    const { id } = await first.upload(Buffer.from('<svg><title>Heavy</title></svg>'));
    // A restart, on a slower machine: loading the stored level now runs out of time.
    const catalog = await openWith(jobs, store, () => now);
    jobs.calls = 0;
    jobs.failWith = timeout({ stage: 'world', segments: 5000 });
    await expect(catalog.getHole(id)).rejects.toMatchObject({ code: 'LEVEL_TOO_COMPLEX' });
    await expect(catalog.resolveCourse({ holes: [id] })).rejects.toMatchObject({
      code: 'LEVEL_TOO_COMPLEX',
      field: 'course.holes[0]',
      message: expect.stringMatching(new RegExp(`^course.holes\\[0\\]: level "${id}": building`)),
    });
    expect(jobs.calls).toBe(1);
    expect(logs.map((l) => l.event)).toContain('stored_too_complex');
    expect(await store.has(id)).toBe(true);
    expect((await catalog.listLevels()).map((l) => l.id)).toContain(id);
    now += 61_000;
    jobs.failWith = null;
    expect((await catalog.getHole(id))?.name).toBe('Heavy');
    expect(jobs.calls).toBe(2);
  });

  test('a busy queue while loading a course is SERVER_BUSY with retryAfterMs for the socket', async () => {
    const jobs = scriptedJobs();
    const store = createMemoryLevelStore();
    const { id } = await (await openWith(jobs, store)).upload(Buffer.from('<svg/>'));
    const catalog = await openWith(jobs, store);
    jobs.failWith = new JobError('busy', 'full', { retryAfterMs: 2500 });
    await expect(catalog.resolveCourse({ holes: [id] })).rejects.toMatchObject({
      code: 'SERVER_BUSY',
      retryAfterMs: 2500,
      field: 'course.holes[0]',
    });
  });

  test('many requests for one stored level share one check, and it is cached', async () => {
    const jobs = scriptedJobs();
    const store = createMemoryLevelStore();
    const { id } = await (await openWith(jobs, store)).upload(Buffer.from('<svg/>'));
    const catalog = await openWith(jobs, store);
    jobs.calls = 0;
    let open;
    jobs.gate = new Promise((resolve) => (open = resolve));
    const waiting = [
      catalog.getHole(id),
      catalog.getLevel(id),
      catalog.levelJson(id),
      catalog.getHole(id),
    ];
    open();
    const [hole, level, json, again] = await Promise.all(waiting);
    expect(jobs.calls).toBe(1);
    expect(again).toBe(hole);
    expect(JSON.parse(/** @type {string} */ (json))).toMatchObject({ id, name: level?.name });
    expect(await catalog.levelJson(id)).toBe(json);
    expect(jobs.calls).toBe(1);
  });

  test('the same file sent twice at once is checked once: one 201, one duplicate', async () => {
    const jobs = scriptedJobs();
    const catalog = await openWith(jobs);
    let open;
    jobs.gate = new Promise((resolve) => (open = resolve));
    const bytes = Buffer.from('<svg><title>Twice</title></svg>');
    const both = Promise.all([catalog.upload(bytes), catalog.upload(Buffer.from(bytes))]);
    open();
    const [a, b] = await both;
    expect([a.created, b.created]).toEqual([true, false]);
    expect(b.id).toBe(a.id);
    expect(jobs.calls).toBe(1);
  });
});

describe('a hole with movers', () => {
  // The real loader and physics: the game plays movers on the hole clock and draws them
  // itself (docs/levels.md 6d), so their layer is left out of the artwork it serves.
  test.each([
    ['windmill', ['blade-east', 'blade-south', 'blade-west', 'blade-north']],
    ['sliding-gate', ['gate', 'gate-board']],
  ])('%s: playable, its world has the movers, its artwork not', (name, ids) => {
    const bytes = new Uint8Array(
      readFileSync(new URL(`../../fixtures/levels/movers/${name}.svg`, import.meta.url)),
    );
    const checked = /** @type {any} */ (checkLevel(engines, bytes, `${name}.svg`));
    expect(checked.errors).toBeUndefined();
    expect(checked.ok).toBe(true);
    const world = JSON.parse(checked.worldText);
    expect(world.movers.length).toBeGreaterThan(0);
    const svg = sanitizeLevel(engines, bytes);
    const text = new TextDecoder().decode(bytes);
    for (const id of ids) {
      expect(text).toContain(`id="${id}"`);
      expect(svg).not.toContain(`id="${id}"`);
    }
    // The rest of the artwork is still there.
    expect(svg).toContain('id="border"');
  });
});
