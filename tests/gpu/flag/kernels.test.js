import { createCpuBackend } from '../../../shared/flag/cpu-backend.js';
import { restLengths } from '../../../shared/flag/grid.js';
import { sceneUniforms } from '../../../shared/flag/passes.js';
import { windAt } from '../../../shared/flag/wind.js';
import { crumpled, headlessFlag, params, random, relativeError, wOf } from './helpers.js';

// Each kernel on headless-gl against its CPU twin on the same inputs: a crumpled,
// moving 13 x 9 flag (odd sizes catch an off-by-one in the texel addressing) in a
// gusty wind. Error: elementwise, per texel, |gpu - cpu| over |cpu| (the length of the
// xyz vector, helpers.js relativeError), at most 1e-5; w exactly equal.
const p = params({ cols: 13, rows: 9, gust: 0.8, windMPerS: [5, 1, 4] });
const state = crumpled(p);
const uniforms = {
  ...sceneUniforms(p, restLengths(p)),
  uWind: windAt(p, 0.37),
  uScale: 7.5e-4,
  uH6: 1.5e-3 / 6,
};
const faceCount = (p.cols - 1) * (p.rows - 1) * 4;
const next = random(11);
const arbitrary = (n) => Float32Array.from({ length: n }, () => next());
const inputs = {
  pos: state.position,
  vel: state.velocity,
  face: arbitrary(faceCount).map((x) => 0.01 * x),
  acc1: arbitrary(state.position.length).map((x) => 30 * x),
  vel2: arbitrary(state.position.length),
  vel3: arbitrary(state.position.length),
  vel4: arbitrary(state.position.length),
};

let flag;
beforeAll(async () => {
  flag = await headlessFlag();
});
afterAll(() => flag?.destroy());

/** Runs one pass on a backend and reads its output. */
function runPass(backend, pass) {
  const names = new Set([pass.output, ...Object.values(pass.inputs)]);
  backend.allocate(
    [...names].map((name) => ({ name, faces: name === 'face' })),
    p,
  );
  for (const name of Object.values(pass.inputs)) backend.write(name, inputs[name]);
  backend.run(pass, uniforms);
  const out = backend.read(pass.output);
  backend.dispose();
  return out;
}

describe.each([
  ['faces', { kernel: 'faces', output: 'face', inputs: { uPosition: 'pos', uVelocity: 'vel' } }],
  [
    'accel',
    {
      kernel: 'accel',
      output: 'acc',
      inputs: { uPosition: 'pos', uVelocity: 'vel', uFaceForce: 'face' },
    },
  ],
  ['axpy', { kernel: 'axpy', output: 'out', inputs: { uA: 'pos', uB: 'vel' } }],
  [
    'rk4',
    {
      kernel: 'rk4',
      output: 'out',
      inputs: { uY: 'vel', uK1: 'acc1', uK2: 'vel2', uK3: 'vel3', uK4: 'vel4' },
    },
  ],
  ['normals', { kernel: 'normals', output: 'normal', inputs: { uPosition: 'pos' } }],
])('the %s kernel on the GPU', (name, pass) => {
  test('matches the CPU reference to a relative error of 1e-5', () => {
    const gpu = runPass(flag.backend(), pass);
    const cpu = runPass(createCpuBackend(), pass);
    expect(cpu.some((v) => v !== 0)).toBe(true);
    expect(gpu.every(Number.isFinite)).toBe(true);
    expect(relativeError(gpu, cpu)).toBeLessThanOrEqual(1e-5);
    expect(wOf(gpu)).toEqual(wOf(cpu));
  });
});

test('the kernel error is elementwise: one texel off by 9e-5 of itself fails it, however large the others', () => {
  const expected = Float32Array.from({ length: 16 }, (_, k) => (k < 4 ? 1e4 : 1e-3 * (k % 4)));
  const actual = Float32Array.from(expected);
  actual[9] *= 1 + 2e-4; // 9e-5 of its texel (1, 2, 3) x 1e-3
  expect(relativeError(actual, expected)).toBeGreaterThan(5e-5);
  // The normwise error would have hidden it.
  expect(Math.abs(actual[9] - expected[9]) / 1e4).toBeLessThan(1e-9);
});

test('the accel kernel gives pinned particles exactly zero and keeps w = 0 in its output', () => {
  const pass = {
    kernel: 'accel',
    output: 'acc',
    inputs: { uPosition: 'pos', uVelocity: 'vel', uFaceForce: 'face' },
  };
  const gpu = runPass(flag.backend(), pass);
  for (let j = 0; j < p.rows; j += 1) {
    const o = 4 * j * p.cols; // column 0: the pole
    expect(Array.from(gpu.subarray(o, o + 4))).toEqual([0, 0, 0, 0]);
  }
});
