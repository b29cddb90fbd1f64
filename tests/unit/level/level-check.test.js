import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { LIMITS } from '../../../shared/level/index.js';
import { readAtMost } from '../../../tools/level-check.js';
import { arcBomb } from '../../fixtures/levels/hostile.js';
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

  test('a path of huge arcs (millions of segments once flattened) is invalid, with valid JSON, not a crash', () => {
    // Before the budget reached the flattening this ran for 18 s, took 2.9 GB and printed
    // 387 MB (or died in JSON.stringify with more arcs).
    const r = run(file('arc-bomb.svg', arcBomb(60, 3600)), '--json');
    expect(r.status).toBe(1);
    expect(r.stderr).toBe('');
    const out = JSON.parse(r.stdout);
    expect(out.ok).toBe(false);
    // 3600 filled circles of radius 60 in one path are also far too costly to paint.
    expect(out.errors).toEqual([
      expect.objectContaining({ code: 'TOO_MANY_SEGMENTS', element: 'bomb' }),
      expect.objectContaining({ code: 'RENDER_BUDGET_EXCEEDED', element: 'bomb' }),
    ]);
    expect(out.walls.map((w) => w.id)).toEqual(['border']);
    const text = run(file('arc-fine.svg', arcBomb(900, 3000)));
    expect(text.status).toBe(1);
    expect(text.stdout).toMatch(
      /error CURVE_TOO_FINE \[bomb\]: Path "bomb" in layer "walls" has an arc too large for the ball/,
    );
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

  test('a PNG saved by mistake is named as a PNG, in the report and in --json', () => {
    const png = fileURLToPath(new URL('../../fixtures/not-svg/hole.png', import.meta.url));
    const text = run(png);
    expect(text.status).toBe(1);
    expect(text.stdout).toMatch(/hole\.png: INVALID: 1 error, 0 warnings\n/);
    expect(text.stdout).toContain(
      '  error FILE_NOT_SVG: This is a PNG image, not an SVG drawing. Fix: Save your hole from Inkscape as SVG.\n',
    );
    const json = JSON.parse(run(png, '--json').stdout);
    expect(json.errors.map((e) => e.code)).toEqual(['FILE_NOT_SVG']);
  });

  test('warnings print too, and keep exit 0', () => {
    const r = run(file('warn.svg', hole({ root: 'data-colour="red"' })));
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(
      /warning SETTING_UNKNOWN \[svg1\]: "data-colour" is not a level setting/,
    );
  });

  test('text from the file cannot send escape sequences to the terminal', () => {
    // ESC itself (&#27;) is not XML; the one-character CSI (U+009B) and DEL are.
    const r = run(
      file('esc.svg', hole({ tee: '<rect id="x&#x9b;31m&#x7f;" width="1" height="1"/>' })),
    );
    expect(r.status).toBe(1);
    expect(r.stdout).not.toMatch(/[\u007f-\u009f]/);
    expect(r.stdout).toContain('[x?31m?]');
    const esc = run(
      file('esc2.svg', hole({ tee: '<rect id="x&#27;[31m" width="1" height="1"/>' })),
    );
    expect(esc.status).toBe(1);
    expect(esc.stdout).not.toContain('\u001b');
    expect(esc.stdout).toMatch(
      /error INVALID_CHARACTER: The file refers to the character U\+001B \(&#27;\)/,
    );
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

  test('a device that never ends (/dev/zero) is too large after 512 KB, not read to the end', () => {
    // Reading the whole of /dev/zero first would never finish (or run out of memory).
    const r = run('/dev/zero', '--json');
    expect(r.status).toBe(1);
    const out = JSON.parse(r.stdout);
    expect(out.ok).toBe(false);
    expect(out.errors).toEqual([
      expect.objectContaining({ code: 'FILE_TOO_LARGE', element: null }),
    ]);
    expect(out.errors[0].message).toMatch(/larger than the limit of 512 KB/);
  });

  test('a regular file over the limit: only limit + 1 bytes are read, and its size is reported', () => {
    const big = file(
      'big.svg',
      hole({ layers: `<desc>${'x'.repeat(3 * LIMITS.maxBytes)}</desc>` }),
    );
    const read = readAtMost(big, LIMITS.maxBytes);
    expect(read.bytes.length).toBe(LIMITS.maxBytes + 1);
    expect(read.totalBytes).toBeGreaterThan(3 * LIMITS.maxBytes);
    const r = run(big);
    expect(r.status).toBe(1);
    expect(r.stdout).toMatch(/error FILE_TOO_LARGE: The file is 15\d\d KB; the limit is 512 KB\./);
    // A file within the limit is read whole.
    const small = readAtMost(firstHole, LIMITS.maxBytes);
    expect(small.totalBytes).toBe(small.bytes.length);
    expect(small.bytes.toString('utf8')).toMatch(/<\/svg>\s*$/);
  });

  test.each([
    ['a valid hole', () => hole(), 0, /valid: "Test hole"/],
    [
      '600 KB',
      () => 'x'.repeat(600 * 1024),
      1,
      /FILE_TOO_LARGE: The file is larger than the limit/,
    ],
  ])('a named pipe holding %s is read like a file', async (_what, content, status, output) => {
    const fifo = join(dir, `fifo-${status}`);
    expect(spawnSync('mkfifo', [fifo]).status).toBe(0);
    // cat writes into the pipe from its own process (it blocks until the checker opens it, and
    // dies of SIGPIPE if the checker stops reading early).
    const feeder = spawn('sh', ['-c', 'cat > "$1"', 'sh', fifo], {
      stdio: ['pipe', 'ignore', 'ignore'],
    });
    feeder.stdin.on('error', () => {});
    feeder.stdin.end(content());
    const r = await new Promise((resolve) => {
      const child = spawn(process.execPath, [cli, fifo], { stdio: ['ignore', 'pipe', 'ignore'] });
      let stdout = '';
      child.stdout.on('data', (d) => {
        stdout += d;
      });
      child.once('exit', (code) => resolve({ status: code, stdout }));
    });
    feeder.kill();
    expect(r.status).toBe(status);
    expect(r.stdout).toMatch(output);
  });

  test('--help prints the usage and exits 0', () => {
    const r = run('--help');
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/^Usage: node tools\/level-check\.js FILE\.svg \[--json\]/);
    expect(r.stdout).toMatch(/0 the hole is valid, 1 it is invalid, 2 usage error/);
  });
});
