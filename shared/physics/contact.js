/**
 * Contact response of the swept solver: every wall feature the ball touches at the contact
 * point takes part, so corners, wedges and slots are one impact, not a chain of re-hits.
 *
 * Frictionless impact against immovable walls (thesis eq. 4.8: v' = -k v along the normal,
 * the tangential part kept). With several features touching at once, with unit normals n_i
 * pointing towards the ball, the admissible velocities form the cone C = { v : v . n_i >= 0 }.
 * The impact is split into compression and restitution (Poisson's hypothesis):
 *   compression  v_c = the projection of v onto C (the perfectly inelastic outcome),
 *   restitution  v'  = v_c + k (v_c - v).
 * For one feature this is exactly v' = v - (1 + k)(v . n) n, the seed's eq. 4.11/4.13, and
 * for two perpendicular walls hit at once it gives v' = -k v. Because a projection onto a
 * convex cone satisfies v_c . (v - v_c) = 0, |v'|^2 = |v_c|^2 + k^2 |v - v_c|^2: energy is
 * kept exactly for k = 1 and lost otherwise, and v' is admissible for every touching feature
 * that v approached. In 2D the projection is v itself, its projection onto one of the lines
 * v . n_i = 0, or 0, whichever admissible candidate is nearest v.
 */
import { cellAt } from './broadphase.js';
import { capNormalValid, faceTouchSide } from './capsule.js';
import * as geometryLayout from './geometry.js';
import * as stateLayout from './state.js';
import * as tolerances from './tolerance.js';

// Constants are bound here once as module-local constants: V8 compiles those into the
// code, but reads an imported binding from its module cell at every use, and a step
// uses dozens (docs/physics.md, "Speed").
const { SEG_STRIDE } = geometryLayout;
const { X, Y } = stateLayout;
const { DIR_TOL } = tolerances;

// The only Math functions used here (docs/physics.md, determinism), bound once: a global
// lookup per call is slow in VM contexts such as the test runner's.
const { abs, sqrt } = Math;

/** At most this many touching features take part in one impact (the rest are ignored). */
export const MAX_TOUCHING = 16;

/**
 * Collects into the world's scratch.normals (2 doubles each) the unit normals of every
 * feature touching the ball at its position, starting with the feature just hit (scratch
 * hitFeature and hitNormal, from the solver's query), and their ids into scratch.touchIds.
 * Feature ids: face of segment i is i; circle of vertex v is segCount + v.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st  ball state (state.js)
 * @returns {number} the number of normals written
 */
export function gatherTouching(w, st) {
  const out = w.scratch.normals;
  const ids = w.scratch.touchIds;
  const px = st[X];
  const py = st[Y];
  const hitFeature = w.scratch.hitFeature;
  out[0] = w.scratch.hitNormal[0];
  out[1] = w.scratch.hitNormal[1];
  ids[0] = hitFeature;
  let count = 1;
  const cell = cellAt(w.wallGrid, px, py);
  if (cell < 0) return count;
  const { seg, segVert, vertXY, vertCap, segCount } = w.walls;
  const r = w.radius;
  const tolLen = w.tolLen;
  const reach = r + tolLen;
  const vertStamp = w.scratch.vertStamp;
  const stamp = nextStamp(w);
  if (hitFeature >= segCount) vertStamp[hitFeature - segCount] = stamp;
  const { cellStart, cellItems } = w.wallGrid;
  for (let k = cellStart[cell], end = cellStart[cell + 1]; k < end && count < MAX_TOUCHING; k++) {
    const i = cellItems[k];
    // Farther than the reach from the segment's line: neither its face nor its vertex circles
    // (which lie on the line) can touch.
    const o = i * SEG_STRIDE;
    if (abs(seg[o + 4] * px + seg[o + 5] * py + seg[o + 6]) > reach) continue;
    if (i !== hitFeature) {
      const side = faceTouchSide(seg, i, r, tolLen, px, py);
      if (side !== 0) {
        out[2 * count] = side * seg[i * SEG_STRIDE + 4];
        out[2 * count + 1] = side * seg[i * SEG_STRIDE + 5];
        ids[count] = i;
        count++;
      }
    }
    for (let e = 0; e < 2 && count < MAX_TOUCHING; e++) {
      const v = segVert[2 * i + e];
      if (vertStamp[v] === stamp || vertCap[v] === 0) continue;
      vertStamp[v] = stamp;
      const mx = px - vertXY[2 * v];
      const my = py - vertXY[2 * v + 1];
      const dist = sqrt(mx * mx + my * my);
      if (dist > reach || dist === 0) continue;
      out[2 * count] = mx / dist;
      out[2 * count + 1] = my / dist;
      if (capNormalValid(w, v, out, count)) {
        ids[count] = segCount + v;
        count++;
      }
    }
  }
  return count;
}

/** Stamps stay below 2^30 so they remain small integers (no boxing) in every engine. */
const STAMP_LIMIT = 0x3fffffff;

/**
 * A fresh stamp for the world's visited-marks (segments, vertices, zone edges); clears the
 * marks when the counter reaches STAMP_LIMIT, so a stale mark can never equal a live stamp.
 * @param {import('./world.js').World} w
 */
export function nextStamp(w) {
  const s = w.scratch;
  s.stamp++;
  if (s.stamp >= STAMP_LIMIT) {
    s.segStamp.fill(0);
    s.vertStamp.fill(0);
    s.edgeStamp.fill(0);
    s.stamp = 1;
  }
  return s.stamp;
}

/**
 * The impact law above, for a ball moving along a unit direction at some speed s.
 * In: io[0], io[1] the direction, io[2] the restitution k in [0, 1]. Out: io[0], io[1] the
 * new direction, io[2] the factor on the speed: the new speed is s * io[2] (exactly 1 for
 * k = 1, so elastic bounces keep the speed bit-exact). Doubles go in and out through io so
 * that the call allocates nothing (state.js).
 * @param {Float64Array} normals  unit normals, 2 doubles each
 * @param {number} count
 * @param {Float64Array} io
 */
export function resolveImpact(normals, count, io) {
  const ux = io[0];
  const uy = io[1];
  const k = io[2];
  const out = io;
  let cx = ux;
  let cy = uy;
  if (!admissible(normals, count, ux, uy)) {
    // Nearest admissible candidate among the projections onto the lines v . n_i = 0 (the
    // distance to candidate i is |u . n_i|); none admissible means the apex, 0.
    cx = 0;
    cy = 0;
    // Squared distances of unit vectors are at most 4: 4 is "none yet" (a literal, so the
    // engine keeps this double unboxed).
    let best = 4;
    for (let i = 0; i < count; i++) {
      const un = ux * normals[2 * i] + uy * normals[2 * i + 1];
      if (un >= -DIR_TOL) continue;
      const qx = ux - un * normals[2 * i];
      const qy = uy - un * normals[2 * i + 1];
      if (un * un < best && admissible(normals, count, qx, qy)) {
        best = un * un;
        cx = qx;
        cy = qy;
      }
    }
  }
  const jx = cx - ux;
  const jy = cy - uy;
  const vx = cx + k * jx;
  const vy = cy + k * jy;
  const norm = sqrt(vx * vx + vy * vy);
  if (norm === 0) {
    out[0] = ux;
    out[1] = uy;
    out[2] = 0;
    return;
  }
  out[0] = vx / norm;
  out[1] = vy / norm;
  out[2] = k === 1 ? 1 : sqrt(cx * cx + cy * cy + k * k * (jx * jx + jy * jy));
}

/**
 * @param {Float64Array} normals
 * @param {number} count
 * @param {number} vx
 * @param {number} vy
 */
function admissible(normals, count, vx, vy) {
  for (let i = 0; i < count; i++) {
    if (vx * normals[2 * i] + vy * normals[2 * i + 1] < -DIR_TOL) return false;
  }
  return true;
}
