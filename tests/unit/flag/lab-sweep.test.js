import { BLOW_UP_STRAIN, checkState, maxStretch } from '../../../shared/flag/detectors.js';
import { restLengths, restState } from '../../../shared/flag/grid.js';
import { LAB_LIMITS, PIN_MODES, windLimitMPerS } from '../../../shared/flag/params.js';
import { planAutoFrame } from '../../../shared/flag/stability.js';
import { cpuSim, params } from './helpers.js';

// `auto` never explodes anywhere the lab allows: every corner of its space (the grid's
// extremes and aspect ratios, the softest and stiffest springs per group with 0 where the
// lab allows it, no and the most damping, the strongest wind the cloth holds with the
// strongest gusts, each pin mode) under each integrator, started from a crumpled,
// stretched, moving state so that every mode is excited at once: a step past the bound
// grows the fastest mode by 1.3 to 2.4 times a step (NSV at 1 % to 10 % over), so a few
// dozen steps show it. Each corner runs up to a frame of 1/60 s, capped by a budget of
// particle-steps (the 128 x 128 corners run a part of a frame). The physics from rest, on
// the lab's own time scale, is stability.test.js's.

const GRIDS = [
  [LAB_LIMITS.cols.min, LAB_LIMITS.rows.min],
  [LAB_LIMITS.cols.max, LAB_LIMITS.rows.min],
  [LAB_LIMITS.cols.min, LAB_LIMITS.rows.max],
  [LAB_LIMITS.cols.max, LAB_LIMITS.rows.max],
];

const k = LAB_LIMITS.stiffnessNPerM;
const c = LAB_LIMITS.dampingNsPerM;

/** The spring corners: every group at its softest, every group at its stiffest, and mixed. */
const SPRINGS = {
  softest: [k.structural.min, k.shear.min, k.bend.min],
  stiffest: [k.structural.max, k.shear.max, k.bend.max],
  'stiff, no shear': [k.structural.max, k.shear.min, k.bend.max],
  'soft, stiff bend': [k.structural.min, k.shear.min, k.bend.max],
};

/**
 * @param {number} cols @param {number} rows @param {number[]} stiffness @param {number} damping
 * @param {string} pins @param {number} directionDeg
 */
function corner(cols, rows, stiffness, damping, pins, directionDeg) {
  const springs = {
    structural: { stiffnessNPerM: stiffness[0], dampingNsPerM: damping },
    shear: { stiffnessNPerM: stiffness[1], dampingNsPerM: damping },
    bend: { stiffnessNPerM: stiffness[2], dampingNsPerM: damping },
  };
  const gust = LAB_LIMITS.gust.max;
  const base = params({ cols, rows, pins, springs, gust });
  const speed = windLimitMPerS(base);
  const a = (directionDeg * Math.PI) / 180;
  return params({
    cols,
    rows,
    pins,
    springs,
    gust,
    windMPerS: [speed * Math.cos(a), 0, speed * Math.sin(a)],
  });
}

/**
 * The rest state crumpled: every free particle moved by up to an eighth of a cell in the
 * plane and a fifth out of it, and given a velocity of up to 1 m/s, seeded. Springs
 * start stretched, compressed and turned by up to about 30 %.
 * @param {import('../../../shared/flag/params.js').FlagParams} p
 */
function crumpled(p, seed = 11) {
  const state = restState(p);
  const [dx, dy] = restLengths(p);
  const cell = Math.min(dx, dy);
  let x = seed >>> 0;
  const next = () => {
    x = (Math.imul(x, 1664525) + 1013904223) >>> 0;
    return x / 2 ** 31 - 1;
  };
  for (let o = 0; o < state.position.length; o += 4) {
    if (state.position[o + 3] === 0) continue;
    state.position[o] += (cell / 8) * next();
    state.position[o + 1] += (cell / 8) * next();
    state.position[o + 2] += (cell / 5) * next();
    for (let d = 0; d < 3; d += 1) state.velocity[o + d] = next();
  }
  return state;
}

/** Model evaluations (particles times steps, four a step for RK4) one corner may spend. */
const BUDGET = 30_000;

/** At least this many steps per corner: past the bound the fastest mode grows 100-fold. */
const MIN_STEPS = 16;

/**
 * Runs auto for up to one frame from the crumpled start and returns what the test checks.
 * @param {import('../../../shared/flag/params.js').FlagParams} p
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 */
function run(p, integrator) {
  const plan = planAutoFrame(integrator, p, 1 / 60);
  const cost = plan.integrator === 'rk4' ? 4 : 1;
  const steps = Math.min(
    plan.substeps,
    Math.max(MIN_STEPS, Math.floor(BUDGET / (cost * p.cols * p.rows))),
  );
  const sim = cpuSim(p, plan.integrator);
  const start = crumpled(p);
  sim.reset(start);
  for (let s = 0; s < steps; s += 1) sim.step(plan.stepS);
  const state = sim.readState();
  const health = checkState(state, p);
  return {
    ran: plan.integrator,
    steps,
    ok: health.ok,
    detail: health.ok ? '' : health.detail,
    startStretch: maxStretch(start.position, p).stretch,
    stretch: maxStretch(state.position, p).stretch,
  };
}

/** Every corner of the lab's space on the small grids; on 128 x 128 each pin mode once. */
function corners() {
  const cases = [];
  for (const [cols, rows] of GRIDS) {
    const big = cols * rows > 4096;
    Object.entries(SPRINGS).forEach(([springName, stiffness], s) => {
      for (const damping of [c.min, c.max]) {
        PIN_MODES.forEach((pins, n) => {
          // 128 x 128 costs 32 times 128 x 4: there the spring, damping and pin corners
          // are covered in three runs (the softest and stiffest springs, both dampings).
          if (big && !(s === (n % 2) * 1 && damping === [c.min, c.max, c.max][n])) return;
          // Face on, along the flag, and from behind the pole, in turn.
          const directionDeg = [90, 0, 180][n];
          cases.push({ cols, rows, springName, stiffness, damping, pins, directionDeg });
        });
      }
    });
  }
  return cases;
}

describe('auto never explodes at the corners of what the lab allows', () => {
  const cases = corners();

  test('the sweep covers every grid, spring, damping and pin corner', () => {
    expect(cases).toHaveLength(3 * 24 + 3);
    const big = cases.filter((x) => x.cols * x.rows > 4096);
    expect(big.map((x) => x.pins).sort()).toEqual([...PIN_MODES].sort());
    expect(new Set(big.map((x) => x.damping))).toEqual(new Set([c.min, c.max]));
    expect(new Set(big.map((x) => x.springName))).toEqual(new Set(['softest', 'stiffest']));
  });

  test.each(['nsv', 'rk4', 'euler'])(
    '%s: finite, and stretched nowhere near a blow-up, at every corner',
    (integrator) => {
      const failures = [];
      for (const { cols, rows, springName, stiffness, damping, pins, directionDeg } of cases) {
        const p = corner(cols, rows, stiffness, damping, pins, directionDeg);
        const result = run(p, /** @type {'euler' | 'nsv' | 'rk4'} */ (integrator));
        // The start is strained like the cloth in the strongest gusts it holds.
        expect(result.startStretch).toBeGreaterThan(0.1);
        // A blow-up grows exponentially past BLOW_UP_STRAIN within a few steps; the
        // energy of the crumpled start alone stretches a soft sheet by up to about 1.
        if (!result.ok || !(result.stretch < BLOW_UP_STRAIN / 2)) {
          failures.push({ cols, rows, springName, damping, pins, directionDeg, ...result });
        }
      }
      expect(failures).toEqual([]);
    },
  );
});
