/**
 * Narrowphase of the swept solver: the time of impact of the ball's centre, moving along a
 * straight ray p + u s (|u| = 1, s = distance in scene units), with one wall feature.
 *
 * A segment inflated by the ball radius r is a capsule (Box2D's segment-vs-circle as a
 * capsule of radius 0): two faces, the segment's line offset by +-r along its normal, and a
 * circle of radius r around each vertex. The ball touches the wall exactly when its centre
 * reaches the capsule, so the contact is the first crossing of the ray with a face (within
 * the segment's extent) or with a vertex circle. All functions are pure and allocate
 * nothing; tolerances come from tolerance.js.
 */
import { SEG_STRIDE } from './geometry.js';
import { DIR_TOL } from './tolerance.js';

/** Returned when a feature is not hit within the query distance. */
export const NO_HIT = -1;

/**
 * Face of segment i. With d0 = a px + b py + c the signed distance of the centre from the
 * line (eq. 4.6) and the ball on side S = sign(d0), the distance to the face along the
 * normal is S d0 - r and it closes at the rate w = -S (a ux + b uy) per unit of path, so the
 * face is reached after s = (S d0 - r) / w, and counts if the foot point at that moment lies
 * on the segment (extended by tolLen at each end so that faces and vertex circles overlap).
 * A ball already within r of the line (rounding, or a bad start) and closing is hit at s = 0.
 * @param {Float64Array} seg  segment table (geometry.js)
 * @param {number} i  segment index
 * @param {number} r  ball radius
 * @param {number} tolLen  length tolerance
 * @param {number} px
 * @param {number} py
 * @param {number} ux
 * @param {number} uy
 * @param {number} sMax  query distance
 * @returns {number} distance to the contact, or NO_HIT
 */
export function faceToi(seg, i, r, tolLen, px, py, ux, uy, sMax) {
  const o = i * SEG_STRIDE;
  const a = seg[o + 4];
  const b = seg[o + 5];
  const d0 = a * px + b * py + seg[o + 6];
  const dn = a * ux + b * uy;
  const side = d0 > 0 ? 1 : d0 < 0 ? -1 : dn > 0 ? -1 : 1;
  const closing = -side * dn;
  // Parallel, tangent within DIR_TOL, or moving away: a face is never hit that way.
  if (closing <= DIR_TOL) return NO_HIT;
  const gap = side * d0 - r;
  const s = gap > 0 ? gap / closing : 0;
  if (s > sMax) return NO_HIT;
  const lambda = seg[o + 7] * (px + ux * s - seg[o]) + seg[o + 8] * (py + uy * s - seg[o + 1]);
  if (lambda < -tolLen || lambda > seg[o + 9] + tolLen) return NO_HIT;
  return s;
}

/**
 * Vertex circle of radius r around (vx, vy). With m = p - v, the ray meets the circle where
 * |m + u s|^2 = r^2, s^2 + 2 (m.u) s + |m|^2 - r^2 = 0. The path's miss distance from the
 * vertex, h = |m x u|, gives the discriminant without cancellation as (r - h)(r + h), and the
 * entry root is taken as (|m|^2 - r^2) / (-(m.u) + sqrt(disc)), which is stable near contact.
 * The test is exact (a path missing by less than r is a contact, however shallow); the one
 * tangency that is structural rather than chance, a ball sliding along a face past that
 * face's own vertex, is recognised by the caller (slidesAlongIncidentFace).
 * @param {number} vx
 * @param {number} vy
 * @param {number} r
 * @param {number} px
 * @param {number} py
 * @param {number} ux
 * @param {number} uy
 * @param {number} sMax
 * @returns {number} distance to the contact, or NO_HIT
 */
export function capToi(vx, vy, r, px, py, ux, uy, sMax) {
  const mx = px - vx;
  const my = py - vy;
  const mu = mx * ux + my * uy;
  if (mu >= 0) return NO_HIT;
  const mm = mx * mx + my * my;
  const c = mm - r * r;
  if (c <= 0) {
    // Touching (or inside by rounding): a contact now if the ball closes on the vertex
    // faster than DIR_TOL, i.e. -(u . m) / |m| > DIR_TOL; a tangent velocity (what a k = 0
    // impact on this circle leaves) slides off it.
    return mu * mu > DIR_TOL * DIR_TOL * mm ? 0 : NO_HIT;
  }
  const h = Math.abs(mx * uy - my * ux);
  if (h >= r) return NO_HIT;
  // The closing rate at the contact point is sqrt(disc) / r; at or below DIR_TOL the path is
  // tangent (this only differs from h >= r by far less than the rounding of disc).
  const disc = (r - h) * (r + h);
  if (disc <= DIR_TOL * DIR_TOL * r * r) return NO_HIT;
  const s = c / (Math.sqrt(disc) - mu);
  return s <= sMax ? s : NO_HIT;
}

/**
 * Whether the ball at p, moving along u, slides along a face that ends at vertex v: it
 * touches that face's line (gap within tolLen) and moves parallel to it (|u . n| <= DIR_TOL).
 * Then its path is tangent to the vertex circle in exact arithmetic (the circle and the face
 * meet there with the same tangent), so any contact the rounded numbers would report with
 * the circle is spurious: at a free end or a convex join the ball rolls straight on.
 * @param {import('./geometry.js').WallGeometry} walls
 * @param {number} v
 * @param {number} r
 * @param {number} tolLen
 * @param {number} px
 * @param {number} py
 * @param {number} ux
 * @param {number} uy
 */
export function slidesAlongIncidentFace(walls, v, r, tolLen, px, py, ux, uy) {
  const seg = walls.seg;
  for (let j = walls.vertDirStart[v], end = walls.vertDirStart[v + 1]; j < end; j++) {
    const o = walls.vertSeg[j] * SEG_STRIDE;
    const a = seg[o + 4];
    const b = seg[o + 5];
    if (Math.abs(a * ux + b * uy) > DIR_TOL) continue;
    const d = a * px + b * py + seg[o + 6];
    if (Math.abs(Math.abs(d) - r) <= tolLen) return true;
  }
  return false;
}

/**
 * Whether a contact normal n on the circle of vertex v lies on its valid arc (geometry.js):
 * n . t_j <= coneTol for every incident direction t_j. A normal off the arc is inside a
 * neighbour's capsule, whose face is hit no later, so rejecting it loses no contact.
 * @param {import('./geometry.js').WallGeometry} walls
 * @param {number} v
 * @param {number} nx
 * @param {number} ny
 * @param {number} coneTol
 */
export function capNormalValid(walls, v, nx, ny, coneTol) {
  const dirs = walls.vertDir;
  for (let j = walls.vertDirStart[v], end = walls.vertDirStart[v + 1]; j < end; j++) {
    if (nx * dirs[2 * j] + ny * dirs[2 * j + 1] > coneTol) return false;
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
  if (Math.abs(d) > r + tolLen) return 0;
  const lambda = seg[o + 7] * (px - seg[o]) + seg[o + 8] * (py - seg[o + 1]);
  if (lambda < -tolLen || lambda > seg[o + 9] + tolLen) return 0;
  return d >= 0 ? 1 : -1;
}
