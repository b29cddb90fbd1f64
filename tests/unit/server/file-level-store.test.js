import { mkdtempSync, rmSync, readdirSync, writeFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { openFileLevelStore, writeAtomically } from '../../../server/store/file-level-store.js';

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
    expect(await again.list()).toEqual([meta('u-a')]);
    expect(Buffer.from((await again.get('u-a')).svg).toString()).toBe('<svg/>');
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
