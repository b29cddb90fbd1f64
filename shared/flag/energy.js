/**
 * Total mechanical energy of the cloth [J]: kinetic, elastic (every spring, with the
 * constant the accel kernel gives it: grid.js springStiffness) and
 * gravitational, from a state read back from any backend. Pinned particles
 * (inverse mass 0) neither move nor count. Dampers, drag and wind make it change;
 * without them it is conserved, which is what the integrator tests measure.
 */
import { restLengths, SPRING_OFFSETS, springStiffness } from './grid.js';

const { sqrt } = Math; // a local binding for the loop

/**
 * @param {Float32Array} position  grid.js layout (w: inverse mass)
 * @param {Float32Array} velocity
 * @param {import('./params.js').FlagParams} params
 * @returns {{ kinetic: number, elastic: number, gravitational: number, total: number }}
 */
export function mechanicalEnergy(position, velocity, params) {
  const { cols, rows, gravityMPerS2: g } = params;
  let kinetic = 0;
  let gravitational = 0;
  for (let o = 0; o < position.length; o += 4) {
    const w = position[o + 3];
    if (w === 0) continue;
    const mass = 1 / w;
    const v2 = velocity[o] ** 2 + velocity[o + 1] ** 2 + velocity[o + 2] ** 2;
    kinetic += 0.5 * mass * v2;
    gravitational -= mass * (g[0] * position[o] + g[1] * position[o + 1] + g[2] * position[o + 2]);
  }
  const rest = restLengths(params);
  let elastic = 0;
  for (const offset of SPRING_OFFSETS) {
    const { group, di, dj, rest: axis, restScale } = offset;
    if (params.springs[group].stiffnessNPerM === 0) continue;
    const stiffness = springStiffness(params, offset);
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
        elastic += 0.5 * stiffness(i, j) * (len - l0) ** 2;
      }
    }
  }
  return { kinetic, elastic, gravitational, total: kinetic + elastic + gravitational };
}
