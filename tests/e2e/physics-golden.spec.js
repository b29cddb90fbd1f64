/**
 * Determinism across engines (issue 3): Chromium, importing shared/physics from the real
 * server exactly as the client does, reproduces the golden hashes recorded in Node
 * (tests/fixtures/physics/golden.json) for every shot of every case: the fixture courses one
 * test each, the nine Classic holes in one per solver, the eleven Funfair holes (every course
 * element, slopes included) in one, the mover holes of issue 16 (a windmill, a sliding gate;
 * every shot at its own tick of the hole clock) in one.
 */
import { test, expect } from './fixtures.js';
import { goldenRunner, loadGolden, runnerInput } from '../fixtures/physics/golden.js';
import { MOVER_COURSES } from '../fixtures/physics/scenes.js';

const golden = loadGolden();
const builtin = golden.cases.filter((c) => c.scene.startsWith('builtin-'));
const funfair = builtin.filter((c) => c.scene.startsWith('builtin-funfair-'));
const classic = builtin.filter((c) => !funfair.includes(c));
const movers = golden.cases.filter((c) => MOVER_COURSES.includes(c.scene));
const groups = [
  ...golden.cases
    .filter((c) => !builtin.includes(c) && !movers.includes(c))
    .map((c) => [c.name, [c]]),
  ...['swept', 'discrete'].map((solver) => [
    `the Classic course (9 holes, ${solver})`,
    classic.filter((c) => c.solver === solver),
  ]),
  // Every course element, slopes included (swept: the discrete solver has no slopes).
  [`the Funfair course (${funfair.length} holes, swept)`, funfair],
  // Loaded from their level files as the server would; each shot at its own hole-clock tick.
  [`the mover holes (${movers.map((c) => c.scene).join(', ')})`, movers],
];

for (const [title, cases] of groups) {
  test(`Chromium reproduces the golden hashes of ${title}, bit for bit`, async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('/');
    for (const c of cases) {
      const input = { moduleUrl: '/shared/physics/index.js', ...runnerInput(golden, c) };
      const { hashes, digest } = await page.evaluate(goldenRunner, input);
      expect(hashes).toHaveLength(c.hashes.length);
      const first = hashes.findIndex((h, i) => h !== c.hashes[i]);
      expect({ case: c.name, firstDifferentShot: first, digest }).toEqual({
        case: c.name,
        firstDifferentShot: -1,
        digest: c.digest,
      });
    }
    expect(consoleErrors).toEqual([]);
  });
}

test('the page runs shared/physics as served, with the same tool-facing API', async ({ page }) => {
  await page.goto('/');
  const api = await page.evaluate(async () => {
    const physics = await import('/shared/physics/index.js');
    const world = physics.createWorld({ segments: [[0, 0, 100, 0]], radius: 5 });
    let error = null;
    try {
      physics.createWorld({ segments: [], radius: -1 });
    } catch (err) {
      error = { name: err.name, field: err.field };
    }
    return { exports: Object.keys(physics).sort(), solver: world.solver, error };
  });
  expect(api.exports).toEqual(
    expect.arrayContaining(['createWorld', 'hashState', 'PhysicsDefinitionError', 'simulateShot']),
  );
  expect(api.solver).toBe('swept');
  expect(api.error).toEqual({ name: 'PhysicsDefinitionError', field: 'radius' });
});
