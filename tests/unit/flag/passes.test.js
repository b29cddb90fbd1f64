import { readFileSync } from 'node:fs';
import { CPU_KERNELS } from '../../../shared/flag/cpu.js';
import { createCpuBackend } from '../../../shared/flag/cpu-backend.js';
import { NEIGHBOURS, SPRING_OFFSETS } from '../../../shared/flag/grid.js';
import {
  EVALUATIONS_PER_STEP,
  INTEGRATORS,
  KERNEL_SHADERS,
  NORMALS_PASS,
  PASS_LISTS,
  STATE_SWAPS,
  textureLayout,
} from '../../../shared/flag/passes.js';
import { FLAG_SHADER_FILES, loadFlagShaders } from '../../../shared/flag/shaders.js';

/** @param {string} name */
const shader = (name) => readFileSync(new URL(`../../../shaders/${name}`, import.meta.url), 'utf8');

describe('the pass lists', () => {
  test.each(INTEGRATORS)('%s never samples the texture a pass writes (ping-pong)', (integrator) => {
    for (const pass of PASS_LISTS[integrator]) {
      expect(Object.values(pass.inputs)).not.toContain(pass.output);
    }
    expect(Object.values(NORMALS_PASS.inputs)).not.toContain(NORMALS_PASS.output);
  });

  test.each(INTEGRATORS)(
    '%s reads only the state or what an earlier pass of the step wrote',
    (integrator) => {
      const written = new Set(['pos', 'vel']);
      for (const pass of PASS_LISTS[integrator]) {
        for (const input of Object.values(pass.inputs)) expect(written).toContain(input);
        written.add(pass.output);
      }
      for (const [, next] of STATE_SWAPS) expect(written).toContain(next);
    },
  );

  test.each(INTEGRATORS)('%s never overwrites the state it steps from', (integrator) => {
    const outputs = PASS_LISTS[integrator].map((pass) => pass.output);
    expect(outputs).not.toContain('pos');
    expect(outputs).not.toContain('vel');
  });

  test('each integrator evaluates the model as often as its cost says: Euler and NSV once, RK4 four times', () => {
    for (const integrator of INTEGRATORS) {
      const evaluations = PASS_LISTS[integrator].filter((pass) => pass.kernel === 'accel').length;
      expect(evaluations).toBe(EVALUATIONS_PER_STEP[integrator]);
    }
    expect(PASS_LISTS.rk4.filter((p) => p.kernel === 'faces').map((p) => p.timeOffset)).toEqual([
      0, 0.5, 0.5, 1,
    ]);
  });

  test('NSV updates the velocity first and moves with the new one; Euler moves with the old one', () => {
    const order = (list) =>
      list.filter((p) => p.kernel === 'axpy').map((p) => `${p.output}<-${p.inputs.uB}`);
    expect(order(PASS_LISTS.nsv)).toEqual(['velNext<-acc', 'posNext<-velNext']);
    expect(order(PASS_LISTS.euler)).toEqual(['posNext<-vel', 'velNext<-acc']);
  });

  test('the face texture is the only one of face size', () => {
    expect(
      textureLayout('rk4')
        .filter((t) => t.faces)
        .map((t) => t.name),
    ).toEqual(['face']);
  });

  test('the CPU backend refuses a pass that samples its own output', () => {
    const backend = createCpuBackend();
    backend.allocate([{ name: 'a', faces: false }], { cols: 2, rows: 2 });
    expect(() =>
      backend.run({ kernel: 'axpy', output: 'a', inputs: { uA: 'a', uB: 'a' } }, { uScale: 1 }),
    ).toThrow(/samples the texture it writes/);
  });
});

describe('the shaders and their CPU twins', () => {
  test('every kernel has a shader in shaders/ and a CPU twin', () => {
    for (const [kernel, file] of Object.entries(KERNEL_SHADERS)) {
      expect(shader(file)).toMatch(/void main\(\)/);
      expect(typeof CPU_KERNELS[kernel]).toBe('function');
    }
  });

  test("each shader's samplers are exactly the inputs its passes bind", () => {
    const passes = [...Object.values(PASS_LISTS).flat(), NORMALS_PASS];
    for (const [kernel, file] of Object.entries(KERNEL_SHADERS)) {
      const samplers = [...shader(file).matchAll(/uniform\s+sampler2D\s+(\w+)/g)]
        .map((m) => m[1])
        .sort();
      for (const pass of passes.filter((p) => p.kernel === kernel)) {
        expect(Object.keys(pass.inputs).sort()).toEqual(samplers);
      }
    }
  });

  test('the accel shader sums the twelve neighbours in the order of NEIGHBOURS, as the CPU does', () => {
    const calls = [
      ...shader('cloth-accel.frag').matchAll(/spring\(x1, v1, cell, vec2\((-?\d)\.0, (-?\d)\.0\)/g),
    ];
    expect(calls.map(([, di, dj]) => [Number(di), Number(dj)])).toEqual(
      NEIGHBOURS.map((n) => [n.di, n.dj]),
    );
    expect(SPRING_OFFSETS).toHaveLength(6);
  });

  test('every shader is GLSL ES 1.00 source as WebGL 1 and three.js RawShaderMaterial take it', () => {
    for (const file of FLAG_SHADER_FILES) {
      const text = shader(file);
      // Printable ASCII only: some WebGL compilers reject an apostrophe even in a comment.
      expect([...text].filter((ch) => !/^[\x20-\x26\x28-\x7e\n]$/.test(ch))).toEqual([]);
      // No #version: three.js puts its #defines first, and ES 1.00 is the default.
      expect(text).not.toMatch(/#version/);
      expect(text).toMatch(/precision highp float;/);
    }
  });

  test('loadFlagShaders reads every file through the reader it is given', async () => {
    const asked = [];
    const sources = await loadFlagShaders(async (name) => {
      asked.push(name);
      return shader(name);
    });
    expect(asked.sort()).toEqual([...FLAG_SHADER_FILES].sort());
    expect(sources['cloth-accel.frag']).toBe(shader('cloth-accel.frag'));
  });
});
