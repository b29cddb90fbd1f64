import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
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
      'analysis',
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

  test('a hole with a windmill: the summary counts the movers, --json lists them after the zones', () => {
    const windmill = fileURLToPath(
      new URL('../../fixtures/levels/movers/windmill.svg', import.meta.url),
    );
    const text = run(windmill, '--no-analysis');
    expect(text.status).toBe(0);
    expect(text.stdout).toMatch(/movers +1 mover \(1 rotate, 0 slide\), 16 segments/);
    const r = run(windmill, '--json', '--no-analysis');
    expect(r.status).toBe(0);
    const out = JSON.parse(r.stdout);
    expect(Object.keys(out)).toEqual([
      'ok',
      'name',
      'viewBox',
      'ball',
      'cup',
      'walls',
      'zones',
      'movers',
      'par',
      'errors',
      'warnings',
    ]);
    expect(out.movers).toEqual([
      {
        id: 'windmill',
        segments: expect.any(Array),
        motion: { kind: 'rotate', pivot: [240, 100], periodS: 4, phase: 0 },
      },
    ]);
    expect(out.movers[0].segments).toHaveLength(16);
  });

  test('--json has the analysis: the contract keys, and its proofs as shot vectors', () => {
    const { analysis } = JSON.parse(run(firstHole, '--json').stdout);
    expect(Object.keys(analysis)).toEqual([
      'holeInOne',
      'minStrokes',
      'solvable',
      'expectedStrokes',
      'suggestedPar',
      'difficulty',
      'budget',
    ]);
    expect(Object.keys(analysis.holeInOne)).toEqual(['possible', 'fraction', 'shot']);
    expect(analysis.holeInOne.possible).toBe(true);
    expect(Object.keys(analysis.holeInOne.shot)).toEqual(['vx', 'vy']);
    expect(analysis.minStrokes.strokes).toBe(analysis.minStrokes.shots.length);
    expect(analysis.solvable).toBe('yes');
    expect(Object.keys(analysis.expectedStrokes)).toEqual(['mean', 'low', 'high']);
    expect(Number.isInteger(analysis.suggestedPar)).toBe(true);
    expect([1, 2, 3, 4, 5]).toContain(analysis.difficulty);
    expect(Object.keys(analysis.budget)).toEqual(['shotsSimulated', 'ms']);
    expect(analysis.budget.shotsSimulated).toBeGreaterThan(0);
  });

  test('the readable report has the analysis; --no-analysis leaves it out, in both forms', () => {
    expect(run(firstHole).stdout).toMatch(
      /analysis \d+ shots simulated in \d+ ms\n {4}hole in one {2}yes, from [\d.]+ % of the aim space, e\.g\. \(-?[\d.]+, -?[\d.]+\)\n {4}fewest {7}1 /,
    );
    const plain = run(firstHole, '--no-analysis');
    expect(plain.status).toBe(0);
    expect(plain.stdout).not.toMatch(/analysis/);
    const json = JSON.parse(run(firstHole, '--json', '--no-analysis').stdout);
    expect(Object.keys(json)).not.toContain('analysis');
    expect(json.ok).toBe(true);
  });

  test('the analysis warns: a par far from the suggestion, with what it found', () => {
    const path = file('par-9.svg', hole({ root: 'data-par="9"' }));
    const out = JSON.parse(run(path, '--json').stdout);
    expect(out.ok).toBe(true);
    const unfair = out.warnings.find((w) => w.code === 'PAR_UNFAIR');
    expect(unfair.message).toMatch(/^Par 9 is \d+ strokes from the suggested par \d+: /);
    expect(unfair.element).toBeNull();
    const text = run(path);
    expect(text.status).toBe(0);
    expect(text.stdout).toMatch(/warning PAR_UNFAIR: Par 9 is/);
  });

  test('an invalid hole has no analysis (null), unless its cup is proved unreachable', () => {
    const broken = JSON.parse(run(file('no-cup.svg', hole({ cup: null })), '--json').stdout);
    expect(broken.analysis).toBeNull();
    const walls =
      '<rect id="border" x="10" y="10" width="380" height="180"/>' +
      '<rect id="box" x="320" y="70" width="60" height="60"/>';
    const boxed = run(file('boxed.svg', hole({ walls })), '--json');
    expect(boxed.status).toBe(1);
    expect(JSON.parse(boxed.stdout).analysis.solvable).toBe('no');
  });

  test('--heatmap OUT.svg draws the tee scan; a bad path is exit 2 naming it', () => {
    const out = join(dir, 'heat.svg');
    const r = run(firstHole, '--heatmap', out);
    expect(r.status).toBe(0);
    const svg = readFileSync(out, 'utf8');
    expect(svg).toMatch(/^<svg xmlns="http:\/\/www\.w3\.org\/2000\/svg"/);
    // 360 directions by 24 powers: a cell each, the aces outlined again.
    const chart = svg.match(/<g data-part="chart"[^>]*>(.*?)<\/g>/)[1];
    expect(chart.match(/<path /g)).toHaveLength(360 * 24);
    const aces = svg.match(/<g data-part="aces"[^>]*>(.*?)<\/g>/)[1];
    expect(aces.match(/<path /g).length).toBeGreaterThan(0);
    expect(svg).not.toMatch(/First Putt/); // nothing from the file
    const bad = run(firstHole, '--heatmap', join(dir, 'no-such-dir', 'heat.svg'));
    expect(bad.status).toBe(2);
    expect(bad.stderr).toMatch(/cannot write .*no-such-dir/);
    expect(run(firstHole, '--heatmap').status).toBe(2);
    const both = run(firstHole, '--heatmap', out, '--no-analysis');
    expect(both.status).toBe(2);
    expect(both.stderr).toMatch(/--heatmap needs the analysis/);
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
    expect(r.stdout).toMatch(
      /^Usage: node tools\/level-check\.js FILE\.svg \[--json\] \[--no-analysis\] \[--heatmap OUT\.svg\]/,
    );
    expect(r.stdout).toMatch(/0 the hole is valid, 1 it is invalid, 2 usage error/);
  });
});
