/**
 * Child process for allocation.test.js: runs one long shot after warming the JIT up on exactly
 * the paths it takes, and prints markers around it, so that
 * `node --trace-gc` output between them shows every garbage collection the stepping caused.
 *   node --max-semi-space-size=1 --trace-gc alloc-probe.js <swept|discrete|slopes> <steps>
 * ("slopes": the swept solver with the two zones made slopes, solver-slope.js.)
 */
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { loadScene, worldDefinition } from '../../fixtures/physics/scenes.js';

const [solver, stepsArg] = process.argv.slice(2);
const steps = Number(stepsArg);
const scene = loadScene('classic');
// The classic hole with both zones made sand (so the shot never ends in water), perfectly
// elastic and without deceleration, so one shot runs for as many steps as asked while
// bouncing off faces and vertex circles and crossing zones and the cup.
// With "slopes" both zones pull instead (frictionless, so the ball never stops there either):
// curved flight, contacts and crossings between slopes and flat ground.
const slopes = solver === 'slopes';
const world = createWorld(
  worldDefinition(scene, {
    solver: slopes ? 'swept' : solver,
    restitution: 1,
    rollDecelPerS2: 0,
    zones: scene.zones.map((z, i) =>
      slopes
        ? { kind: 'slope', polygon: z.polygon, g: i === 0 ? [40, 70] : [-60, 20] }
        : { kind: 'sand', polygon: z.polygon },
    ),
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
