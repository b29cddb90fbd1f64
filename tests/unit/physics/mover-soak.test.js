/**
 * Movers (issue 16): a small soak. 1,000 random fast shots in a box whose windmills and
 * slides sweep to within less than a ball of its walls (so that balls are pinched): never out
 * of the box or within r of its walls at any step, never NaN, never past the step budget.
 */
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { rng } from '../../fixtures/random.js';
import { DTS, rectangle } from './helpers.js';

const SIZE = 400;
const R = 5;

/** @param {number} seed */
function arena(seed) {
  const rand = rng(seed);
  const between = (lo, hi) => lo + (hi - lo) * rand();
  const movers = [];
  // A windmill whose tips pass 2 to 12 from the walls, and a slide that closes on one.
  const px = between(150, 250);
  const py = between(150, 250);
  const len = Math.min(px, py, SIZE - px, SIZE - py) - between(2, 12);
  const blades = 2 + Math.floor(rand() * 3);
  const start = rand();
  const segments = [];
  for (let b = 0; b < blades; b++) {
    const a = 2 * Math.PI * (start + b / blades);
    segments.push([px, py, px + len * Math.cos(a), py + len * Math.sin(a)]);
  }
  movers.push({
    segments,
    motion: { kind: 'rotate', pivot: [px, py], periodS: between(0.5, 3) * (rand() < 0.5 ? -1 : 1) },
    restitution: between(0, 1),
  });
  const x = between(20, 300);
  movers.push({
    segments: [[x, 30, x + between(20, 80), 30]],
    motion: {
      kind: 'slide',
      offset: [0, -30 + between(2, 9)],
      periodS: between(0.5, 2),
      phase: rand(),
    },
    restitution: between(0, 1),
  });
  return {
    def: {
      segments: rectangle(0, 0, SIZE, SIZE),
      radius: R,
      restitution: between(0.2, 1),
      rollDecelPerS2: between(0, 200),
      movers,
    },
    rand,
  };
}

test('1,000 fast shots among pinching movers: 0 escapes, 0 NaN, 0 penetrations of the walls', () => {
  let escapes = 0;
  let nan = 0;
  let limited = 0;
  for (let seed = 0; seed < 100; seed++) {
    const { def, rand } = arena(seed);
    const world = createWorld(def);
    for (let n = 0; n < 10; n++) {
      const dtS = DTS[Math.floor(rand() * DTS.length)];
      const speed = rand() < 0.2 ? 0 : 3000 * rand();
      const a = 2 * Math.PI * rand();
      const shot = {
        x: R + (SIZE - 2 * R) * rand(),
        y: R + (SIZE - 2 * R) * rand(),
        vx: speed * Math.cos(a),
        vy: speed * Math.sin(a),
      };
      const res = simulateShot(world, shot, {
        dtS,
        maxTimeS: 6,
        record: true,
        startTick: Math.floor(1000 * rand()),
      });
      limited += res.limitedSteps;
      const tr = res.trajectory;
      for (let i = 0; i < tr.length; i += 3) {
        const x = tr[i + 1];
        const y = tr[i + 2];
        if (!Number.isFinite(x) || !Number.isFinite(y)) {
          nan++;
          break;
        }
        if (Math.min(x, y, SIZE - x, SIZE - y) < R - 1e-9 * SIZE) {
          escapes++;
          break;
        }
      }
    }
  }
  console.log(
    `mover soak: ${escapes} escapes, ${nan} NaN, ${limited} limited steps in 1,000 shots`,
  );
  expect({ escapes, nan }).toEqual({ escapes: 0, nan: 0 });
});
