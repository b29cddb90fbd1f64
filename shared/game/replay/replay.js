/**
 * A replay: one hole as a room played it, a few numbers per shot. The level, the hole's
 * physics parameters, the players, and each shot in order (who, the hole tick it started
 * at, its velocity, and the outcome and state hash of the server's simulation); positions
 * are not kept: simulating the shots again gives them (verify.js), and the hashes say
 * whether it gave the same. The Match makes one when a hole ends (`holeReplay`); whoever
 * stores it adds its id and the level's content hash (level-hash.js).
 *
 * `replayProblem` checks a replay read from outside (a file, a store) field by field.
 */
import { HOLE_STATUS, OUTCOMES } from '../../protocol.js';

/** The replay format's version. */
export const REPLAY_VERSION = 1;

/**
 * The physics a replay was simulated with: the swept solver of shared/physics, whose results
 * are bit-exact in every engine. A change of the physics that moves any ball is a new version
 * (swept-2: a rotating mover's gaps are bounded in the frame that turns with it, which changes
 * some shots that meet a windmill: a blade now carries on a ball it used to pass through;
 * docs/physics.md, "Movers").
 */
export const PHYSICS_VERSION = 'swept-2';

/**
 * The earlier physics versions whose replays this code still rolls the same, and on which
 * worlds (a level's physics world definition): a version's change moves only some balls.
 * swept-2 changed only what a rotating mover does.
 * @type {Readonly<Record<string, (world: any) => boolean>>}
 */
const SAME_ROLL_AS_NOW = Object.freeze({
  'swept-1': (world) => !(world?.movers ?? []).some((m) => m?.motion?.kind === 'rotate'),
});

/**
 * Whether a replay simulated with `physics` may roll the same here: this version, or an
 * earlier one that some worlds roll the same under (then `physicsRollsSame` decides, given
 * the world).
 * @param {string} physics
 */
export function physicsKnown(physics) {
  return physics === PHYSICS_VERSION || Object.hasOwn(SAME_ROLL_AS_NOW, physics);
}

/**
 * Whether a replay simulated with `physics` rolls the same here on this world.
 * @param {string} physics
 * @param {any} world  the level's physics world definition (its `movers` decide)
 */
export function physicsRollsSame(physics, world) {
  if (physics === PHYSICS_VERSION) return true;
  return Object.hasOwn(SAME_ROLL_AS_NOW, physics) && SAME_ROLL_AS_NOW[physics](world);
}

/**
 * @typedef {object} HoleReplay
 * @property {number} v              REPLAY_VERSION
 * @property {string} physics        PHYSICS_VERSION
 * @property {string} levelId
 * @property {string} levelName
 * @property {number | null} par
 * @property {number} startedAt      when the hole started (server ms)
 * @property {{ tee: { x: number, y: number }, dtS: number, maxTimeS: number,
 *   maxShotSpeed: number }} hole   the physics parameters the shots were simulated with
 * @property {number} maxStrokes     the room's stroke cap
 * @property {Array<{ id: string, name: string, color: string }>} players
 * @property {import('../match/state.js').HoleShot[]} shots
 * @property {Array<{ playerId: string, strokes: number, status: string }>} results
 * @property {string} [id]           given by the store
 * @property {string} [levelHash]    the level's content hash (level-hash.js), given by the shell
 */

/**
 * The replay of the hole that has just ended.
 * @param {import('../match/state.js').MatchState} state  at the hole's end
 * @returns {HoleReplay}
 */
export function holeReplay(state) {
  const hole = /** @type {NonNullable<typeof state.hole>} */ (state.hole);
  const index = hole.index;
  // The players who left are in it if they finished the hole or shot in it (a player who
  // left before finishing has shots and no result).
  const shot = new Set(hole.shots.map((s) => s.playerId));
  const players = [
    ...state.players.map((p) => ({ id: p.id, name: p.name, color: p.color })),
    ...state.departed
      .filter(
        (d) => (d.statuses[index] !== null && d.statuses[index] !== undefined) || shot.has(d.id),
      )
      .map((d) => ({ id: d.id, name: d.name, color: d.color })),
  ];
  const results = [
    ...state.players.map((p) => ({
      playerId: p.id,
      strokes: p.strokes,
      status: /** @type {string} */ (p.holeStatus),
    })),
    ...state.departed
      .filter((d) => d.statuses[index] !== null && d.statuses[index] !== undefined)
      .map((d) => ({
        playerId: d.id,
        strokes: /** @type {number} */ (d.scores[index]),
        status: /** @type {string} */ (d.statuses[index]),
      })),
  ];
  return {
    v: REPLAY_VERSION,
    physics: PHYSICS_VERSION,
    levelId: hole.levelId,
    levelName: hole.name,
    par: hole.par,
    startedAt: hole.startedAt,
    hole: {
      tee: { x: hole.tee.x, y: hole.tee.y },
      dtS: hole.dtS,
      maxTimeS: hole.maxTimeS,
      maxShotSpeed: hole.maxShotSpeed,
    },
    maxStrokes: state.options.maxStrokes,
    players,
    shots: hole.shots.map((s) => ({ ...s })),
    results,
  };
}

const STATUSES = new Set(Object.values(HOLE_STATUS));

/**
 * What is wrong with a replay read from outside, naming the field; null when nothing is.
 * @param {unknown} value
 * @returns {string | null}
 */
export function replayProblem(value) {
  const r = /** @type {any} */ (value);
  if (!r || typeof r !== 'object' || Array.isArray(r)) return 'the replay is not a JSON object';
  if (r.v !== REPLAY_VERSION) return `v: expected ${REPLAY_VERSION}, got ${JSON.stringify(r.v)}`;
  if (typeof r.physics !== 'string') return 'physics: expected a string';
  if (typeof r.levelId !== 'string' || r.levelId === '') return 'levelId: expected a level id';
  const finite = (/** @type {unknown} */ x) => typeof x === 'number' && Number.isFinite(x);
  const h = r.hole;
  if (!h || !finite(h.tee?.x) || !finite(h.tee?.y)) return 'hole.tee: expected { x, y }';
  for (const key of ['dtS', 'maxTimeS', 'maxShotSpeed']) {
    if (!finite(h[key]) || h[key] <= 0) return `hole.${key}: expected a number above 0`;
  }
  if (!Number.isInteger(r.maxStrokes) || r.maxStrokes < 1)
    return 'maxStrokes: expected an integer >= 1';
  if (!Array.isArray(r.players)) return 'players: expected an array';
  const ids = new Set();
  for (const [i, p] of r.players.entries()) {
    if (typeof p?.id !== 'string' || typeof p?.name !== 'string') {
      return `players[${i}]: expected { id, name, color }`;
    }
    ids.add(p.id);
  }
  if (!Array.isArray(r.shots)) return 'shots: expected an array';
  for (const [i, s] of r.shots.entries()) {
    const at = `shots[${i}]`;
    if (!ids.has(s?.playerId)) return `${at}.playerId: not one of the players`;
    if (!Number.isInteger(s.tick) || s.tick < 0) return `${at}.tick: expected an integer >= 0`;
    if (!finite(s.vx) || !finite(s.vy)) return `${at}: vx and vy must be finite numbers`;
    if (!OUTCOMES.includes(s.outcome))
      return `${at}.outcome: expected one of ${OUTCOMES.join(', ')}`;
    if (s.hash !== null && typeof s.hash !== 'string')
      return `${at}.hash: expected a string or null`;
  }
  if (!Array.isArray(r.results)) return 'results: expected an array';
  for (const [i, x] of r.results.entries()) {
    if (!ids.has(x?.playerId)) return `results[${i}].playerId: not one of the players`;
    if (!Number.isInteger(x.strokes) || x.strokes < 0)
      return `results[${i}].strokes: expected an integer >= 0`;
    if (!STATUSES.has(x.status))
      return `results[${i}].status: expected one of ${[...STATUSES].join(', ')}`;
  }
  return null;
}
