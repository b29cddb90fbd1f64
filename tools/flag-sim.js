#!/usr/bin/env node
/**
 * Runs the flag headless and reports its final state, its energy and its cost.
 *
 *   node tools/flag-sim.js --backend cpu|gl --cols 32 --rows 20 \
 *     --integrator euler|nsv|rk4|auto --dt 0.002 --steps 1000 \
 *     [--stiffness K] [--damping C] [--wind x,y,z] [--gust 0] [--json]
 *
 * Every option may be left out and takes the project's default (shared/flag/params.js):
 * cpu, 32 x 20, auto, 0.002 s, 1000 steps, stiffness and damping scale 1, the default
 * wind, gust 0. --stiffness multiplies every spring constant, --damping every damper
 * constant. An explicit integrator takes each step of --dt as one step; `auto` runs
 * symplectic Euler (NSV, the cheapest stable choice) with the substeps its stability
 * bound needs (shared/flag/stability.js). The gl backend needs the optional `gl`
 * package and an X server: run it as `xvfb-run -a node tools/flag-sim.js --backend gl`.
 *
 * --json prints one object: backend, cols, rows, integrator, dt, steps, substeps,
 * positions (row-major [x, y, z] of the final state), energy (total mechanical energy
 * after every step), maxStrain (max |l/l0 - 1| over all springs, final state), finite,
 * msPerStep; and method, the integrator that ran. A number that is not finite (after a
 * blow-up) is null, as JSON has no NaN.
 */
import { readFileSync, realpathSync } from 'node:fs';
import { performance } from 'node:perf_hooks';
import { fileURLToPath } from 'node:url';
import { createCpuBackend } from '../shared/flag/cpu-backend.js';
import { firstNonFinite, maxStrain } from '../shared/flag/detectors.js';
import { mechanicalEnergy } from '../shared/flag/energy.js';
import { createGlBackend } from '../shared/flag/gl-backend.js';
import {
  DEFAULT_PARAMS,
  FlagParamError,
  rangeText,
  resolveParams,
  scaleSprings,
} from '../shared/flag/params.js';
import { COMPUTE_SHADER_FILES, loadFlagShaders } from '../shared/flag/shaders.js';
import { FlagSimulation } from '../shared/flag/simulation.js';
import { planFrame } from '../shared/flag/stability.js';

const USAGE = `usage: node tools/flag-sim.js [--backend cpu|gl] [--cols 32] [--rows 20]
  [--integrator euler|nsv|rk4|auto] [--dt 0.002] [--steps 1000] [--stiffness K]
  [--damping C] [--wind x,y,z] [--gust 0] [--json]
(the gl backend: xvfb-run -a node tools/flag-sim.js --backend gl ...)`;

/** Thrown for a bad command line; printed with the usage, exit code 2. */
class UsageError extends Error {}

const DEFAULTS = {
  backend: 'cpu',
  cols: DEFAULT_PARAMS.cols,
  rows: DEFAULT_PARAMS.rows,
  integrator: 'auto',
  dt: 0.002,
  steps: 1000,
  stiffness: 1,
  damping: 1,
  wind: DEFAULT_PARAMS.windMPerS,
  gust: 0,
  json: false,
};

/**
 * @param {string} name @param {string} text
 * @param {{ integer?: boolean, min?: number, exclusiveMin?: number, max?: number }} rule
 */
function number(name, text, { integer = false, min = -Infinity, exclusiveMin, max = Infinity }) {
  const value = Number(text);
  if (text.trim() === '' || !Number.isFinite(value)) {
    throw new UsageError(`--${name} must be a number, got "${text}"`);
  }
  if (integer && !Number.isInteger(value)) {
    throw new UsageError(`--${name} must be an integer, got ${text}`);
  }
  if (exclusiveMin !== undefined && value <= exclusiveMin) {
    throw new UsageError(`--${name} must be > ${exclusiveMin}, got ${text}`);
  }
  if (value < min || value > max) {
    throw new UsageError(`--${name} ${rangeText(min, max)}, got ${text}`);
  }
  return value;
}

/**
 * @param {string[]} argv
 */
export function parseArgs(argv) {
  const options = { ...DEFAULTS };
  /** @type {Record<string, (text: string) => void>} */
  const valued = {
    backend: (t) => {
      if (t !== 'cpu' && t !== 'gl')
        throw new UsageError(`--backend must be cpu or gl, got "${t}"`);
      options.backend = t;
    },
    cols: (t) => (options.cols = number('cols', t, { integer: true, min: 2, max: 1024 })),
    rows: (t) => (options.rows = number('rows', t, { integer: true, min: 2, max: 1024 })),
    integrator: (t) => {
      if (!['euler', 'nsv', 'rk4', 'auto'].includes(t)) {
        throw new UsageError(`--integrator must be euler, nsv, rk4 or auto, got "${t}"`);
      }
      options.integrator = t;
    },
    dt: (t) => (options.dt = number('dt', t, { exclusiveMin: 0, max: 1 })),
    steps: (t) => (options.steps = number('steps', t, { integer: true, min: 0, max: 1e7 })),
    stiffness: (t) => (options.stiffness = number('stiffness', t, { min: 0 })),
    damping: (t) => (options.damping = number('damping', t, { min: 0 })),
    wind: (t) => {
      const parts = t.split(',');
      if (parts.length !== 3) throw new UsageError(`--wind must be x,y,z in m/s, got "${t}"`);
      options.wind = /** @type {[number, number, number]} */ (
        parts.map((part, k) => number(`wind (component ${'xyz'[k]})`, part, {}))
      );
    },
    gust: (t) => (options.gust = number('gust', t, { min: 0, max: 1 })),
  };
  for (let k = 0; k < argv.length; k += 1) {
    const arg = argv[k];
    if (arg === '--json') {
      options.json = true;
      continue;
    }
    if (arg === '--help' || arg === '-h') throw new UsageError('');
    const match = /^--([a-z]+)(?:=(.*))?$/.exec(arg);
    if (!match || !(match[1] in valued)) throw new UsageError(`unknown option "${arg}"`);
    const [, name, inline] = match;
    const text = inline ?? argv[(k += 1)];
    if (text === undefined) throw new UsageError(`--${name} needs a value`);
    valued[name](text);
  }
  return options;
}

/** @param {string} name */
function readShader(name) {
  return readFileSync(new URL(`../shaders/${name}`, import.meta.url), 'utf8');
}

/** A headless-gl context, or an error that says how to get one. */
async function headlessGl() {
  let createGl;
  try {
    ({ default: createGl } = await import('gl'));
  } catch (err) {
    throw new Error(
      `the gl backend needs the optional npm package "gl" (headless-gl), which is not installed or did not build: ${/** @type {Error} */ (err).message}. ` +
        'Install it with `npm install` (without --omit=optional), or use --backend cpu.',
      { cause: err },
    );
  }
  const gl = createGl(1, 1, { preserveDrawingBuffer: false });
  if (!gl) {
    throw new Error(
      'headless-gl returned no WebGL context: it needs an X server. ' +
        'Run it as `xvfb-run -a node tools/flag-sim.js --backend gl ...`.',
    );
  }
  return gl;
}

/**
 * Runs the simulation the options describe.
 * @param {ReturnType<typeof parseArgs>} options
 */
export async function run(options) {
  const params = scaleSprings(
    resolveParams({
      cols: options.cols,
      rows: options.rows,
      windMPerS: options.wind,
      gust: options.gust,
    }),
    options.stiffness,
    options.damping,
  );
  const method = options.integrator === 'auto' ? 'nsv' : options.integrator;
  let substeps = 1;
  if (options.integrator === 'auto') {
    const plan = planFrame('nsv', params, options.dt, { maxSubsteps: 1e6 });
    if (plan.slowMotion) {
      throw new UsageError(
        `--dt ${options.dt} needs more than 1e6 substeps with these springs, dampers and wind; use a smaller --dt or lower --stiffness, --damping or --wind`,
      );
    }
    substeps = plan.substeps;
  }

  let gl = null;
  const backend =
    options.backend === 'gl'
      ? createGlBackend(
          (gl = await headlessGl()),
          await loadFlagShaders(readShader, COMPUTE_SHADER_FILES),
        )
      : createCpuBackend();
  const sim = new FlagSimulation(backend, params, { integrator: method });
  const position = new Float32Array(params.cols * params.rows * 4);
  const velocity = new Float32Array(params.cols * params.rows * 4);
  const energy = [];
  let stepMs = 0;
  for (let s = 0; s < options.steps; s += 1) {
    const start = performance.now();
    sim.advance(options.dt, substeps);
    backend.finish?.();
    stepMs += performance.now() - start;
    sim.readPositions(position);
    sim.readVelocities(velocity);
    energy.push(mechanicalEnergy(position, velocity, params).total);
  }
  sim.readPositions(position);
  sim.readVelocities(velocity);
  sim.dispose();
  gl?.getExtension('STACKGL_destroy_context')?.destroy();

  // JSON has no NaN or Infinity: a value that is not finite (an integrator that blew up)
  // is written as null, in positions, energy and maxStrain alike, as JSON.stringify
  // would; `finite` says so in one field.
  const positions = [];
  for (let o = 0; o < position.length; o += 4) {
    positions.push([
      finiteOrNull(position[o]),
      finiteOrNull(position[o + 1]),
      finiteOrNull(position[o + 2]),
    ]);
  }
  return {
    backend: options.backend,
    cols: params.cols,
    rows: params.rows,
    integrator: options.integrator,
    dt: options.dt,
    steps: options.steps,
    substeps,
    positions,
    energy: energy.map(finiteOrNull),
    maxStrain: finiteOrNull(maxStrain(position, params).strain),
    finite: firstNonFinite(position) < 0 && firstNonFinite(velocity) < 0,
    msPerStep: options.steps > 0 ? stepMs / options.steps : 0,
    method,
  };
}

/** @param {number} value */
function finiteOrNull(value) {
  return Number.isFinite(value) ? value : null;
}

/** @param {Awaited<ReturnType<typeof run>>} r */
function summary(r) {
  const lastEnergy = r.energy.length > 0 ? r.energy[r.energy.length - 1] : undefined;
  const energyText =
    lastEnergy === undefined
      ? 'none (no steps)'
      : lastEnergy === null
        ? 'not finite'
        : `${lastEnergy.toPrecision(6)} J`;
  const strainText = r.maxStrain === null ? 'not finite' : `${(100 * r.maxStrain).toFixed(3)} %`;
  return [
    `flag ${r.cols} x ${r.rows} on ${r.backend}, ${r.integrator}${r.integrator === 'auto' ? ` (${r.method})` : ''}`,
    `${r.steps} steps of ${r.dt} s, ${r.substeps} substep${r.substeps === 1 ? '' : 's'} each`,
    `final energy ${energyText}, max strain ${strainText}, ${r.finite ? 'finite' : 'NOT FINITE (the integrator blew up)'}`,
    `${r.msPerStep.toFixed(4)} ms per step`,
  ].join('\n');
}

async function main() {
  let options;
  try {
    options = parseArgs(process.argv.slice(2));
  } catch (err) {
    if (!(err instanceof UsageError)) throw err;
    if (err.message) process.stderr.write(`flag-sim: ${err.message}\n`);
    process.stderr.write(`${USAGE}\n`);
    process.exit(err.message ? 2 : 0);
  }
  try {
    const result = await run(options);
    process.stdout.write(options.json ? `${JSON.stringify(result)}\n` : `${summary(result)}\n`);
  } catch (err) {
    const e = /** @type {Error} */ (err);
    const usage = e instanceof UsageError || e instanceof FlagParamError;
    process.stderr.write(`flag-sim: ${e.message}\n`);
    process.exit(usage ? 2 : 1);
  }
}

// Run when executed, not when imported (the tests import parseArgs).
if (process.argv[1] && realpathSync(process.argv[1]) === fileURLToPath(import.meta.url)) {
  await main();
}
