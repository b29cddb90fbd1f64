/**
 * Determinism (issue 3): recorded random shots (1,000 per fixture course case, 1,008 from the
 * tees of the built-in holes (nine Classic with each solver, eleven Funfair swept), 1,000 on each mover hole of issue 16, every
 * one at its own tick of the hole clock) give exactly the recorded final-state hashes.
 * tests/e2e/physics-golden.spec.js checks the same hashes in Chromium, so Node and the browser
 * agree bit for bit.
 */
import {
  goldenRunner,
  loadGolden,
  NODE_MODULE_URL,
  runnerInput,
} from '../../fixtures/physics/golden.js';
import { loadScene, MOVER_COURSES, worldDefinition } from '../../fixtures/physics/scenes.js';
import { createWorld, hashState, simulateShot } from '../../../shared/physics/index.js';

const golden = loadGolden();
/** The cases on a world with movers (the mover holes, and any built-in hole that has some). */
const withMovers = golden.cases.filter((c) => worldDefinition(loadScene(c.scene)).movers);

describe('golden hashes', () => {
  test('cover 1,000 recorded shots per fixture course, 1,000 per solver on Classic and 1,000 on Funfair', () => {
    const builtin = golden.cases.filter((c) => c.scene.startsWith('builtin-'));
    const funfair = builtin.filter((c) => c.scene.startsWith('builtin-funfair-'));
    const classic = builtin.filter((c) => !funfair.includes(c));
    const fixtures = golden.cases.filter((c) => !c.scene.startsWith('builtin-'));
    expect(fixtures.length).toBeGreaterThanOrEqual(5);
    // The nine Classic holes with each solver; the eleven Funfair holes with the swept solver
    // (the discrete one has no slopes).
    expect(classic.filter((c) => c.solver === 'swept')).toHaveLength(9);
    expect(classic.filter((c) => c.solver === 'discrete')).toHaveLength(9);
    expect(funfair.filter((c) => c.solver === 'swept')).toHaveLength(11);
    expect(funfair.filter((c) => c.solver === 'discrete')).toHaveLength(0);
    for (const c of golden.cases) expect(c.hashes).toHaveLength(golden.shots[c.shots].length);
    for (const c of fixtures) expect(golden.shots[c.shots].length).toBeGreaterThanOrEqual(1000);
    const shots = (cases) => cases.reduce((n, c) => n + golden.shots[c.shots].length, 0);
    for (const solver of ['swept', 'discrete']) {
      expect(shots(classic.filter((c) => c.solver === solver))).toBeGreaterThanOrEqual(1000);
    }
    expect(shots(funfair)).toBeGreaterThanOrEqual(1000);
  });

  test('the mover holes are cases with the shots at their own hole-clock ticks; a walls-only world has every shot at tick 0', () => {
    for (const scene of MOVER_COURSES) {
      expect(withMovers.filter((c) => c.scene === scene && c.solver === 'swept')).toHaveLength(1);
    }
    for (const c of golden.cases) {
      const ticks = golden.shots[c.shots].map((shot) => shot[4] ?? 0);
      expect(ticks.every((t) => Number.isSafeInteger(t) && t >= 0)).toBe(true);
      if (!withMovers.includes(c)) {
        expect(ticks.every((t) => t === 0)).toBe(true);
        continue;
      }
      // Every shot carries its tick; they are varied, from 0 to past 10^6, with many of them
      // beyond 10^5 (10^7 at 1/120 s is a day's play).
      expect(golden.shots[c.shots].every((shot) => shot.length === 5)).toBe(true);
      expect(new Set(ticks).size).toBeGreaterThan(0.6 * ticks.length);
      expect(ticks.filter((t) => t < 100).length).toBeGreaterThan(0.1 * ticks.length);
      expect(ticks.filter((t) => t >= 1e5).length).toBeGreaterThan(0.1 * ticks.length);
      expect(Math.max(...ticks)).toBeGreaterThan(1e6);
    }
  });

  test.each(MOVER_COURSES)(
    "%s: balls at rest in the swept area are struck by the mover wherever it is at the shot's tick, and the movers change the shots",
    (scene) => {
      const c = withMovers.find((k) => k.scene === scene);
      const definition = worldDefinition(loadScene(scene), { solver: c.solver });
      const world = createWorld(definition);
      const bare = createWorld({ ...definition, movers: undefined });
      const options = { dtS: c.dtS, maxTimeS: c.maxTimeS };
      const shots = golden.shots[c.shots];
      const rests = shots.filter(([, , vx, vy]) => vx === 0 && vy === 0);
      expect(rests.length).toBeGreaterThanOrEqual(100);
      // Struck from rest at many phases: every one of them moves (a contact, off its start).
      const struck = rests.map(([x, y, , , startTick]) => {
        const r = simulateShot(world, { x, y, vx: 0, vy: 0 }, { ...options, startTick });
        return r.contacts.length > 0 && (r.x !== x || r.y !== y);
      });
      expect(struck.every(Boolean)).toBe(true);
      // ... at every eighth of the first mover's cycle, so with its blades or its gate anywhere.
      const { periodS, phase } = definition.movers[0].motion;
      const eighths = rests.map(([, , , , startTick]) => {
        const u = (startTick * c.dtS) / periodS + phase;
        return Math.floor(8 * (u - Math.floor(u)));
      });
      expect(new Set(eighths).size).toBe(8);
      // The rolling shots: the movers decide some of them (the walls-only hole ends them
      // elsewhere; measured 263 of 875 at the windmill, 50 at the gate, which only the shots
      // through the gap between its fences meet).
      const rolling = shots.filter(([, , vx, vy]) => vx !== 0 || vy !== 0);
      const changed = rolling.filter(([x, y, vx, vy, startTick]) => {
        const shot = { x, y, vx, vy };
        return (
          simulateShot(world, shot, { ...options, startTick }).hash !==
          simulateShot(bare, shot, options).hash
        );
      });
      expect(changed.length).toBeGreaterThan(0.04 * rolling.length);
    },
  );

  test.each(golden.cases.map((c) => [c.name, c]))(
    '%s: every final state hashes as recorded',
    async (_name, c) => {
      const { hashes, digest } = await goldenRunner({
        moduleUrl: NODE_MODULE_URL,
        ...runnerInput(golden, c),
      });
      const first = hashes.findIndex((h, i) => h !== c.hashes[i]);
      expect({ firstDifferentShot: first, digest }).toEqual({
        firstDifferentShot: -1,
        digest: c.digest,
      });
    },
  );
});

describe('hashState', () => {
  test('is the result hash, and changes with any bit of the state', () => {
    const world = createWorld({ segments: [[0, 0, 100, 0]], radius: 5, rollDecelPerS2: 10 });
    const result = simulateShot(
      world,
      { x: 50, y: -20, vx: 13, vy: 31 },
      { dtS: 1 / 60, maxTimeS: 10 },
    );
    expect(result.hash).toMatch(/^[0-9a-f]{16}$/);
    expect(hashState(result)).toBe(result.hash);
    const nudged = { ...result, x: result.x + result.x * Number.EPSILON };
    expect(nudged.x).not.toBe(result.x);
    expect(hashState(nudged)).not.toBe(result.hash);
    expect(hashState({ ...result, steps: result.steps + 1 })).not.toBe(result.hash);
    expect(hashState({ ...result, outcome: 'timeout' })).not.toBe(result.hash);
  });
});
