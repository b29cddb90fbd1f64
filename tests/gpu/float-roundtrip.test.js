import { GlCompute } from '../../shared/gpu/gl-compute.js';
import { createHeadlessGl, shaderSource } from '../helpers/headless-gl.js';

describe('a full-screen pass on headless-gl', () => {
  let gl;
  let compute;

  beforeAll(async () => {
    gl = await createHeadlessGl();
    compute = new GlCompute(gl, { vertexSource: shaderSource('quad.vert') }).init();
  });

  afterAll(() => {
    compute?.dispose();
    gl?.getExtension('STACKGL_destroy_context')?.destroy();
  });

  test('copies RGBA float texels exactly, including negative values and values above 1', () => {
    const width = 7;
    const height = 5;
    const input = new Float32Array(width * height * 4);
    // Deterministic values spanning signs and magnitudes, rounded to float32.
    let seed = 12345;
    for (let i = 0; i < input.length; i += 1) {
      seed = (seed * 1103515245 + 12345) % 2147483648;
      input[i] = (seed / 2147483648 - 0.5) * 2 ** ((i % 40) - 20);
    }
    input.set([-1.5, 1e6, 3.0000002, -12345.678], 0);

    const source = compute.createTarget(width, height, input);
    const target = compute.createTarget(width, height);
    compute.run(compute.createProgram('copy.frag', shaderSource('copy.frag')), target, {
      uSource: source,
    });
    const output = compute.read(target);

    expect(output.some((v) => v < 0)).toBe(true);
    expect(output.some((v) => v > 1)).toBe(true);
    expect(Array.from(output)).toEqual(Array.from(input));
  });

  test('reports a shader compile error with the file name and the log', () => {
    expect(() => compute.createProgram('broken.frag', 'void main() { gl_FragColor = 1; }')).toThrow(
      /broken\.frag: compile failed/,
    );
  });

  test('refuses a pass that samples its own target', () => {
    const target = compute.createTarget(1, 1);
    const copy = compute.createProgram('copy.frag', shaderSource('copy.frag'));
    expect(() => compute.run(copy, target, { uSource: target })).toThrow(/samples the target/);
  });
});
