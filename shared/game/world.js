/**
 * The adapter from a loaded level (shared/level `loadLevel` output) to what a hole is
 * played with: the physics world definition of shared/physics `createWorld`, the tee, the
 * full-power shot speed and the time step. The server and every client call this same
 * function, so they simulate with the same numbers.
 */
import { GAME_DEFAULTS } from './defaults.js';

/**
 * @typedef {object} LoadedLevel  (the subset of loadLevel's output used here)
 * @property {[number, number, number, number]} viewBox
 * @property {{ x: number, y: number, r: number }} ball
 * @property {{ x: number, y: number, r: number }} cup
 * @property {Array<{ id?: string, segments: Array<[number, number, number, number]>,
 *   restitution?: number, kick?: number, oneWay?: boolean }>} walls  a bumper's restitution
 *   and kick (ball radii per second); a one-way wall's flag
 * @property {Array<{ kind: string, id?: string, polygon: Array<[number, number]>, decelMultiplier?: number, slope?: [number, number] }>} zones  kind: shared/zone-kinds.js
 * @property {{ restitution?: number, rollDecel?: number }} [settings]
 * @property {Array<{ entry: { x: number, y: number, r: number }, exit: { x: number, y: number } }>} [teleports]
 * @property {import('../level/movers.js').LevelMover[]} [movers]  createWorld's movers, in
 *   scene units and seconds, with the ids of their groups
 */

/**
 * @typedef {object} WorldDefinition  (the createWorld argument; scene units and seconds)
 * @property {Array<[number, number, number, number]>} segments
 * @property {number} radius
 * @property {number} restitution
 * @property {number} rollDecelPerS2
 * @property {number} captureSpeed
 * @property {{ x: number, y: number, r: number } | null} cup
 * @property {Array<{ kind: string, polygon: Array<[number, number]>, decelMultiplier?: number, g?: [number, number] }>} zones
 * @property {number} sandDecelMultiplier
 * @property {{ minX: number, minY: number, maxX: number, maxY: number } | null} bounds
 * @property {'swept' | 'discrete'} solver
 * @property {Array<{ segment: [number, number, number, number], restitution: number,
 *   kick: number, oneWay?: boolean }>} [walls]  the bumpers and one-way walls (only when the
 *   level has any)
 * @property {number} [maxBumperSpeed]  with bumpers: the fastest they may send the ball
 * @property {Array<{ entry: { x: number, y: number, r: number }, exit: { x: number, y: number } }>} [teleports]
 * @property {Array<{ segments: number[][], motion: object, restitution?: number }>} [movers]
 *   the moving walls (shared/physics/movers.js), only when the level has any
 */

/**
 * @typedef {object} HolePhysics
 * @property {WorldDefinition} world
 * @property {{ x: number, y: number }} tee
 * @property {number} maxShotSpeed  scene units per second of a shot vector of length 1
 * @property {number} dtS
 * @property {number} maxTimeS
 */

/**
 * Level settings override the defaults: `restitution` (unitless, 0 to 1) and `rollDecel`
 * (ball radii per s², like the default; docs/levels.md). The level loader has range-checked
 * them already.
 * @param {LoadedLevel} level
 * @param {Partial<typeof GAME_DEFAULTS>} [overrides]  server-wide defaults, for tests
 * @returns {HolePhysics}
 */
export function holePhysics(level, overrides = {}) {
  const defaults = { ...GAME_DEFAULTS, ...overrides };
  const settings = level.settings ?? {};
  const r = level.ball.r;
  const [vx, vy, vw, vh] = level.viewBox;
  const rollDecelRadii = settings.rollDecel ?? defaults.rollDecelRadiiPerS2;
  const restitution = settings.restitution ?? defaults.restitution;
  // Walls of their own (bumpers, one-way walls) go in `walls`; the others are plain segments.
  const isBumper = (/** @type {LoadedLevel['walls'][number]} */ wall) =>
    wall.restitution !== undefined || wall.kick !== undefined || wall.oneWay === true;
  const bumpers = level.walls.filter(isBumper).flatMap((wall) =>
    wall.segments.map((s) => ({
      segment: /** @type {[number, number, number, number]} */ ([...s]),
      restitution: wall.restitution ?? restitution,
      kick: (wall.kick ?? 0) * r,
      ...(wall.oneWay ? { oneWay: true } : {}),
    })),
  );
  /** @type {WorldDefinition} */
  const world = {
    segments: level.walls
      .filter((wall) => !isBumper(wall))
      .flatMap((wall) =>
        wall.segments.map((s) => /** @type {[number, number, number, number]} */ ([...s])),
      ),
    radius: r,
    restitution,
    rollDecelPerS2: rollDecelRadii * r,
    captureSpeed: defaults.captureSpeedRadiiPerS * r,
    cup: { x: level.cup.x, y: level.cup.y, r: level.cup.r },
    zones: level.zones.map((zone) => ({
      kind: zone.kind,
      polygon: zone.polygon.map((p) => /** @type {[number, number]} */ ([p[0], p[1]])),
      // A sand shape's own data-decel-multiplier; otherwise the world's sandDecelMultiplier.
      ...(zone.decelMultiplier === undefined ? {} : { decelMultiplier: zone.decelMultiplier }),
      // A slope's pull, from ball radii per s² to scene units.
      ...(zone.slope === undefined
        ? {}
        : { g: /** @type {[number, number]} */ ([zone.slope[0] * r, zone.slope[1] * r]) }),
    })),
    sandDecelMultiplier: defaults.sandDecelMultiplier,
    // Leaving the drawing's viewBox ends the shot as "out" (a ball over a gap in the walls).
    bounds: { minX: vx, minY: vy, maxX: vx + vw, maxY: vy + vh },
    solver: defaults.solver,
    // Bumpers and teleporters only where the level has some, so a level without keeps its
    // world (and hash).
    ...(bumpers.length > 0
      ? { walls: bumpers, maxBumperSpeed: defaults.maxBumperSpeedRadiiPerS * r }
      : {}),
    ...(level.teleports?.length
      ? {
          teleports: level.teleports.map((t) => ({
            entry: { x: t.entry.x, y: t.entry.y, r: t.entry.r },
            exit: { x: t.exit.x, y: t.exit.y },
          })),
        }
      : {}),
    // Movers as the level gives them, already in scene units and seconds, without their ids.
    ...(level.movers?.length
      ? {
          movers: level.movers.map((m) => ({
            segments: m.segments.map((s) => [...s]),
            motion:
              m.motion.kind === 'rotate'
                ? { ...m.motion, pivot: [...m.motion.pivot] }
                : { ...m.motion, offset: [...m.motion.offset] },
            ...(m.restitution === undefined ? {} : { restitution: m.restitution }),
          })),
        }
      : {}),
  };
  return {
    world,
    tee: { x: level.ball.x, y: level.ball.y },
    maxShotSpeed: defaults.maxShotSpeedRadiiPerS * r,
    dtS: defaults.dtS,
    maxTimeS: defaults.maxShotTimeS,
  };
}
