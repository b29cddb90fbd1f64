/**
 * Shot vectors for the analysis: the aim space is direction and power, a shot vector of the
 * protocol (shared/game/shot.js) being power × (cos θ, sin θ) with power in (0, 1]. Directions
 * come from our own trigonometry in turns (shared/physics/trig.js), so a grid of aims, and a
 * modelled player's error, are the same numbers in every engine.
 */
import { sinCosTurns } from '../physics/trig.js';

const { sqrt } = Math;

/**
 * The modelled player's errors (docs/levels.md, "Hole analysis"): the direction off by a
 * normal deviate of `aimSdDeg` degrees, the power off by a normal factor of `powerSd` (5 %:
 * a shot of power p is played at p (1 + 0.05 z)), capped at full power as the protocol caps a
 * shot vector's length at 1, and never below `minPower`.
 */
export const PLAYER_MODEL = Object.freeze({ aimSdDeg: 2, powerSd: 0.05, minPower: 0.02 });

const scratch = new Float64Array(2);
/** 1 − 2^-52, exactly. */
const ONE_LESS = 0.9999999999999998;

/**
 * The grid of the aim space: `directions` equal turns from +x (y down: clockwise on screen),
 * each with `powers` powers k / powers, k = 1..powers. Pair i is (vx, vy) at 2i, 2i + 1;
 * direction d and power k (1-based) are pair d × powers + k − 1.
 * @param {number} directions
 * @param {number} powers
 * @param {number} [turn]  the first direction, in turns
 * @returns {Float64Array}
 */
export function aimGrid(directions, powers, turn = 0) {
  const out = new Float64Array(2 * directions * powers);
  for (let d = 0; d < directions; d += 1) {
    sinCosTurns(turn + d / directions, scratch, 0);
    for (let k = 1; k <= powers; k += 1) {
      const i = 2 * (d * powers + k - 1);
      out[i] = (scratch[1] * k) / powers;
      out[i + 1] = (scratch[0] * k) / powers;
      withinUnit(out, i);
    }
  }
  return out;
}

/**
 * `powers` shots straight at a point, at powers k / powers.
 * @param {{ x: number, y: number }} from
 * @param {{ x: number, y: number }} to
 * @param {number} powers
 * @returns {Float64Array}
 */
export function aimedAt(from, to, powers) {
  const out = new Float64Array(2 * powers);
  const dx = to.x - from.x;
  const dy = to.y - from.y;
  const d = sqrt(dx * dx + dy * dy);
  if (!(d > 0)) return new Float64Array(0);
  for (let k = 1; k <= powers; k += 1) {
    out[2 * k - 2] = ((dx / d) * k) / powers;
    out[2 * k - 1] = ((dy / d) * k) / powers;
    withinUnit(out, 2 * k - 2);
  }
  return out;
}

/**
 * The shot a modelled player plays when aiming at (vx, vy): turned by a normal error and
 * scaled by another (PLAYER_MODEL), written to out[0], out[1].
 * @param {number} vx
 * @param {number} vy
 * @param {import('./random.js').Random} random
 * @param {Float64Array} out
 * @param {typeof PLAYER_MODEL} [model]
 */
export function playedShot(vx, vy, random, out, model = PLAYER_MODEL) {
  const power = sqrt(vx * vx + vy * vy);
  const turn = (random.normal() * model.aimSdDeg) / 360;
  let played = power * (1 + model.powerSd * random.normal());
  if (played > 1) played = 1;
  if (played < model.minPower) played = model.minPower;
  sinCosTurns(turn, scratch, 0);
  const ux = vx / power;
  const uy = vy / power;
  // Rotated by the error, then set to the played power (renormalized: a unit vector turned is
  // unit only within rounding).
  const rx = ux * scratch[1] - uy * scratch[0];
  const ry = ux * scratch[0] + uy * scratch[1];
  const n = sqrt(rx * rx + ry * ry);
  out[0] = (rx / n) * played;
  out[1] = (ry / n) * played;
  withinUnit(out, 0);
}

/**
 * Shortens the vector at v[i], v[i + 1] by an ulp or two where rounding left it longer than 1,
 * so every shot the analysis reports is one the protocol accepts.
 * @param {Float64Array} v
 * @param {number} i
 */
function withinUnit(v, i) {
  while (v[i] * v[i] + v[i + 1] * v[i + 1] > 1) {
    v[i] *= ONE_LESS;
    v[i + 1] *= ONE_LESS;
  }
}
