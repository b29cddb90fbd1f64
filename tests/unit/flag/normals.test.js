import { normalsKernel } from '../../../shared/flag/cpu.js';
import { restState } from '../../../shared/flag/grid.js';
import { params } from './helpers.js';

const cols = 7;
const rows = 5;
const p = params({ cols, rows });
const uniforms = { uGrid: [cols, rows] };

/** @param {Float32Array} position */
function normals(position) {
  const out = new Float32Array(cols * rows * 4);
  normalsKernel(out, position, uniforms);
  return out;
}

describe('normals by central differences', () => {
  test('a flat sheet has the normal +z everywhere, edges and corners included', () => {
    const out = normals(restState(p).position);
    for (let o = 0; o < out.length; o += 4) {
      expect([out[o], out[o + 1], Math.abs(out[o + 2] - 1)].map(Math.abs)).toEqual([0, 0, 0]);
    }
  });

  test('the sheet turned into the x-z plane has the normal along y, unit length', () => {
    const { position } = restState(p);
    for (let o = 0; o < position.length; o += 4) {
      position[o + 2] = position[o + 1]; // y -> z
      position[o + 1] = 0;
    }
    const out = normals(position);
    for (let o = 0; o < out.length; o += 4) {
      expect(Math.abs(out[o + 1])).toBeCloseTo(1, 6);
      expect(Math.hypot(out[o], out[o + 1], out[o + 2])).toBeCloseTo(1, 6);
    }
  });

  test('on a cylinder the normals are radial, from central differences inside and one-sided differences at the edges', () => {
    // Bend the fly around the y axis: particle i at angle i * a on a circle of radius R.
    const { position } = restState(p);
    const radius = 0.5;
    const step = 0.25;
    for (let j = 0; j < rows; j += 1) {
      for (let i = 0; i < cols; i += 1) {
        const o = 4 * (j * cols + i);
        position[o] = radius * Math.sin(i * step);
        position[o + 2] = radius * (1 - Math.cos(i * step));
      }
    }
    const out = normals(position);
    for (let i = 0; i < cols; i += 1) {
      const o = 4 * (2 * cols + i);
      // The true normal at angle t points to the axis: (-sin t, 0, cos t).
      // A central difference over [t - a, t + a] is exact on a circle; the one-sided
      // difference at an edge gives the normal of the chord's midpoint, at t -+ a/2.
      const t = i === 0 ? step / 2 : i === cols - 1 ? (cols - 1.5) * step : i * step;
      expect(out[o]).toBeCloseTo(-Math.sin(t), 6);
      expect(out[o + 1]).toBeCloseTo(0, 6);
      expect(out[o + 2]).toBeCloseTo(Math.cos(t), 6);
    }
  });

  test('a collapsed sheet (all particles in one point) gets +z, not NaN', () => {
    const out = normals(new Float32Array(cols * rows * 4));
    expect(out.every(Number.isFinite)).toBe(true);
    expect(out[2]).toBe(1);
  });
});
