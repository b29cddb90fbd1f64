#!/usr/bin/env node
/* global document */ // page.evaluate callbacks below run in the browser
/**
 * The flag's speed-against-error report: `npm run bench:flag` (xvfb-run -a node
 * bench/flag.js) writes docs/bench/flag.md and its SVG charts.
 *
 *   1. Critical step: for each integrator, the largest stable step measured by bisection
 *      on the real pass lists (energy growth from a nudged rest) against the theory of
 *      shared/flag/stability.js, over a range of stiffness.
 *   2. Error against cost: a work-precision chart against an RK4 reference at a tiny step.
 *   3. Throughput: particle-steps per second of the GPU backends on headless-gl and in
 *      headless Chromium (three.js, SwiftShader) and of the CPU reference, in one run.
 *
 * The machine is shared and noisy, so the throughput section quotes ratios measured in
 * the same run. `--quick` runs fewer points (a smoke test of the script itself).
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import os from 'node:os';
import { performance } from 'node:perf_hooks';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright';
import playwrightConfig from '../playwright.config.js';
import { createApp } from '../server/http/app.js';
import { createCpuBackend } from '../shared/flag/cpu-backend.js';
import { createGlBackend } from '../shared/flag/gl-backend.js';
import { resolveParams, scaleSprings } from '../shared/flag/params.js';
import { EVALUATIONS_PER_STEP } from '../shared/flag/passes.js';
import { COMPUTE_SHADER_FILES, loadFlagShaders } from '../shared/flag/shaders.js';
import { FlagSimulation } from '../shared/flag/simulation.js';
import {
  boundStep,
  criticalStep,
  modalEstimates,
  planFrame,
  STEP_SAFETY,
} from '../shared/flag/stability.js';
import { QUIET, measureCriticalStep } from './flag-measure.js';
import { barChart, lineChart } from './flag-svg.js';

const quick = process.argv.includes('--quick');
const root = new URL('../', import.meta.url);
const docs = fileURLToPath(new URL('docs/bench/', root));
const INTEGRATORS = /** @type {const} */ (['euler', 'nsv', 'rk4']);
const NAMES = { euler: 'explicit Euler', nsv: 'NSV (symplectic Euler)', rk4: 'RK4' };
const SHORT = { euler: 'Euler', nsv: 'NSV', rk4: 'RK4' };

/** @param {string} text */
const log = (text) => process.stderr.write(`bench:flag: ${text}\n`);

/** @param {number} v @param {number} [digits] */
const fmt = (v, digits = 3) =>
  Number.isFinite(v) ? Number(v.toPrecision(digits)).toString() : String(v);

// ---------------------------------------------------------------- 1. critical step

function criticalSteps() {
  const scales = quick ? [0.25, 1, 4] : [0.25, 0.5, 1, 2, 4, 8, 16];
  const base = resolveParams({ ...QUIET });
  /** @type {Record<string, { scale: number, theoryS: number, measuredS: number }[]>} */
  const rows = { euler: [], nsv: [], rk4: [] };
  for (const integrator of INTEGRATORS) {
    for (const scale of scales) {
      const p = scaleSprings(base, scale, 1);
      const theoryS = criticalStep(integrator, p);
      const start = performance.now();
      const measuredS = measureCriticalStep(p, integrator, theoryS, {
        steps: integrator === 'rk4' ? 1000 : 1500,
        iterations: quick ? 5 : 8,
      });
      rows[integrator].push({ scale, theoryS, measuredS });
      log(
        `critical step ${integrator} x${scale}: theory ${fmt(theoryS * 1e3)} ms, measured ${fmt(measuredS * 1e3)} ms (${Math.round(performance.now() - start)} ms)`,
      );
    }
  }
  return { base, rows };
}

// ---------------------------------------------------------------- 2. work-precision

function workPrecision() {
  const p = resolveParams({}); // the default flag: gravity, 6.3 m/s wind, no gusts
  const durationS = quick ? 0.05 : 0.2;
  /** @param {'euler' | 'nsv' | 'rk4'} integrator @param {number} h */
  const runTo = (integrator, h, arrayType = Float32Array) => {
    const steps = Math.round(durationS / h);
    const sim = new FlagSimulation(createCpuBackend({ arrayType }), p, { integrator });
    const start = performance.now();
    for (let s = 0; s < steps; s += 1) sim.step(durationS / steps);
    return { position: sim.readPositions(), ms: performance.now() - start, steps };
  };
  const referenceH = 1e-5;
  log(`work-precision: RK4 reference (float64) at h = ${referenceH} s over ${durationS} s`);
  // In float64: at so small a step float32 would round the increments away.
  const reference = runTo('rk4', referenceH, Float64Array);
  /** @type {Record<string, { h: number, evaluationsPerS: number, error: number, msPerSimS: number }[]>} */
  const rows = { euler: [], nsv: [], rk4: [] };
  for (const integrator of INTEGRATORS) {
    let h = 0.9 * criticalStep(integrator, p);
    for (let level = 0; level < (quick ? 3 : 6); level += 1, h /= 2) {
      const run = runTo(integrator, h);
      let error = 0;
      for (let k = 0; k < run.position.length; k += 1) {
        error = Math.max(error, Math.abs(run.position[k] - reference.position[k]));
      }
      const stepS = durationS / run.steps;
      rows[integrator].push({
        h: stepS,
        evaluationsPerS: EVALUATIONS_PER_STEP[integrator] / stepS,
        error,
        msPerSimS: run.ms / durationS,
      });
      log(`work-precision ${integrator} h = ${fmt(stepS * 1e3)} ms: error ${fmt(error)} m`);
    }
  }
  return { p, durationS, referenceH, rows };
}

// ---------------------------------------------------------------- 3. throughput

const SIZES = quick
  ? [
      [32, 20],
      [64, 40],
    ]
  : [
      [32, 20],
      [64, 40],
      [128, 80],
      [256, 160],
    ];

/** Rounds of every throughput measurement; the report takes the median. */
const ROUNDS = quick ? 1 : 3;

/** How long each throughput measurement runs at least [ms]. */
const MIN_MS = quick ? 200 : 800;

/**
 * Steps `sim` for at least `minMs` (and 5 steps) after a warm-up of 20 steps (shader
 * compilation, JIT), and returns particle-steps per second. `sync` waits for the
 * backend to finish (a read-back on the GPU). This function is also run in the page,
 * by its source text, so it uses nothing from its scope.
 * @param {{ step: (h: number) => void }} sim @param {() => void} sync
 * @param {number} particles @param {number} minMs
 */
function measureSteps(sim, sync, particles, minMs) {
  const h = 1e-4;
  for (let s = 0; s < 20; s += 1) sim.step(h);
  sync();
  let steps = 0;
  const start = performance.now();
  let elapsed = 0;
  while (steps < 5 || elapsed < minMs) {
    sim.step(h);
    steps += 1;
    if (steps % 10 === 0) {
      sync();
      elapsed = performance.now() - start;
    }
  }
  sync();
  elapsed = performance.now() - start;
  return (particles * steps) / (elapsed / 1000);
}

/** @param {number[]} values */
function median(values) {
  const sorted = [...values].sort((x, y) => x - y);
  return sorted[Math.floor(sorted.length / 2)];
}

/** The Mesa drivers this process has mapped (Linux), to name headless-gl's rasterizer. */
function mappedGlDrivers() {
  try {
    const maps = readFileSync('/proc/self/maps', 'utf8');
    return [...new Set([...maps.matchAll(/\/([\w-]+_dri\.so)/g)].map((m) => m[1]))];
  } catch {
    return [];
  }
}

/** The three contenders in this process and in Chromium, ready to measure a grid. */
async function throughputRig() {
  const { default: createGl } = await import('gl').catch((err) => {
    throw new Error(`bench:flag needs the optional package "gl" (headless-gl): ${err.message}`, {
      cause: err,
    });
  });
  const gl = createGl(1, 1);
  if (!gl)
    throw new Error(
      'headless-gl returned no WebGL context: run `npm run bench:flag` (xvfb-run -a).',
    );
  const sources = await loadFlagShaders(
    (name) => readFileSync(new URL(`shaders/${name}`, root), 'utf8'),
    COMPUTE_SHADER_FILES,
  );
  const glInfo = {
    version: gl.getParameter(gl.VERSION),
    renderer: gl.getParameter(gl.RENDERER),
    drivers: mappedGlDrivers(),
  };

  const app = createApp({ version: 'bench', startedAt: Date.now() });
  const server = createServer(app);
  await new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(undefined)));
  const address = /** @type {import('node:net').AddressInfo} */ (server.address());
  const { executablePath, args } = /** @type {any} */ (playwrightConfig).use.launchOptions;
  const browser = await chromium.launch({ executablePath, args });
  // The page rebuilds measureSteps from its source text (one copy of the loop for both
  // sides), which the pages' CSP forbids; the benchmark's context may bypass it.
  const page = await (await browser.newContext({ bypassCSP: true })).newPage();
  await page.goto(`http://127.0.0.1:${address.port}/flag/banner.html?mode=static`);
  const browserInfo = await page.evaluate(async (measureSource) => {
    const { WebGLRenderer } = await import('three');
    const { createThreeBackend } = await import('/flag/three-backend.js');
    const { fetchFlagShaders } = await import('/flag/flag-runtime.js');
    const { createCpuBackend: cpuBackend } = await import('@shared/flag/cpu-backend.js');
    const { FlagSimulation: Simulation } = await import('@shared/flag/simulation.js');
    const { resolveParams: resolve } = await import('@shared/flag/params.js');
    const sources = await fetchFlagShaders();
    const renderer = new WebGLRenderer({ canvas: document.createElement('canvas') });
    const context = renderer.getContext();
    const debug = context.getExtension('WEBGL_debug_renderer_info');
    const measure = new Function(`return (${measureSource})`)();
    /** @type {any} */ (globalThis).flagBench = (cols, rows, kind, minMs) => {
      const p = resolve({ cols, rows });
      if (kind === 'gpu') {
        const backend = createThreeBackend(renderer, sources);
        const sim = new Simulation(backend, p, { integrator: 'nsv' });
        const rate = measure(sim, () => backend.read('pos'), cols * rows, minMs);
        sim.dispose();
        return rate;
      }
      const sim = new Simulation(cpuBackend(), p, { integrator: 'nsv' });
      return measure(sim, () => {}, cols * rows, minMs);
    };
    return {
      userAgent: navigator.userAgent,
      renderer: String(
        context.getParameter(debug ? debug.UNMASKED_RENDERER_WEBGL : context.RENDERER),
      ),
    };
  }, measureSteps.toString());

  return {
    glInfo,
    browserInfo,
    /** @param {number} cols @param {number} rows */
    cpu(cols, rows) {
      const sim = new FlagSimulation(createCpuBackend(), resolveParams({ cols, rows }), {
        integrator: 'nsv',
      });
      return measureSteps(sim, () => {}, cols * rows, MIN_MS);
    },
    /** @param {number} cols @param {number} rows */
    gl(cols, rows) {
      const backend = createGlBackend(gl, sources);
      const sim = new FlagSimulation(backend, resolveParams({ cols, rows }), { integrator: 'nsv' });
      const rate = measureSteps(sim, () => backend.read('pos'), cols * rows, MIN_MS);
      sim.dispose();
      return rate;
    },
    /** @param {number} cols @param {number} rows @param {'gpu' | 'cpu'} kind */
    browser(cols, rows, kind) {
      return page.evaluate(
        ([c, r, k, ms]) => /** @type {any} */ (globalThis).flagBench(c, r, k, ms),
        /** @type {const} */ ([cols, rows, kind, MIN_MS]),
      );
    },
    async close() {
      gl.getExtension('STACKGL_destroy_context')?.destroy();
      await browser.close();
      await new Promise((resolve) => server.close(() => resolve(undefined)));
    },
  };
}

/**
 * Every contender on every grid, ROUNDS times interleaved (so a busy moment of the shared
 * machine hits all of them alike), the median of each.
 */
async function throughput() {
  const rig = await throughputRig();
  try {
    /** @type {Record<'gl' | 'browserGpu' | 'cpu' | 'browserCpu', number[][]>} */
    const runs = { gl: [], browserGpu: [], cpu: [], browserCpu: [] };
    for (let round = 0; round < ROUNDS; round += 1) {
      for (const [k, [cols, rows]] of SIZES.entries()) {
        for (const key of Object.keys(runs)) runs[/** @type {keyof typeof runs} */ (key)][k] ??= [];
        runs.cpu[k].push(rig.cpu(cols, rows));
        runs.gl[k].push(rig.gl(cols, rows));
        runs.browserGpu[k].push(await rig.browser(cols, rows, 'gpu'));
        runs.browserCpu[k].push(await rig.browser(cols, rows, 'cpu'));
        log(`throughput round ${round + 1}, ${cols} x ${rows} done`);
      }
    }
    return {
      glInfo: rig.glInfo,
      browserInfo: rig.browserInfo,
      gl: runs.gl.map(median),
      browserGpu: runs.browserGpu.map(median),
      cpu: runs.cpu.map(median),
      browserCpu: runs.browserCpu.map(median),
    };
  } finally {
    await rig.close();
  }
}

// ---------------------------------------------------------------- the report

/**
 * The smallest and largest measured / theory over every integrator and stiffness.
 * @param {Record<string, { theoryS: number, measuredS: number }[]>} rows
 */
function ratioRange(rows) {
  const ratios = Object.values(rows).flatMap((r) => r.map((x) => x.measuredS / x.theoryS));
  return `${Math.min(...ratios).toFixed(3)} and ${Math.max(...ratios).toFixed(3)}`;
}

/**
 * Sentences on the work-precision rows: the observed order from the first halving, and
 * the smallest error and where it is.
 * @param {Record<string, { h: number, error: number }[]>} rows
 */
function precisionSummary(rows) {
  return INTEGRATORS.map((integrator) => {
    const r = rows[integrator];
    const order = Math.log2(r[0].error / r[1].error);
    const best = r.reduce((a, b) => (b.error < a.error ? b : a));
    const rises = best !== r[r.length - 1];
    return (
      `- ${NAMES[integrator]}: observed order ${order.toFixed(1)} over the first halving; smallest error ` +
      `${fmt(best.error)} m at ${fmt(best.h * 1e3)} ms${rises ? ', rising again below it (float32 rounding)' : ''}.`
    );
  });
}

async function main() {
  const started = new Date();
  mkdirSync(docs, { recursive: true });
  const critical = criticalSteps();
  const precision = workPrecision();
  const speed = await throughput();

  // Charts.
  const criticalSvg = lineChart({
    title: 'Critical step against stiffness (32 x 20 flag, default dampers)',
    xLabel: 'stiffness scale (x the default springs)',
    yLabel: 'critical step h* [s]',
    series: INTEGRATORS.flatMap((integrator, k) => [
      {
        name: `${SHORT[integrator]}: theory`,
        points: critical.rows[integrator].map((r) => [r.scale, r.theoryS]),
        markers: false,
        colour: k,
      },
      {
        name: `${SHORT[integrator]}: measured`,
        points: critical.rows[integrator].map((r) => [r.scale, r.measuredS]),
        line: false,
        colour: k,
      },
    ]),
  });
  const precisionSvg = lineChart({
    title: `Error against cost (default flag, ${precision.durationS} s, RK4 reference at 1e-5 s)`,
    xLabel: 'model evaluations per simulated second',
    yLabel: 'max position error [m]',
    series: INTEGRATORS.map((integrator, k) => ({
      name: NAMES[integrator],
      points: precision.rows[integrator].map((r) => [r.evaluationsPerS, r.error]),
      colour: k,
    })),
  });
  const categories = SIZES.map(([c, r]) => `${c} x ${r}`);
  const throughputSvg = barChart({
    title: 'Throughput, NSV (particle-steps per second, log scale)',
    yLabel: 'particle-steps / s',
    categories,
    series: [
      { name: 'GPU, headless-gl', values: speed.gl },
      { name: 'GPU, Chromium three.js', values: speed.browserGpu },
      { name: 'CPU reference, Node', values: speed.cpu },
      { name: 'CPU reference, Chromium', values: speed.browserCpu },
    ],
  });
  writeFileSync(`${docs}flag-critical-step.svg`, criticalSvg);
  writeFileSync(`${docs}flag-work-precision.svg`, precisionSvg);
  writeFileSync(`${docs}flag-throughput.svg`, throughputSvg);

  const m = modalEstimates(precision.p);
  const cpuInfo = os.cpus()[0];
  const substeps = planFrame('nsv', precision.p, 1 / 60).substeps;
  const lines = [
    '# Flag benchmark',
    '',
    `Generated by \`npm run bench:flag\` (\`xvfb-run -a node bench/flag.js${quick ? ' --quick' : ''}\`) on ${started.toISOString()}.`,
    '',
    '## Machine',
    '',
    `- CPU: ${cpuInfo?.model ?? 'unknown'}, ${os.cpus().length} cores available (shared with other jobs), ${Math.round(os.totalmem() / 2 ** 30)} GiB`,
    `- OS: ${os.type()} ${os.release()} (${os.arch()}), Node ${process.version}`,
    `- headless-gl: ${speed.glInfo.version}, renderer "${speed.glInfo.renderer}" on Xvfb, through Mesa ${speed.glInfo.drivers.join(', ') || '(driver unknown)'}: a software rasterizer, no GPU`,
    `- Chromium: ${speed.browserInfo.userAgent.match(/Chrome\/[\d.]+/)?.[0] ?? speed.browserInfo.userAgent}, WebGL 2 renderer "${speed.browserInfo.renderer}": a software rasterizer too`,
    '',
    '## 1. Critical step against stiffness',
    '',
    'Every spring constant scaled by the factor, dampers at their defaults (so the damping',
    'ratio falls as the stiffness rises). The 32 x 20 flag at rest in still air without',
    'gravity, nudged by 0.1 mm; a step is unstable when the energy after 1500 steps (1000',
    'for RK4) exceeds its start, and bisection brackets the critical step to',
    `${quick ? '~6' : '~0.8'} %. Theory is \`criticalStep\` of shared/flag/stability.js: the lattice`,
    'bound on w_max with the damped-oscillator limits (explicit Euler h <= c/k, NSV',
    'w h <= 2 undamped, RK4 w h <= 2 sqrt(2) undamped). `auto` (planFrame) steps at',
    `${STEP_SAFETY} of \`boundStep\`, the bound that holds in every shape the cloth takes; on the`,
    `default flag that is ${INTEGRATORS.map((i) => `${fmt((STEP_SAFETY * boundStep(i, precision.p)) / criticalStep(i, precision.p), 2)} (${SHORT[i]})`).join(', ')} of the theory at rest.`,
    '',
    '![critical step](flag-critical-step.svg)',
    '',
    '| stiffness | ' +
      INTEGRATORS.map((i) => `${NAMES[i]}: theory / measured [ms] (measured / theory)`).join(
        ' | ',
      ) +
      ' |',
    '| ---: | ' + INTEGRATORS.map(() => '---:').join(' | ') + ' |',
    ...critical.rows.nsv.map(
      (_, k) =>
        `| x${critical.rows.nsv[k].scale} | ` +
        INTEGRATORS.map((i) => {
          const r = critical.rows[i][k];
          return `${fmt(r.theoryS * 1e3)} / ${fmt(r.measuredS * 1e3)} (${(r.measuredS / r.theoryS).toFixed(3)})`;
        }).join(' | ') +
        ' |',
    ),
    '',
    `Measured over theory lies between ${ratioRange(critical.rows)}, within the bisection's resolution of 1:`,
    'the estimate is an upper bound on the frequency (hence a lower bound on the step) and',
    'a tight one, so `auto` is safe and spends few substeps more than the flag needs.',
    'Explicit Euler falls as 1/k (its',
    'limit is the damper-to-spring ratio c/k); NSV and RK4 as 1/sqrt(k), RK4 at about',
    '1.4 times the NSV step (2 sqrt(2) against 2) for four times the work.',
    '',
    '## 2. Error against cost',
    '',
    `The default flag (gravity, ${fmt(Math.hypot(...precision.p.windMPerS))} m/s wind, no gusts) from rest for`,
    `${precision.durationS} s, each integrator from 0.9 of its critical step down by halves; error is`,
    `the largest position difference from RK4 at h = ${precision.referenceH} s at the end. Cost is model`,
    'evaluations (a `faces` and an `accel` pass each) per simulated second: one per step for',
    `Euler and NSV, four for RK4. Here w_max = ${fmt(m.omegaMax)} rad/s.`,
    '',
    '![work-precision](flag-work-precision.svg)',
    '',
    '| integrator | step [ms] | evaluations / s | error [m] | CPU ms per simulated s |',
    '| --- | ---: | ---: | ---: | ---: |',
    ...INTEGRATORS.flatMap((i) =>
      precision.rows[i].map(
        (r) =>
          `| ${NAMES[i]} | ${fmt(r.h * 1e3)} | ${fmt(r.evaluationsPerS)} | ${fmt(r.error)} | ${fmt(r.msPerSimS)} |`,
      ),
    ),
    '',
    ...precisionSummary(precision.rows),
    '',
    `Explicit Euler cannot even start where the others are accurate: its step is bounded by c/k, ${fmt(
      precision.rows.nsv[0].h / precision.rows.euler[0].h,
      2,
    )} times`,
    'below the NSV step for the default dampers. The state is float32, as on the GPU, so',
    'each integrator has a floor: once the truncation error is below the rounding of the',
    'many small increments, smaller steps only add rounding and the error grows again (the',
    'reference runs in float64 for that reason). For a visual flag at a fixed budget NSV',
    `near its critical step is the cheapest stable choice; RK4 near its own is ${fmt(
      precision.rows.nsv[0].error / precision.rows.rk4[0].error,
      2,
    )} times more accurate`,
    `for ${fmt(precision.rows.rk4[0].evaluationsPerS / precision.rows.nsv[0].evaluationsPerS, 2)} times the work.`,
    '',
    '## 3. Throughput',
    '',
    'Particle-steps per second of NSV (four passes a step) on the GPU backends and the CPU',
    `reference, all in this run: ${ROUNDS} round${ROUNDS === 1 ? '' : 's'}, each contender on each grid in turn, each`,
    `measurement at least ${MIN_MS} ms after 20 warm-up steps with the GPU waited on (a read-back)`,
    'before the clock stops; the table gives the medians. Both "GPUs" here are software',
    'rasterizers (this machine has no graphics hardware), so the GPU columns measure the pass',
    'structure run on the CPU cores, which is why they only pass the CPU reference on large',
    'grids, where a pass has enough texels to spread over the cores; on graphics hardware a',
    'pass of these grids takes microseconds.',
    '',
    '![throughput](flag-throughput.svg)',
    '',
    '| grid | GPU headless-gl | GPU Chromium (three.js) | CPU reference, Node | CPU reference, Chromium | headless-gl / CPU | Chromium GPU / CPU |',
    '| --- | ---: | ---: | ---: | ---: | ---: | ---: |',
    ...SIZES.map(
      ([c, r], k) =>
        `| ${c} x ${r} | ${fmt(speed.gl[k])} | ${fmt(speed.browserGpu[k])} | ${fmt(speed.cpu[k])} | ${fmt(speed.browserCpu[k])} | ${fmt(speed.gl[k] / speed.cpu[k], 2)} | ${fmt(speed.browserGpu[k] / speed.browserCpu[k], 2)} |`,
    ),
    '',
    `A frame at 60 fps of the default flag needs ${substeps} NSV substeps in \`auto\`, ${fmt(
      (precision.p.cols * precision.p.rows * substeps * 60) / 1e6,
    )} million particle-steps per second.`,
    '',
  ];
  writeFileSync(`${docs}flag.md`, `${lines.join('\n')}`);
  log(
    `wrote ${docs}flag.md and three SVG charts (${Math.round((Date.now() - started.getTime()) / 1000)} s)`,
  );
}

main().catch((err) => {
  process.stderr.write(`bench:flag: ${err.stack ?? err.message}\n`);
  process.exit(1);
});
