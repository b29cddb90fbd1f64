import { GlCompute } from '../../../shared/gpu/gl-compute.js';
import { createHeadlessGl, shaderSource } from '../../helpers/headless-gl.js';

// The drawing shaders (flag.vert, flag.frag) on headless-gl: a flat 4 x 3 flag whose
// positions and normals come from float textures, drawn with an orthographic camera into
// a 40 x 30 float target that the flag fills. Lighting is two-sided diffuse:
// base * (ambient + (1 - ambient) |n . l|).
const cols = 4;
const rows = 3;
const size = [40, 30];

let gl;
let compute;
let program;
beforeAll(async () => {
  gl = await createHeadlessGl();
  compute = new GlCompute(gl, { vertexSource: shaderSource('quad.vert') }).init();
  const compile = (type, name) => {
    const shader = gl.createShader(type);
    gl.shaderSource(shader, shaderSource(name));
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS))
      throw new Error(`${name}: ${gl.getShaderInfoLog(shader)}`);
    return shader;
  };
  program = gl.createProgram();
  gl.attachShader(program, compile(gl.VERTEX_SHADER, 'flag.vert'));
  gl.attachShader(program, compile(gl.FRAGMENT_SHADER, 'flag.frag'));
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS))
    throw new Error(gl.getProgramInfoLog(program));
});
afterAll(() => {
  compute?.dispose();
  gl?.getExtension('STACKGL_destroy_context')?.destroy();
});

/** Positions of a flat 1.5 m x 1 m flag, shifted by `dx`; normals all `normal`. */
function state(dx, normal) {
  const position = new Float32Array(cols * rows * 4);
  const normals = new Float32Array(cols * rows * 4);
  for (let j = 0; j < rows; j += 1) {
    for (let i = 0; i < cols; i += 1) {
      const o = 4 * (j * cols + i);
      position.set([(1.5 * i) / (cols - 1) + dx, 1 - j / (rows - 1), 0, 1], o);
      normals.set([...normal, 0], o);
    }
  }
  return { position, normals };
}

/** Draws the flag and returns the target's RGBA floats. */
function draw({
  dx = 0,
  normal = [0, 0, 1],
  light = [0, 0, 1],
  ambient = 0.25,
  colour = [0.8, 0.4, 0.2, 1],
}) {
  const { position, normals } = state(dx, normal);
  const positionTexture = compute.createTarget(cols, rows, position);
  const normalTexture = compute.createTarget(cols, rows, normals);
  const banner = compute.createTarget(1, 1, new Float32Array(colour));
  const target = compute.createTarget(...size);

  const cells = [];
  const uvs = [];
  for (let j = 0; j < rows; j += 1) {
    for (let i = 0; i < cols; i += 1) {
      cells.push((i + 0.5) / cols, (j + 0.5) / rows);
      uvs.push(i / (cols - 1), 1 - j / (rows - 1));
    }
  }
  const index = [];
  for (let j = 0; j < rows - 1; j += 1) {
    for (let i = 0; i < cols - 1; i += 1) {
      const p = j * cols + i;
      index.push(p, p + 1, p + cols + 1, p, p + cols + 1, p + cols);
    }
  }
  const buffer = (data, kind = gl.ARRAY_BUFFER) => {
    const b = gl.createBuffer();
    gl.bindBuffer(kind, b);
    gl.bufferData(kind, data, gl.STATIC_DRAW);
    return b;
  };
  const cellBuffer = buffer(new Float32Array(cells));
  const uvBuffer = buffer(new Float32Array(uvs));
  const indexBuffer = buffer(new Uint16Array(index), gl.ELEMENT_ARRAY_BUFFER);

  gl.useProgram(program);
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  gl.viewport(0, 0, ...size);
  gl.clearColor(0, 0, 0, 0);
  gl.clear(gl.COLOR_BUFFER_BIT);
  for (const [name, b] of [
    ['aCell', cellBuffer],
    ['aUv', uvBuffer],
  ]) {
    const location = gl.getAttribLocation(program, name);
    gl.bindBuffer(gl.ARRAY_BUFFER, b);
    gl.enableVertexAttribArray(location);
    gl.vertexAttribPointer(location, 2, gl.FLOAT, false, 0, 0);
  }
  [positionTexture, normalTexture, banner].forEach((t, unit) => {
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, t.texture);
  });
  const u = (name) => gl.getUniformLocation(program, name);
  gl.uniform1i(u('uPosition'), 0);
  gl.uniform1i(u('uNormal'), 1);
  gl.uniform1i(u('uBanner'), 2);
  gl.uniform3fv(u('uLightDirection'), light);
  gl.uniform1f(u('uAmbient'), ambient);
  // Orthographic: x in [0, 1.5] and y in [0, 1] fill clip space.
  gl.uniformMatrix4fv(u('projectionMatrix'), false, [
    2 / 1.5,
    0,
    0,
    0,
    0,
    2,
    0,
    0,
    0,
    0,
    1,
    0,
    -1,
    -1,
    0,
    1,
  ]);
  gl.uniformMatrix4fv(
    u('modelViewMatrix'),
    false,
    [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
  );
  gl.uniformMatrix3fv(u('normalMatrix'), false, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indexBuffer);
  gl.drawElements(gl.TRIANGLES, index.length, gl.UNSIGNED_SHORT, 0);
  const pixels = compute.read(target);
  for (const t of [positionTexture, normalTexture, banner, target]) compute.disposeTarget(t);
  for (const b of [cellBuffer, uvBuffer, indexBuffer]) gl.deleteBuffer(b);
  return pixels;
}

const pixel = (pixels, x, y) =>
  Array.from(pixels.subarray(4 * (y * size[0] + x), 4 * (y * size[0] + x) + 4));

describe('flag.vert and flag.frag', () => {
  test('facing the light, the cloth shows its banner colour at full brightness', () => {
    const out = pixel(draw({}), 20, 15);
    expect(out[0]).toBeCloseTo(0.8, 5);
    expect(out[1]).toBeCloseTo(0.4, 5);
    expect(out[2]).toBeCloseTo(0.2, 5);
    expect(out[3]).toBe(1);
  });

  test('lit at an angle: ambient + (1 - ambient) |n . l|, the same from the back (two-sided)', () => {
    const light = [0.6, 0, 0.8];
    const front = pixel(draw({ light }), 20, 15);
    const back = pixel(draw({ light, normal: [0, 0, -1] }), 20, 15);
    const expected = 0.8 * (0.25 + 0.75 * 0.8);
    expect(front[0]).toBeCloseTo(expected, 5);
    expect(back[0]).toBeCloseTo(expected, 5);
  });

  test('edge on to the light, only the ambient share remains', () => {
    expect(pixel(draw({ light: [1, 0, 0] }), 20, 15)[0]).toBeCloseTo(0.8 * 0.25, 5);
  });

  test('vertices come from the position texture: moving it moves the drawn cloth', () => {
    const still = draw({});
    const moved = draw({ dx: 0.75 }); // half the width to the right
    expect(pixel(still, 5, 15)[3]).toBe(1);
    expect(pixel(moved, 5, 15)[3]).toBe(0); // uncovered
    expect(pixel(moved, 30, 15)[3]).toBe(1);
  });
});
