/**
 * Determinism (issue 3): recorded random shots (1,000 per fixture course case, 1,008 from the
 * tees of the nine built-in holes with each solver) give exactly the recorded final-state
 * hashes. tests/e2e/physics-golden.spec.js checks the same
 * hashes in Chromium, so Node and the browser agree bit for bit.
 */
import {
  goldenRunner,
  loadGolden,
  NODE_MODULE_URL,
  runnerInput,
} from '../../fixtures/physics/golden.js';
import { createWorld, hashState, simulateShot } from '../../../shared/physics/index.js';

const golden = loadGolden();

describe('golden hashes', () => {
  test('cover 1,000 recorded shots per fixture course, 1,000 per solver on Classic and 1,000 on Funfair', () => {
    const builtin = golden.cases.filter((c) => c.scene.startsWith('builtin-'));
    const funfair = builtin.filter((c) => c.scene.startsWith('builtin-funfair-'));
    const classic = builtin.filter((c) => !funfair.includes(c));
    const fixtures = golden.cases.filter((c) => !c.scene.startsWith('builtin-'));
    expect(fixtures.length).toBeGreaterThanOrEqual(3);
    // The nine Classic holes with each solver; the nine Funfair holes with the swept solver
    // (the discrete one has no slopes).
    expect(classic.filter((c) => c.solver === 'swept')).toHaveLength(9);
    expect(classic.filter((c) => c.solver === 'discrete')).toHaveLength(9);
    expect(funfair.filter((c) => c.solver === 'swept')).toHaveLength(9);
    expect(funfair.filter((c) => c.solver === 'discrete')).toHaveLength(0);
    for (const c of golden.cases) expect(c.hashes).toHaveLength(golden.shots[c.shots].length);
    for (const c of fixtures) expect(golden.shots[c.shots].length).toBeGreaterThanOrEqual(1000);
    const shots = (cases) => cases.reduce((n, c) => n + golden.shots[c.shots].length, 0);
    for (const solver of ['swept', 'discrete']) {
      expect(shots(classic.filter((c) => c.solver === solver))).toBeGreaterThanOrEqual(1000);
    }
    expect(shots(funfair)).toBeGreaterThanOrEqual(1000);
  });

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
