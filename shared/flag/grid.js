/**
 * The cloth's topology: which particle is tied to which, rest lengths, pins, and the
 * rest state. Everything the shaders hard-code about the grid is defined here once.
 *
 * State layout (the RGBA float textures and the CPU arrays alike): particle (i, j) at
 * offset 4 * (j * cols + i);
 *   position: x, y, z [m], w = inverse mass [1/kg], 0 for a pinned particle
 *   velocity: x, y, z [m/s], w = 0
 * Face (i, j), between particles (i, j), (i+1, j), (i, j+1), (i+1, j+1), sits at
 * offset 4 * (j * (cols - 1) + i) of the (cols - 1) x (rows - 1) face texture.
 */

/**
 * The twelve neighbours of a particle, in the order cloth-accel.frag sums them (and so
 * the CPU reference too). `rest` names the component of the rest-length vector
 * (dx, dy, diagonal) and `restScale` multiplies it (bend springs span two cells).
 * @type {ReadonlyArray<{ group: 'structural' | 'shear' | 'bend', di: number, dj: number, rest: 0 | 1 | 2, restScale: number }>}
 */
export const NEIGHBOURS = Object.freeze([
  { group: 'structural', di: 1, dj: 0, rest: 0, restScale: 1 },
  { group: 'structural', di: -1, dj: 0, rest: 0, restScale: 1 },
  { group: 'structural', di: 0, dj: 1, rest: 1, restScale: 1 },
  { group: 'structural', di: 0, dj: -1, rest: 1, restScale: 1 },
  { group: 'shear', di: 1, dj: 1, rest: 2, restScale: 1 },
  { group: 'shear', di: -1, dj: -1, rest: 2, restScale: 1 },
  { group: 'shear', di: 1, dj: -1, rest: 2, restScale: 1 },
  { group: 'shear', di: -1, dj: 1, rest: 2, restScale: 1 },
  { group: 'bend', di: 2, dj: 0, rest: 0, restScale: 2 },
  { group: 'bend', di: -2, dj: 0, rest: 0, restScale: 2 },
  { group: 'bend', di: 0, dj: 2, rest: 1, restScale: 2 },
  { group: 'bend', di: 0, dj: -2, rest: 1, restScale: 2 },
]);

/** Each spring once (the neighbours with a positive orientation), for energy and strain. */
export const SPRING_OFFSETS = Object.freeze(
  NEIGHBOURS.filter(({ di, dj }) => di > 0 || (di === 0 && dj > 0)),
);

/**
 * Rest spacing along a row (dx) and a column (dy), and the shear diagonal, all in metres,
 * rounded to float32 as the shaders receive them so both sides use identical lengths.
 * @param {{ cols: number, rows: number, widthM: number, heightM: number }} params
 * @returns {[number, number, number]}
 */
export function restLengths({ cols, rows, widthM, heightM }) {
  const dx = widthM / (cols - 1);
  const dy = heightM / (rows - 1);
  return [Math.fround(dx), Math.fround(dy), Math.fround(Math.sqrt(dx * dx + dy * dy))];
}

/**
 * @param {'pole' | 'corners' | 'top'} pins
 * @param {number} i
 * @param {number} j
 * @param {number} rows
 */
export function isPinned(pins, i, j, rows) {
  if (i !== 0) return false;
  if (pins === 'pole') return true;
  if (pins === 'corners') return j === 0 || j === rows - 1;
  return j === 0;
}

/**
 * The rest state: flat in the x-y plane, top row at y = heightM, at rest.
 * @param {import('./params.js').FlagParams} params
 * @returns {{ position: Float32Array, velocity: Float32Array }}
 */
export function restState(params) {
  const { cols, rows, massKg, pins } = params;
  const [dx, dy] = restLengths(params);
  const inverseMassPerKg = (cols * rows) / massKg;
  const position = new Float32Array(cols * rows * 4);
  const velocity = new Float32Array(cols * rows * 4);
  for (let j = 0; j < rows; j += 1) {
    for (let i = 0; i < cols; i += 1) {
      const o = 4 * (j * cols + i);
      position[o] = i * dx;
      position[o + 1] = (rows - 1 - j) * dy;
      position[o + 2] = 0;
      position[o + 3] = isPinned(pins, i, j, rows) ? 0 : inverseMassPerKg;
    }
  }
  return { position, velocity };
}

/** Mass of one particle [kg]. @param {{ cols: number, rows: number, massKg: number }} params */
export function particleMassKg({ cols, rows, massKg }) {
  return massKg / (cols * rows);
}
