/**
 * Rolling around a wall's end on a slope (docs/physics.md, "Slopes"): the centre moves on the
 * circle of radius R (the ball's radius, as touched) about the vertex E, pressed on by g.
 * With n the unit normal (from E to the centre), t = sigma (-n_y, n_x) the direction of
 * motion and V >= 0 the speed:
 *   n' = sigma V (-n_y, n_x) / R,   V' = g . t - a,
 * and the wall pushes with N = -(g . n) - V^2 / R. This is a polynomial system, so its Taylor
 * series at the anchor follows from Cauchy products: with X, Y, W the coefficients of n_x,
 * n_y and V,
 *   X[j+1] = -sigma (W * Y)[j] / (R (j + 1)),   Y[j+1] = sigma (W * X)[j] / (R (j + 1)),
 *   W[j+1] = (sigma (g_y X[j] - g_x Y[j]) - a [j = 0]) / (j + 1).
 * The series is taken to ORDER terms and used for a time h at which its last two terms are
 * below 2^-56 of the first (Jorba and Zou's step rule; at half the step those terms bound the
 * truncation, which is then below 2^-60 of the state), after which the solver anchors a new
 * series. The roll ends where the speed falls to 0, where N would become negative (the ball
 * leaves the wall), or where the normal reaches a face of one of the vertex's segments (it
 * then slides along that face): found by bisection to the last bit, after sampling the
 * piece at ROLL_SAMPLES points (a sign change between samples is found; a condition that
 * comes and goes between two samples, a fiftieth of a series step apart, is not).
 */
import { exp, log } from './elementary.js';
import * as stateLayout from './state.js';

const { X: SX, Y: SY } = stateLayout;

// The only Math functions used here (docs/physics.md, determinism), bound once.
const { abs, max, min, sqrt } = Math;

/** Terms of the series (degree ORDER - 1). */
const ORDER = 24;
const ROLL_SAMPLES = 48;
const SERIES_TOL = 1.3877787807814457e-17;

// Layout of a roll (Float64Array(ROLL_LENGTH)).
const R_EX = 0;
const R_EY = 1;
const R_R = 2;
const R_SIGMA = 3;
const R_GX = 4;
const R_GY = 5;
const R_A = 6;
const R_VERT = 7;
/** The time from the anchor for which the series is used. */
export const R_TAU_MAX = 8;
const R_COEF = 9;
export const ROLL_LENGTH = R_COEF + 3 * ORDER;

/**
 * Starts a roll around vertex v from the ball's position (st), along the unit tangent
 * (tx, ty), at speed v0, with deceleration a on the slope st[ZONE_GX], st[ZONE_GY].
 * @param {Float64Array} roll
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 * @param {number} v
 * @param {number} tx
 * @param {number} ty
 * @param {number} v0
 * @param {number} a
 */
export function rollBegin(roll, w, st, v, tx, ty, v0, a) {
  const ex = w.walls.vertXY[2 * v];
  const ey = w.walls.vertXY[2 * v + 1];
  const mx = st[SX] - ex;
  const my = st[SY] - ey;
  const R = sqrt(mx * mx + my * my);
  const nx = mx / R;
  const ny = my / R;
  const sigma = -ny * tx + nx * ty >= 0 ? 1 : -1;
  const gx = st[stateLayout.ZONE_GX];
  const gy = st[stateLayout.ZONE_GY];
  roll[R_EX] = ex;
  roll[R_EY] = ey;
  roll[R_R] = R;
  roll[R_SIGMA] = sigma;
  roll[R_GX] = gx;
  roll[R_GY] = gy;
  roll[R_A] = a;
  roll[R_VERT] = v;
  const Xc = R_COEF;
  const Yc = R_COEF + ORDER;
  const Wc = R_COEF + 2 * ORDER;
  roll[Xc] = nx;
  roll[Yc] = ny;
  roll[Wc] = v0;
  for (let j = 0; j + 1 < ORDER; j++) {
    let wy = 0;
    let wx = 0;
    for (let i = 0; i <= j; i++) {
      wy += roll[Wc + i] * roll[Yc + j - i];
      wx += roll[Wc + i] * roll[Xc + j - i];
    }
    roll[Xc + j + 1] = (-sigma * wy) / (R * (j + 1));
    roll[Yc + j + 1] = (sigma * wx) / (R * (j + 1));
    roll[Wc + j + 1] =
      (sigma * (gy * roll[Xc + j] - gx * roll[Yc + j]) - (j === 0 ? a : 0)) / (j + 1);
  }
  // The step: the last two terms below SERIES_TOL of the state (speeds relative to a speed
  // scale: the speed, or what the slope gives over the circle, sqrt(|g| R)).
  const vScale = max(v0, sqrt(sqrt(gx * gx + gy * gy) * R), a * 1e-3);
  let h = Infinity;
  for (let j = ORDER - 2; j < ORDER; j++) {
    const size = abs(roll[Xc + j]) + abs(roll[Yc + j]) + abs(roll[Wc + j]) / vScale;
    if (size > 0) h = min(h, exp(log(SERIES_TOL / size) / j));
  }
  roll[R_TAU_MAX] = 0.5 * h;
}

/**
 * The roll's position and velocity tau seconds after its anchor into out (x y vx vy speed).
 * @param {Float64Array} roll
 * @param {number} tau
 * @param {Float64Array} out
 */
export function rollAt(roll, tau, out) {
  let nx = 0;
  let ny = 0;
  let v = 0;
  for (let j = ORDER - 1; j >= 0; j--) {
    nx = nx * tau + roll[R_COEF + j];
    ny = ny * tau + roll[R_COEF + ORDER + j];
    v = v * tau + roll[R_COEF + 2 * ORDER + j];
  }
  const n = sqrt(nx * nx + ny * ny);
  nx /= n;
  ny /= n;
  const R = roll[R_R];
  const sigma = roll[R_SIGMA];
  if (v < 0) v = 0;
  out[0] = roll[R_EX] + R * nx;
  out[1] = roll[R_EY] + R * ny;
  out[2] = -sigma * v * ny;
  out[3] = sigma * v * nx;
  out[4] = v;
}

/**
 * Whether the roll has ended at tau: stopped, left (N < 0), or reached a face.
 * @param {Float64Array} roll
 * @param {import('./world.js').World} w
 * @param {number} tau
 * @param {Float64Array} out  scratch
 */
function ended(roll, w, tau, out) {
  rollAt(roll, tau, out);
  const v = out[4];
  if (v <= 0) return true;
  const R = roll[R_R];
  const nx = (out[0] - roll[R_EX]) / R;
  const ny = (out[1] - roll[R_EY]) / R;
  if (-(roll[R_GX] * nx + roll[R_GY] * ny) < (v * v) / R) return true;
  const walls = w.walls;
  const dirs = walls.vertDir;
  const vert = roll[R_VERT];
  for (let i = walls.vertDirStart[vert], end = walls.vertDirStart[vert + 1]; i < end; i++) {
    if (nx * dirs[2 * i] + ny * dirs[2 * i + 1] > w.coneTol) return true;
  }
  return false;
}

/**
 * The first time in (tau0, tau1] at which the roll ends (see above), or Infinity.
 * @param {Float64Array} roll
 * @param {import('./world.js').World} w
 * @param {number} tau0
 * @param {number} tau1
 * @param {Float64Array} out  scratch (5 doubles)
 */
export function rollEnd(roll, w, tau0, tau1, out) {
  let lo = tau0;
  for (let k = 1; k <= ROLL_SAMPLES; k++) {
    const hi = tau0 + ((tau1 - tau0) * k) / ROLL_SAMPLES;
    if (ended(roll, w, hi, out)) {
      let a = lo;
      let b = hi;
      for (let it = 0; it < 64 && b - a > 0; it++) {
        const mid = 0.5 * (a + b);
        if (mid <= a || mid >= b) break;
        if (ended(roll, w, mid, out)) b = mid;
        else a = mid;
      }
      return b;
    }
    lo = hi;
  }
  return Infinity;
}
