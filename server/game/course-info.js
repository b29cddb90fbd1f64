/**
 * Courses as the server holds them (HoleDefs with their compiled worlds, from the level
 * catalog) and as the Match knows them (CourseInfo: ids, names, pars and each hole's shot
 * parameters, never a world, so that an event log stays small and plain).
 */

/**
 * A hole ready to play: the level's name and par, its physics parameters (shared/game
 * holePhysics) and the compiled world (shared/physics createWorld).
 * @typedef {object} HoleDef
 * @property {string} levelId
 * @property {string} name
 * @property {number | null} par
 * @property {{ tee: { x: number, y: number }, dtS: number, maxTimeS: number,
 *   maxShotSpeed: number, world?: object }} physics  holePhysics's fields (`world`, the
 *   definition, may be left out when `worldText` has it)
 * @property {unknown} world      the compiled world the shots are simulated in
 * @property {string} [worldText] JSON of the world definition, made once (by the level check)
 */

/**
 * @typedef {object} Course
 * @property {string | null} id  a built-in course id, or null for a custom list
 * @property {string} name
 * @property {HoleDef[]} holes
 */

/** @typedef {import('../../shared/game/match/state.js').CourseInfo} CourseInfo */

/** @type {WeakMap<Course, CourseInfo>} */
const infos = new WeakMap();

/**
 * What the Match needs of a course. Made once per Course, so the default course is one
 * object shared by every room (the match treats it as read-only).
 * @param {Course | null} course
 * @returns {CourseInfo | null}
 */
export function courseInfo(course) {
  if (!course) return null;
  let info = infos.get(course);
  if (!info) {
    info = {
      id: course.id,
      name: course.name,
      holes: course.holes.map((def) => ({
        levelId: def.levelId,
        name: def.name,
        par: def.par,
        tee: { x: def.physics.tee.x, y: def.physics.tee.y },
        dtS: def.physics.dtS,
        maxTimeS: def.physics.maxTimeS,
        maxShotSpeed: def.physics.maxShotSpeed,
      })),
    };
    infos.set(course, info);
  }
  return info;
}
