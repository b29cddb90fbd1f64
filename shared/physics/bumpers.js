/**
 * Bumpers: walls with a restitution k of their own, in [0, 2] (above 1 a wall gives energy),
 * and a kick u >= 0 (scene units / s), a push away from the wall at every contact. For one
 * feature touched, with the unit normal n pointing towards the ball:
 *
 *   v' = v - (1 + k)(v . n) n + u n
 *
 * which for the world's own k and u = 0 is the impact law of contact.js. Several features
 * touched at once (a corner, a slot) take part in one impact as contact.js describes, with
 * the largest k among the features the ball moves into, and the sum of their kicks u_i n_i
 * added to the outcome. A vertex circle takes the largest k and the largest u of the walls
 * meeting there, so a bumper's ends bounce like the bumper.
 *
 * Bounded: the new speed is at most the world's maxBumperSpeed, and, as for every wall,
 * contacts past the step's elastic budget (solver-swept.js) are perfectly inelastic and kick
 * nothing, so a ball between two bumpers gains speed only up to the cap and never overflows.
 * A world whose walls all have its restitution and no kick has no bumpers (world.bumpers is
 * null) and never comes here: its results are bit for bit those without this module.
 */
import * as tolerances from './tolerance.js';

const { DIR_TOL } = tolerances;
const { max, sqrt } = Math;

/**
 * @typedef {{ k: Float64Array, u: Float64Array }} Bumpers  k and u per feature id (the face
 *   of segment i is i, the circle of vertex v is segCount + v)
 */

/**
 * @param {import('./definition.js').WallProperties} props  per segment
 * @param {import('./geometry.js').WallGeometry} walls
 * @returns {Bumpers}
 */
export function buildBumpers(props, walls) {
  const { segCount, vertCount, segVert } = walls;
  const k = new Float64Array(segCount + vertCount);
  const u = new Float64Array(segCount + vertCount);
  k.set(props.restitution);
  u.set(props.kick);
  for (let i = 0; i < segCount; i++) {
    for (let e = 0; e < 2; e++) {
      const f = segCount + segVert[2 * i + e];
      k[f] = max(k[f], props.restitution[i]);
      u[f] = max(u[f], props.kick[i]);
    }
  }
  return { k, u };
}

/**
 * The restitution and the kick of an impact with `count` touching features (contact.js
 * gatherTouching: their normals and ids), for a ball moving along the unit direction
 * (ux, uy): the largest k of the features it moves into (the one just hit always counts),
 * and the sum of their kicks. Out: io[2] the restitution, kick[0], kick[1] the kick vector.
 * @param {Bumpers} bumpers
 * @param {Float64Array} normals
 * @param {Int32Array} ids
 * @param {number} count
 * @param {number} ux
 * @param {number} uy
 * @param {Float64Array} io
 * @param {Float64Array} kick
 */
export function bumperImpact(bumpers, normals, ids, count, ux, uy, io, kick) {
  let k = 0;
  let kx = 0;
  let ky = 0;
  for (let i = 0; i < count; i++) {
    const nx = normals[2 * i];
    const ny = normals[2 * i + 1];
    if (i > 0 && ux * nx + uy * ny >= -DIR_TOL) continue; // moving along it or away
    const f = ids[i];
    k = max(k, bumpers.k[f]);
    const u = bumpers.u[f];
    kx += u * nx;
    ky += u * ny;
  }
  io[2] = k;
  kick[0] = kx;
  kick[1] = ky;
}

/**
 * The velocity after an impact with a kick: the speed s and unit direction (dx, dy) the
 * impact law gave, plus the kick, capped at maxSpeed. Out: io[0], io[1] the direction,
 * io[2] the speed.
 * @param {number} s
 * @param {number} dx
 * @param {number} dy
 * @param {Float64Array} kick
 * @param {number} maxSpeed
 * @param {Float64Array} io
 */
export function kicked(s, dx, dy, kick, maxSpeed, io) {
  const vx = s * dx + kick[0];
  const vy = s * dy + kick[1];
  const speed = sqrt(vx * vx + vy * vy);
  if (speed === 0) {
    io[0] = dx;
    io[1] = dy;
    io[2] = 0;
    return;
  }
  io[0] = vx / speed;
  io[1] = vy / speed;
  io[2] = speed < maxSpeed ? speed : maxSpeed;
}
