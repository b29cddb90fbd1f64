/**
 * Free motion on a slope, in closed form: dv/dt = g - a v / |v| (docs/physics.md, "Slopes").
 *
 * With G = |g|, k = a / G, and theta the angle between v and g (0 < theta < pi), the motion
 * turns towards g: V dtheta/dt = -G sin theta and dV/dt = G cos theta - a. Dividing,
 * d ln V / d theta = (k - cos theta) / sin theta, so V = C tan(theta/2)^k / sin theta. In the
 * half-angle w = tan(theta / 2), which falls from w0 towards 0, and the parameter
 * lambda = ln(w / w0) <= 0 (so that a path of any length is a moderate number), everything is
 * an integral of powers, with rho = e^lambda and P(m) = integral of x^(m - 1) from rho to 1
 * (elementary.js powIntegral):
 *   speed  V = V0 rho^(k - 1) (1 + w0^2 rho^2) / (1 + w0^2)
 *   time   t = Q [P(k - 1) + w0^2 P(k + 1)],                    Q = V0 / (G (1 + w0^2))
 *   along g      X = K [P(2k - 2) - w0^4 P(2k + 2)],             K = V0^2 / (G (1 + w0^2)^2)
 *   across it    Y = 2 w0 K [P(2k - 1) + w0^2 P(2k + 1)]
 * from the anchor, in the frame of g's direction and the perpendicular e on the side the ball
 * moves to. dt/dlambda = -V / G. For k > 1 (a > G) the ball stops at lambda = -Infinity, at a
 * finite time and place (the same formulas, each P(m) = 1 / m); for k <= 1 it never stops.
 * A path with v parallel to g (theta = 0 or pi) is a straight line, which the caller handles.
 *
 * Only + - * / and sqrt, with the exponential and logarithm of elementary.js: the path is
 * exact up to rounding (a few units in the last place of each term) and bit-identical
 * everywhere. It is evaluated from its anchor at any time, so no error accumulates along it.
 */
import { expIn, powIntegralIn } from './elementary.js';

// The only Math functions used here (docs/physics.md, determinism), bound once.
const { abs, max, sqrt } = Math;

// The layout of a curve (one Float64Array(CURVE_LENGTH)).
export const C_AX = 0;
export const C_AY = 1;
export const C_V0 = 2;
/** Unit direction of g, and the unit perpendicular on the side the ball moves to. */
export const C_GX = 3;
export const C_GY = 4;
export const C_EX = 5;
export const C_EY = 6;
export const C_G = 7;
export const C_K = 8;
export const C_W0 = 9;
export const C_W02 = 10;
export const C_KK = 11;
export const C_Q = 12;
/** Time from the anchor to the stop (Infinity when k <= 1). */
export const C_TSTOP = 13;
/** The last lambda solved for, and its time: where the next solve starts. */
export const C_LAMBDA = 14;
export const C_TAU = 15;
/** In and out of the functions below (doubles never cross a call: elementary.js). */
export const C_ASK = 16;
export const C_L = 17;
const C_T = 18;
const C_V = 19;
const C_S = 20;
export const CURVE_LENGTH = 24;

/** A half-angle beyond this (theta within about 2^-59 of pi) is straight up the slope. */
const W_MAX = 1152921504606846976;

/**
 * Sets up the curve from the anchor (x, y), direction (ux, uy) (unit), speed V0 > 0, on a
 * slope of acceleration (gx, gy) and deceleration a. Returns false when the motion is along g
 * (the direction parallel to it, or within 2^-59 of straight up): the caller moves the ball
 * in a straight line instead.
 * @param {Float64Array} c
 * @param {number} x
 * @param {number} y
 * @param {number} ux
 * @param {number} uy
 * @param {number} v0
 * @param {number} gx
 * @param {number} gy
 * @param {number} a
 */
export function curveBegin(c, x, y, ux, uy, v0, gx, gy, a) {
  const G = sqrt(gx * gx + gy * gy);
  const hx = gx / G;
  const hy = gy / G;
  const cos = ux * hx + uy * hy;
  const cross = hx * uy - hy * ux;
  const sin = abs(cross);
  if (sin === 0) return false;
  const w0 = cos >= 0 ? sin / (1 + cos) : (1 - cos) / sin;
  if (!(w0 < W_MAX)) return false;
  const side = cross > 0 ? 1 : -1;
  const w02 = w0 * w0;
  const k = a / G;
  c[C_AX] = x;
  c[C_AY] = y;
  c[C_V0] = v0;
  c[C_GX] = hx;
  c[C_GY] = hy;
  c[C_EX] = -side * hy;
  c[C_EY] = side * hx;
  c[C_G] = G;
  c[C_K] = k;
  c[C_W0] = w0;
  c[C_W02] = w02;
  c[C_KK] = (v0 * v0) / (G * (1 + w02) * (1 + w02));
  c[C_Q] = v0 / (G * (1 + w02));
  c[C_TSTOP] = k > 1 ? c[C_Q] * (1 / (k - 1) + w02 / (k + 1)) : Infinity;
  c[C_LAMBDA] = 0;
  c[C_TAU] = 0;
  return true;
}

/**
 * c[C_T] = the time from the anchor at which the curve reaches lambda = c[C_L].
 * @param {Float64Array} c
 */
function timeIn(c) {
  const k = c[C_K];
  const lambda = c[C_L];
  c[C_S] = k - 1;
  c[C_S + 1] = lambda;
  powIntegralIn(c, C_S);
  c[C_S + 2] = k + 1;
  c[C_S + 3] = lambda;
  powIntegralIn(c, C_S + 2);
  c[C_T] = c[C_Q] * (c[C_S] + c[C_W02] * c[C_S + 2]);
}

/**
 * c[C_V] = the speed at lambda = c[C_L].
 * @param {Float64Array} c
 */
function speedIn(c) {
  const lambda = c[C_L];
  const w02 = c[C_W02];
  c[C_S] = (c[C_K] - 1) * lambda;
  expIn(c, C_S);
  c[C_S + 1] = 2 * lambda;
  expIn(c, C_S + 1);
  c[C_V] = (c[C_V0] * c[C_S] * (1 + w02 * c[C_S + 1])) / (1 + w02);
}

/**
 * Time from the anchor at which the curve reaches lambda (for tests and tools).
 * @param {Float64Array} c
 * @param {number} lambda
 */
export function curveTime(c, lambda) {
  c[C_L] = lambda;
  timeIn(c);
  return c[C_T];
}

/**
 * Position and velocity at lambda = c[C_L] into out[0..4]: x, y, vx, vy, speed.
 * @param {Float64Array} c
 * @param {Float64Array} out
 */
export function curveAt(c, out) {
  const k = c[C_K];
  const lambda = c[C_L];
  const w0 = c[C_W0];
  const w02 = c[C_W02];
  const kk = c[C_KK];
  c[C_S] = 2 * k - 2;
  c[C_S + 1] = lambda;
  powIntegralIn(c, C_S);
  c[C_S + 2] = 2 * k + 2;
  c[C_S + 3] = lambda;
  powIntegralIn(c, C_S + 2);
  const along = kk * (c[C_S] - w02 * w02 * c[C_S + 2]);
  c[C_S] = 2 * k - 1;
  c[C_S + 1] = lambda;
  powIntegralIn(c, C_S);
  c[C_S + 2] = 2 * k + 1;
  c[C_S + 3] = lambda;
  powIntegralIn(c, C_S + 2);
  const across = 2 * w0 * kk * (c[C_S] + w02 * c[C_S + 2]);
  const gx = c[C_GX];
  const gy = c[C_GY];
  const ex = c[C_EX];
  const ey = c[C_EY];
  out[0] = c[C_AX] + along * gx + across * ex;
  out[1] = c[C_AY] + along * gy + across * ey;
  speedIn(c);
  const speed = c[C_V];
  c[C_S] = lambda;
  expIn(c, C_S);
  const w = w0 * c[C_S];
  const w2 = w * w;
  const cos = (1 - w2) / (1 + w2);
  const sin = (2 * w) / (1 + w2);
  out[2] = speed * (cos * gx + sin * ex);
  out[3] = speed * (cos * gy + sin * ey);
  out[4] = speed;
}

/**
 * Sets c[C_L] (and c[C_LAMBDA]) to the lambda at which the curve is tau = c[C_ASK] seconds
 * past its anchor (-Infinity at or past the stop). t(lambda) is monotone
 * (dt/dlambda = -V / G), so the root is bracketed: from the last lambda solved for (or 0), the
 * first bracket is twice the Newton step from there, widened by doubling until it holds the
 * root, then narrowed by Newton's method where a Newton step stays inside it and at least
 * halves it in two steps, and by bisection otherwise (a "safe" Newton: Newton alone creeps
 * where V is small, near the top of a ball's climb).
 * @param {Float64Array} c
 */
export function curveSolve(c) {
  const tau = c[C_ASK];
  if (tau <= 0) {
    c[C_L] = 0;
    return;
  }
  if (tau >= c[C_TSTOP]) {
    c[C_L] = -Infinity;
    return;
  }
  const G = c[C_G];
  // t(hi) <= tau <= t(lo), lo < hi <= 0.
  let hi = 0;
  let width = 1;
  if (c[C_TAU] <= tau) {
    hi = c[C_LAMBDA];
    c[C_L] = hi;
    speedIn(c);
    const guess = ((tau - c[C_TAU]) * G) / c[C_V];
    if (guess > 0 && guess < 0.5) width = 2 * guess;
  }
  let lo = hi - width;
  for (;;) {
    c[C_L] = lo;
    timeIn(c);
    if (c[C_T] >= tau) break;
    hi = lo;
    width *= 2;
    lo = hi - width;
  }
  let lambda = 0.5 * (lo + hi);
  let last = hi - lo;
  let before = last;
  for (let it = 0; it < 200; it++) {
    c[C_L] = lambda;
    timeIn(c);
    const t = c[C_T];
    if (t === tau) break;
    if (t < tau) hi = lambda;
    else lo = lambda;
    if (hi - lo <= 4.440892098500626e-16 * max(1, abs(lo))) break;
    speedIn(c);
    let next = lambda + ((t - tau) * G) / c[C_V];
    if (!(next > lo && next < hi) || abs(next - lambda) > 0.5 * before) next = 0.5 * (lo + hi);
    before = last;
    last = abs(next - lambda);
    if (last <= 4.440892098500626e-16 * max(1, abs(lambda))) {
      lambda = next;
      break;
    }
    lambda = next;
  }
  c[C_LAMBDA] = lambda;
  c[C_TAU] = tau;
  c[C_L] = lambda;
}
