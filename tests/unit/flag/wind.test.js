import { accelKernel, facesKernel } from '../../../shared/flag/cpu.js';
import { restLengths, restState } from '../../../shared/flag/grid.js';
import { sceneUniforms } from '../../../shared/flag/passes.js';
import { maxWindSpeed, windAt } from '../../../shared/flag/wind.js';
import { QUIET, params } from './helpers.js';

const rho = 1.2;
const C = 1.1;
const K = 0.5 * rho * C;

/** A flat cols x rows sheet in the x-y plane and its uniforms, wind `wind`. */
function sheet(wind, { cols = 5, rows = 4 } = {}) {
  const p = params({
    ...QUIET,
    windMPerS: wind,
    cols,
    rows,
    widthM: 1.2,
    heightM: 0.9,
    airDensityKgPerM3: rho,
    dragCoefficient: C,
    springs: {
      structural: { stiffnessNPerM: 0, dampingNsPerM: 0 },
      shear: { stiffnessNPerM: 0, dampingNsPerM: 0 },
      bend: { stiffnessNPerM: 0, dampingNsPerM: 0 },
    },
  });
  const state = restState(p);
  const uniforms = { ...sceneUniforms(p, restLengths(p)), uWind: wind };
  const faces = new Float32Array((cols - 1) * (rows - 1) * 4);
  const [dx, dy] = restLengths(p);
  return { p, state, uniforms, faces, faceArea: dx * dy };
}

/** Seeded numbers in [-1, 1). */
function random(seed) {
  let x = seed >>> 0;
  return () => {
    x = (Math.imul(x, 1664525) + 1013904223) >>> 0;
    return x / 2 ** 31 - 1;
  };
}

describe('wind on the faces', () => {
  test('no force when the wind is parallel to the cloth', () => {
    const s = sheet([6, -2.5, 0]);
    facesKernel(s.faces, s.state.position, s.state.velocity, s.uniforms);
    expect(s.faces.every((f) => f === 0)).toBe(true);
  });

  test('1/2 rho C v^2 A along the normal when the wind is perpendicular', () => {
    const v = 7;
    const s = sheet([0, 0, v]);
    facesKernel(s.faces, s.state.position, s.state.velocity, s.uniforms);
    for (let o = 0; o < s.faces.length; o += 4) {
      expect(Math.abs(s.faces[o])).toBe(0);
      expect(Math.abs(s.faces[o + 1])).toBe(0);
      expect(s.faces[o + 2] / (K * v * v * s.faceArea)).toBeCloseTo(1, 6);
    }
  });

  test('at an angle the force stays along the normal and scales with cos (A . n_w)', () => {
    const v = 5;
    const angle = 0.6;
    const s = sheet([v * Math.sin(angle), 0, v * Math.cos(angle)]);
    facesKernel(s.faces, s.state.position, s.state.velocity, s.uniforms);
    expect(s.faces[0]).toBeCloseTo(0, 12);
    expect(s.faces[2] / (K * v * v * s.faceArea * Math.cos(angle))).toBeCloseTo(1, 6);
  });

  test('the relative air velocity counts: a cloth moving with the wind feels none, against it more', () => {
    const s = sheet([0, 0, 4]);
    s.state.velocity.forEach((_, k) => (s.state.velocity[k] = k % 4 === 2 ? 4 : 0));
    facesKernel(s.faces, s.state.position, s.state.velocity, s.uniforms);
    expect(s.faces.every((f) => f === 0)).toBe(true);
    s.state.velocity.forEach((_, k) => (s.state.velocity[k] = k % 4 === 2 ? -2 : 0));
    facesKernel(s.faces, s.state.position, s.state.velocity, s.uniforms);
    expect(s.faces[2] / (K * 36 * s.faceArea)).toBeCloseTo(1, 6);
  });

  test('the relative air velocity is capped at the length uSpeedCap, 1.5 times the top wind speed plus 5 m/s', () => {
    const s = sheet([0, 0, 0]);
    expect(s.uniforms.uSpeedCap).toBe(5);
    s.state.velocity.forEach((_, k) => (s.state.velocity[k] = k % 4 === 2 ? 20 : 0));
    facesKernel(s.faces, s.state.position, s.state.velocity, s.uniforms);
    // |v| = 20 m/s is taken as 5 m/s: the force is 1/2 rho C 5^2 A, not 1/2 rho C 20^2 A
    // (nor 1/2 rho C 5 * 20 A, which capping only the speed in the bracket would give).
    expect(s.faces[2] / (-K * 5 * 5 * s.faceArea)).toBeCloseTo(1, 6);
    // Below the cap nothing changes.
    s.state.velocity.forEach((_, k) => (s.state.velocity[k] = k % 4 === 2 ? 4.9 : 0));
    facesKernel(s.faces, s.state.position, s.state.velocity, s.uniforms);
    expect(s.faces[2] / (-K * 4.9 * 4.9 * s.faceArea)).toBeCloseTo(1, 6);
  });

  test('a face moving through still air is pushed back: aerodynamic damping', () => {
    const s = sheet([0, 0, 0]);
    s.state.velocity.forEach((_, k) => (s.state.velocity[k] = k % 4 === 2 ? 3 : 0));
    facesKernel(s.faces, s.state.position, s.state.velocity, s.uniforms);
    expect(s.faces[2]).toBeLessThan(0);
    expect(s.faces[2] / (-K * 9 * s.faceArea)).toBeCloseTo(1, 6);
  });
});

describe('sharing the face forces among the particles', () => {
  // A crumpled 6 x 5 sheet in a random wind, every particle free (w = 1), springs,
  // gravity and drag off: the accel kernel then returns each particle's wind share.
  const cols = 6;
  const rows = 5;
  const s = sheet([3, -1, 5], { cols, rows });
  const next = random(99);
  for (let k = 0; k < s.state.position.length; k += 1) {
    if (k % 4 === 3) s.state.position[k] = 1;
    else s.state.position[k] += 0.05 * next();
    s.state.velocity[k] = k % 4 === 3 ? 0 : 0.8 * next();
  }
  facesKernel(s.faces, s.state.position, s.state.velocity, s.uniforms);
  const shares = new Float32Array(cols * rows * 4);
  accelKernel(shares, s.state.position, s.state.velocity, s.faces, s.uniforms);
  const face = (fi, fj, c) => s.faces[4 * (fj * (cols - 1) + fi) + c];
  const share = (i, j, c) => shares[4 * (j * cols + i) + c];

  test('every particle gets a quarter of each face it touches: one at a corner, two at an edge, four inside', () => {
    for (let c = 0; c < 3; c += 1) {
      expect(share(0, 0, c)).toBeCloseTo(face(0, 0, c) / 4, 6);
      expect(share(cols - 1, rows - 1, c)).toBeCloseTo(face(cols - 2, rows - 2, c) / 4, 6);
      expect(share(2, 0, c)).toBeCloseTo((face(1, 0, c) + face(2, 0, c)) / 4, 6);
      expect(share(0, 2, c)).toBeCloseTo((face(0, 1, c) + face(0, 2, c)) / 4, 6);
      const inner = face(1, 1, c) + face(2, 1, c) + face(1, 2, c) + face(2, 2, c);
      expect(share(2, 2, c)).toBeCloseTo(inner / 4, 6);
    }
  });

  test('the shares sum to the face forces exactly, edges and corners included', () => {
    for (let c = 0; c < 3; c += 1) {
      let faces = 0;
      let particles = 0;
      for (let o = c; o < s.faces.length; o += 4) faces += s.faces[o];
      for (let o = c; o < shares.length; o += 4) particles += shares[o];
      expect(Math.abs(faces)).toBeGreaterThan(1e-3);
      expect(particles / faces).toBeCloseTo(1, 5);
    }
  });

  test("the seed's linear-filter lookup would not: it counts edge faces twice and corner faces four times", () => {
    // The seed samples the face texture with LINEAR filtering at each particle's
    // corner point: an average of the four faces around it, clamped at the border.
    const clamp = (v, hi) => Math.min(Math.max(v, 0), hi);
    let seedSum = 0;
    let faces = 0;
    for (let j = 0; j < rows; j += 1) {
      for (let i = 0; i < cols; i += 1) {
        let sum = 0;
        for (const [fi, fj] of [
          [i - 1, j - 1],
          [i, j - 1],
          [i - 1, j],
          [i, j],
        ]) {
          sum += face(clamp(fi, cols - 2), clamp(fj, rows - 2), 2);
        }
        seedSum += sum / 4;
      }
    }
    for (let o = 2; o < s.faces.length; o += 4) faces += s.faces[o];
    expect(Math.abs(seedSum / faces - 1)).toBeGreaterThan(0.1);
  });
});

describe('gusts', () => {
  const base = { windMPerS: [6, 0, 2], gust: 0.6, gustPeriodS: 1.2, gustSeed: 5 };
  const times = Array.from({ length: 400 }, (_, k) => k * 0.05);

  test('no gust, no change: the mean wind at every time', () => {
    for (const t of times) expect(windAt({ ...base, gust: 0 }, t)).toEqual([6, 0, 2]);
  });

  test('equal seeds give equal winds, and another seed another', () => {
    const a = times.map((t) => windAt(base, t));
    const b = times.map((t) => windAt(base, t));
    const c = times.map((t) => windAt({ ...base, gustSeed: 6 }, t));
    expect(a).toEqual(b);
    expect(a).not.toEqual(c);
  });

  test('gusts vary the speed and the heading, within the bound the stability module uses', () => {
    const speeds = times.map((t) => Math.hypot(...windAt(base, t)));
    const headings = times.map((t) => {
      const [x, , z] = windAt(base, t);
      return Math.atan2(z, x);
    });
    expect(Math.max(...speeds) - Math.min(...speeds)).toBeGreaterThan(2);
    expect(Math.max(...headings) - Math.min(...headings)).toBeGreaterThan(0.2);
    for (const speed of speeds) expect(speed).toBeLessThanOrEqual(maxWindSpeed(base) + 1e-9);
  });

  test('the wind changes smoothly: no jump between close times', () => {
    for (const t of times) {
      const a = windAt(base, t);
      const b = windAt(base, t + 1e-4);
      expect(Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2])).toBeLessThan(0.02);
    }
  });
});
