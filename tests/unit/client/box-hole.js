/**
 * The hole the replay tests play (not a test file): a walled 400 × 200 box, walls 10 in,
 * the tee at (60, 100), the cup at (340, 100), made by the game's own holePhysics; and the
 * server's side of a shot in it, simulated as the room does (trajectory recorded).
 */
import { holePhysics } from '../../../shared/game/world.js';
import { createWorld, simulateShot } from '../../../shared/physics/index.js';

/**
 * @param {{ zones?: Array<{ kind: string, polygon: number[][] }>, movers?: any[] }} [options]
 *   movers: the level's (shared/level: id, segments, motion), on the hole clock
 */
export function boxHole({ zones = [], movers = undefined } = {}) {
  const physics = holePhysics({
    viewBox: [0, 0, 400, 200],
    ball: { x: 60, y: 100, r: 5 },
    cup: { x: 340, y: 100, r: 10 },
    walls: [
      {
        segments: [
          [10, 10, 390, 10],
          [390, 10, 390, 190],
          [390, 190, 10, 190],
          [10, 190, 10, 10],
        ],
      },
    ],
    zones: /** @type {any} */ (zones),
    ...(movers ? { movers } : {}),
  });
  const world = createWorld(physics.world);
  const { dtS, maxTimeS } = physics;
  /**
   * @param {{ x: number, y: number }} start
   * @param {number} vx
   * @param {number} vy
   */
  const serverShot = (start, vx, vy) =>
    simulateShot(world, { x: start.x, y: start.y, vx, vy }, { dtS, maxTimeS, record: true });
  return { physics, world, serverShot };
}
