/**
 * The CPU reference: the cloth kernels of shaders/cloth-*.frag in JavaScript, over
 * Float32Array "textures" laid out as the GPU's (grid.js). It is the test oracle of the
 * GPU backends and the fallback where a browser has no float render targets.
 *
 * Each kernel reads its inputs, writes one output array, and sums in the same order as
 * its shader, so the two differ only by rounding: JavaScript computes each texel in
 * float64 and rounds once when it stores it, the GPU rounds every operation to float32.
 * Uniforms are rounded to float32 first, as the GPU receives them.
 * No kernel allocates; module-level scratch holds the running sums.
 */

import { NEIGHBOURS } from './grid.js';

// Captured once: a global lookup of `Math` per call is slow in some hosts (Jest's vm
// contexts make it a hundred times slower than a local binding).
const { fround, sqrt, max, min } = Math;

/**
 * @typedef {object} KernelUniforms
 * @property {number[]} uGrid        cols, rows
 * @property {number[]} [uWind]      faces: wind at the stage time [m/s]
 * @property {number} [uAero]        faces: 1/2 rho C [kg/m^3]
 * @property {number} [uSpeedCap]    faces: largest relative air speed used [m/s]
 * @property {number[]} [uRest]      accel: dx, dy, diagonal [m]
 * @property {number[]} [uStructuralX] accel: an inside spring along a row: stiffness [N/m], damping [N s/m]
 * @property {number[]} [uStructuralY] along a column
 * @property {number[]} [uShear]       diagonal
 * @property {number[]} [uBendX]       two cells along a row
 * @property {number[]} [uBendY]       two cells along a column
 * @property {number[]} [uGravity]   accel: [m/s^2]
 * @property {number} [uAirDamping]  accel: [1/s]
 * @property {number} [uScale]       axpy: the step factor [s]
 * @property {number} [uH6]          rk4: h / 6 [s]
 */

/**
 * Wind force on every face (cloth-faces.frag; eqs. 3.13-3.15 with the relative air
 * velocity, capped at the length uSpeedCap, wind.js aeroSpeedCap). Output:
 * (cols - 1) x (rows - 1) texels, xyz [N].
 * @param {Float32Array} out
 * @param {Float32Array} pos
 * @param {Float32Array} vel
 * @param {KernelUniforms} u
 */
export function facesKernel(out, pos, vel, u) {
  const cols = u.uGrid[0];
  const rows = u.uGrid[1];
  const wind = /** @type {number[]} */ (u.uWind);
  const wx = fround(wind[0]);
  const wy = fround(wind[1]);
  const wz = fround(wind[2]);
  const aero = fround(/** @type {number} */ (u.uAero));
  const speedCap = fround(/** @type {number} */ (u.uSpeedCap));
  const faceCols = cols - 1;
  for (let fj = 0; fj < rows - 1; fj += 1) {
    for (let fi = 0; fi < faceCols; fi += 1) {
      const o00 = 4 * (fj * cols + fi);
      const o10 = o00 + 4;
      const o01 = o00 + 4 * cols;
      const o11 = o01 + 4;
      let rx = wx - (vel[o00] + vel[o10] + vel[o01] + vel[o11]) * 0.25;
      let ry = wy - (vel[o00 + 1] + vel[o10 + 1] + vel[o01 + 1] + vel[o11 + 1]) * 0.25;
      let rz = wz - (vel[o00 + 2] + vel[o10 + 2] + vel[o01 + 2] + vel[o11 + 2]) * 0.25;
      let speed = sqrt(rx * rx + ry * ry + rz * rz);
      if (speed > speedCap) {
        // The relative velocity is capped as a vector: the force and its derivatives
        // stay within the stability bound (stability.js).
        const shrink = speedCap / speed;
        rx *= shrink;
        ry *= shrink;
        rz *= shrink;
        speed = speedCap;
      }
      const ax = pos[o10] - pos[o00];
      const ay = pos[o10 + 1] - pos[o00 + 1];
      const az = pos[o10 + 2] - pos[o00 + 2];
      const bx = pos[o11] - pos[o00];
      const by = pos[o11 + 1] - pos[o00 + 1];
      const bz = pos[o11 + 2] - pos[o00 + 2];
      const cx = pos[o01] - pos[o00];
      const cy = pos[o01 + 1] - pos[o00 + 1];
      const cz = pos[o01 + 2] - pos[o00 + 2];
      // Area vectors of the two triangles (eq. 3.13): A = 1/2 e1 x e2.
      const a1x = 0.5 * (ay * bz - az * by);
      const a1y = 0.5 * (az * bx - ax * bz);
      const a1z = 0.5 * (ax * by - ay * bx);
      const a2x = 0.5 * (by * cz - bz * cy);
      const a2y = 0.5 * (bz * cx - bx * cz);
      const a2z = 0.5 * (bx * cy - by * cx);
      const s1 = triangleScale(a1x, a1y, a1z, rx, ry, rz, speed, aero);
      const s2 = triangleScale(a2x, a2y, a2z, rx, ry, rz, speed, aero);
      const o = 4 * (fj * faceCols + fi);
      out[o] = s1 * a1x + s2 * a2x;
      out[o + 1] = s1 * a1y + s2 * a2y;
      out[o + 2] = s1 * a1z + s2 * a2z;
      out[o + 3] = 0;
    }
  }
}

/**
 * Eq. 3.15 per triangle: F = 1/2 rho C |v|^2 (A . n_w) n = [1/2 rho C |v| (A . v) / |A|] A.
 * Returns the bracket, the factor on A.
 * @param {number} ax @param {number} ay @param {number} az
 * @param {number} rx @param {number} ry @param {number} rz
 * @param {number} speed @param {number} aero
 */
function triangleScale(ax, ay, az, rx, ry, rz, speed, aero) {
  const area = sqrt(ax * ax + ay * ay + az * az);
  if (area === 0) return 0;
  return (aero * speed * (ax * rx + ay * ry + az * rz)) / area;
}

/** Running force sum of one particle [N]. */
const force = new Float64Array(3);

/**
 * The twelve springs of a particle, in grid.js NEIGHBOURS order: the neighbour's offset
 * (SPRING_DI, SPRING_DJ) and, filled per particle, [rest length m, stiffness N/m, damping
 * N s/m] at 3k in `spring`. addSpring takes the spring's index, not the three numbers: a
 * double passed to a call the JIT does not inline is boxed as a heap number, and the
 * kernel then allocated some 4 KB per step of a 7 x 5 cloth (the flagstick's garbage).
 */
const SPRING_DI = Int8Array.from(NEIGHBOURS, (n) => n.di);
const SPRING_DJ = Int8Array.from(NEIGHBOURS, (n) => n.dj);
const SPRINGS = SPRING_DI.length;
const spring = new Float64Array(3 * SPRINGS);

/**
 * Adds spring k (of `spring`) between particle 1 (at o1) and its neighbour at (i2, j2)
 * to `force` (cloth-accel.frag's spring()).
 * @param {Float32Array} pos @param {Float32Array} vel
 * @param {number} o1 @param {number} i2 @param {number} j2
 * @param {number} cols @param {number} rows
 * @param {number} k
 */
function addSpring(pos, vel, o1, i2, j2, cols, rows, k) {
  if (i2 < 0 || j2 < 0 || i2 >= cols || j2 >= rows) return;
  const restLength = spring[3 * k];
  const stiffness = spring[3 * k + 1];
  const damping = spring[3 * k + 2];
  const o2 = 4 * (j2 * cols + i2);
  const dx = pos[o2] - pos[o1];
  const dy = pos[o2 + 1] - pos[o1 + 1];
  const dz = pos[o2 + 2] - pos[o1 + 2];
  const len = sqrt(dx * dx + dy * dy + dz * dz);
  if (len === 0) return;
  const nx = dx / len;
  const ny = dy / len;
  const nz = dz / len;
  // Eqs. 3.4-3.5: kP dl with dl = x12 - n l0 = (|x12| - l0) n, written so that the
  // small difference |x12| - l0 is formed once; eqs. 3.8-3.9: kT ((v2 - v1) . n) n.
  const s =
    stiffness * (len - restLength) +
    damping *
      ((vel[o2] - vel[o1]) * nx +
        (vel[o2 + 1] - vel[o1 + 1]) * ny +
        (vel[o2 + 2] - vel[o1 + 2]) * nz);
  force[0] += s * nx;
  force[1] += s * ny;
  force[2] += s * nz;
}

/**
 * Acceleration of every particle (cloth-accel.frag): the springs and dampers of the
 * three groups (grid.js NEIGHBOURS order; half constants for a spring along the border,
 * grid.js boundaryFactor), a quarter of the wind force of each adjacent face, times the
 * inverse mass, plus gravity, minus linear air drag. Pinned particles (inverse mass 0)
 * get zero.
 * @param {Float32Array} out
 * @param {Float32Array} pos
 * @param {Float32Array} vel
 * @param {Float32Array} faces
 * @param {KernelUniforms} u
 */
export function accelKernel(out, pos, vel, faces, u) {
  const cols = u.uGrid[0];
  const rows = u.uGrid[1];
  const rest = /** @type {number[]} */ (u.uRest);
  const rx = fround(rest[0]);
  const ry = fround(rest[1]);
  const rd = fround(rest[2]);
  const rx2 = 2 * rx;
  const ry2 = 2 * ry;
  const structuralX = /** @type {number[]} */ (u.uStructuralX);
  const structuralY = /** @type {number[]} */ (u.uStructuralY);
  const shear = /** @type {number[]} */ (u.uShear);
  const bendX = /** @type {number[]} */ (u.uBendX);
  const bendY = /** @type {number[]} */ (u.uBendY);
  const ksx = fround(structuralX[0]);
  const csx = fround(structuralX[1]);
  const ksy = fround(structuralY[0]);
  const csy = fround(structuralY[1]);
  const kh = fround(shear[0]);
  const ch = fround(shear[1]);
  const kbx = fround(bendX[0]);
  const cbx = fround(bendX[1]);
  const kby = fround(bendY[0]);
  const cby = fround(bendY[1]);
  const gravity = /** @type {number[]} */ (u.uGravity);
  const gx = fround(gravity[0]);
  const gy = fround(gravity[1]);
  const gz = fround(gravity[2]);
  const air = fround(/** @type {number} */ (u.uAirDamping));
  const faceCols = cols - 1;
  const faceRows = rows - 1;
  // The rest lengths, and the shear springs (k 4-7), the same for every particle.
  for (let k = 0; k < SPRINGS; k += 1) {
    spring[3 * k] = k < 2 ? rx : k < 4 ? ry : k < 8 ? rd : k < 10 ? rx2 : ry2;
    if (k >= 4 && k < 8) {
      spring[3 * k + 1] = kh;
      spring[3 * k + 2] = ch;
    }
  }
  for (let j = 0; j < rows; j += 1) {
    // Row springs in the top and bottom rows run along the border (grid.js boundaryFactor).
    const rowEdge = j === 0 || j === rows - 1 ? 0.5 : 1;
    for (let i = 0; i < cols; i += 1) {
      const columnEdge = i === 0 || i === cols - 1 ? 0.5 : 1;
      const o = 4 * (j * cols + i);
      const w = pos[o + 3];
      if (w === 0) {
        out[o] = 0;
        out[o + 1] = 0;
        out[o + 2] = 0;
        out[o + 3] = 0;
        continue;
      }
      force[0] = 0;
      force[1] = 0;
      force[2] = 0;
      // The edge factors of the structural and bend springs (k 0-3 and 8-11), written
      // in place: a call taking them would box them.
      spring[1] = spring[4] = rowEdge * ksx;
      spring[2] = spring[5] = rowEdge * csx;
      spring[7] = spring[10] = columnEdge * ksy;
      spring[8] = spring[11] = columnEdge * csy;
      spring[25] = spring[28] = rowEdge * kbx;
      spring[26] = spring[29] = rowEdge * cbx;
      spring[31] = spring[34] = columnEdge * kby;
      spring[32] = spring[35] = columnEdge * cby;
      for (let k = 0; k < SPRINGS; k += 1)
        addSpring(pos, vel, o, i + SPRING_DI[k], j + SPRING_DJ[k], cols, rows, k);
      // A quarter of each adjacent face's wind force (faces (i-1, j-1), (i, j-1),
      // (i-1, j), (i, j) where they exist): at an edge or a corner a particle has only
      // two or one faces, so the shares of every face still sum to its force exactly.
      let sx = 0;
      let sy = 0;
      let sz = 0;
      for (let fj = j - 1; fj <= j; fj += 1) {
        if (fj < 0 || fj >= faceRows) continue;
        for (let fi = i - 1; fi <= i; fi += 1) {
          if (fi < 0 || fi >= faceCols) continue;
          const f = 4 * (fj * faceCols + fi);
          sx += faces[f];
          sy += faces[f + 1];
          sz += faces[f + 2];
        }
      }
      const fx = force[0] + 0.25 * sx;
      const fy = force[1] + 0.25 * sy;
      const fz = force[2] + 0.25 * sz;
      out[o] = w * fx + gx - air * vel[o];
      out[o + 1] = w * fy + gy - air * vel[o + 1];
      out[o + 2] = w * fz + gz - air * vel[o + 2];
      out[o + 3] = 0;
    }
  }
}

/**
 * out = a + scale * b on xyz, keeping a's w (cloth-axpy.frag): an explicit update of
 * positions (w: inverse mass) or velocities.
 * @param {Float32Array} out @param {Float32Array} a @param {Float32Array} b
 * @param {KernelUniforms} u
 */
export function axpyKernel(out, a, b, u) {
  const scale = fround(/** @type {number} */ (u.uScale));
  for (let o = 0; o < out.length; o += 4) {
    out[o] = a[o] + scale * b[o];
    out[o + 1] = a[o + 1] + scale * b[o + 1];
    out[o + 2] = a[o + 2] + scale * b[o + 2];
    out[o + 3] = a[o + 3];
  }
}

/**
 * RK4's combination (eq. 3.21, cloth-rk4.frag): y + h/6 (k1 + 2 k2 + 2 k3 + k4),
 * summed left to right, keeping y's w.
 * @param {Float32Array} out @param {Float32Array} y
 * @param {Float32Array} k1 @param {Float32Array} k2 @param {Float32Array} k3 @param {Float32Array} k4
 * @param {KernelUniforms} u
 */
export function rk4Kernel(out, y, k1, k2, k3, k4, u) {
  const h6 = fround(/** @type {number} */ (u.uH6));
  for (let o = 0; o < out.length; o += 4) {
    for (let c = 0; c < 3; c += 1) {
      const sum = k1[o + c] + 2 * k2[o + c] + 2 * k3[o + c] + k4[o + c];
      out[o + c] = y[o + c] + h6 * sum;
    }
    out[o + 3] = y[o + 3];
  }
}

/**
 * Unit normals by central differences (eqs. 3.24-3.25), one-sided at the edges
 * (cloth-normals.frag): n = (x(i+1, j) - x(i-1, j)) x (x(i, j-1) - x(i, j+1)). Rows run
 * down the flag, so the second tangent points up and a flat flag's normal is +z.
 * @param {Float32Array} out @param {Float32Array} pos @param {KernelUniforms} u
 */
export function normalsKernel(out, pos, u) {
  const cols = u.uGrid[0];
  const rows = u.uGrid[1];
  for (let j = 0; j < rows; j += 1) {
    const jUp = 4 * max(j - 1, 0) * cols;
    const jDown = 4 * min(j + 1, rows - 1) * cols;
    for (let i = 0; i < cols; i += 1) {
      const left = 4 * (j * cols + max(i - 1, 0));
      const right = 4 * (j * cols + min(i + 1, cols - 1));
      const up = jUp + 4 * i;
      const down = jDown + 4 * i;
      const ax = pos[right] - pos[left];
      const ay = pos[right + 1] - pos[left + 1];
      const az = pos[right + 2] - pos[left + 2];
      const bx = pos[up] - pos[down];
      const by = pos[up + 1] - pos[down + 1];
      const bz = pos[up + 2] - pos[down + 2];
      const nx = ay * bz - az * by;
      const ny = az * bx - ax * bz;
      const nz = ax * by - ay * bx;
      const len = sqrt(nx * nx + ny * ny + nz * nz);
      const o = 4 * (j * cols + i);
      if (len > 0) {
        out[o] = nx / len;
        out[o + 1] = ny / len;
        out[o + 2] = nz / len;
      } else {
        out[o] = 0;
        out[o + 1] = 0;
        out[o + 2] = 1;
      }
      out[o + 3] = 0;
    }
  }
}

/**
 * The kernels by name, each taking (out, inputs by sampler name, uniforms). The pass
 * lists (passes.js) name kernels and samplers exactly as the shaders do.
 * @type {Record<string, (out: Float32Array, t: Record<string, Float32Array>, u: KernelUniforms) => void>}
 */
export const CPU_KERNELS = {
  faces: (out, t, u) => facesKernel(out, t.uPosition, t.uVelocity, u),
  accel: (out, t, u) => accelKernel(out, t.uPosition, t.uVelocity, t.uFaceForce, u),
  axpy: (out, t, u) => axpyKernel(out, t.uA, t.uB, u),
  rk4: (out, t, u) => rk4Kernel(out, t.uY, t.uK1, t.uK2, t.uK3, t.uK4, u),
  normals: (out, t, u) => normalsKernel(out, t.uPosition, u),
};
