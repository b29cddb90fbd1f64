/**
 * Detectors for a simulation that has gone wrong, run on a state read back from any
 * backend: a non-finite number anywhere (the end of every explosion), and strain, the
 * largest |l / l0 - 1| over all springs (the start of one: a flag in a fair wind
 * stretches a few per cent, an unstable one without bound, well before it overflows).
 */
import { restLengths, SPRING_OFFSETS } from './grid.js';

// Local bindings for the loops (a global lookup per call is slow in some hosts).
const { sqrt, abs } = Math;
const { isFinite, isNaN } = Number;

/**
 * Strain beyond which a flag is taken to have blown up: a spring at five times its rest
 * length. Real stretch stays well below it within the lab's limits (under
 * stability.js DESIGN_STRAIN = 0.5 from rest, under 2 from the crumpled start of
 * tests/unit/flag/lab-sweep.test.js), while an unstable integrator grows exponentially and
 * crosses it a few steps before it overflows.
 */
export const BLOW_UP_STRAIN = 4;

/**
 * Index of the first non-finite float (NaN or +-Infinity), or -1.
 * @param {ArrayLike<number>} values
 */
export function firstNonFinite(values) {
  for (let k = 0; k < values.length; k += 1) {
    if (!isFinite(values[k])) return k;
  }
  return -1;
}

/**
 * The largest |l / l0 - 1| over every spring of the three groups, and where it is.
 * NaN positions give strain NaN.
 * @param {Float32Array} position
 * @param {{ cols: number, rows: number, widthM: number, heightM: number }} params
 * @returns {{ strain: number, i: number, j: number, group: string }}
 */
export function maxStrain(position, params) {
  const { cols, rows } = params;
  const rest = restLengths(params);
  let worst = { strain: 0, i: -1, j: -1, group: '' };
  for (const { group, di, dj, rest: axis, restScale } of SPRING_OFFSETS) {
    const l0 = rest[axis] * restScale;
    for (let j = 0; j < rows; j += 1) {
      const j2 = j + dj;
      if (j2 < 0 || j2 >= rows) continue;
      for (let i = 0; i + di < cols; i += 1) {
        const o1 = 4 * (j * cols + i);
        const o2 = 4 * (j2 * cols + i + di);
        const len = sqrt(
          (position[o2] - position[o1]) ** 2 +
            (position[o2 + 1] - position[o1 + 1]) ** 2 +
            (position[o2 + 2] - position[o1 + 2]) ** 2,
        );
        const strain = abs(len / l0 - 1);
        if (isNaN(strain)) return { strain: NaN, i, j, group };
        if (strain > worst.strain) worst = { strain, i, j, group };
      }
    }
  }
  return worst;
}

/**
 * The largest stretch l / l0 - 1 of a structural spring, and where: the edges of the
 * faces, whose growth the stability bound's wind terms allow up to DESIGN_STRAIN
 * (stability.js). Unlike maxStrain it ignores compression, and the shear and bend
 * pairs, which a folding cloth shortens by design. NaN positions give NaN.
 * @param {Float32Array} position
 * @param {{ cols: number, rows: number, widthM: number, heightM: number }} params
 * @returns {{ stretch: number, i: number, j: number }}
 */
export function maxStretch(position, params) {
  const { cols, rows } = params;
  const rest = restLengths(params);
  let worst = { stretch: -Infinity, i: -1, j: -1 };
  for (const { group, di, dj, rest: axis } of SPRING_OFFSETS) {
    if (group !== 'structural') continue;
    const l0 = rest[axis];
    for (let j = 0; j + dj < rows; j += 1) {
      for (let i = 0; i + di < cols; i += 1) {
        const o1 = 4 * (j * cols + i);
        const o2 = 4 * ((j + dj) * cols + i + di);
        const len = sqrt(
          (position[o2] - position[o1]) ** 2 +
            (position[o2 + 1] - position[o1 + 1]) ** 2 +
            (position[o2 + 2] - position[o1 + 2]) ** 2,
        );
        const stretch = len / l0 - 1;
        if (isNaN(stretch)) return { stretch: NaN, i, j };
        if (stretch > worst.stretch) worst = { stretch, i, j };
      }
    }
  }
  return worst;
}

/**
 * Whether a state has blown up, and why.
 * @param {{ position: Float32Array, velocity: Float32Array }} state
 * @param {{ cols: number, rows: number, widthM: number, heightM: number }} params
 * @param {{ strainLimit?: number }} [options]
 * @returns {{ ok: true, strain: number } | { ok: false, reason: 'non-finite' | 'strain', strain: number, detail: string }}
 */
export function checkState(state, params, { strainLimit = BLOW_UP_STRAIN } = {}) {
  for (const [name, values] of /** @type {const} */ ([
    ['position', state.position],
    ['velocity', state.velocity],
  ])) {
    const bad = firstNonFinite(values);
    if (bad >= 0) {
      const particle = bad >> 2;
      return {
        ok: false,
        reason: 'non-finite',
        strain: NaN,
        detail: `${name} of particle (${particle % params.cols}, ${Math.floor(particle / params.cols)}) is ${values[bad]}`,
      };
    }
  }
  const worst = maxStrain(state.position, params);
  if (!(worst.strain <= strainLimit)) {
    return {
      ok: false,
      reason: 'strain',
      strain: worst.strain,
      detail: `a ${worst.group} spring at (${worst.i}, ${worst.j}) is strained ${(100 * worst.strain).toFixed(0)} %`,
    };
  }
  return { ok: true, strain: worst.strain };
}
