/**
 * Small helpers shared by the physics tests (not a test file: jest only runs *.test.js).
 */
import { createWorld, simulateShot } from '../../../shared/physics/index.js';

/** The six step sizes of issue 3, seconds. */
export const DTS = [1 / 30, 1 / 60, 1 / 120, 1 / 240, 1 / 480, 1 / 960];
export const SOLVERS = ['swept', 'discrete'];

/**
 * @param {object} def  createWorld definition
 * @param {{ x: number, y: number, vx: number, vy: number }} shot
 * @param {{ dtS?: number, maxTimeS?: number, record?: boolean, solver?: string }} [opts]
 */
export function shoot(def, shot, { dtS = 1 / 120, maxTimeS = 20, record = false, solver } = {}) {
  const world = createWorld(solver ? { ...def, solver } : def);
  return simulateShot(world, shot, { dtS, maxTimeS, record });
}

/** Axis-aligned rectangle walls (closed, corners shared). */
export function rectangle(x0, y0, x1, y1) {
  return [
    [x0, y0, x1, y0],
    [x1, y0, x1, y1],
    [x1, y1, x0, y1],
    [x0, y1, x0, y0],
  ];
}

/** Relative difference |a - b| / max(|b|, tiny). */
export function rel(a, b) {
  return Math.abs(a - b) / Math.max(Math.abs(b), 1e-300);
}

/** Direction angle of a vector, radians. */
export function angle(vx, vy) {
  return Math.atan2(vy, vx);
}

/** Smallest difference of two angles, radians. */
export function angleDiff(a, b) {
  let d = a - b;
  while (d > Math.PI) d -= 2 * Math.PI;
  while (d < -Math.PI) d += 2 * Math.PI;
  return Math.abs(d);
}

/**
 * Rows of a recorded trajectory as [t, x, y].
 * @param {Float64Array} tr
 */
export function rows(tr) {
  const out = [];
  for (let i = 0; i < tr.length; i += 3) out.push([tr[i], tr[i + 1], tr[i + 2]]);
  return out;
}
