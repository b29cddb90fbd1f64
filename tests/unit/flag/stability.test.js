import { accelKernel } from '../../../shared/flag/cpu.js';
import { checkState, maxStretch } from '../../../shared/flag/detectors.js';
import { faceMassKg, restLengths, restState } from '../../../shared/flag/grid.js';
import { LAB_LIMITS, PIN_MODES, windLimitMPerS } from '../../../shared/flag/params.js';
import { sceneUniforms } from '../../../shared/flag/passes.js';
import {
  boundStep,
  checkStep,
  criticalStep,
  criticalStepEuler,
  criticalStepNsv,
  criticalStepRk4,
  criticalStepRk4Box,
  DESIGN_STRAIN,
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

  test('RK4 over a box of modes: the least step of every (w, g) in [0, w] x [0, g], which the corner (w, g) is not', () => {
    // Brute force over a fine grid of the box, against the scan of criticalStepRk4Box.
    for (const [w, g] of [
      [100, 0],
      [100, 60],
      [100, 250],
      [100, 5000],
      [10, 5000],
    ]) {
      let least = Infinity;
      for (let a = 0; a <= 60; a += 1) {
        for (let b = 0; b <= 60; b += 1) {
          if (a === 0 && b === 0) continue;
          least = Math.min(least, criticalStepRk4((w * a) / 60, (g * b) / 60));
        }
      }
      const box = criticalStepRk4Box(w, g);
      expect(box).toBeLessThanOrEqual(least);
      expect(box / least).toBeGreaterThan(0.995);
    }
    // Where it matters: heavy damping on a soft mode is limited by its real root g
    // (h g <= 2.785), so a box whose corner is critically damped (h w = 2.785 there)
    // holds only half that step, and an overdamped corner is not its box's worst mode.
    expect(criticalStepRk4Box(100, 200)).toBeLessThan(0.55 * criticalStepRk4(100, 200));
    expect(criticalStepRk4Box(100, 250)).toBeLessThan(0.85 * criticalStepRk4(100, 250));
    expect(criticalStepRk4Box(100, 1000) * 1000).toBeCloseTo(2.785, 2);
    // A damping ratio of 0.5 is the corner itself: there the box adds only its margin.
    expect(criticalStepRk4Box(100, 100) / criticalStepRk4(100, 100)).toBeGreaterThan(0.99);
  });
});

describe('w_max from the spring constants and the mass', () => {
  /**
   * The top eigenvalue of M^-1 K of the real, finite, pinned grid by power iteration,
   * K applied through the CPU accel kernel: -(a(x + e u) - a(x)) / e about the state x
   * (the rest state unless given), springs only.
   */
  function powerIteration(p, iterations = 400, base = restState(p).position) {
    const uniforms = { ...sceneUniforms(p, restLengths(p)), uWind: [0, 0, 0] };
    const faces = new Float32Array((p.cols - 1) * (p.rows - 1) * 4);
    const zero = new Float32Array(base.length);
    const moved = new Float32Array(base.length);
    const acc = new Float32Array(base.length);
    const acc0 = new Float32Array(base.length);
    accelKernel(acc0, base, zero, faces, uniforms);
    const e = 1e-5 * Math.min(...restLengths(p));
    let u = Float64Array.from(base, (_, k) => (k % 4 === 3 ? 0 : Math.sin(k * 12.9898) % 1));
    let lambda = 0;
    for (let it = 0; it < iterations; it += 1) {
      let norm = 0;
      for (let k = 0; k < u.length; k += 1) norm += u[k] * u[k];
      norm = Math.sqrt(norm);
      for (let k = 0; k < u.length; k += 1) {
        moved[k] = k % 4 === 3 ? base[k] : base[k] + (e * u[k]) / norm;
      }
      accelKernel(acc, moved, zero, faces, uniforms);
      const next = new Float64Array(u.length);
      let dot = 0;
      for (let k = 0; k < u.length; k += 1) {
        if (k % 4 === 3) continue;
        next[k] = -(acc[k] - acc0[k]) / e;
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

  test('in any shape: a sheared or stretched cloth can pass the bound at rest, never the one auto plans with', () => {
    // Structural springs only (no shear to resist a shear): 14 x 14, pinned at the pole.
    const p = params({
      ...QUIET,
      cols: 14,
      rows: 14,
      widthM: 1,
      heightM: 1,
      springs: { shear: { stiffnessNPerM: 0 }, bend: { stiffnessNPerM: 0 } },
    });
    const rest = restState(p);
    /** @param {(x: number, y: number) => [number, number, number]} map */
    const shaped = (map) => {
      const position = Float32Array.from(rest.position);
      for (let o = 0; o < position.length; o += 4) {
        if (position[o + 3] === 0) continue;
        [position[o], position[o + 1], position[o + 2]] = map(
          rest.position[o],
          rest.position[o + 1],
        );
      }
      return position;
    };
    const { omegaMax: atRest, bound } = modalEstimates(p);
    const shapes = {
      // Every cell a rhombus of 30 degrees: row and column springs nearly parallel.
      sheared: shaped((x, y) => [x + 0.866 * (1 - y), 0.5 * y + 0.5, 0]),
      // Every spring stretched by 40 %: the tension stiffens it sideways.
      stretched: shaped((x, y) => [1.4 * x, 1.4 * y - 0.4, 0]),
      // A fold along the fly: rows bent out of the plane.
      folded: shaped((x, y) => [x, y, 0.15 * Math.sin(9 * x)]),
    };
    const found = Object.fromEntries(
      Object.entries(shapes).map(([name, position]) => [name, powerIteration(p, 300, position)]),
    );
    for (const w of Object.values(found)) expect(w).toBeLessThanOrEqual(bound.omegaMax * 1.001);
    expect(found.sheared).toBeGreaterThan(1.2 * atRest);
    expect(found.stretched).toBeGreaterThan(1.05 * atRest);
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
    expect(faceMassKg(p)).toBeCloseTo(0.15 / (31 * 19), 12);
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

  test('the fewest substeps that keep every step within STEP_SAFETY of the bound step', () => {
    for (const integrator of ['euler', 'nsv', 'rk4']) {
      const plan = planFrame(integrator, p, 1 / 60);
      expect(plan.stable).toBe(true);
      expect(plan.boundStepS).toBe(boundStep(integrator, p));
      expect(plan.criticalStepS).toBe(criticalStep(integrator, p));
      expect(plan.stepS * plan.substeps).toBeCloseTo(1 / 60, 12);
      expect(plan.stepS).toBeLessThanOrEqual(STEP_SAFETY * plan.boundStepS);
      // one substep fewer would step past the safety margin
      expect(1 / 60 / (plan.substeps - 1)).toBeGreaterThan(STEP_SAFETY * plan.boundStepS);
    }
  });

  test('the bound step is below the critical step at rest, by what any shape may add', () => {
    for (const integrator of ['euler', 'nsv', 'rk4']) {
      const ratio = boundStep(integrator, p) / criticalStep(integrator, p);
      expect(ratio).toBeLessThanOrEqual(1);
      expect(ratio).toBeGreaterThan(0.7);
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
    expect(slow.stepS).toBeCloseTo(STEP_SAFETY * slow.boundStepS, 12);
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

  test('checkStep flags a fixed step beyond the critical one, and one the bound does not guarantee', () => {
    const h = criticalStep('nsv', p);
    const bound = boundStep('nsv', p);
    expect(checkStep('nsv', p, 0.9 * bound)).toMatchObject({ stable: true, guaranteed: true });
    expect(checkStep('nsv', p, (h + bound) / 2)).toMatchObject({ stable: true, guaranteed: false });
    expect(checkStep('nsv', p, 1.1 * h)).toMatchObject({ stable: false, guaranteed: false });
    expect(checkStep('nsv', p, 1.1 * h).ratio).toBeCloseTo(1.1, 12);
  });
});

describe('the physics does not change with the grid', () => {
  // The default cloth hanging in still air (drag raised so that it settles), on grids
  // of square cells, of cells 14 times taller than wide and 15 times wider than
  // tall. With per-spring constants (the seed's) the 64 x 4 sheet is 8 times softer
  // along the fly and sags by most of its height; with the sheet's constants spread by
  // the cell geometry (grid.js springWeights) it hangs as the square grids do. Wide cells
  // hang a little stiffer: diagonals nearly along the rows, stiff enough to keep the
  // sheet's shear, also stiffen it along the fly (docs/flag.md, "Springs and dampers").
  /** @param {number} cols @param {number} rows */
  function hang(cols, rows) {
    const p = params({ cols, rows, windMPerS: [0, 0, 0], airDampingPerS: 40 });
    const sim = cpuSim(p, 'nsv');
    for (let f = 0; f < 45; f += 1) {
      const plan = planAutoFrame('nsv', p, 1 / 60);
      sim.advance(plan.dtS, plan.substeps);
    }
    const position = sim.readPositions();
    const corner = 4 * ((rows - 1) * cols + cols - 1); // the bottom fly corner
    return {
      drop: -position[corner + 1], // from y = 0 at rest [m]
      stretch: maxStretch(position, p).stretch,
    };
  }

  test('the fly end droops by the same amount on square and tall cells, and within a factor 2 on wide ones', () => {
    const square = hang(16, 11);
    expect(square.drop).toBeGreaterThan(0.002);
    expect(square.drop).toBeLessThan(0.1);
    for (const [cols, rows] of [
      [64, 4],
      [31, 21],
    ]) {
      const other = hang(cols, rows);
      expect(other.stretch).toBeLessThan(0.05);
      expect(Math.abs(other.drop - square.drop)).toBeLessThan(0.1 * square.drop);
    }
    const wide = hang(4, 31);
    expect(wide.stretch).toBeLessThan(0.05);
    expect(wide.drop).toBeGreaterThan(0.5 * square.drop);
    expect(wide.drop).toBeLessThan(square.drop);
  });
});

describe("the lab's wind limit keeps the cloth within the bound's envelope", () => {
  // From rest, the softest cloth the lab allows (no shear or bend springs, no dampers)
  // in the strongest wind it holds with the strongest gusts, for 2 s: its stretch stays
  // within DESIGN_STRAIN, where auto's bound holds, at each pin mode. The same cloth in
  // the lab's top wind would stretch past it: the limit is what the physics needs.
  const soft = {
    structural: { stiffnessNPerM: LAB_LIMITS.stiffnessNPerM.structural.min, dampingNsPerM: 0 },
    shear: { stiffnessNPerM: 0, dampingNsPerM: 0 },
    bend: { stiffnessNPerM: 0, dampingNsPerM: 0 },
  };
  /** @param {string} pins @param {number} speed @param {number} directionDeg */
  function blow(pins, speed, directionDeg, frames = 120) {
    const a = (directionDeg * Math.PI) / 180;
    const p = params({
      cols: 20,
      rows: 14,
      pins,
      springs: soft,
      gust: 1,
      windMPerS: [speed * Math.cos(a), 0, speed * Math.sin(a)],
    });
    const sim = cpuSim(p, 'nsv');
    let worst = 0;
    for (let f = 0; f < frames; f += 1) {
      const plan = planAutoFrame('nsv', p, 1 / 60);
      sim.advance(plan.dtS, plan.substeps);
      if (f % 4 === 3) {
        const state = sim.readState();
        expect(checkState(state, p).ok).toBe(true);
        worst = Math.max(worst, maxStretch(state.position, p).stretch);
      }
    }
    return worst;
  }
  const limit = windLimitMPerS(params({ springs: soft, gust: 1 }));

  test('a 200 N/m cloth holds about 7 m/s with gusts of 1', () => {
    expect(limit).toBeGreaterThan(6);
    expect(limit).toBeLessThan(8);
    expect(windLimitMPerS(params({ gust: 0 }))).toBeCloseTo(Math.sqrt((0.5 * 400) / 0.9), 6);
  });

  test.each([
    ['pole', 90],
    ['corners', 90],
    ['top', 0],
  ])('pins %s, wind at %i degrees', (pins, directionDeg) => {
    expect(PIN_MODES).toContain(pins);
    expect(blow(pins, limit, directionDeg)).toBeLessThan(DESIGN_STRAIN);
  });

  test('the top wind of the lab would stretch it past the envelope', () => {
    expect(blow('corners', LAB_LIMITS.windSpeedMPerS.max, 90, 60)).toBeGreaterThan(DESIGN_STRAIN);
  });
});
