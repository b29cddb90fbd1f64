/**
 * Stability: how long a step each integrator can take on a given flag, and so how many
 * substeps a frame needs (`auto` mode).
 *
 * Each mode of the linearised cloth is a damped oscillator x'' = -w^2 x - g x' (w: its
 * angular frequency [rad/s], g: its damping rate [1/s]). For that test problem the
 * step h is stable when the step matrix has spectral radius <= 1:
 *
 *   explicit Euler  [x, v] -> [x + h v, v - h (w^2 x + g v)]: det = 1 - h g + h^2 w^2 <= 1
 *                   gives h <= g / w^2 (= c/k for a spring and its damper; no h at all
 *                   without damping), and 4 - 2 h g + h^2 w^2 >= 0 when overdamped.
 *   symplectic Euler (NSV)  trace 2 - h g - h^2 w^2, det 1 - h g (Jury):
 *                   h^2 w^2 + 2 h g <= 4, so h <= 4 / (g + sqrt(g^2 + 4 w^2));
 *                   w h <= 2 undamped.
 *   RK4             |R(h L)| <= 1 with R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 and L the
 *                   roots of L^2 + g L + w^2; w h <= 2 sqrt(2) undamped (found here by
 *                   bisection, exact to 1e-12).
 *
 * w_max is estimated from the spring constants and the mass: on the infinite lattice a
 * plane wave exp(i q . (i, j)) has the 2 x 2 dynamic matrix
 *   D(q) = (1/m) sum over springs o of 2 k_o (1 - cos q . o) n_o n_o^T,
 * and w_max^2 = max over q of its largest eigenvalue. The finite, pinned grid's
 * stiffness matrix is bounded by a principal submatrix of the infinite one, so this is
 * an upper bound on the real w_max^2 at rest (Cauchy interlacing), and a tight one
 * (within a few per cent for 16 x 16 and up). The dampers give g_max the same way, plus
 * the linear air drag and the aerodynamic damping of the relative wind.
 */
import { particleMassKg, restLengths, SPRING_OFFSETS } from './grid.js';
import { SPRING_GROUPS } from './params.js';
import { aeroSpeedCap } from './wind.js';

/**
 * Fraction of the critical step that `auto` uses: the margin covers the geometric
 * stiffness of stretched springs (k (1 - l0/l) across them, ~1 % of k) and the
 * nonlinearity of large motions.
 */
export const STEP_SAFETY = 0.9;

/** The most substeps `auto` spends on one frame; beyond it the flag slows down instead. */
export const MAX_SUBSTEPS = 1000;

/**
 * Critical step of explicit Euler for x'' = -w^2 x - g x' [s] (Infinity if none bounds it).
 * @param {number} omega @param {number} gamma
 */
export function criticalStepEuler(omega, gamma) {
  if (omega === 0) return gamma > 0 ? 2 / gamma : Infinity;
  if (gamma >= 2 * omega) return 4 / (gamma + Math.sqrt(gamma * gamma - 4 * omega * omega));
  return gamma / (omega * omega);
}

/**
 * Critical step of symplectic Euler (NSV) [s].
 * @param {number} omega @param {number} gamma
 */
export function criticalStepNsv(omega, gamma) {
  if (omega === 0 && gamma === 0) return Infinity;
  return 4 / (gamma + Math.sqrt(gamma * gamma + 4 * omega * omega));
}

/**
 * |R(z)|^2 for RK4's stability polynomial at z = x + i y.
 * @param {number} x @param {number} y
 */
function rk4GainSquared(x, y) {
  // Horner in complex arithmetic: R = 1 + z (1 + z/2 (1 + z/3 (1 + z/4))).
  let re = 1 + x / 4;
  let im = y / 4;
  for (const c of [3, 2, 1]) {
    const nre = 1 + (x * re - y * im) / c;
    const nim = (x * im + y * re) / c;
    re = nre;
    im = nim;
  }
  return re * re + im * im;
}

/**
 * Critical step of RK4 [s], by bisection on |R(h L)| = 1 for the oscillator's roots L.
 * @param {number} omega @param {number} gamma
 */
export function criticalStepRk4(omega, gamma) {
  if (omega === 0 && gamma === 0) return Infinity;
  // Roots of L^2 + g L + w^2 = 0 as (re, im) pairs.
  const disc = gamma * gamma - 4 * omega * omega;
  /** @type {[number, number][]} */
  const roots =
    disc < 0
      ? [[-gamma / 2, Math.sqrt(-disc) / 2]]
      : [
          [(-gamma - Math.sqrt(disc)) / 2, 0],
          [(-gamma + Math.sqrt(disc)) / 2, 0],
        ];
  const magnitude = Math.max(...roots.map(([re, im]) => Math.sqrt(re * re + im * im)));
  const stable = (/** @type {number} */ h) =>
    roots.every(([re, im]) => rk4GainSquared(h * re, h * im) <= 1 + 1e-15);
  // |z| <= 2.5 is inside RK4's region in every left-half-plane direction; walk out in
  // small steps to the first unstable h, then bisect.
  let lo = 2.5 / magnitude;
  let hi = lo;
  while (stable(hi)) {
    lo = hi;
    hi += 0.01 / magnitude;
  }
  for (let k = 0; k < 60; k += 1) {
    const mid = (lo + hi) / 2;
    if (stable(mid)) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** @type {Record<'euler' | 'nsv' | 'rk4', (omega: number, gamma: number) => number>} */
export const CRITICAL_STEP = {
  euler: criticalStepEuler,
  nsv: criticalStepNsv,
  rk4: criticalStepRk4,
};

/**
 * max over q of the top eigenvalue of sum_o 2 c_o (1 - cos q . o) n_o n_o^T, where c_o is
 * the group's stiffness or damping constant: the lattice bound above, before dividing
 * by the mass.
 * @param {import('./params.js').FlagParams} params
 * @param {'stiffnessNPerM' | 'dampingNsPerM'} field
 */
function latticeMaximum(params, field) {
  const { cos, sqrt, min, max, PI } = Math; // local bindings for the scan
  const [dx, dy] = restLengths(params);
  const springs = SPRING_OFFSETS.map(({ group, di, dj }) => {
    const x = di * dx;
    const y = dj * dy;
    const l2 = x * x + y * y;
    return {
      di,
      dj,
      c: params.springs[group][field],
      xx: (x * x) / l2,
      xy: (x * y) / l2,
      yy: (y * y) / l2,
    };
  }).filter((s) => s.c > 0);
  if (springs.length === 0) return 0;
  /** @param {number} qx @param {number} qy */
  const top = (qx, qy) => {
    let a = 0;
    let b = 0;
    let d = 0;
    for (const s of springs) {
      const weight = 2 * s.c * (1 - cos(qx * s.di + qy * s.dj));
      a += weight * s.xx;
      b += weight * s.xy;
      d += weight * s.yy;
    }
    return (a + d) / 2 + sqrt(((a - d) / 2) ** 2 + b * b);
  };
  // D(q) is even and 2 pi periodic, and the lattice is symmetric under j -> -j, so
  // q in [0, pi]^2 covers every wave; a coarse scan then a fine one around the best.
  const n = 48;
  let best = 0;
  let bestX = 0;
  let bestY = 0;
  for (let a = 0; a <= n; a += 1) {
    for (let b = 0; b <= n; b += 1) {
      const value = top((PI * a) / n, (PI * b) / n);
      if (value > best) [best, bestX, bestY] = [value, a, b];
    }
  }
  const step = PI / n;
  for (let a = -10; a <= 10; a += 1) {
    for (let b = -10; b <= 10; b += 1) {
      const qx = min(PI, max(0, bestX * step + (a * step) / 10));
      const qy = min(PI, max(0, bestY * step + (b * step) / 10));
      best = max(best, top(qx, qy));
    }
  }
  return best;
}

/** @type {WeakMap<object, ReturnType<typeof computeModalEstimates>>} */
const estimates = new WeakMap();

/**
 * The modal estimates that bound every integrator's step on this flag, computed once
 * per parameters object (the lab plans every frame).
 * @param {import('./params.js').FlagParams} params
 */
export function modalEstimates(params) {
  let found = estimates.get(params);
  if (!found) {
    found = computeModalEstimates(params);
    estimates.set(params, found);
  }
  return found;
}

/**
 * @param {import('./params.js').FlagParams} params
 * @returns {{ omegaMax: number, omegaAero: number, gammaMax: number, gammaSprings: number, gammaAir: number, gammaAero: number, minDampingRatioS: number }}
 *   omegaMax [rad/s]; gamma* [1/s]; minDampingRatioS = min over stiff groups of c/k [s]
 */
function computeModalEstimates(params) {
  const mass = particleMassKg(params);
  const gammaSprings = latticeMaximum(params, 'dampingNsPerM') / mass;
  // Relative wind v on a face of area A: the normal force 1/2 rho C |v| (A . v) has
  // derivative up to rho C |v| A per unit of face velocity; a particle carries a quarter
  // of four faces and a quarter of their velocity, so on a smooth mode its damping rate
  // is rho C |v| A / m, with |v| at most the kernel's cap (wind.js aeroSpeedCap).
  // The same force turns with the face: a corner moved by dx tilts its faces by about
  // dx / l, so the wind adds a stiffness of up to 4 (1/2 rho C v^2 A) / l per particle
  // (four faces, a quarter of each, four corners each), which matters for soft cloth in
  // a strong wind.
  const [dx, dy] = restLengths(params);
  const area = dx * dy;
  const speedCap = aeroSpeedCap(params);
  const rhoC = params.airDensityKgPerM3 * params.dragCoefficient;
  const gammaAero = (rhoC * speedCap * area) / mass;
  const omegaAero2 = (2 * rhoC * speedCap * speedCap * area) / (Math.min(dx, dy) * mass);
  const omegaMax = Math.sqrt(latticeMaximum(params, 'stiffnessNPerM') / mass + omegaAero2);
  const gammaAir = params.airDampingPerS;
  let minDampingRatioS = Infinity;
  for (const group of SPRING_GROUPS) {
    const { stiffnessNPerM, dampingNsPerM } = params.springs[group];
    if (stiffnessNPerM > 0)
      minDampingRatioS = Math.min(minDampingRatioS, dampingNsPerM / stiffnessNPerM);
  }
  return {
    omegaMax,
    omegaAero: Math.sqrt(omegaAero2),
    gammaMax: gammaSprings + gammaAir + gammaAero,
    gammaSprings,
    gammaAir,
    gammaAero,
    minDampingRatioS,
  };
}

/**
 * The largest stable step of `integrator` on this flag [s] (before STEP_SAFETY); 0 when
 * none is (explicit Euler with an undamped spring group).
 *
 * NSV and RK4 lose stability at the fastest mode, and damping only shrinks their
 * regions, so w_max is paired with the largest damping g_max. Explicit Euler is the
 * other way round: damping is what makes it stable at all. A mode's damping over its
 * stiffness is a Rayleigh quotient of the dampers over the springs, at least the
 * smallest group ratio c/k, plus the air drag over w^2; so every underdamped mode is
 * stable for h <= min c/k + g_air / w_max^2, and the overdamped fastest mode adds
 * Euler's second condition.
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @param {import('./params.js').FlagParams} params
 */
export function criticalStep(integrator, params) {
  const m = modalEstimates(params);
  if (integrator === 'euler') {
    if (m.omegaMax === 0) return criticalStepEuler(0, m.gammaMax);
    const underdamped = m.minDampingRatioS + m.gammaAir / (m.omegaMax * m.omegaMax);
    const overdamped = criticalStepEuler(m.omegaMax, m.gammaSprings + m.gammaAir);
    // The smooth modes the relative wind damps: h <= 2 / g for a purely damped mode.
    const dragged = criticalStepEuler(0, m.gammaAir + m.gammaAero);
    return Math.min(underdamped, overdamped, dragged);
  }
  return CRITICAL_STEP[integrator](m.omegaMax, m.gammaMax);
}

/**
 * How to cover a frame of `frameDtS` stably: the substep count of `auto` mode, the
 * fewest steps of at most STEP_SAFETY times the critical step. If that exceeds
 * `maxSubsteps` the frame is shortened (slow motion) rather than run unstably.
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @param {import('./params.js').FlagParams} params
 * @param {number} frameDtS
 * @param {{ maxSubsteps?: number }} [options]
 * @returns {{ substeps: number, stepS: number, dtS: number, criticalStepS: number, stable: boolean, slowMotion: boolean }}
 *   dtS: the simulated time actually covered (== frameDtS unless slowMotion);
 *   stable: false only when no step is stable (then substeps is maxSubsteps, stepS tiny)
 */
export function planFrame(integrator, params, frameDtS, { maxSubsteps = MAX_SUBSTEPS } = {}) {
  const criticalStepS = criticalStep(integrator, params);
  if (!(criticalStepS > 0)) {
    return { substeps: 0, stepS: 0, dtS: 0, criticalStepS, stable: false, slowMotion: true };
  }
  const limit = STEP_SAFETY * criticalStepS;
  const needed = Math.max(1, Math.ceil(frameDtS / limit - 1e-9));
  if (needed <= maxSubsteps) {
    return {
      substeps: needed,
      stepS: frameDtS / needed,
      dtS: frameDtS,
      criticalStepS,
      stable: true,
      slowMotion: false,
    };
  }
  return {
    substeps: maxSubsteps,
    stepS: limit,
    dtS: limit * maxSubsteps,
    criticalStepS,
    stable: true,
    slowMotion: true,
  };
}

/**
 * `auto` mode for one frame: the chosen integrator with planFrame's substeps, unless
 * explicit Euler cannot do the frame: no step is stable (an undamped spring group and no
 * air drag), or it would need more than `maxSubsteps` (its step is bounded by c/k, not
 * by the frequency). Then the frame runs symplectic Euler, the cheapest stable choice,
 * and `fallback` says why, so the flag never explodes and never freezes.
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @param {import('./params.js').FlagParams} params
 * @param {number} frameDtS
 * @param {{ maxSubsteps?: number }} [options]
 */
export function planAutoFrame(integrator, params, frameDtS, options) {
  const own = planFrame(integrator, params, frameDtS, options);
  if (integrator !== 'euler' || (own.stable && !own.slowMotion)) {
    return { ...own, integrator, fallback: '' };
  }
  const nsv = planFrame('nsv', params, frameDtS, options);
  if (own.stable && nsv.slowMotion) return { ...own, integrator, fallback: '' };
  const needed = Math.ceil(frameDtS / (STEP_SAFETY * own.criticalStepS));
  return {
    ...nsv,
    criticalStepS: own.criticalStepS,
    integrator: /** @type {'euler' | 'nsv' | 'rk4'} */ ('nsv'),
    fallback: own.stable
      ? `explicit Euler would need ${needed} substeps a frame (its step is bounded by c/k, ${(own.criticalStepS * 1000).toPrecision(2)} ms here): auto runs NSV`
      : 'explicit Euler is unstable without damping in every spring group, whatever the step: auto runs NSV',
  };
}

/**
 * Whether a fixed step is stable for this flag, and by what margin (the lab's warning).
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @param {import('./params.js').FlagParams} params
 * @param {number} stepS
 */
export function checkStep(integrator, params, stepS) {
  const criticalStepS = criticalStep(integrator, params);
  return { stable: stepS <= criticalStepS, criticalStepS, ratio: stepS / criticalStepS };
}
