/**
 * Shot vectors: what a player may send, and the velocity it becomes. A shot is a vector,
 * never an angle (no trig: the velocity is one multiplication, bit-exact everywhere).
 */
import { ERROR } from '../protocol.js';

/**
 * Checks an aim vector. NaN and ±Infinity (JSON's 1e999 parses to Infinity) are caught
 * before the length, whose square would hide them.
 * @param {number} vx
 * @param {number} vy
 * @returns {null | { code: string, message: string }}  null when the vector may be shot
 */
export function checkShotVector(vx, vy) {
  if (!Number.isFinite(vx) || !Number.isFinite(vy)) {
    return { code: ERROR.SHOT_NOT_FINITE, message: 'shot vector components must be finite' };
  }
  const lengthSquared = vx * vx + vy * vy;
  if (lengthSquared > 1) {
    return {
      code: ERROR.SHOT_OUT_OF_RANGE,
      message: `shot vector length ${Math.sqrt(lengthSquared)} is above 1`,
    };
  }
  if (lengthSquared === 0) return { code: ERROR.SHOT_ZERO, message: 'shot vector has length 0' };
  return null;
}

/**
 * The start velocity of a checked vector, in scene units per second.
 * @param {number} vx
 * @param {number} vy
 * @param {number} maxShotSpeed  scene units per second at length 1
 */
export function shotVelocity(vx, vy, maxShotSpeed) {
  return { vx: vx * maxShotSpeed, vy: vy * maxShotSpeed };
}
