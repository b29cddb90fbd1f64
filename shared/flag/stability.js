/**
 * Stability: how long a step each integrator can take on a given flag, and so how many
 * substeps a frame needs (`auto` mode). docs/flag.md, "Integrators and stability", has
 * the derivations; in short:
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
 * With symmetric stiffness K and damping C (springs, dampers, still-air drag), every
 * eigenvalue of a step is that of the scalar oscillator with w^2 = x*Kx and g = x*Cx for
 * its eigenvector x (unit in the mass norm): so a step that is stable for every (w, g) in
 * [0, w_max] x [0, g_max] is stable for the cloth. Two such boxes are computed:
 *
 *   at rest ("theory", criticalStep): the flat, unstretched cloth, where each spring
 *     acts along its rest direction. On the infinite lattice a plane wave
 *     exp(i q . (i, j)) has the 2 x 2 dynamic matrix
 *       D(q) = (1/m) sum over springs o of 2 k_o (1 - cos q . o) n_o n_o^T,
 *     and w_max^2 = max over q of its largest eigenvalue. The finite grid (half-mass
 *     edges, half-constant border springs, pins) is a mirror-symmetric, constrained part
 *     of the infinite one, so this bounds its w_max^2 from above, and tightly; the
 *     bisection of tests/unit/flag/critical-step.test.js measures it within 5 %.
 *   in any shape (the envelope, boundStep, what auto plans with): a spring of any length
 *     l and direction n has the Hessian k (n n^T + (1 - l0/l) (I - n n^T)) <= k I, and a
 *     damper c n n^T <= c I, so the isotropic lattice sum S(q) = (1/m) sum 2 k_o (1 - cos
 *     q . o) bounds w_max^2 however the cloth is stretched, sheared or folded; the wind's
 *     terms are bounded for faces strained up to DESIGN_STRAIN.
 */
import { faceMassKg, restLengths, SPRING_OFFSETS, springWeights } from './grid.js';
import { SPRING_GROUPS } from './params.js';
import { aeroSpeedCap } from './wind.js';

/**
 * Fraction of the bound step that `auto` uses: a margin for float32 rounding and for the
 * change of the Jacobian within one step of a large motion. The bound itself already
 * holds for every shape of the cloth (see above), so the margin is small.
 */
export const STEP_SAFETY = 0.95;

/** The most substeps `auto` spends on one frame; beyond it the flag slows down instead. */
export const MAX_SUBSTEPS = 1000;

/**
 * The largest stretch of a structural spring (l / l0 - 1) for which the wind's terms of
 * the bound hold: it bounds the edges and the areas of the faces. The springs and
 * dampers are bounded for any strain. The lab's limits keep the flag inside it
 * (tests/unit/flag/stability.test.js sweeps their corners).
 */
export const DESIGN_STRAIN = 0.5;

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
 * RK4's critical step for every oscillator in the box [0, w] x [0, g] [s]. RK4's region
 * is not a half-disc (its radius is 2.83 on the imaginary axis, 2.79 on the real one and
 * 2.64 at 123 degrees), so the pair (w, g) is not always the worst: a less damped or a
 * softer mode can be. For a damping ratio z = g'/(2 w') < 1 the worst mode of the box is
 * the fastest one, w' = min(w, g / (2 z)); the scan over z takes the least, less a
 * margin for its resolution. An overdamped mode has real roots, the faster one below g'
 * <= g, which RK4 takes up to h g = 2.785: the limit of a soft mode in heavy damping.
 * @param {number} omega @param {number} gamma
 */
export function criticalStepRk4Box(omega, gamma) {
  if (omega === 0 && gamma === 0) return Infinity;
  let best = gamma > 0 ? criticalStepRk4(0, gamma) : Infinity;
  const samples = 400;
  for (let k = 0; k < samples; k += 1) {
    const zeta = k / samples;
    const w = zeta === 0 ? omega : Math.min(omega, gamma / (2 * zeta));
    if (w === 0) continue;
    best = Math.min(best, criticalStepRk4(w, 2 * zeta * w));
  }
  return best * (1 - 1e-3);
}

/**
 * max over q of the top eigenvalue of sum_o 2 c_o (1 - cos q . o) n_o n_o^T (or, with
 * `isotropic`, of its trace sum_o 2 c_o (1 - cos q . o), the bound for springs pointing
 * anywhere), where c_o is the constant of an inside spring of offset o (the group's sheet
 * constant times grid.js springWeights): the lattice bound above, before dividing by the
 * mass.
 * @param {import('./params.js').FlagParams} params
 * @param {'stiffnessNPerM' | 'dampingNsPerM'} field
 * @param {boolean} isotropic
 */
function latticeMaximum(params, field, isotropic) {
  const { cos, sqrt, min, max, PI } = Math; // local bindings for the scan
  const [dx, dy] = restLengths(params);
  const weights = springWeights(params);
  const springs = SPRING_OFFSETS.map(({ group, di, dj, rest }) => {
    const x = di * dx;
    const y = dj * dy;
    const l2 = x * x + y * y;
    return {
      di,
      dj,
      c: params.springs[group][field] * weights[rest],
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
    return isotropic ? a + d : (a + d) / 2 + sqrt(((a - d) / 2) ** 2 + b * b);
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
/** RK4's bound step per parameters object (boundStep). @type {WeakMap<object, number>} */
const rk4BoundSteps = new WeakMap();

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
 * @typedef {object} ModalBox
 * @property {number} omegaMax      [rad/s]: springs and wind
 * @property {number} gammaMax      [1/s]: dampers, still-air drag and wind
 * @property {number} gammaAir      [1/s]
 * @property {number} gammaAero     [1/s]
 */

/**
 * @param {import('./params.js').FlagParams} params
 * @returns {ModalBox & { minDampingRatioS: number, bound: ModalBox }}
 *   the box at rest (the theory), with minDampingRatioS = min over stiff groups of c/k
 *   [s]; `bound`: the box for every shape within DESIGN_STRAIN (what auto plans with)
 */
function computeModalEstimates(params) {
  // The lattice's particle: an inside one, a quarter of four faces. Edge particles
  // have half the mass and half the border springs, so the same ratio (grid.js).
  const mass = faceMassKg(params);
  // The wind on a face of area A, relative air velocity v (capped at |v| <= c, wind.js
  // aeroSpeedCap): F = 1/2 rho C |v| (A . v) A / |A| per triangle. Per unit of face
  // velocity its derivative is at most rho C c |A|; a particle takes a quarter of four
  // faces, each moving at a quarter of four particles, so in the mass norm the damping
  // is at most rho C c A / m_face (Cauchy-Schwarz over the faces; docs/flag.md). Per
  // unit of corner displacement a triangle's force turns and grows by at most
  // sqrt(2) (1/2 rho C) c^2 times half the opposite edge, which sums to a stiffness of
  // at most rho C c^2 sqrt(sum of the squared edge sums of the four corners / 2) / m_face:
  // at rest sqrt((dx + dy)^2 + dx^2 + dy^2); in any shape whose structural springs are
  // stretched by at most e, with the diagonal at most (1 + e) (dx + dy), at most
  // (1 + e) sqrt(2) (dx + dy), and the area at most (1 + e)^2 dx dy. The wind's terms are
  // not symmetric (the wind does work on the flag: flutter is real), so they are added
  // by their norms.
  const [dx, dy] = restLengths(params);
  const speedCap = aeroSpeedCap(params);
  const rhoC = params.airDensityKgPerM3 * params.dragCoefficient;
  const gammaAir = params.airDampingPerS;
  const stretch = 1 + DESIGN_STRAIN;
  const aero = {
    rest: {
      gamma: (rhoC * speedCap * dx * dy) / mass,
      omega2: (rhoC * speedCap * speedCap * Math.sqrt((dx + dy) ** 2 + dx * dx + dy * dy)) / mass,
    },
    bound: {
      gamma: (rhoC * speedCap * dx * dy * stretch * stretch) / mass,
      omega2: (rhoC * speedCap * speedCap * stretch * Math.SQRT2 * (dx + dy)) / mass,
    },
  };

  /** @param {boolean} isotropic @param {{ gamma: number, omega2: number }} wind @returns {ModalBox} */
  const box = (isotropic, wind) => {
    const gammaSprings = latticeMaximum(params, 'dampingNsPerM', isotropic) / mass;
    return {
      omegaMax: Math.sqrt(latticeMaximum(params, 'stiffnessNPerM', isotropic) / mass + wind.omega2),
      gammaMax: gammaSprings + gammaAir + wind.gamma,
      gammaAir,
      gammaAero: wind.gamma,
    };
  };

  let minDampingRatioS = Infinity;
  for (const group of SPRING_GROUPS) {
    const { stiffnessNPerM, dampingNsPerM } = params.springs[group];
    if (stiffnessNPerM > 0)
      minDampingRatioS = Math.min(minDampingRatioS, dampingNsPerM / stiffnessNPerM);
  }
  return { ...box(false, aero.rest), minDampingRatioS, bound: box(true, aero.bound) };
}

/**
 * Explicit Euler's step for a box of modes [s]. A mode's damping over its stiffness is a
 * Rayleigh quotient of the dampers over the springs, at least the smallest group ratio
 * c/k, plus the air drag over w^2; so every underdamped mode is stable for
 * h <= min c/k + g_air / w_max^2. An overdamped mode needs h <= 4 / (g + sqrt(g^2 -
 * 4 w^2)), least for a soft mode in the heaviest damping: h <= 2 / g_max.
 * @param {ModalBox} m @param {number} minDampingRatioS
 */
function eulerStep(m, minDampingRatioS) {
  const overdamped = criticalStepEuler(0, m.gammaMax);
  if (m.omegaMax === 0) return overdamped;
  const underdamped = minDampingRatioS + m.gammaAir / (m.omegaMax * m.omegaMax);
  return Math.min(underdamped, overdamped);
}

/**
 * The critical step of `integrator` for the flag at rest [s]: the theory the bisection
 * of tests/unit/flag/critical-step.test.js and bench/flag.js measure; 0 when no step is
 * stable (explicit Euler with an undamped spring group and no air drag).
 *
 * NSV and RK4 lose stability at the fastest mode, and damping only shrinks their
 * regions, so w_max is paired with the largest damping g_max. Explicit Euler is the
 * other way round: damping is what makes it stable at all (eulerStep).
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @param {import('./params.js').FlagParams} params
 */
export function criticalStep(integrator, params) {
  const m = modalEstimates(params);
  if (integrator === 'euler') return eulerStep(m, m.minDampingRatioS);
  return CRITICAL_STEP[integrator](m.omegaMax, m.gammaMax);
}

/**
 * The step `integrator` is guaranteed stable with in every shape the flag can take
 * (strains up to DESIGN_STRAIN) [s]: the box of the isotropic bound, where NSV's region
 * is monotone (its corner (w_max, g_max) is the worst mode) and RK4's is scanned
 * (criticalStepRk4Box). Explicit Euler's c/k rule holds for the dampers beside the
 * springs; a stretched spring's sideways stiffness has no damper beside it, which only
 * the air drag and the wind damp (docs/flag.md).
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @param {import('./params.js').FlagParams} params
 */
export function boundStep(integrator, params) {
  const m = modalEstimates(params);
  if (integrator === 'euler') return eulerStep(m.bound, m.minDampingRatioS);
  if (integrator === 'rk4') {
    // Hundreds of bisections: once per parameters object, like the estimates.
    let step = rk4BoundSteps.get(params);
    if (step === undefined) {
      step = criticalStepRk4Box(m.bound.omegaMax, m.bound.gammaMax);
      rk4BoundSteps.set(params, step);
    }
    return step;
  }
  return criticalStepNsv(m.bound.omegaMax, m.bound.gammaMax);
}

/**
 * How to cover a frame of `frameDtS` stably: the substep count of `auto` mode, the
 * fewest steps of at most STEP_SAFETY times the bound step. If that exceeds
 * `maxSubsteps` the frame is shortened (slow motion) rather than run unstably.
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @param {import('./params.js').FlagParams} params
 * @param {number} frameDtS
 * @param {{ maxSubsteps?: number }} [options]
 * @returns {{ substeps: number, stepS: number, dtS: number, criticalStepS: number, boundStepS: number, stable: boolean, slowMotion: boolean }}
 *   dtS: the simulated time actually covered (== frameDtS unless slowMotion);
 *   criticalStepS: at rest (the theory); boundStepS: guaranteed in every shape;
 *   stable: false only when no step is stable (then substeps is 0)
 */
export function planFrame(integrator, params, frameDtS, { maxSubsteps = MAX_SUBSTEPS } = {}) {
  const criticalStepS = criticalStep(integrator, params);
  const boundStepS = boundStep(integrator, params);
  if (!(boundStepS > 0)) {
    return {
      substeps: 0,
      stepS: 0,
      dtS: 0,
      criticalStepS,
      boundStepS,
      stable: false,
      slowMotion: true,
    };
  }
  const limit = STEP_SAFETY * boundStepS;
  const needed = Math.max(1, Math.ceil(frameDtS / limit - 1e-9));
  if (needed <= maxSubsteps) {
    return {
      substeps: needed,
      stepS: frameDtS / needed,
      dtS: frameDtS,
      criticalStepS,
      boundStepS,
      stable: true,
      slowMotion: false,
    };
  }
  return {
    substeps: maxSubsteps,
    stepS: limit,
    dtS: limit * maxSubsteps,
    criticalStepS,
    boundStepS,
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
  const needed = Math.ceil(frameDtS / (STEP_SAFETY * own.boundStepS));
  return {
    ...nsv,
    criticalStepS: own.criticalStepS,
    boundStepS: own.boundStepS,
    integrator: /** @type {'euler' | 'nsv' | 'rk4'} */ ('nsv'),
    fallback: own.stable
      ? `explicit Euler would need ${needed} substeps a frame (its step is bounded by c/k, ${(own.boundStepS * 1000).toPrecision(2)} ms here): auto runs NSV`
      : 'explicit Euler is unstable without damping in every spring group, whatever the step: auto runs NSV',
  };
}

/**
 * Whether a fixed step is stable for this flag, and by what margin (the lab's warning):
 * `stable` within the critical step at rest, `guaranteed` within the bound step.
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @param {import('./params.js').FlagParams} params
 * @param {number} stepS
 */
export function checkStep(integrator, params, stepS) {
  const criticalStepS = criticalStep(integrator, params);
  const boundStepS = boundStep(integrator, params);
  return {
    stable: stepS <= criticalStepS,
    guaranteed: stepS <= boundStepS,
    criticalStepS,
    boundStepS,
    ratio: stepS / criticalStepS,
  };
}
