import {
  BLOW_UP_STRAIN,
  checkState,
  firstNonFinite,
  maxStrain,
} from '../../../shared/flag/detectors.js';
import { restLengths, restState } from '../../../shared/flag/grid.js';
import { params } from './helpers.js';

const p = params({ cols: 6, rows: 4 });

describe('the NaN detector', () => {
  test('finds the first NaN or infinity, and -1 when all is finite', () => {
    expect(firstNonFinite(new Float32Array([1, 2, 3]))).toBe(-1);
    expect(firstNonFinite(new Float32Array([1, NaN, Infinity]))).toBe(1);
    expect(firstNonFinite([0, 0, -Infinity])).toBe(2);
  });

  test('checkState names the array and the particle', () => {
    const state = restState(p);
    state.velocity[4 * (2 * p.cols + 3) + 1] = NaN;
    expect(checkState(state, p)).toMatchObject({
      ok: false,
      reason: 'non-finite',
      detail: 'velocity of particle (3, 2) is NaN',
    });
  });
});

describe('the strain detector', () => {
  test('is zero at rest', () => {
    expect(maxStrain(restState(p).position, p).strain).toBeLessThan(1e-6);
    expect(checkState(restState(p), p)).toMatchObject({ ok: true });
  });

  test('measures |l / l0 - 1| and names the worst spring', () => {
    const { position } = restState(p);
    const [dx] = restLengths(p);
    // Pull the last column 10 % of a cell further out: its structural springs
    // stretch by 10 %, its bend springs by 5 %.
    for (let j = 0; j < p.rows; j += 1) position[4 * (j * p.cols + p.cols - 1)] += 0.1 * dx;
    const worst = maxStrain(position, p);
    expect(worst.strain).toBeCloseTo(0.1, 5);
    expect(worst).toMatchObject({ group: 'structural', i: p.cols - 2 });
  });

  test('counts compression too: a spring folded to half its length is strained 50 %', () => {
    const { position } = restState(p);
    const [, dy] = restLengths(p);
    position[4 * (1 * p.cols + 2) + 1] += 0.5 * dy; // (2, 1) halfway up to (2, 0)
    expect(maxStrain(position, p).strain).toBeCloseTo(0.5, 4);
  });

  test('checkState reports a blow-up beyond BLOW_UP_STRAIN, not below', () => {
    const state = restState(p);
    const [dx] = restLengths(p);
    state.position[4 * (p.cols - 1)] += 0.9 * BLOW_UP_STRAIN * dx;
    expect(checkState(state, p)).toMatchObject({ ok: true });
    state.position[4 * (p.cols - 1)] += 0.2 * BLOW_UP_STRAIN * dx;
    const verdict = checkState(state, p);
    expect(verdict).toMatchObject({ ok: false, reason: 'strain' });
    expect(verdict.detail).toMatch(/structural spring at \(4, 0\)/);
  });

  test('NaN positions read as NaN strain, which checkState never passes', () => {
    const state = restState(p);
    state.position[0] = NaN;
    expect(maxStrain(state.position, p).strain).toBeNaN();
    expect(checkState(state, p).ok).toBe(false);
  });
});
