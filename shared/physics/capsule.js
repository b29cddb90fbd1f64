/**
 * Narrowphase of the swept solver: the time of impact of the ball's centre, moving along a
 * straight ray p + u s (|u| = 1, s = distance in scene units), with one wall feature.
 *
 * A segment inflated by the ball radius r is a capsule (Box2D's segment-vs-circle as a
 * capsule of radius 0): two faces, the segment's line offset by +-r along its normal, and a
 * circle of radius r around each vertex. The ball touches the wall exactly when its centre
 * reaches the capsule, so the contact is the first crossing of the ray with a face (within
 * the segment's extent) or with a vertex circle. All functions are pure and allocate
 * nothing, and pass their doubles through the world's path query (broadphase.js) rather than
 * as arguments; tolerances come from tolerance.js.
 */
import * as queryLayout from './broadphase.js';
import * as geometryLayout from './geometry.js';
import * as tolerances from './tolerance.js';

// Constants are bound here once as module-local constants: V8 compiles those into the
// code, but reads an imported binding from its module cell at every use, and a step
// uses dozens (docs/physics.md, "Speed").
const { Q_LIMIT, Q_PX, Q_PY, Q_TOI, Q_UX, Q_UY } = queryLayout;
const { SEG_STRIDE } = geometryLayout;
const { DIR_TOL } = tolerances;

// The only Math functions used here (docs/physics.md, determinism), bound once: a global
// lookup per call is slow in VM contexts such as the test runner's.
const { abs, sqrt } = Math;

/**
 * Face of segment i, for the query's path (broadphase.js: Q_PX .. Q_UY) up to q[Q_LIMIT].
 * With d0 = a px + b py + c the signed distance of the centre from the line (eq. 4.6) and the
 * ball on side S = sign(d0), the distance to the face along the normal is S d0 - r and it
 * closes at the rate w = -S (a ux + b uy) per unit of path, so the face is reached after
 * s = (S d0 - r) / w, and counts if the foot point at that moment lies on the segment
 * (extended by tolLen at each end so that faces and vertex circles overlap). A ball already
 * within r of the line (rounding, or a bad start) and closing is hit at s = 0.
 * @param {import('./world.js').World} w
 * @param {number} i  segment index
 * @param {Float64Array} q  path query
 * @returns {boolean} whether it is hit; the distance is then in q[Q_TOI]
 */
export function faceToi(w, i, q) {
  const seg = w.walls.seg;
  const o = i * SEG_STRIDE;
  const px = q[Q_PX];
  const py = q[Q_PY];
  const ux = q[Q_UX];
  const uy = q[Q_UY];
  const a = seg[o + 4];
  const b = seg[o + 5];
  const d0 = a * px + b * py + seg[o + 6];
  const dn = a * ux + b * uy;
  const side = d0 > 0 ? 1 : d0 < 0 ? -1 : dn > 0 ? -1 : 1;
  const closing = -side * dn;
  // Parallel, tangent within DIR_TOL, or moving away: a face is never hit that way.
  if (closing <= DIR_TOL) return false;
  const gap = side * d0 - w.radius;
  const s = gap > 0 ? gap / closing : 0;
  if (s > q[Q_LIMIT]) return false;
  const lambda = seg[o + 7] * (px + ux * s - seg[o]) + seg[o + 8] * (py + uy * s - seg[o + 1]);
  if (lambda < -w.tolLen || lambda > seg[o + 9] + w.tolLen) return false;
  q[Q_TOI] = s;
  return true;
}

/**
 * Circle of radius r around vertex v, for the query's path up to q[Q_LIMIT]. With m = p - v,
 * the ray meets the circle where |m + u s|^2 = r^2, s^2 + 2 (m.u) s + |m|^2 - r^2 = 0. The
 * path's miss distance from the vertex, h = |m x u|, gives the discriminant without
 * cancellation as (r - h)(r + h), and the entry root is taken as
 * (|m|^2 - r^2) / (-(m.u) + sqrt(disc)), which is stable near contact. The test is exact (a
 * path missing by less than r is a contact, however shallow); the one tangency that is
 * structural rather than chance, a ball sliding along a face past that face's own vertex, is
 * recognised by the caller (slidesAlongIncidentFace).
 * @param {import('./world.js').World} w
 * @param {number} v  vertex index
 * @param {Float64Array} q  path query
 * @returns {boolean} whether it is hit; the distance is then in q[Q_TOI]
 */
export function capToi(w, v, q) {
  const r = w.radius;
  const ux = q[Q_UX];
  const uy = q[Q_UY];
  const mx = q[Q_PX] - w.walls.vertXY[2 * v];
  const my = q[Q_PY] - w.walls.vertXY[2 * v + 1];
  const mu = mx * ux + my * uy;
  if (mu >= 0) return false;
  const mm = mx * mx + my * my;
  const c = mm - r * r;
  if (c <= 0) {
    // Touching (or inside by rounding): a contact now if the ball closes on the vertex
    // faster than DIR_TOL, i.e. -(u . m) / |m| > DIR_TOL; a tangent velocity (what a k = 0
    // impact on this circle leaves) slides off it.
    if (!(mu * mu > DIR_TOL * DIR_TOL * mm)) return false;
    q[Q_TOI] = 0;
    return true;
  }
  const h = abs(mx * uy - my * ux);
  if (h >= r) return false;
  // The closing rate at the contact point is sqrt(disc) / r; at or below DIR_TOL the path is
  // tangent (this only differs from h >= r by far less than the rounding of disc).
  const disc = (r - h) * (r + h);
  if (disc <= DIR_TOL * DIR_TOL * r * r) return false;
  const s = c / (sqrt(disc) - mu);
  if (s > q[Q_LIMIT]) return false;
  q[Q_TOI] = s;
  return true;
}

/**
 * Whether the ball at the query's start, moving along its direction, slides along a face that
 * ends at vertex v: it touches that face's line (gap within tolLen) and moves parallel to it
 * (|u . n| <= DIR_TOL). Then its path is tangent to the vertex circle in exact arithmetic (the
 * circle and the face meet there with the same tangent), so any contact the rounded numbers
 * would report with the circle is spurious: at a free end or a convex join the ball rolls
 * straight on.
 * @param {import('./world.js').World} w
 * @param {number} v
 * @param {Float64Array} q  path query
 */
export function slidesAlongIncidentFace(w, v, q) {
  const walls = w.walls;
  const seg = walls.seg;
  for (let j = walls.vertDirStart[v], end = walls.vertDirStart[v + 1]; j < end; j++) {
    const o = walls.vertSeg[j] * SEG_STRIDE;
    const a = seg[o + 4];
    const b = seg[o + 5];
    if (abs(a * q[Q_UX] + b * q[Q_UY]) > DIR_TOL) continue;
    const d = a * q[Q_PX] + b * q[Q_PY] + seg[o + 6];
    if (abs(abs(d) - w.radius) <= w.tolLen) return true;
  }
  return false;
}

/**
 * Whether the contact normal n = normals[2 * j], normals[2 * j + 1] on the circle of vertex v
 * lies on its valid arc (geometry.js): n . t_i <= coneTol for every incident direction t_i. A
 * normal off the arc is inside a neighbour's capsule, whose face is hit no later, so
 * rejecting it loses no contact.
 * @param {import('./world.js').World} w
 * @param {number} v
 * @param {Float64Array} normals
 * @param {number} j
 */
export function capNormalValid(w, v, normals, j) {
  const walls = w.walls;
  const dirs = walls.vertDir;
  const nx = normals[2 * j];
  const ny = normals[2 * j + 1];
  for (let i = walls.vertDirStart[v], end = walls.vertDirStart[v + 1]; i < end; i++) {
    if (nx * dirs[2 * i] + ny * dirs[2 * i + 1] > w.coneTol) return false;
  }
  return true;
}

/**
 * Side (+1 / -1 along the segment's normal) on which the ball touches face i at p, within
 * tolLen, or 0 when it does not touch it.
 * @param {Float64Array} seg
 * @param {number} i
 * @param {number} r
 * @param {number} tolLen
 * @param {number} px
 * @param {number} py
 */
export function faceTouchSide(seg, i, r, tolLen, px, py) {
  const o = i * SEG_STRIDE;
  const d = seg[o + 4] * px + seg[o + 5] * py + seg[o + 6];
  if (abs(d) > r + tolLen) return 0;
  const lambda = seg[o + 7] * (px - seg[o]) + seg[o + 8] * (py - seg[o + 1]);
  if (lambda < -tolLen || lambda > seg[o + 9] + tolLen) return 0;
  return d >= 0 ? 1 : -1;
}
