import {
  FlagParamError,
  DEFAULT_PARAMS,
  resolveParams,
  scaleSprings,
} from '../../../shared/flag/params.js';
import { createCpuBackend } from '../../../shared/flag/cpu-backend.js';
import { FlagSimulation } from '../../../shared/flag/simulation.js';
import { cpuSim, params } from './helpers.js';

describe('parameters', () => {
  test('the defaults: a 32 x 20, 1.5 m x 1 m, 150 g flag on its pole, in a 6.3 m/s wind', () => {
    expect(resolveParams()).toMatchObject({
      cols: 32,
      rows: 20,
      widthM: 1.5,
      heightM: 1,
      massKg: 0.15,
      pins: 'pole',
      gust: 0,
    });
    expect(Object.isFrozen(DEFAULT_PARAMS)).toBe(true);
  });

  test('overrides merge per spring group and per field', () => {
    const p = resolveParams({ springs: { bend: { stiffnessNPerM: 5 } } });
    expect(p.springs.bend).toEqual({
      stiffnessNPerM: 5,
      dampingNsPerM: DEFAULT_PARAMS.springs.bend.dampingNsPerM,
    });
    expect(p.springs.structural).toEqual(DEFAULT_PARAMS.springs.structural);
  });

  test.each([
    [{ cols: 1 }, 'cols'],
    [{ rows: 2.5 }, 'rows'],
    [{ massKg: 0 }, 'massKg'],
    [{ windMPerS: [1, 2] }, 'windMPerS'],
    [{ windMPerS: [1, NaN, 0] }, 'windMPerS[1]'],
    [{ gust: 2 }, 'gust'],
    [{ pins: 'left' }, 'pins'],
    [{ springs: { structural: { stiffnessNPerM: -1 } } }, 'springs.structural.stiffnessNPerM'],
    [{ springs: { twist: {} } }, 'springs.twist'],
    [{ colour: 'red' }, 'colour'],
  ])('%j is refused with a FlagParamError naming %s', (overrides, field) => {
    expect(() => resolveParams(/** @type {any} */ (overrides))).toThrow(FlagParamError);
    try {
      resolveParams(/** @type {any} */ (overrides));
    } catch (err) {
      expect(err).toMatchObject({ code: 'FLAG_PARAM', field });
      expect(err.message.startsWith(`${field}: `)).toBe(true);
    }
  });

  test('scaleSprings multiplies every stiffness by one factor and every damping by the other', () => {
    const p = scaleSprings(resolveParams(), 3, 0.5);
    for (const group of ['structural', 'shear', 'bend']) {
      expect(p.springs[group].stiffnessNPerM).toBeCloseTo(
        3 * DEFAULT_PARAMS.springs[group].stiffnessNPerM,
        12,
      );
      expect(p.springs[group].dampingNsPerM).toBeCloseTo(
        0.5 * DEFAULT_PARAMS.springs[group].dampingNsPerM,
        12,
      );
    }
  });
});

describe('a simulation', () => {
  const p = params({ cols: 10, rows: 6, gust: 0.7 });

  test('counts steps and time; advance splits a frame into equal substeps', () => {
    const sim = cpuSim(p, 'nsv');
    sim.advance(0.01, 4);
    expect(sim.steps).toBe(4);
    expect(sim.timeS).toBeCloseTo(0.01, 15);
  });

  test('repeats exactly, gusts included, and another gust seed gives another run', () => {
    const run = (q) => {
      const sim = cpuSim(q, 'rk4');
      for (let s = 0; s < 200; s += 1) sim.step(5e-4);
      return Array.from(sim.readPositions());
    };
    expect(run(p)).toEqual(run(p));
    expect(run(params({ cols: 10, rows: 6, gust: 0.7, gustSeed: 2 }))).not.toEqual(run(p));
  });

  test('switching integrator or parameters keeps the state and the clock', () => {
    const sim = cpuSim(p, 'nsv');
    for (let s = 0; s < 50; s += 1) sim.step(5e-4);
    const before = sim.readPositions();
    sim.setIntegrator('rk4');
    sim.setParams(params({ cols: 10, rows: 6, windMPerS: [1, 0, 0] }));
    expect(Array.from(sim.readPositions())).toEqual(Array.from(before));
    expect(sim.steps).toBe(50);
    expect(sim.integrator).toBe('rk4');
    expect(() => sim.setParams(params({ cols: 11, rows: 6 }))).toThrow(/new grid size/);
  });

  test('new pins take effect on the state: unpinned particles get their mass back', () => {
    const sim = cpuSim(p, 'nsv');
    sim.setParams(params({ cols: 10, rows: 6, gust: 0.7, pins: 'top' }));
    const position = sim.readPositions();
    expect(position[3]).toBe(0); // (0, 0) still pinned
    expect(position[4 * 10 + 3]).toBeGreaterThan(0); // (0, 1) free now
  });

  test('reset returns to rest at t = 0', () => {
    const sim = cpuSim(p, 'euler');
    const rest = sim.readPositions();
    sim.advance(0.01, 100);
    sim.reset();
    expect(Array.from(sim.readPositions())).toEqual(Array.from(rest));
    expect([sim.steps, sim.timeS]).toEqual([0, 0]);
  });

  test('refuses an unknown integrator', () => {
    expect(
      () =>
        new FlagSimulation(createCpuBackend(), p, { integrator: /** @type {any} */ ('verlet') }),
    ).toThrow(/euler, nsv or rk4/);
  });
});
