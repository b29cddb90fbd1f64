import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { hole } from './svg.js';

const cli = fileURLToPath(new URL('../../../tools/level-check.js', import.meta.url));
const firstHole = fileURLToPath(
  new URL('../../../levels/classic/01-first-putt.svg', import.meta.url),
);
const run = (...args) =>
  spawnSync(process.execPath, [cli, ...args], { encoding: 'utf8', timeout: 20000 });

let dir;
const file = (name, text) => {
  const path = join(dir, name);
  writeFileSync(path, text);
  return path;
};
beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'level-check-'));
});
afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('node tools/level-check.js FILE.svg [--json]', () => {
  test('a valid hole: exit 0 and a readable summary', () => {
    const r = run(firstHole);
    expect(r.status).toBe(0);
    expect(r.stderr).toBe('');
    expect(r.stdout).toMatch(/01-first-putt\.svg: valid: "First Putt", par 2/);
    expect(r.stdout).toMatch(/tee +\(200, 300\), ball radius 7/);
    expect(r.stdout).toMatch(/walls +1 wall, 32 segments/);
  });

  test('--json prints exactly one object with the contract keys, in order', () => {
    const r = run(firstHole, '--json');
    expect(r.status).toBe(0);
    expect(r.stdout.trim().split('\n')).toHaveLength(1);
    const out = JSON.parse(r.stdout);
    expect(Object.keys(out)).toEqual([
      'ok',
      'name',
      'viewBox',
      'ball',
      'cup',
      'walls',
      'zones',
      'par',
      'errors',
      'warnings',
    ]);
    expect(out).toMatchObject({
      ok: true,
      name: 'First Putt',
      viewBox: [0, 0, 960, 600],
      ball: { x: 200, y: 300, r: 7 },
      cup: { x: 760, y: 300, r: 12 },
      zones: [],
      par: 2,
      errors: [],
      warnings: [],
    });
    expect(out.walls).toEqual([{ id: 'lane', segments: expect.any(Array) }]);
    for (const s of out.walls[0].segments) {
      expect(s).toHaveLength(4);
      for (const v of s) expect(typeof v).toBe('number');
    }
  });

  test('--json may come first', () => {
    expect(JSON.parse(run('--json', firstHole).stdout).ok).toBe(true);
  });

  test('an invalid hole: exit 1, every error with code, element and fix', () => {
    const bad = file(
      'bad.svg',
      hole({ cup: '<circle id="cup" cx="350" cy="100" r="3"/>', root: 'data-par="99"' }),
    );
    const r = run(bad);
    expect(r.status).toBe(1);
    expect(r.stdout).toMatch(/bad\.svg: INVALID: 2 errors, 0 warnings/);
    expect(r.stdout).toMatch(
      /error SETTING_OUT_OF_RANGE \[svg1\]: data-par="99" is out of range.*Fix: /,
    );
    expect(r.stdout).toMatch(/error CUP_TOO_SMALL \[cup\]: /);
    const json = run(bad, '--json');
    expect(json.status).toBe(1);
    const out = JSON.parse(json.stdout);
    expect(out.ok).toBe(false);
    expect(out.errors.map((e) => e.code)).toEqual(['SETTING_OUT_OF_RANGE', 'CUP_TOO_SMALL']);
    for (const e of out.errors) expect(Object.keys(e)).toEqual(['code', 'message', 'element']);
  });

  test('a file that is not a level at all is invalid, not a crash', () => {
    const r = run(file('junk.svg', '\u0000\u0001 not xml'), '--json');
    expect(r.status).toBe(1);
    expect(JSON.parse(r.stdout)).toMatchObject({
      ok: false,
      viewBox: null,
      ball: null,
      cup: null,
      walls: [],
      zones: [],
      par: null,
    });
  });

  test('warnings print too, and keep exit 0', () => {
    const r = run(file('warn.svg', hole({ root: 'data-colour="red"' })));
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(
      /warning SETTING_UNKNOWN \[svg1\]: "data-colour" is not a level setting/,
    );
  });

  test('text from the file cannot send escape sequences to the terminal', () => {
    const r = run(file('esc.svg', hole({ tee: '<rect id="x&#27;[31m" width="1" height="1"/>' })));
    expect(r.status).toBe(1);
    expect(r.stdout).not.toContain('\u001b');
    expect(r.stdout).toContain('[x?[31m]');
  });

  test.each([
    [[], /no file given/],
    [['a.svg', 'b.svg'], /one file at a time/],
    [['--yaml', 'a.svg'], /unknown option --yaml/],
    [[join('/nonexistent', 'hole.svg')], /cannot read/],
  ])('usage errors exit 2: %j', (args, message) => {
    const r = run(...args);
    expect(r.status).toBe(2);
    expect(r.stdout).toBe('');
    expect(r.stderr).toMatch(message);
  });

  test('--help prints the usage and exits 0', () => {
    const r = run('--help');
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/^Usage: node tools\/level-check\.js FILE\.svg \[--json\]/);
    expect(r.stdout).toMatch(/0 the hole is valid, 1 it is invalid, 2 usage error/);
  });
});
