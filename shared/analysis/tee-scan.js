/**
 * The tee scan: every shot of the aim grid (aim.js) from the tee, once. It answers the hole in
 * one, draws the heatmap (heatmap.js), and its resting places are the fewest-strokes search's
 * first frontier (fewest.js).
 */
import { aimGrid } from './aim.js';

/** Outcome codes of the scan, one byte per shot. */
export const SCAN_OUTCOMES = Object.freeze(['rest', 'holed', 'water', 'out', 'timeout']);
/** A shot the budget left unplayed. */
export const NOT_PLAYED = 255;

/**
 * @typedef {object} TeeScan
 * @property {number} directions
 * @property {number} powers
 * @property {Float64Array} aims      (vx, vy) per shot (aim.js aimGrid)
 * @property {Uint8Array} outcomes    SCAN_OUTCOMES index per shot, NOT_PLAYED past the budget
 * @property {Float64Array} ends      (x, y) where each shot left the ball
 * @property {Float64Array} landings  (x, y) where the next shot is played from
 * @property {boolean} complete       every shot was played
 */

/**
 * @param {import('./shooter.js').Shooter} shooter
 * @param {{ directions: number, powers: number }} grid
 * @returns {TeeScan}
 */
export function scanTee(shooter, grid) {
  const { directions, powers } = grid;
  const n = directions * powers;
  const aims = aimGrid(directions, powers);
  const outcomes = new Uint8Array(n).fill(NOT_PLAYED);
  const ends = new Float64Array(2 * n);
  const landings = new Float64Array(2 * n);
  const { x, y } = shooter.tee;
  let complete = true;
  for (let i = 0; i < n; i += 1) {
    const landing = shooter.shoot(x, y, aims[2 * i], aims[2 * i + 1]);
    if (!landing) {
      complete = false;
      break;
    }
    outcomes[i] = SCAN_OUTCOMES.indexOf(landing.outcome);
    ends[2 * i] = landing.endX;
    ends[2 * i + 1] = landing.endY;
    landings[2 * i] = landing.x;
    landings[2 * i + 1] = landing.y;
  }
  return { directions, powers, aims, outcomes, ends, landings, complete };
}

const HOLED = SCAN_OUTCOMES.indexOf('holed');

/** Aces replayed with the game's step, most surrounded first, before none is taken as proof. */
const ACES_CONFIRMED_AT_MOST = 16;

/**
 * The hole in one from the scan: whether one exists (true when a shot holes, confirmed with
 * the game's own step; false only when it is proved impossible; else null), the fraction of
 * the aim space (uniform in direction and in power) that holes, and the confirmed ace most
 * surrounded by other aces (the one a player can best repeat), or null.
 * @param {TeeScan} scan
 * @param {boolean} impossible  proved that no shot can hole from the tee (aceOutOfReach)
 * @param {(shots: Array<{ vx: number, vy: number }>) => number | null} confirm  shooter.js
 * @returns {{ possible: boolean | null, fraction: number, shot: { vx: number, vy: number } | null }}
 */
export function holeInOne(scan, impossible, confirm) {
  const { directions, powers, outcomes, aims } = scan;
  const holed = (/** @type {number} */ d, /** @type {number} */ k) =>
    k >= 0 && k < powers && outcomes[((d + directions) % directions) * powers + k] === HOLED;
  /** @type {Array<{ i: number, score: number }>} */
  const aces = [];
  for (let d = 0; d < directions; d += 1) {
    for (let k = 0; k < powers; k += 1) {
      if (!holed(d, k)) continue;
      let score = 0;
      for (let a = -2; a <= 2; a += 1)
        for (let b = -2; b <= 2; b += 1) score += +holed(d + a, k + b);
      aces.push({ i: d * powers + k, score });
    }
  }
  const played = outcomes.reduce((n, o) => n + +(o !== NOT_PLAYED), 0);
  const fraction = played > 0 ? aces.length / played : 0;
  const ranked = [...aces].sort((a, b) => b.score - a.score || a.i - b.i);
  for (const { i } of ranked.slice(0, ACES_CONFIRMED_AT_MOST)) {
    const shot = { vx: aims[2 * i], vy: aims[2 * i + 1] };
    if (confirm([shot]) === 1) return { possible: true, fraction, shot };
  }
  return { possible: impossible ? false : null, fraction, shot: null };
}

/**
 * Whether a hole in one is proved impossible by distance alone: on a hole without slopes,
 * teleporters, movers or walls that give energy back (restitution above 1, a kick), a ball never rolls
 * farther than a full-power shot's stopping distance v² / (2a) on open felt (sand and walls only
 * take speed away), and it must roll at least from the tee to the cup's edge.
 * @param {import('../game/world.js').HolePhysics} hole
 * @returns {boolean}
 */
export function aceOutOfReach(hole) {
  const { world, tee, maxShotSpeed } = hole;
  if (!world.cup) return true;
  if (world.zones.some((z) => z.g !== undefined)) return false;
  if ((world.teleports ?? []).length > 0) return false;
  // A mover's blade can push the ball on, farther than the shot alone would roll.
  if ((world.movers ?? []).length > 0) return false;
  if (world.restitution > 1) return false;
  if ((world.walls ?? []).some((w) => w.restitution > 1 || w.kick > 0)) return false;
  const reach = (maxShotSpeed * maxShotSpeed) / (2 * world.rollDecelPerS2);
  const dx = world.cup.x - tee.x;
  const dy = world.cup.y - tee.y;
  return Math.sqrt(dx * dx + dy * dy) - world.cup.r > reach;
}
