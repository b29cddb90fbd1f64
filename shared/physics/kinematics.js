/**
 * Free flight between events, exact for the model's constant rolling deceleration.
 *
 * The ball moves along a fixed unit direction u; its speed falls at a constant a (scene
 * units / s^2) until it is 0, after which it stays at rest. With s0 the speed at the start:
 *   speed     v(t) = s0 - a t                       for 0 <= t <= s0 / a
 *   distance  s(t) = s0 t - a t^2 / 2
 *   stopping  t_stop = s0 / a,  s_stop = s0^2 / (2 a)
 * Both solvers use these for the motion itself, so the solvers differ only in how they find
 * and resolve contacts, and the swept solver's results do not depend on dt.
 */

import * as tolerances from './tolerance.js';

/**
 * A distance or time that is never reached ("no such event on this path"). It is the global
 * Infinity, read once: a global lookup per use is slow in VM contexts such as the test
 * runner's, where it would dominate a step.
 */
export const NEVER = Infinity;

// Constants are bound here once as module-local constants: V8 compiles those into the
// code, but reads an imported binding from its module cell at every use, and a step
// uses dozens (docs/physics.md, "Speed").
const { REL_TOL } = tolerances;

// The only Math functions used here (docs/physics.md, determinism), bound once: a global
// lookup per call is slow in VM contexts such as the test runner's.
const { sqrt } = Math;

/**
 * Whether a ball at speed s0 under deceleration a stops within tS seconds. A stop that falls
 * within a relative REL_TOL of the end of the interval counts as within it: the speed left
 * over would be rounding noise of the speed itself (tolerance.js), and the ball would
 * otherwise crawl a rounding-sized distance into one more step.
 * @param {number} s0  units/s
 * @param {number} a  units/s^2
 * @param {number} tS  seconds
 */
export function stopsWithin(s0, a, tS) {
  return a > 0 && tS * a >= s0 * (1 - REL_TOL);
}

/**
 * Distance covered in tS seconds; only valid for tS <= stopTimeS(s0, a).
 * @param {number} s0
 * @param {number} a
 * @param {number} tS
 */
export function distanceIn(s0, a, tS) {
  return tS * (s0 - 0.5 * a * tS);
}

/**
 * Time to cover sigma (<= the stopping distance): the root of s0 t - a t^2 / 2 = sigma,
 * t = (s0 - sqrt(s0^2 - 2 a sigma)) / a, written as 2 sigma / (s0 + sqrt(s0^2 - 2 a sigma))
 * so that it has no cancellation for small a sigma and also holds for a = 0 (t = sigma / s0).
 * The radicand is clamped at 0: at the stopping distance it is 0 up to rounding.
 * @param {number} s0
 * @param {number} a
 * @param {number} sigma
 */
export function timeToCover(s0, a, sigma) {
  if (sigma <= 0) return 0;
  const radicand = s0 * s0 - 2 * a * sigma;
  return (2 * sigma) / (s0 + sqrt(radicand > 0 ? radicand : 0));
}
