import { mkdtempSync, rmSync, readdirSync, writeFileSync, readFileSync, cpSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { openFileLevelStore, writeAtomically } from '../../../server/store/file-level-store.js';
import { content, stored } from '../../helpers/level-store-contract.js';

/** A data directory as the store wrote it before levels had versions (two real uploads). */
const OLD_DATA_DIR = fileURLToPath(new URL('../../fixtures/data-dir-v0', import.meta.url));

const meta = (id, createdAt = '2026-01-01T00:00:00.000Z') => ({
  id,
  sha256: 'ab'.repeat(32),
  name: `Level ${id}`,
  par: 3,
  bytes: 6,
  createdAt,
});

describe('the file store on disk', () => {
  let dir;
  beforeEach(() => {
    dir = mkdtempSync(join(tmpdir(), 'flagstick-store-'));
  });
  afterEach(() => rmSync(dir, { recursive: true, force: true }));

  test('survives a reopen, and writes no temporary files that stay', async () => {
    const store = await openFileLevelStore(dir);
    await store.put(meta('u-a'), Buffer.from('<svg/>'));
    expect(readdirSync(join(dir, 'levels')).sort()).toEqual(['u-a.json', 'u-a.svg']);
    const again = await openFileLevelStore(dir);
    expect(await again.list()).toEqual([stored(meta('u-a'))]);
    expect(Buffer.from((await again.get('u-a')).svg).toString()).toBe('<svg/>');
  });

  test('keeps a file per version, named by its address, and the level in one .json', async () => {
    const store = await openFileLevelStore(dir);
    await store.put(meta('u-a'), Buffer.from('<svg 1/>'));
    await store.replace('u-a', content('Two'), Buffer.from('<svg 2/>'));
    await store.replace('u-a', content('Three'), Buffer.from('<svg 3/>'));
    const levels = join(dir, 'levels');
    expect(readdirSync(levels).sort()).toEqual(['u-a-v2.svg', 'u-a-v3.svg', 'u-a.json', 'u-a.svg']);
    expect(readFileSync(join(levels, 'u-a-v3.svg'), 'utf8')).toBe('<svg 3/>');
    const doc = JSON.parse(readFileSync(join(levels, 'u-a.json'), 'utf8'));
    expect(doc.versions.map((v) => [v.version, v.name])).toEqual([
      [1, 'Level u-a'],
      [2, 'Two'],
      [3, 'Three'],
    ]);
  });

  test('at open, removes the bytes of a replace interrupted before its .json, and keeps those of a damaged one', async () => {
    const store = await openFileLevelStore(dir);
    await store.put(meta('u-a'), Buffer.from('<svg/>'));
    await store.put(meta('u-b'), Buffer.from('<svg/>'));
    await store.replace('u-b', content('Two'), Buffer.from('<svg 2/>'));
    const levels = join(dir, 'levels');
    writeFileSync(join(levels, 'u-a-v2.svg'), '<svg half/>'); // its .json never named it
    writeFileSync(join(levels, 'u-b.json'), '{ broken'); // damaged: u-b's bytes stay
    const warnings = [];
    const reopened = await openFileLevelStore(dir, {
      log: { warn: (obj) => warnings.push(obj), info: () => {} },
    });
    expect((await reopened.list()).map((m) => [m.id, m.version])).toEqual([['u-a', 1]]);
    expect(readdirSync(levels).sort()).toEqual([
      'u-a.json',
      'u-a.svg',
      'u-b-v2.svg',
      'u-b.json',
      'u-b.svg',
    ]);
    expect(warnings.map((w) => w.file)).toEqual(['u-b.json']);
  });

  test('a version whose file is missing makes its level unreadable, skipped and logged', async () => {
    const store = await openFileLevelStore(dir);
    await store.put(meta('u-a'), Buffer.from('<svg/>'));
    await store.replace('u-a', content('Two'), Buffer.from('<svg 2/>'));
    rmSync(join(dir, 'levels', 'u-a-v2.svg'));
    const warnings = [];
    const reopened = await openFileLevelStore(dir, {
      log: { warn: (obj) => warnings.push(obj), info: () => {} },
    });
    expect(await reopened.list()).toEqual([]);
    expect(warnings[0]).toMatchObject({
      file: 'u-a.json',
      err: expect.stringMatching(/version 2/),
    });
    expect(readdirSync(join(dir, 'levels')).sort()).toEqual(['u-a.json', 'u-a.svg']);
  });

  test('opens a data directory written before levels had versions, as it is, and changes no file', async () => {
    cpSync(OLD_DATA_DIR, dir, { recursive: true });
    const levels = join(dir, 'levels');
    const before = Object.fromEntries(
      readdirSync(levels).map((name) => [name, readFileSync(join(levels, name), 'utf8')]),
    );
    const warnings = [];
    const store = await openFileLevelStore(dir, {
      log: { warn: (obj) => warnings.push(obj), info: () => {} },
    });
    expect(
      (await store.list()).map((m) => [m.id, m.version, m.name, m.par, m.editTokenHash]),
    ).toEqual([
      ['u-479b31c786c888c2', 1, 'Old First', 2, null],
      ['u-c2e04908eead24a4', 1, 'Old Second', 4, null],
    ]);
    const first = await store.get('u-479b31c786c888c2');
    expect(Buffer.from(first.svg).toString()).toBe(before['u-479b31c786c888c2.svg']);
    expect(first.meta.updatedAt).toBe(first.meta.createdAt);
    expect(warnings).toEqual([]);
    const after = Object.fromEntries(
      readdirSync(levels).map((name) => [name, readFileSync(join(levels, name), 'utf8')]),
    );
    expect(after).toEqual(before);
  });

  test('at open, removes interrupted writes, skips damaged metadata, and never deletes a level', async () => {
    const store = await openFileLevelStore(dir);
    await store.put(meta('u-a'), Buffer.from('<svg/>'));
    const levels = join(dir, 'levels');
    writeFileSync(join(levels, 'u-b.svg.tmp-00ff'), 'half');
    writeFileSync(join(levels, 'u-c.svg'), '<svg/>'); // metadata never written
    writeFileSync(join(levels, 'u-d.json'), '{ broken');
    writeFileSync(join(levels, 'u-e.json'), JSON.stringify(meta('u-e'))); // its svg is missing
    const warnings = [];
    const reopened = await openFileLevelStore(dir, {
      log: { warn: (obj) => warnings.push(obj), info: () => {} },
    });
    expect((await reopened.list()).map((m) => m.id)).toEqual(['u-a']);
    expect(readdirSync(levels).sort()).toEqual(['u-a.json', 'u-a.svg', 'u-d.json', 'u-e.json']);
    expect(warnings.map((w) => w.file).sort()).toEqual(['u-d.json', 'u-e.json']);
  });

  test('refuses an id that is not a safe file name', async () => {
    const store = await openFileLevelStore(dir);
    await expect(store.put(meta('../evil'), Buffer.from('x'))).rejects.toThrow(/bad level id/);
  });

  test('writeAtomically replaces the file whole and leaves no temporary file', async () => {
    const path = join(dir, 'x.json');
    await writeAtomically(path, Buffer.from('one'));
    await writeAtomically(path, Buffer.from('two'));
    expect(readFileSync(path, 'utf8')).toBe('two');
    expect(readdirSync(dir)).toEqual(['x.json']);
  });
});
