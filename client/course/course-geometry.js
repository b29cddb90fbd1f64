/**
 * What the course view draws of a hole, from its physics world: the game screen (a hole
 * from the server's `holeStart`) and the replay page (a level's `physics`) build it the same
 * way, so a replay shows the course exactly as the game did.
 */

/**
 * @param {{ name: string, tee: { x: number, y: number }, world: any }} hole  world: the
 *   physics world definition (shared/game/world.js WorldDefinition)
 * @param {[number, number, number, number]} [viewBox]  for a world without bounds
 * @returns {import('./course-view.js').LevelGeometry}
 */
export function courseGeometry(hole, viewBox = [0, 0, 1000, 1000]) {
  const bounds = hole.world.bounds;
  return {
    name: hole.name,
    viewBox: bounds
      ? [bounds.minX, bounds.minY, bounds.maxX - bounds.minX, bounds.maxY - bounds.minY]
      : viewBox,
    ball: { x: hole.tee.x, y: hole.tee.y, r: hole.world.radius },
    cup: hole.world.cup ?? { x: -1e6, y: -1e6, r: 0 },
    // The walls drawn are the physics segments themselves: what you see is what you hit;
    // bumpers (walls of their own restitution or kick) and one-way walls apart, so they can
    // look it (course-view.js draws a one-way wall's way through as arrows).
    teleports: hole.world.teleports ?? [],
    // Movers: drawn as their segments at u = 0, turned and moved to the pose of the hole
    // time by course-view.js setMoverPoses (the physics' own pose function).
    movers: (hole.world.movers ?? []).map((/** @type {any} */ m) => ({
      segments: m.segments,
      pivot: m.motion.kind === 'rotate' ? m.motion.pivot : null,
    })),
    // Slopes, so the course can shade them and show which way they pull.
    slopes: (hole.world.zones ?? [])
      .filter((/** @type {any} */ z) => z.kind === 'slope' && Array.isArray(z.g))
      .map((/** @type {any} */ z) => ({ polygon: z.polygon, g: z.g })),
    walls: [
      { id: 'physics', segments: hole.world.segments },
      ...['bumpers', 'one-way'].map((id) => ({
        id,
        segments: (hole.world.walls ?? [])
          .filter((/** @type {any} */ w) => (w.oneWay === true) === (id === 'one-way'))
          .map((/** @type {any} */ w) => w.segment),
      })),
    ],
  };
}
