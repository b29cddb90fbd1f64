/**
 * Child process for allocation.test.js: runs one long shot after warming the JIT up on exactly
 * the paths it takes, and prints markers around it, so that
 * `node --trace-gc` output between them shows every garbage collection the stepping caused.
 *   node --max-semi-space-size=1 --trace-gc alloc-probe.js <swept|discrete> <steps>
 */
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { loadScene, worldDefinition } from '../../fixtures/physics/scenes.js';

const [solver, stepsArg] = process.argv.slice(2);
const steps = Number(stepsArg);
const scene = loadScene('classic');
// The classic hole with both zones made sand (so the shot never ends in water), perfectly
// elastic and without deceleration, so one shot runs for as many steps as asked while
// bouncing off faces and vertex circles and crossing zones and the cup.
const world = createWorld(
  worldDefinition(scene, {
    solver,
    restitution: 1,
    rollDecelPerS2: 0,
    zones: scene.zones.map((z) => ({ kind: 'sand', polygon: z.polygon })),
  }),
);
const dtS = 1 / 960;
const shot = { x: scene.ball.x, y: scene.ball.y, vx: 300, vy: 170 };
// Two warm-up shots: the first collects type feedback (a branch first taken before the
// engine allocated feedback for the function deoptimizes once, in the second).
for (let i = 0; i < 2; i++) simulateShot(world, shot, { dtS, maxTimeS: (steps / 4) * dtS });
console.log('PROBE-BEGIN');
const result = simulateShot(world, shot, { dtS, maxTimeS: steps * dtS });
console.log('PROBE-END');
console.log(JSON.stringify({ steps: result.steps, contacts: result.contacts.length }));
