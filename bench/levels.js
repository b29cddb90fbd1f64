#!/usr/bin/env node
/**
 * Level loading against its budget (issue 4): `npm run bench:levels`.
 *
 * Every hostile input must get a clear error, or be stripped, in under 1 s. Timed here: every
 * case of tests/fixtures/levels/hostile.js (the issue's list and the stress cases), every
 * built-in hole of levels/classic and levels/template.svg, with a minimal valid hole as the
 * baseline, each
 *   - in this process: loadLevel (which includes the sanitizer's report) and sanitizeSvg (what
 *     the display gets), in ROUNDS interleaved rounds; the first round is the first call on
 *     that input (code compiled for earlier cases, not for this one), the others give the
 *     least time; CPU time (process.cpuUsage) beside wall time, since the machine is shared;
 *   - through the CLI in a fresh process (`node tools/level-check.js FILE --json`), which pays
 *     Node's start-up and runs everything cold: the least wall and CPU time (/usr/bin/time) of
 *     CLI_RUNS runs, with the exit code and the first error code checked against the fixture;
 *   - the route checks (shared/level/reach.js) alone, on every case that reaches them: the
 *     time per unit of their work budget (MAX_WORK), which the budget's size rests on;
 *   - time against input size (tests/fixtures/levels/nesting.js): each hostile construct nested
 *     or repeated 10 to 100,000 times, the answer at the real limits and the least CPU time of
 *     loadLevel and sanitizeSvg with the size and element limits lifted (so that the largest
 *     are timed on the construct, not refused by a count), in time per kilobyte at each
 *     tenfold step, and the CLI's cold time at the real limits.
 * The server checks an upload (loadLevel) and sanitizes it (sanitizeSvg) as separate jobs on
 * pooled worker threads, each with its own time limit, so a case's cost is the worst of its
 * first in-process load, first in-process sanitize and least CLI run. Each of those is taken
 * as the lesser of its wall time and its CPU time: the main thread's time is at most both (the
 * wall time also counts waiting for a core on this shared machine; the CPU time also counts
 * V8's compiler and GC helper threads, which run beside the main thread), and on an idle
 * machine the wall time is the main thread's. A case within 0.3 s of the 1 s budget is
 * flagged.
 * Writes docs/bench/levels.md. Exits 1 when a case gives the wrong answer.
 *   node bench/levels.js [--quick]   (--quick: one round and one CLI run, to a temp dir)
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { cpus, loadavg, platform, release, tmpdir, totalmem } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadLevel, sanitizeSvg } from '../shared/level/index.js';
import { checkRoutes, routeScene } from '../shared/level/reach.js';
import { MAX_WORK } from '../shared/level/route-grid.js';
import { parseXml } from '../shared/level/xml-xmldom.js';
import { HOSTILE, holeWith } from '../tests/fixtures/levels/hostile.js';
import { NESTING, NESTING_DEPTHS } from '../tests/fixtures/levels/nesting.js';
import { RENDER_SECTION, sectionOf, withSection } from './sections.js';

const QUICK = process.argv.includes('--quick');
const ROUNDS = QUICK ? 1 : 5;
const CLI_RUNS = QUICK ? 1 : 3;
const BUDGET_MS = 1000;
const MARGIN_MS = 300;
const ROOT = fileURLToPath(new URL('../', import.meta.url));
const OUT_DIR = QUICK ? join(tmpdir(), 'flagstick-bench') : join(ROOT, 'docs', 'bench');

/**
 * @typedef {{ name: string, group: 'baseline' | 'hostile' | 'built-in', text: string,
 *   error: string | null | undefined, warning?: string }} Case
 *   error: the first error code expected (null: none; undefined: not checked)
 */

/** @returns {Case[]} */
function cases() {
  const course = JSON.parse(readFileSync(join(ROOT, 'levels/classic/course.json'), 'utf8'));
  const builtIn = [
    ...course.holes.map((/** @type {{ file: string }} */ h) => `levels/classic/${h.file}`),
    'levels/template.svg',
  ];
  return [
    { name: 'minimal valid hole', group: 'baseline', text: holeWith(), error: null },
    ...HOSTILE.map((c) => ({
      name: c.name,
      group: /** @type {const} */ ('hostile'),
      text: c.text(),
      error: c.error,
      warning: c.warning,
    })),
    ...builtIn.map((file) => ({
      name: file,
      group: /** @type {const} */ ('built-in'),
      text: readFileSync(join(ROOT, file), 'utf8'),
      error: file.endsWith('template.svg') ? undefined : null,
    })),
  ];
}

const cpuMs = () => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
};

/**
 * Wall and CPU milliseconds of one call.
 * @template T
 * @param {() => T} f
 * @returns {{ wallMs: number, cpuMs: number, value: T }}
 */
function timed(f) {
  const c0 = cpuMs();
  const t0 = performance.now();
  const value = f();
  return { wallMs: performance.now() - t0, cpuMs: cpuMs() - c0, value };
}

/**
 * Whether a loaded level is the answer the case expects; a reason when not.
 * @param {Case} c
 * @param {import('../shared/level/load.js').Level} level
 * @returns {string | null}
 */
function wrongAnswer(c, level) {
  if (c.error === undefined) return null;
  const first = level.errors[0]?.code ?? null;
  if (first !== c.error) return `first error ${first}, expected ${c.error}`;
  if (c.warning && !level.warnings.some((w) => w.code === c.warning)) {
    return `no ${c.warning} warning`;
  }
  return null;
}

/**
 * @param {Case[]} all
 */
function inProcess(all) {
  const rows = all.map(() => ({
    firstLoad: { wallMs: 0, cpuMs: 0 },
    firstSanitize: { wallMs: 0, cpuMs: 0 },
    load: { wallMs: Infinity, cpuMs: Infinity },
    sanitize: { wallMs: Infinity, cpuMs: Infinity },
    /** @type {string | null} */
    wrong: null,
    /** @type {import('../shared/level/load.js').Level | null} */
    level: null,
  }));
  for (let round = 0; round < ROUNDS; round += 1) {
    all.forEach((c, k) => {
      const row = rows[k];
      const load = timed(() => loadLevel(c.text, { parseXml, fileName: 'bench.svg' }));
      const sanitize = timed(() => {
        try {
          return sanitizeSvg(c.text, { parseXml });
        } catch (err) {
          return /** @type {any} */ (err).code ?? 'threw';
        }
      });
      if (round === 0) {
        row.firstLoad = load;
        row.firstSanitize = sanitize;
        row.level = load.value;
        row.wrong = wrongAnswer(c, load.value);
      }
      for (const [key, t] of /** @type {const} */ ([
        ['load', load],
        ['sanitize', sanitize],
      ])) {
        row[key].wallMs = Math.min(row[key].wallMs, t.wallMs);
        row[key].cpuMs = Math.min(row[key].cpuMs, t.cpuMs);
      }
    });
  }
  return rows;
}

/**
 * The least of CLI_RUNS fresh `level-check --json` processes, checked against the case.
 * @param {Case} c
 * @param {string} dir
 */
function cli(c, dir) {
  const file = join(dir, 'case.svg');
  writeFileSync(file, c.text);
  let best = { wallMs: Infinity, cpuMs: Infinity };
  /** @type {string | null} */
  let wrong = null;
  for (let run = 0; run < CLI_RUNS; run += 1) {
    const out = spawnSync(
      '/usr/bin/time',
      ['-f', '%e %U %S', process.execPath, join(ROOT, 'tools/level-check.js'), file, '--json'],
      { encoding: 'utf8', maxBuffer: 64 * 1024 * 1024 },
    );
    const [wallS, userS, sysS] = out.stderr.trim().split('\n').pop().split(' ').map(Number);
    best = {
      wallMs: Math.min(best.wallMs, wallS * 1000),
      cpuMs: Math.min(best.cpuMs, (userS + sysS) * 1000),
    };
    let level;
    try {
      level = JSON.parse(out.stdout);
    } catch {
      wrong = `exit ${out.status}, no JSON on stdout`;
      continue;
    }
    const expectedExit = level.ok ? 0 : 1;
    if (out.status !== expectedExit) wrong = `exit ${out.status} for ok ${level.ok}`;
    else wrong = wrong ?? wrongAnswer(c, level);
  }
  return { ...best, wrong };
}

/**
 * checkRoutes alone on a level that reached it: ms per 10^6 units of work, least of ROUNDS.
 * @param {import('../shared/level/load.js').Level} level
 */
function routes(level) {
  if (!level.ok || !level.ball || !level.cup || !level.viewBox) return null;
  const scene = routeScene(level);
  let best = Infinity;
  let result = checkRoutes(scene);
  for (let round = 0; round < ROUNDS; round += 1) {
    const t = timed(() => checkRoutes(scene));
    best = Math.min(best, t.cpuMs);
    result = t.value;
  }
  return { cpuMs: best, work: result.work, open: result.open, cup: result.cup };
}

/**
 * Where a cold process spends its time on one file: Node's start and the imports, then the
 * loader's phases (parse, DOM walk, the sanitizer's report, and the rest: geometry, placement,
 * route checks), CPU ms, the least of CLI_RUNS fresh processes.
 * @param {string} text
 * @param {string} dir
 * @returns {Record<string, number>}
 */
function coldPhases(text, dir) {
  const file = join(dir, 'phases.svg');
  writeFileSync(file, text);
  const url = (/** @type {string} */ path) => new URL(path, new URL('file://' + ROOT)).href;
  const script = `
    const cpu = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; };
    const started = cpu();
    const { parseXml } = await import(${JSON.stringify(url('shared/level/xml-xmldom.js'))});
    const { readDocument } = await import(${JSON.stringify(url('shared/level/parse.js'))});
    const { sanitizeDocument } = await import(${JSON.stringify(url('shared/level/sanitize.js'))});
    const { loadLevel, LIMITS } = await import(${JSON.stringify(url('shared/level/index.js'))});
    const { readFileSync } = await import('node:fs');
    const out = { 'Node start': started, imports: cpu() - started };
    const text = readFileSync(process.argv[1], 'utf8');
    const time = (key, f) => { const t = cpu(); const v = f(); out[key] = cpu() - t; return v; };
    const mode = process.argv[2];
    if (mode === 'load') time('loadLevel', () => loadLevel(text, { parseXml }));
    else {
      const doc = time('parse (xmldom)', () => parseXml(text));
      time('DOM walk', () => readDocument(doc, LIMITS));
      time("sanitizer's report", () => sanitizeDocument(doc));
    }
    console.log(JSON.stringify(out));`;
  /** @type {Record<string, number>} */
  const best = {};
  for (const mode of ['phases', 'load']) {
    for (let run = 0; run < CLI_RUNS; run += 1) {
      const out = spawnSync(process.execPath, ['--input-type=module', '-e', script, file, mode], {
        encoding: 'utf8',
      });
      for (const [key, v] of Object.entries(JSON.parse(out.stdout))) {
        best[key] = Math.min(best[key] ?? Infinity, v);
      }
    }
  }
  const parts = best['parse (xmldom)'] + best['DOM walk'] + best["sanitizer's report"];
  const whole = best.loadLevel;
  delete best.loadLevel;
  return {
    ...best,
    'geometry, placement, route checks': Math.max(0, whole - parts),
    'loadLevel in all': whole,
  };
}

/**
 * The main thread's time is at most both the wall time and the process's CPU time.
 * @param {{ wallMs: number, cpuMs: number }} t
 */
const mainThreadMs = (t) => Math.min(t.wallMs, t.cpuMs);

const ms = (/** @type {number} */ v) => (v < 10 ? v.toFixed(1) : Math.round(v).toString());

/**
 * The size and element limits lifted for the time-against-size rows: room for 100,000 of each
 * construct, so that the largest are timed on the construct, not refused by a count.
 */
const LIFTED = { maxBytes: 8 * 1024 * 1024, maxElements: 200000 };

/**
 * Each construct at each depth: the answer and the CLI's time at the real limits, and the least
 * CPU time of ROUNDS loads and sanitizes with the size limit lifted.
 * @param {string} dir
 */
function nesting(dir) {
  return NESTING.map((construct) => ({
    construct,
    rows: NESTING_DEPTHS.map((n) => {
      const text = construct.text(n);
      const level = loadLevel(text, { parseXml });
      const code =
        level.errors[0]?.code ?? (level.warnings[0] ? `(${level.warnings[0].code})` : 'ok');
      let loadMs = Infinity;
      let sanitizeMs = Infinity;
      for (let round = 0; round < ROUNDS; round += 1) {
        loadMs = Math.min(loadMs, timed(() => loadLevel(text, { parseXml, limits: LIFTED })).cpuMs);
        const s = timed(() => {
          try {
            return sanitizeSvg(text, { parseXml, limits: LIFTED });
          } catch (err) {
            return /** @type {any} */ (err).code;
          }
        });
        sanitizeMs = Math.min(sanitizeMs, s.cpuMs);
      }
      const lifted = loadLevel(text, { parseXml, limits: LIFTED }).errors[0]?.code ?? 'ok';
      const run = cli(
        { name: construct.name, group: 'hostile', text, error: level.errors[0]?.code ?? null },
        dir,
      );
      return { n, bytes: Buffer.byteLength(text), code, lifted, loadMs, sanitizeMs, cli: run };
    }),
  }));
}

function main() {
  const all = cases();
  const load0 = loadavg();
  const started = new Date();
  const rows = inProcess(all);
  const dir = mkdtempSync(join(tmpdir(), 'flagstick-levels-'));
  const cliRows = all.map((c) => cli(c, dir));
  rmSync(dir, { recursive: true, force: true });
  const routeRows = rows.map((r) => (r.level ? routes(r.level) : null));
  const nestDir = mkdtempSync(join(tmpdir(), 'flagstick-levels-'));
  const nestRows = nesting(nestDir);
  rmSync(nestDir, { recursive: true, force: true });
  const load1 = loadavg();

  const baseline = cliRows[0];
  const verdicts = all.map((c, k) => {
    const r = rows[k];
    return {
      worstMs: Math.max(...[r.firstLoad, r.firstSanitize, cliRows[k]].map(mainThreadMs)),
      worstWallMs: Math.max(r.firstLoad.wallMs, r.firstSanitize.wallMs, cliRows[k].wallMs),
    };
  });
  const slowest = (/** @type {'worstMs' | 'worstWallMs'} */ key) =>
    verdicts.reduce((a, v, k) => (v[key] > verdicts[a][key] ? k : a), 0);
  const worst = slowest('worstMs');
  const worstWall = slowest('worstWallMs');
  const close = all.filter((_, k) => verdicts[k].worstMs > BUDGET_MS - MARGIN_MS);
  const overWall = all.filter((_, k) => verdicts[k].worstWallMs > BUDGET_MS);
  const phaseDir = mkdtempSync(join(tmpdir(), 'flagstick-levels-'));
  const phases = coldPhases(all[worst].text, phaseDir);
  rmSync(phaseDir, { recursive: true, force: true });
  const warmLoad = Math.max(...rows.map((r) => r.load.cpuMs));
  const warmSanitize = Math.max(...rows.map((r) => r.sanitize.cpuMs));
  const wrong = all
    .map((c, k) => [c.name, rows[k].wrong ?? cliRows[k].wrong])
    .filter(([, w]) => w !== null);
  for (const { construct, rows: nr } of nestRows) {
    for (const r of nr) if (r.cli.wrong) wrong.push([`${construct.name} ×${r.n}`, r.cli.wrong]);
  }
  const slowestCli = Math.max(
    ...nestRows.flatMap(({ rows: nr }) => nr.map((r) => mainThreadMs(r.cli))),
  );
  /** Per construct, the largest ratio of time per byte between a size and the next (10x). */
  const worstStep = (/** @type {typeof nestRows[number]['rows']} */ nr) => {
    let worst = 0;
    for (let k = 1; k < nr.length; k += 1) {
      const prev = (nr[k - 1].loadMs + nr[k - 1].sanitizeMs) / nr[k - 1].bytes;
      const here = (nr[k].loadMs + nr[k].sanitizeMs) / nr[k].bytes;
      // Below a millisecond, CPU time is mostly clock granularity and start-up: not a step.
      if (nr[k].loadMs + nr[k].sanitizeMs >= 1) worst = Math.max(worst, here / prev);
    }
    return worst;
  };
  const steepest = Math.max(...nestRows.map(({ rows: nr }) => worstStep(nr)));

  const cpu = cpus();
  const lines = [
    '# Level loading: every hostile input and built-in hole against the 1 s budget',
    '',
    `Command: \`npm run bench:levels\` (\`node bench/levels.js\`), ${started.toISOString().slice(0, 16).replace('T', ' ')} UTC.`,
    `Machine: ${cpu[0]?.model ?? 'unknown CPU'}, ${cpu.length} cores, ${Math.round(totalmem() / 2 ** 30)} GiB, ${platform()} ${release()}, Node ${process.version}; load average ${load0[0].toFixed(1)} at the start, ${load1[0].toFixed(1)} at the end (the machine is shared: wall times include waiting for a core, CPU times do not).`,
    '',
    `**Verdict:** the slowest case is "${all[worst].name}" at ${ms(verdicts[worst].worstMs)} ms, a margin of ${ms(BUDGET_MS - verdicts[worst].worstMs)} ms under the ${BUDGET_MS} ms budget. ${close.length === 0 ? `No case is within ${MARGIN_MS} ms of it.` : `Within ${MARGIN_MS} ms of it: ${close.map((c) => `"${c.name}"`).join(', ')}.`} Warm (a pooled worker that has loaded files before: the least of the rounds), no load takes more than ${ms(warmLoad)} ms and no sanitize more than ${ms(warmSanitize)} ms.`,
    '',
    `**Wall time on this machine:** the slowest is "${all[worstWall].name}" at ${ms(verdicts[worstWall].worstWallMs)} ms; ${overWall.length === 0 ? 'none is over the budget.' : `over the budget: ${overWall.map((c) => `"${c.name}"`).join(', ')}, while waiting for a core (compare the CPU times).`}`,
    '',
    `${wrong.length === 0 ? 'Every case gave the expected answer (first error code, or the warning of what was stripped) in-process and through the CLI, with the right exit code.' : `WRONG ANSWERS: ${wrong.map(([n, w]) => `"${n}": ${w}`).join('; ')}.`}`,
    '',
    'Columns, all in milliseconds:',
    '',
    '- **first load** and **first sanitize**: the first `loadLevel` and `sanitizeSvg` call on that input in this process, wall time (CPU time in brackets);',
    `- **load**, **sanitize**: the least of ${ROUNDS} interleaved rounds, CPU time;`,
    `- **level-check**: the least of ${CLI_RUNS} fresh \`node tools/level-check.js FILE --json\` processes, wall time (CPU time in brackets), Node's start-up included (most of the baseline's);`,
    '- **× baseline**: level-check CPU time over that of the minimal valid hole;',
    "- **worst**: the largest of first load, first sanitize and level-check, each the lesser of its wall and CPU time (an upper bound of the main thread's time: the wall time also counts waiting for a core, the CPU time V8's helper threads), which is what the budget is checked against (the server runs the check and the sanitizer as separate jobs); the largest wall time in brackets.",
    '',
    '| group | case | first error (or warning) | first load | first sanitize | load | sanitize | level-check | × baseline | worst |',
    '| ----- | ---- | ------------------------ | ---------: | -------------: | ---: | -------: | ----------: | ---------: | ----: |',
  ];
  all.forEach((c, k) => {
    const r = rows[k];
    const level = r.level;
    const code = level?.errors[0]?.code ?? (c.warning ? `(${c.warning})` : '—');
    lines.push(
      `| ${c.group} | ${c.name.replace(/\|/g, '\\|').replace(/</g, '&lt;')} | \`${code}\` | ${ms(r.firstLoad.wallMs)} (${ms(r.firstLoad.cpuMs)}) | ${ms(r.firstSanitize.wallMs)} (${ms(r.firstSanitize.cpuMs)}) | ${ms(r.load.cpuMs)} | ${ms(r.sanitize.cpuMs)} | ${ms(cliRows[k].wallMs)} (${ms(cliRows[k].cpuMs)}) | ${(cliRows[k].cpuMs / baseline.cpuMs).toFixed(2)} | ${ms(verdicts[k].worstMs)} (${ms(verdicts[k].worstWallMs)}) |`,
    );
  });
  // The route checks of every built-in hole and of the cases that stress them; the other
  // hostile cases that reach them are the minimal hole plus stripped artwork.
  const measured = all
    .map((c, k) => ({ c, r: routeRows[k] }))
    .filter(
      ({ c, r }) => r !== null && r.work > 0 && (c.group !== 'hostile' || /route/.test(c.name)),
    );
  lines.push(
    '',
    `## Where the time goes: "${all[worst].name}", cold`,
    '',
    `CPU ms in a fresh process, the least of ${CLI_RUNS} (the phases are timed one by one, and the rest is loadLevel as a whole less them):`,
    '',
    '| phase | CPU ms |',
    '| ----- | -----: |',
    ...Object.entries(phases).map(([key, v]) => `| ${key} | ${ms(v)} |`),
    '',
    'The same file warm takes the "load" column above: most of the cold cost is compiling and warming up the code, and growing the heap for the DOM (xmldom builds every element, attribute and text node as objects), most of which a pooled server worker, warm from earlier files, does not pay again.',
    '',
    '## The route checks',
    '',
    `The route checks (shared/level/reach.js) stop at a work budget of ${MAX_WORK.toLocaleString('en')} units (cells tested against a segment, plus a few passes per cell of each grid) and then claim nothing. Their CPU time alone, least of ${ROUNDS}, on every case that reaches them:`,
    '',
    '| case | open | cup | work | CPU ms | ns per unit |',
    '| ---- | ---- | --- | ---: | -----: | ----------: |',
    ...measured.map(({ c, r }) => {
      const x = /** @type {NonNullable<typeof r>} */ (r);
      return `| ${c.name.replace(/</g, '&lt;')} | ${x.open} | ${x.cup} | ${Math.round(x.work).toLocaleString('en')} | ${ms(x.cpuMs)} | ${((x.cpuMs * 1e6) / x.work).toFixed(1)} |`;
    }),
    '',
    `At the slowest rate measured here, the whole budget costs about ${ms(Math.max(...measured.map(({ r }) => /** @type {any} */ (r).cpuMs / /** @type {any} */ (r).work)) * MAX_WORK || 0)} ms of CPU.`,
    '',
    '## Time against input size: constructs nested or repeated 10 to 100,000 times',
    '',
    `Each construct of tests/fixtures/levels/nesting.js in a valid hole, n times (nested, for blocks, functions, brackets and groups; in a row, for clones, transforms and path commands). **answer**: the first error (or warning) at the real limits, which level-check and the server give alike (tests/integration/nesting.integration.js); **level-check**: its least wall time of ${CLI_RUNS} fresh processes at the real limits (CPU in brackets), Node's start-up included. **load**, **sanitize**: the least CPU ms of ${ROUNDS} with the size limit lifted to ${LIFTED.maxBytes / 1024 / 1024} MB and the element limit to ${LIFTED.maxElements.toLocaleString('en')}, so that the large ones are timed on the construct itself (their answer then in brackets when it differs), and **µs/KB**: the two together per kilobyte of file. Linear work keeps µs/KB flat (or falling, as fixed costs spread) from one tenfold step to the next; **step** is that ratio, which stays near 1 or below for linear work and would be near 10 for quadratic work.`,
    '',
    `**Verdict:** the slowest level-check of any row takes ${ms(slowestCli)} ms (under the 1 s budget${slowestCli > BUDGET_MS ? ': NOT MET' : ''}); the steepest step of any construct is ${steepest.toFixed(2)}x for ten times the input.`,
    '',
    '| construct | n | bytes | answer | level-check | load | sanitize | µs/KB | step |',
    '| --------- | -: | ----: | ------ | ----------: | ---: | -------: | ----: | ---: |',
    ...nestRows.flatMap(({ construct, rows: nr }) =>
      nr.map((r, k) => {
        const perKb = ((r.loadMs + r.sanitizeMs) * 1000) / (r.bytes / 1024);
        const prev = nr[k - 1];
        const step = prev
          ? (r.loadMs + r.sanitizeMs) / r.bytes / ((prev.loadMs + prev.sanitizeMs) / prev.bytes)
          : null;
        const answer =
          r.lifted === r.code || r.code.startsWith('(')
            ? `\`${r.code}\``
            : `\`${r.code}\` (\`${r.lifted}\`)`;
        return `| ${construct.name.replace(/</g, '&lt;')} | ${r.n.toLocaleString('en')} | ${r.bytes.toLocaleString('en')} | ${answer} | ${ms(r.cli.wallMs)} (${ms(r.cli.cpuMs)}) | ${ms(r.loadMs)} | ${ms(r.sanitizeMs)} | ${perKb.toFixed(0)} | ${step === null ? '' : `${step.toFixed(2)}x`} |`;
      }),
    ),
    '',
    'Nesting is refused at the limits before any recursion (64 elements deep: TOO_DEEP; 32 brackets, blocks or functions in CSS: STYLE_TOO_DEEP), so the work on a refused file is the scan up to the refusal and grows with the file at most linearly; clone chains are bounded by the 100000 elements clones may draw, and transforms and path commands are read in one pass (path data in batches of 256 commands, under the 65536-character limit of the gameplay layers). A step above 1 between the smaller sizes is fixed costs and the first growth of the heap (xmldom builds every element, attribute and text node as objects); linearity shows in the step between the largest sizes, near 1.',
    '',
  );
  mkdirSync(OUT_DIR, { recursive: true });
  const out = join(OUT_DIR, 'levels.md');
  // bench/render.js writes the "Render budget" section of the same report: it stays.
  const kept = existsSync(out) ? sectionOf(readFileSync(out, 'utf8'), RENDER_SECTION) : '';
  writeFileSync(out, kept ? withSection(lines.join('\n'), RENDER_SECTION, kept) : lines.join('\n'));
  console.log(lines.slice(0, 6).join('\n'));
  console.log(`wrote ${out}`);
  if (wrong.length > 0) process.exitCode = 1;
}

main();
