import { mkdtempSync, mkdirSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createCatalog, UploadError } from '../../../server/levels/catalog.js';
import { createMemoryLevelStore } from '../../../server/store/level-store.js';
import { fakeEngines } from './fake-engines.js';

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
    expect(catalog.listLevels()).toEqual([
      {
        id: 'classic-course-01-start',
        name: 'Start',
        par: 2,
        builtin: true,
        course: 'classic-course',
      },
      { id: 'classic-course-02', name: 'Second', par: 4, builtin: true, course: 'classic-course' },
    ]);
    expect(logs.map((l) => l.event).sort()).toEqual(['builtin_invalid', 'builtin_unreadable']);
    const course = catalog.defaultCourse();
    expect(course?.holes.map((h) => h.levelId)).toEqual([
      'classic-course-01-start',
      'classic-course-02',
    ]);
    expect(course?.holes[0].physics.tee).toEqual({ x: 50, y: 100 });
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
    [{ id: 'nope' }, 'UNKNOWN_LEVEL', 'course.id'],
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
    expect(store.size).toBe(1);
    expect((await catalog.getHole(first.id))?.name).toBe('Mine');
    expect(catalog.listLevels().at(-1)).toMatchObject({ id: first.id, builtin: false });
    expect(await catalog.sanitizedSvg(first.id)).toMatch(/^<svg/);
  });

  test('refuses an invalid level with 400 and the loader first error', async () => {
    const catalog = await open();
    const err = await catalog.upload(Buffer.from('<svg>BAD</svg>')).catch((e) => e);
    expect(err).toBeInstanceOf(UploadError);
    expect(err).toMatchObject({ status: 400, code: 'TEE_MISSING', element: 'layer1' });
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
      status: 400,
      code: 'PHYSICS_DEFINITION',
    });
  });

  test('answers 507 once the store holds its maximum', async () => {
    const catalog = await open(createMemoryLevelStore(), 1);
    await catalog.upload(Buffer.from('<svg>1</svg>'));
    await expect(catalog.upload(Buffer.from('<svg>2</svg>'))).rejects.toMatchObject({
      status: 507,
      code: 'STORE_FULL',
    });
  });
});
