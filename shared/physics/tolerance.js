/**
 * The numerical tolerances of shared/physics, derived once here and used everywhere.
 *
 * Coordinates are doubles. Near geometry whose coordinates reach magnitude S (the world's
 * `scale`: the largest absolute coordinate of any wall, zone, cup or bound, or the radius if
 * larger), one unit in the last place is ulp(S) = S * 2^-52. A signed distance, a contact
 * point or a miss distance computed from a handful of such coordinates is off by a few
 * ulp(S); a ball sliding along a wall adds a few ulp(S) per step.
 *
 * REL_TOL = 2^-40 = 4096 * 2^-52 sits a factor 4096 above that rounding, so no rounding
 * artefact crosses it, and a factor of about 1000 below the accuracy the swept solver is held
 * to (1e-9 of the course size), so nothing it hides is visible in the results.
 *
 * - Length tolerance `tolLen = S * REL_TOL` (scene units): two distances closer than this are
 *   equal. The ball "touches" a wall when its gap is at most tolLen (which walls take part in
 *   an impact, whether it slides along a face); endpoints of a face are extended by tolLen so
 *   faces and vertex circles overlap instead of leaving a seam; zone crossings within tolLen
 *   of the start of a piece of path are the one it starts on.
 * - Direction tolerance DIR_TOL = REL_TOL (dimensionless, a cosine): a unit direction whose
 *   component along a unit normal is at most DIR_TOL is tangent to it. The deflection such a
 *   graze would have caused is below 2 * (1 + k) * 2^-40 rad, i.e. < 4e-12 rad, and the
 *   depth it can reach is DIR_TOL per unit of path, i.e. ~1e-12 of the course.
 * - Cone tolerance `coneTol = tolLen / r` (a cosine): the angle that tolLen subtends on a
 *   vertex circle of radius r, used where a vertex circle meets a face.
 *
 * Consequence, stated in docs/physics.md: the swept solver never lets the ball's centre come
 * closer to a wall than r - tolLen (up to the DIR_TOL * path-length bound above).
 */

/** 2^-40, written without `**` (not allowed in shared/physics). */
export const REL_TOL = 1 / 1099511627776;

/** Directions: a cosine at or below this is "tangent" (see above). */
export const DIR_TOL = REL_TOL;

/**
 * @param {number} scale  largest absolute coordinate of the world's geometry (scene units)
 * @returns {number} the length tolerance, scene units
 */
export function lengthTolerance(scale) {
  return scale * REL_TOL;
}
