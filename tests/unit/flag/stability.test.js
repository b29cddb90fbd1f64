import { accelKernel } from '../../../shared/flag/cpu.js';
import { checkState } from '../../../shared/flag/detectors.js';
import { particleMassKg, restLengths, restState } from '../../../shared/flag/grid.js';
import { LAB_LIMITS } from '../../../shared/flag/params.js';
import { sceneUniforms } from '../../../shared/flag/passes.js';
import {
  checkStep,
  criticalStep,
  criticalStepEuler,
  criticalStepNsv,
  criticalStepRk4,
  modalEstimates,
  planAutoFrame,
  planFrame,
  STEP_SAFETY,
} from '../../../shared/flag/stability.js';
import { QUIET, cpuSim, params } from './helpers.js';

describe('the critical step of the damped oscillator x" = -w^2 x - g x\'', () => {
  test('explicit Euler: g / w^2 (c/k) when underdamped, nothing without damping', () => {
    expect(criticalStepEuler(100, 0)).toBe(0);
    expect(criticalStepEuler(100, 30)).toBeCloseTo(30 / 100 ** 2, 15);
    // Overdamped: the fast root L = g/2 + sqrt(g^2/4 - w^2) needs h L <= 2.
    const fast = 500 / 2 + Math.sqrt(500 ** 2 / 4 - 100 ** 2);
    expect(criticalStepEuler(100, 500) * fast).toBeCloseTo(2, 12);
  });

  test('NSV: w h = 2 undamped; damping shrinks it to 4 / (g + sqrt(g^2 + 4 w^2))', () => {
    expect(criticalStepNsv(100, 0) * 100).toBeCloseTo(2, 14);
    expect(criticalStepNsv(100, 50)).toBeLessThan(0.02);
    const h = criticalStepNsv(100, 50);
    expect(h * h * 100 ** 2 + 2 * h * 50).toBeCloseTo(4, 12); // the Jury condition, tight
  });

  test('RK4: w h = 2 sqrt(2) undamped, and more than NSV for any damping', () => {
    expect(criticalStepRk4(100, 0) * 100).toBeCloseTo(2 * Math.SQRT2, 10);
    for (const g of [0, 10, 100, 200, 1000]) {
      expect(criticalStepRk4(100, g)).toBeGreaterThan(criticalStepNsv(100, g));
    }
  });
});

describe('w_max from the spring constants and the mass', () => {
  /**
   * The top eigenvalue of M^-1 K of the real, finite, pinned grid by power iteration,
   * K applied through the CPU accel kernel (a(rest + e u) / e, springs only).
   */
  function powerIteration(p, iterations = 400) {
    const rest = restState(p);
    const uniforms = { ...sceneUniforms(p, restLengths(p)), uWind: [0, 0, 0] };
    const faces = new Float32Array((p.cols - 1) * (p.rows - 1) * 4);
    const zero = new Float32Array(rest.velocity.length);
    const moved = new Float32Array(rest.position.length);
    const acc = new Float32Array(rest.position.length);
    const e = 1e-4;
    let u = Float64Array.from(rest.position, (_, k) =>
      k % 4 === 3 ? 0 : Math.sin(k * 12.9898) % 1,
    );
    let lambda = 0;
    for (let it = 0; it < iterations; it += 1) {
      let norm = 0;
      for (let k = 0; k < u.length; k += 1) norm += u[k] * u[k];
      norm = Math.sqrt(norm);
      for (let k = 0; k < u.length; k += 1) {
        moved[k] = k % 4 === 3 ? rest.position[k] : rest.position[k] + (e * u[k]) / norm;
      }
      accelKernel(acc, moved, zero, faces, uniforms);
      const next = new Float64Array(u.length);
      let dot = 0;
      for (let k = 0; k < u.length; k += 1) {
        if (k % 4 === 3) continue;
        next[k] = -acc[k] / e;
        dot += (next[k] * u[k]) / norm;
      }
      lambda = dot;
      u = next;
    }
    return Math.sqrt(lambda);
  }

  test.each([
    ['the default 24 x 16 flag', {}],
    [
      'a stiff, bend-heavy 20 x 20 one',
      { springs: { shear: { stiffnessNPerM: 600 }, bend: { stiffnessNPerM: 900 } } },
    ],
    ['a flat 40 x 8 one pinned at two corners', { pins: 'corners', widthM: 2, heightM: 0.4 }],
  ])('bounds the real top frequency of %s from above, within 15 %%', (_, overrides) => {
    const grid =
      'springs' in overrides
        ? { cols: 20, rows: 20 }
        : overrides.widthM
          ? { cols: 40, rows: 8 }
          : { cols: 24, rows: 16 };
    const p = params({ ...QUIET, ...grid, ...overrides });
    const estimate = modalEstimates(p).omegaMax;
    const actual = powerIteration(p);
    expect(estimate / actual).toBeGreaterThan(0.999);
    expect(estimate / actual).toBeLessThan(1.15);
  });

  test('scales as sqrt(k/m): four times the stiffness, twice the frequency', () => {
    const p = params({ ...QUIET });
    const stiff = params({
      ...QUIET,
      springs: {
        structural: { stiffnessNPerM: 1600 },
        shear: { stiffnessNPerM: 320 },
        bend: { stiffnessNPerM: 80 },
      },
    });
    expect(modalEstimates(stiff).omegaMax / modalEstimates(p).omegaMax).toBeCloseTo(2, 6);
    expect(particleMassKg(p)).toBeCloseTo(0.15 / 640, 12);
  });

  test('wind adds damping and, for soft cloth in a strong wind, stiffness', () => {
    const still = modalEstimates(params({ ...QUIET }));
    const windy = modalEstimates(params({ windMPerS: [25, 0, 0], gust: 1 }));
    expect(still.gammaAero).toBe(0);
    expect(windy.gammaAero).toBeGreaterThan(100);
    expect(windy.omegaMax).toBeGreaterThan(still.omegaMax);
  });
});

describe('auto: substeps from the stability bound', () => {
  const p = params({});

  test('the fewest substeps that keep every step within STEP_SAFETY of the critical step', () => {
    for (const integrator of ['euler', 'nsv', 'rk4']) {
      const plan = planFrame(integrator, p, 1 / 60);
      expect(plan.stable).toBe(true);
      expect(plan.stepS * plan.substeps).toBeCloseTo(1 / 60, 12);
      expect(plan.stepS).toBeLessThanOrEqual(STEP_SAFETY * plan.criticalStepS);
      // one substep fewer would step past the safety margin
      expect(1 / 60 / (plan.substeps - 1)).toBeGreaterThan(STEP_SAFETY * plan.criticalStepS);
    }
  });

  test('RK4 takes longer steps than NSV, and explicit Euler far shorter ones', () => {
    const [euler, nsv, rk4] = ['euler', 'nsv', 'rk4'].map((i) => planFrame(i, p, 1 / 60));
    expect(rk4.stepS).toBeGreaterThan(1.4 * nsv.stepS);
    expect(euler.stepS).toBeLessThan(0.3 * nsv.stepS);
  });

  test('stiffer springs take more substeps; a frame that needs too many runs slower instead', () => {
    const stiff = params({ springs: { structural: { stiffnessNPerM: 4000 } } });
    expect(planFrame('nsv', stiff, 1 / 60).substeps).toBeGreaterThan(
      planFrame('nsv', p, 1 / 60).substeps,
    );
    const slow = planFrame('nsv', stiff, 1, { maxSubsteps: 10 });
    expect(slow).toMatchObject({ substeps: 10, slowMotion: true, stable: true });
    expect(slow.dtS).toBeLessThan(1);
    expect(slow.stepS).toBeCloseTo(STEP_SAFETY * slow.criticalStepS, 12);
  });

  test('explicit Euler with an undamped group and no air drag has no stable step; auto runs NSV and says so', () => {
    const undamped = params({ airDampingPerS: 0, springs: { bend: { dampingNsPerM: 0 } } });
    expect(criticalStep('euler', undamped)).toBe(0);
    expect(planFrame('euler', undamped, 1 / 60).stable).toBe(false);
    const auto = planAutoFrame('euler', undamped, 1 / 60);
    expect(auto).toMatchObject({ integrator: 'nsv', stable: true });
    expect(auto.fallback).toMatch(/unstable without damping/);
    expect(planAutoFrame('nsv', p, 1 / 60).fallback).toBe('');
  });

  test('explicit Euler that would need more than MAX_SUBSTEPS a frame runs NSV instead of freezing', () => {
    // Undamped springs leave only the air drag: h <= 0.2 / w^2, a few nanoseconds.
    const weak = params({ springs: { structural: { dampingNsPerM: 0 } } });
    expect(criticalStep('euler', weak)).toBeGreaterThan(0);
    expect(planFrame('euler', weak, 1 / 60).slowMotion).toBe(true);
    const auto = planAutoFrame('euler', weak, 1 / 60);
    expect(auto).toMatchObject({ integrator: 'nsv', slowMotion: false });
    expect(auto.fallback).toMatch(/explicit Euler would need \d+ substeps a frame/);
    // With its dampers explicit Euler runs itself, at c/k.
    expect(planAutoFrame('euler', p, 1 / 60)).toMatchObject({ integrator: 'euler', fallback: '' });
  });

  test('checkStep flags a fixed step beyond the critical one', () => {
    const h = criticalStep('nsv', p);
    expect(checkStep('nsv', p, 0.9 * h)).toMatchObject({ stable: true });
    expect(checkStep('nsv', p, 1.1 * h)).toMatchObject({ stable: false });
    expect(checkStep('nsv', p, 1.1 * h).ratio).toBeCloseTo(1.1, 12);
  });
});

describe('auto never explodes at the limits the lab allows', () => {
  const k = LAB_LIMITS.stiffnessNPerM;
  const c = LAB_LIMITS.dampingNsPerM;
  const w = LAB_LIMITS.windSpeedMPerS.max;
  const springs = (ks, kh, kb, damping) => ({
    structural: { stiffnessNPerM: ks, dampingNsPerM: damping },
    shear: { stiffnessNPerM: kh, dampingNsPerM: damping },
    bend: { stiffnessNPerM: kb, dampingNsPerM: damping },
  });
  const windAt = (deg) => [
    w * Math.cos((deg * Math.PI) / 180),
    0,
    w * Math.sin((deg * Math.PI) / 180),
  ];
  const cases = [
    [
      'softest springs, strongest gusts, face on',
      { springs: springs(k.structural.min, 0, 0, 0), windMPerS: windAt(90), gust: 1 },
    ],
    [
      'softest springs, one pinned corner, strongest gusts',
      { pins: 'top', springs: springs(k.structural.min, 0, 0, 0), windMPerS: windAt(45), gust: 1 },
    ],
    [
      'stiffest springs, no damping, strongest gusts',
      {
        springs: springs(k.structural.max, k.shear.max, k.bend.max, 0),
        windMPerS: windAt(30),
        gust: 1,
      },
    ],
    [
      'stiffest springs, most damping',
      {
        springs: springs(k.structural.max, k.shear.max, k.bend.max, c.max),
        windMPerS: windAt(0),
        gust: 1,
      },
    ],
    ['the defaults, wind from behind the pole', { windMPerS: windAt(180), gust: 1 }],
    ['still air', { windMPerS: [0, 0, 0] }],
  ];

  // Explicit Euler needs up to MAX_SUBSTEPS per frame here, so it gets fewer frames.
  test.each([
    ['nsv', 60],
    ['rk4', 30],
    ['euler', 8],
  ])('%s, every case, for %i frames of 1/60 s on a 16 x 10 flag', (integrator, frames) => {
    for (const [name, overrides] of cases) {
      const p = params({ cols: 16, rows: 10, ...overrides });
      const sim = cpuSim(p, integrator);
      for (let f = 0; f < frames; f += 1) {
        const plan = planAutoFrame(integrator, p, 1 / 60);
        if (plan.integrator !== sim.integrator) sim.setIntegrator(plan.integrator);
        sim.advance(plan.dtS, plan.substeps);
      }
      const health = checkState(sim.readState(), p);
      expect({ name, ok: health.ok }).toEqual({ name, ok: true });
    }
  });
});
