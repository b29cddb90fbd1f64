/**
 * The flag's parameters: one definition object with documented defaults and units,
 * checked once at the boundary (`resolveParams`), trusted everywhere inside.
 *
 * Frame: metres, seconds, kilograms; y is up, the pole stands on the y axis at x = z = 0
 * and the cloth starts flat in the x-y plane, reaching along +x. Particle (i, j) is column
 * i (0 at the pole) and row j (0 at the top); it sits at texel (i, j) of every state
 * texture and at index j * cols + i of every array ("row-major").
 *
 * Spring and damper constants are the sheet's, per group: the constant of one spring of
 * a square cell (the seed's per-spring kP and kT, eqs. 3.5 and 3.9), which is also the
 * sheet's membrane stiffness [N/m: N per metre of cut per unit strain] and viscosity
 * [N s/m]. Each spring gets its own constant from the cell geometry (grid.js
 * springWeights), so neither the grid's size nor the shape of its cells changes how the
 * flag behaves.
 */
import { gustPeakFactor } from './wind.js';

/** Thrown for a parameter out of range; `field` names it (e.g. "springs.bend.stiffnessNPerM"). */
export class FlagParamError extends Error {
  /**
   * @param {string} field
   * @param {string} message
   */
  constructor(field, message) {
    super(`${field}: ${message}`);
    this.name = 'FlagParamError';
    this.code = 'FLAG_PARAM';
    this.field = field;
  }
}

/** The spring groups of the seed (Fig. 5): structural, shear and bend. */
export const SPRING_GROUPS = /** @type {const} */ (['structural', 'shear', 'bend']);

/** How the cloth is held: the whole pole edge, its two end corners, or its top corner only. */
export const PIN_MODES = /** @type {const} */ (['pole', 'corners', 'top']);

/**
 * @typedef {object} SpringGroupParams
 * @property {number} stiffnessNPerM  kP of eq. 3.5 of a spring of a square cell: the
 *   sheet's membrane stiffness carried by this group
 * @property {number} dampingNsPerM   kT of eq. 3.9 of its damper (one beside every spring)
 */

/**
 * @typedef {object} FlagParams
 * @property {number} cols                  particles along the fly (away from the pole), >= 2
 * @property {number} rows                  particles along the hoist (the pole), >= 2
 * @property {number} widthM                cloth size along the fly at rest
 * @property {number} heightM               cloth size along the hoist at rest
 * @property {number} massKg                the whole cloth, shared equally by the particles
 * @property {[number, number, number]} gravityMPerS2
 * @property {{ structural: SpringGroupParams, shear: SpringGroupParams, bend: SpringGroupParams }} springs
 * @property {number} airDampingPerS        linear drag of still air on every free particle
 * @property {number} airDensityKgPerM3     rho of eq. 3.15
 * @property {number} dragCoefficient       C of eq. 3.15 (force along the face normal)
 * @property {[number, number, number]} windMPerS  the mean wind
 * @property {number} gust                  gust strength, 0 (steady) to 1
 * @property {number} gustPeriodS           time scale of the gust noise
 * @property {number} gustSeed              seed of the gust noise: equal seeds, equal runs
 * @property {'pole' | 'corners' | 'top'} pins
 */

/** @type {Readonly<FlagParams>} */
export const DEFAULT_PARAMS = Object.freeze({
  cols: 32,
  rows: 20,
  widthM: 1.5,
  heightM: 1.0,
  // 100 g/m^2: a polyester flag.
  massKg: 0.15,
  gravityMPerS2: /** @type {[number, number, number]} */ ([0, -9.81, 0]),
  // Stiff enough to stretch about 1 % under its own weight; every damper is 1e-4 s
  // times its spring (stiffness-proportional damping), which damps the grid-scale
  // jitter (damping ratio ~0.3) and leaves the flapping modes lively.
  springs: {
    structural: { stiffnessNPerM: 400, dampingNsPerM: 0.04 },
    shear: { stiffnessNPerM: 80, dampingNsPerM: 0.008 },
    bend: { stiffnessNPerM: 20, dampingNsPerM: 0.002 },
  },
  airDampingPerS: 0.2,
  airDensityKgPerM3: 1.2,
  dragCoefficient: 1.0,
  windMPerS: /** @type {[number, number, number]} */ ([6, 0, 2]),
  gust: 0,
  gustPeriodS: 1.2,
  gustSeed: 1,
  pins: 'pole',
});

/**
 * What the lab page lets a user choose. The stability module keeps every one of these
 * combinations from exploding in `auto` mode, and the cloth's stretch within the bound's
 * envelope (tests/unit/flag/stability.test.js sweeps the corners). docs/flag.md, "The
 * lab's limits", gives the physics behind each.
 */
export const LAB_LIMITS = Object.freeze({
  cols: { min: 4, max: 128 },
  rows: { min: 4, max: 128 },
  // The sheet's stretch stiffness has to carry the flag: below 200 N/m a flag hung from
  // one corner stretches by more than half near its pin under its own weight alone.
  // Shear and bend may be switched off.
  stiffnessNPerM: {
    structural: { min: 200, max: 4000 },
    shear: { min: 0, max: 4000 },
    bend: { min: 0, max: 4000 },
  },
  dampingNsPerM: { min: 0, max: 1 },
  // The top mean speed; a soft cloth holds less (windLimitMPerS).
  windSpeedMPerS: { min: 0, max: 25 },
  gust: { min: 0, max: 1 },
  dtS: { min: 2e-5, max: 5e-3 },
});

/**
 * The largest dynamic pressure times fly length over the structural stiffness a cloth
 * holds: 1/2 rho C v_peak^2 W / kappa, the strain a membrane of stiffness kappa takes
 * when it carries the wind on the whole fly. The stretch of the cloth grows with this
 * number; keeping it below HOLD_NUMBER keeps the stretch (highest near the pins) inside
 * the stability bound's envelope, DESIGN_STRAIN of stability.js
 * (tests/unit/flag/stability.test.js, "the lab's wind limit").
 */
export const HOLD_NUMBER = 0.5;

/**
 * The strongest mean wind [m/s] the lab lets blow on this cloth: LAB_LIMITS' top speed,
 * or less for a soft cloth, so that its gusts' peak keeps 1/2 rho C v^2 W within
 * HOLD_NUMBER times the structural stiffness. A 1.5 m flag of 400 N/m holds gusts up to
 * about 15 m/s: a softer sheet in a gale would stretch to several times its size.
 * @param {Pick<FlagParams, 'springs' | 'gust' | 'airDensityKgPerM3' | 'dragCoefficient' | 'widthM'>} params
 */
export function windLimitMPerS({ springs, gust, airDensityKgPerM3, dragCoefficient, widthM }) {
  const pressureArea = 0.5 * airDensityKgPerM3 * dragCoefficient * widthM;
  const peak =
    pressureArea > 0
      ? Math.sqrt((HOLD_NUMBER * springs.structural.stiffnessNPerM) / pressureArea)
      : Infinity;
  return Math.min(LAB_LIMITS.windSpeedMPerS.max, peak / gustPeakFactor(gust));
}

/** The largest grid any caller may ask for (the lab allows less). */
const MAX_SIDE = 1024;

/**
 * @param {string} field
 * @param {unknown} value
 * @param {{ min?: number, max?: number, integer?: boolean, positive?: boolean }} rule
 */
function checkNumber(
  field,
  value,
  { min = -Infinity, max = Infinity, integer = false, positive = false },
) {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new FlagParamError(field, `must be a finite number, got ${String(value)}`);
  }
  if (integer && !Number.isInteger(value)) {
    throw new FlagParamError(field, `must be an integer, got ${value}`);
  }
  if (positive && value <= 0) throw new FlagParamError(field, `must be > 0, got ${value}`);
  if (value < min || value > max) {
    throw new FlagParamError(field, `${rangeText(min, max)}, got ${value}`);
  }
  return value;
}

/**
 * "must be >= 0", "must be <= 1" or "must be in [0, 1]": an open end is not written as
 * an infinity.
 * @param {number} min @param {number} max
 */
export function rangeText(min, max) {
  if (max === Infinity) return `must be >= ${min}`;
  if (min === -Infinity) return `must be <= ${max}`;
  return `must be in [${min}, ${max}]`;
}

/**
 * @param {string} field
 * @param {unknown} value
 * @returns {[number, number, number]}
 */
function checkVec3(field, value) {
  if (!Array.isArray(value) || value.length !== 3) {
    throw new FlagParamError(field, 'must be an array of 3 numbers');
  }
  return [
    checkNumber(`${field}[0]`, value[0], {}),
    checkNumber(`${field}[1]`, value[1], {}),
    checkNumber(`${field}[2]`, value[2], {}),
  ];
}

/**
 * The defaults with `overrides` spread in (springs per group and per field), checked.
 * @param {Partial<Omit<FlagParams, 'springs'>> & { springs?: Partial<Record<'structural' | 'shear' | 'bend', Partial<SpringGroupParams>>> }} [overrides]
 * @returns {FlagParams}
 */
export function resolveParams(overrides = {}) {
  if (typeof overrides !== 'object' || overrides === null) {
    throw new FlagParamError('params', 'must be an object');
  }
  for (const key of Object.keys(overrides)) {
    if (!(key in DEFAULT_PARAMS)) throw new FlagParamError(key, 'is not a flag parameter');
  }
  const o = /** @type {Record<string, any>} */ (overrides);
  /** @type {Record<string, SpringGroupParams>} */
  const springs = {};
  const springOverrides = o.springs ?? {};
  for (const key of Object.keys(springOverrides)) {
    if (!SPRING_GROUPS.includes(/** @type {any} */ (key))) {
      throw new FlagParamError(`springs.${key}`, 'is not a spring group (structural, shear, bend)');
    }
  }
  for (const group of SPRING_GROUPS) {
    const merged = { ...DEFAULT_PARAMS.springs[group], ...(springOverrides[group] ?? {}) };
    springs[group] = {
      stiffnessNPerM: checkNumber(`springs.${group}.stiffnessNPerM`, merged.stiffnessNPerM, {
        min: 0,
      }),
      dampingNsPerM: checkNumber(`springs.${group}.dampingNsPerM`, merged.dampingNsPerM, {
        min: 0,
      }),
    };
  }
  const p = { ...DEFAULT_PARAMS, ...o };
  const pins = p.pins;
  if (!PIN_MODES.includes(pins)) {
    throw new FlagParamError('pins', `must be one of ${PIN_MODES.join(', ')}, got ${String(pins)}`);
  }
  return {
    cols: checkNumber('cols', p.cols, { min: 2, max: MAX_SIDE, integer: true }),
    rows: checkNumber('rows', p.rows, { min: 2, max: MAX_SIDE, integer: true }),
    widthM: checkNumber('widthM', p.widthM, { positive: true }),
    heightM: checkNumber('heightM', p.heightM, { positive: true }),
    massKg: checkNumber('massKg', p.massKg, { positive: true }),
    gravityMPerS2: checkVec3('gravityMPerS2', p.gravityMPerS2),
    springs: /** @type {FlagParams['springs']} */ (springs),
    airDampingPerS: checkNumber('airDampingPerS', p.airDampingPerS, { min: 0 }),
    airDensityKgPerM3: checkNumber('airDensityKgPerM3', p.airDensityKgPerM3, { min: 0 }),
    dragCoefficient: checkNumber('dragCoefficient', p.dragCoefficient, { min: 0 }),
    windMPerS: checkVec3('windMPerS', p.windMPerS),
    gust: checkNumber('gust', p.gust, { min: 0, max: 1 }),
    gustPeriodS: checkNumber('gustPeriodS', p.gustPeriodS, { positive: true }),
    gustSeed: checkNumber('gustSeed', p.gustSeed, { integer: true, min: 0, max: 2 ** 32 - 1 }),
    pins,
  };
}

/**
 * The same parameters with every spring constant multiplied by `stiffness` and every
 * damper constant by `damping` (the CLI's --stiffness and --damping).
 * @param {FlagParams} params
 * @param {number} stiffness
 * @param {number} damping
 * @returns {FlagParams}
 */
export function scaleSprings(params, stiffness, damping) {
  checkNumber('stiffness', stiffness, { min: 0 });
  checkNumber('damping', damping, { min: 0 });
  /** @type {Record<string, SpringGroupParams>} */
  const springs = {};
  for (const group of SPRING_GROUPS) {
    springs[group] = {
      stiffnessNPerM: params.springs[group].stiffnessNPerM * stiffness,
      dampingNsPerM: params.springs[group].dampingNsPerM * damping,
    };
  }
  return { ...params, springs: /** @type {FlagParams['springs']} */ (springs) };
}
