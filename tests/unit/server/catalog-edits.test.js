/**
 * The catalog's designer loop: checking without storing, the edit token an upload answers,
 * replacing a level (a new version under the same id, every version playable by its own
 * address) and deleting it, on the memory store and the fake engines.
 */
import { mkdtempSync, mkdirSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createHash } from 'node:crypto';
import { createCatalog, LevelError } from '../../../server/levels/catalog.js';
import { createMemoryLevelStore } from '../../../server/store/level-store.js';
import { checkLevel, sanitizeLevel } from '../../../server/levels/prepare.js';
import { fakeEngines } from './fake-engines.js';

let dir;
beforeEach(() => {
  dir = mkdtempSync(join(tmpdir(), 'flagstick-edits-'));
  mkdirSync(join(dir, 'course'));
  writeFileSync(join(dir, 'course', 'course.json'), JSON.stringify({ holes: ['one.svg'] }));
  writeFileSync(join(dir, 'course', 'one.svg'), '<svg><title>Built in</title></svg>');
});
afterEach(() => rmSync(dir, { recursive: true, force: true }));

/** Level jobs on the fake engines whose checks also hand back an analysis of the hole. */
function analysingJobs() {
  const engines = fakeEngines();
  const jobs = {
    checks: 0,
    async prepare(bytes, fileName) {
      jobs.checks += 1;
      const checked = checkLevel(engines, bytes, fileName);
      return checked.ok ? { ...checked, analysis: { strokes: 2 } } : checked;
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

async function open({ store = createMemoryLevelStore(), maxStoredLevels = 100, jobs } = {}) {
  const catalog = await createCatalog({
    levelsDir: dir,
    store,
    engines: fakeEngines(),
    ...(jobs ? { jobs } : {}),
    maxStoredLevels,
  });
  return { catalog, store };
}

const svg = (title) => Buffer.from(`<svg><title>${title}</title></svg>`);
const sha256 = (text) => createHash('sha256').update(text).digest('hex');

/** The rejection of a promise, which must reject. */
async function refusal(promise) {
  const err = await promise.then(
    () => null,
    (e) => e,
  );
  expect(err).toBeInstanceOf(LevelError);
  return err;
}

describe('checking without storing', () => {
  test('runs the checks an upload runs, answers the analysis, and stores nothing', async () => {
    const jobs = analysingJobs();
    const { catalog, store } = await open({ jobs });
    const answer = await catalog.upload(svg('Draft'), { check: true });
    expect(answer).toEqual({
      checked: true,
      name: 'Draft',
      par: 2,
      warnings: [],
      duplicateOf: null,
      analysis: { strokes: 2 },
    });
    expect(jobs.checks).toBe(1);
    expect([await store.size(), await store.list()]).toEqual([0, []]);
    expect((await catalog.listLevels()).filter((l) => !l.builtin)).toEqual([]);
    // The real upload answers the same analysis, and stores it.
    expect(await catalog.upload(svg('Draft'))).toMatchObject({
      created: true,
      analysis: { strokes: 2 },
    });
  });

  test('refuses what the upload would refuse: an invalid file, a full store', async () => {
    const { catalog, store } = await open({ maxStoredLevels: 1 });
    const invalid = await refusal(catalog.upload(Buffer.from('<svg>BAD</svg>'), { check: true }));
    expect(invalid).toMatchObject({ code: 'TEE_MISSING', element: 'layer1' });
    await catalog.upload(svg('Only'));
    const full = await refusal(catalog.upload(svg('Another'), { check: true }));
    expect(full.code).toBe('STORE_FULL');
    // Bytes already stored would not add a level: checked, and named.
    const again = await catalog.upload(svg('Only'), { check: true });
    expect(again).toMatchObject({
      checked: true,
      duplicateOf: `u-${sha256(svg('Only')).slice(0, 16)}`,
    });
    expect(await store.size()).toBe(1);
  });
});

describe('the edit token', () => {
  test('comes once, with the upload that created the level; the store keeps only its hash', async () => {
    const { catalog, store } = await open();
    const first = await catalog.upload(svg('Mine'));
    expect(first).toMatchObject({ created: true, version: 1, editToken: expect.any(String) });
    expect(first.editToken).toMatch(/^[A-Za-z0-9_-]{43}$/);
    expect(first.versionId).toBe(first.id);
    const meta = (await store.get(first.id))?.meta;
    expect(meta?.editTokenHash).toBe(sha256(first.editToken));
    expect(JSON.stringify(await store.list())).not.toContain(first.editToken);
    // The same bytes again are a duplicate, without the token.
    const again = await catalog.upload(svg('Mine'));
    expect(again).toMatchObject({ created: false, id: first.id });
    expect(again).not.toHaveProperty('editToken');
  });

  test('two uploads of one file at once: one gets the token, the duplicate does not', async () => {
    const { catalog } = await open();
    const [a, b] = await Promise.all([catalog.upload(svg('Twice')), catalog.upload(svg('Twice'))]);
    expect([a.created, b.created]).toEqual([true, false]);
    expect(typeof a.editToken).toBe('string');
    expect(b).not.toHaveProperty('editToken');
  });

  test.each([
    ['no token', null, 'EDIT_TOKEN_MISSING'],
    ['an empty one', '', 'EDIT_TOKEN_MISSING'],
    ['another level’s', 'other', 'EDIT_TOKEN_WRONG'],
    ['a guess', 'x'.repeat(43), 'EDIT_TOKEN_WRONG'],
    ['not a token at all', '../../etc', 'EDIT_TOKEN_WRONG'],
  ])('with %s, neither replace nor delete is possible (%s)', async (_what, token, code) => {
    const { catalog, store } = await open();
    const mine = await catalog.upload(svg('Mine'));
    const other = await catalog.upload(svg('Other'));
    const given = token === 'other' ? other.editToken : token;
    expect((await refusal(catalog.replace(mine.id, given, svg('Changed')))).code).toBe(code);
    expect((await refusal(catalog.remove(mine.id, given))).code).toBe(code);
    expect((await refusal(catalog.replace(mine.id, given, svg('C'), { check: true }))).code).toBe(
      code,
    );
    expect((await store.get(mine.id))?.meta).toMatchObject({ version: 1, deleted: false });
  });

  test('a built-in hole, a version’s address and an unknown id cannot be edited', async () => {
    const { catalog } = await open();
    const mine = await catalog.upload(svg('Mine'));
    await catalog.replace(mine.id, mine.editToken, svg('Mine 2'));
    const builtin = await refusal(catalog.replace('course-one', mine.editToken, svg('X')));
    expect(builtin.code).toBe('LEVEL_NOT_EDITABLE');
    const version = await refusal(catalog.remove(`${mine.id}-v2`, mine.editToken));
    expect(version).toMatchObject({
      code: 'LEVEL_NOT_FOUND',
      message: expect.stringMatching(/version 2 of level/),
    });
    expect((await refusal(catalog.remove('u-nope', mine.editToken))).code).toBe('LEVEL_NOT_FOUND');
  });

  test('a level stored before edit tokens existed can be edited by nobody', async () => {
    const store = createMemoryLevelStore();
    await store.put(
      {
        id: 'u-old',
        sha256: 'ab'.repeat(32),
        name: 'Old',
        par: 2,
        bytes: 5,
        createdAt: '2025-01-01T00:00:00.000Z',
      },
      svg('Old'),
    );
    const { catalog } = await open({ store });
    const err = await refusal(catalog.remove('u-old', 'x'.repeat(43)));
    expect(err).toMatchObject({
      code: 'EDIT_TOKEN_WRONG',
      message: expect.stringMatching(/no edit token/),
    });
  });
});

describe('replacing a level', () => {
  test('adds a version under the same id; each version plays by its own address', async () => {
    const jobs = analysingJobs();
    const { catalog } = await open({ jobs });
    const first = await catalog.upload(svg('First'));
    const second = await catalog.replace(first.id, first.editToken, svg('Second'));
    expect(second).toMatchObject({
      created: true,
      id: first.id,
      version: 2,
      versionId: `${first.id}-v2`,
      name: 'Second',
      createdAt: first.createdAt,
      analysis: { strokes: 2 },
    });
    expect(second).not.toHaveProperty('editToken');
    const listed = (await catalog.listLevels()).filter((l) => !l.builtin);
    expect(listed).toMatchObject([
      {
        id: first.id,
        name: 'Second',
        par: 2,
        builtin: false,
        course: null,
        version: 2,
        versionId: `${first.id}-v2`,
        createdAt: first.createdAt,
        updatedAt: second.updatedAt,
      },
    ]);
    // The level id still names version 1, the content its replays and rooms were made with.
    expect((await catalog.getHole(first.id))?.name).toBe('First');
    expect((await catalog.getHole(second.versionId))?.name).toBe('Second');
    expect(JSON.parse(/** @type {string} */ (await catalog.levelJson(second.versionId))).name).toBe(
      'Second',
    );
    expect(await catalog.getHole(`${first.id}-v3`)).toBeNull();
  });

  test('the same bytes as the latest version add nothing; an invalid file or a check stores nothing', async () => {
    const { catalog, store } = await open();
    const first = await catalog.upload(svg('First'));
    const same = await catalog.replace(first.id, first.editToken, svg('First'));
    expect(same).toMatchObject({ created: false, version: 1 });
    const invalid = await refusal(
      catalog.replace(first.id, first.editToken, Buffer.from('<svg>BAD</svg>')),
    );
    expect(invalid.code).toBe('TEE_MISSING');
    const checked = await catalog.replace(first.id, first.editToken, svg('Next'), { check: true });
    expect(checked).toMatchObject({ checked: true, name: 'Next', duplicateOf: null });
    expect((await store.get(first.id))?.meta.version).toBe(1);
  });

  test('a room that chose a version keeps it: the course it resolved is that version', async () => {
    const { catalog } = await open();
    const first = await catalog.upload(svg('First'));
    const course = await catalog.resolveCourse({ holes: [first.id] });
    await catalog.replace(first.id, first.editToken, svg('Second'));
    expect(course.holes.map((h) => [h.levelId, h.name])).toEqual([[first.id, 'First']]);
    // A new course picks whichever version it names.
    const later = await catalog.resolveCourse({ holes: [`${first.id}-v2`, first.id] });
    expect(later.holes.map((h) => h.name)).toEqual(['Second', 'First']);
  });
});

describe('deleting a level', () => {
  test('takes it out of the list and of new courses; its versions stay playable by rooms that have it', async () => {
    const { catalog, store } = await open();
    const mine = await catalog.upload(svg('Mine'));
    await catalog.replace(mine.id, mine.editToken, svg('Mine 2'));
    expect(await catalog.remove(mine.id, mine.editToken)).toEqual({ id: mine.id, deleted: true });
    expect((await catalog.listLevels()).map((l) => l.id)).toEqual(['course-one']);
    expect(await store.size()).toBe(0);
    await expect(catalog.resolveCourse({ holes: [`${mine.id}-v2`] })).rejects.toMatchObject({
      code: 'UNKNOWN_LEVEL',
      field: 'course.holes[0]',
    });
    // A room rebuilt from its log (a cluster's adoption) still gets what it was playing.
    const rebuilt = await catalog.resolveCourse({ holes: [`${mine.id}-v2`] }, { deleted: true });
    expect(rebuilt.holes[0].name).toBe('Mine 2');
    expect(await catalog.sanitizedSvg(mine.id)).toMatch(/^<svg/);
    // Gone for editing: not replaced, not deleted again.
    expect((await refusal(catalog.replace(mine.id, mine.editToken, svg('X')))).code).toBe(
      'LEVEL_NOT_FOUND',
    );
    expect((await refusal(catalog.remove(mine.id, mine.editToken))).code).toBe('LEVEL_NOT_FOUND');
  });

  test('uploading its first file again brings the level back, as a new version with a new token', async () => {
    const { catalog } = await open();
    const mine = await catalog.upload(svg('Mine'));
    await catalog.replace(mine.id, mine.editToken, svg('Mine 2'));
    await catalog.remove(mine.id, mine.editToken);
    const back = await catalog.upload(svg('Mine'));
    expect(back).toMatchObject({
      created: true,
      id: mine.id,
      version: 3,
      versionId: `${mine.id}-v3`,
    });
    expect(back.editToken).not.toBe(mine.editToken);
    expect((await refusal(catalog.remove(mine.id, mine.editToken))).code).toBe('EDIT_TOKEN_WRONG');
    expect((await catalog.listLevels()).at(-1)).toMatchObject({
      id: mine.id,
      version: 3,
      name: 'Mine',
    });
  });
});
