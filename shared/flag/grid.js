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
 *
 * The cloth is a sheet discretised by area, so that its behaviour does not depend on the
 * grid's size or the shape of its cells (docs/flag.md, "Springs and dampers"):
 *   - a particle carries a quarter of the mass of each face around it (an interior one
 *     four quarters, an edge one two, a corner one);
 *   - a spring of offset (di, dj) stands for the strip of sheet it crosses: its constant
 *     is the group's sheet constant times springWeights (the cell geometry) times
 *     boundaryFactor (a half for a spring along the border, which has sheet on one side).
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
 * How a spring's constants follow from its group's sheet constants, per direction (the
 * `rest` index of NEIGHBOURS: along a row, along a column, diagonal).
 *
 * A family of springs of rest direction n and length l, one per cell of area A = dx dy,
 * under a uniform strain e stores (k / 2) l^2 (n . e n)^2 per cell: an energy density
 * (k l^2 / A) (n . e n)^2 / 2.
 *   - Row and column springs: n . e n is e_xx or e_yy, whatever the cell. Holding
 *     k l^2 / A at kappa (a square cell's) gives k = kappa dy / dx along a row (l = dx;
 *     a bend spring, l = 2 dx, over two cells, alike) and kappa dx / dy along a column.
 *     kappa is then the sheet's membrane stiffness: a strain e along a row pulls with
 *     kappa e per metre of the hoist.
 *   - Diagonals at angle t (cos t = dx / l, sin t = dy / l), the pair of one cell:
 *     2 (k l^2 / A) [(cos^2 t e_xx + sin^2 t e_yy)^2 + 4 cos^2 t sin^2 t e_xy^2]. They
 *     alone resist shear (e_xy), and a flag hung from its pole sags by shear, so their
 *     constant keeps the square cell's shear term 2 kappa e_xy^2 on every cell:
 *     k = kappa l^2 / (2 dx dy), which is kappa on a square cell. On an elongated cell
 *     the same diagonals, nearly along its long side, also add kappa (a^2 - 1) to the
 *     stretch stiffness along it (a: the aspect ratio); no choice of positive constants
 *     keeps both exact, and the shear is what shapes the flag (stability.test.js, "the
 *     physics does not change with the grid").
 * On a square grid every spring has kappa, the seed's per-spring constant. Dampers scale
 * alike, so every spring keeps its group's damping ratio c/k.
 * @param {{ cols: number, rows: number, widthM: number, heightM: number }} params
 * @returns {[number, number, number]}  weights along a row, along a column, diagonal
 */
export function springWeights({ cols, rows, widthM, heightM }) {
  const dx = widthM / (cols - 1);
  const dy = heightM / (rows - 1);
  return [dy / dx, dx / dy, (dx * dx + dy * dy) / (2 * dx * dy)];
}

/**
 * A half for a spring that runs along the border of the sheet (a row spring in the top
 * or bottom row, a column spring in the first or last column), which has sheet on one
 * side only; 1 for every other spring. Together with the edge particles' half mass this
 * keeps the border as stiff per kilogram as the inside (and the lattice bound of
 * stability.js an upper bound: the finite grid is the mirror-symmetric part of the
 * infinite one).
 * @param {0 | 1 | 2} axis  the `rest` index of the spring (NEIGHBOURS)
 * @param {number} i @param {number} j  either end of the spring
 * @param {number} cols @param {number} rows
 */
export function boundaryFactor(axis, i, j, cols, rows) {
  if (axis === 0) return j === 0 || j === rows - 1 ? 0.5 : 1;
  if (axis === 1) return i === 0 || i === cols - 1 ? 0.5 : 1;
  return 1;
}

/**
 * The stiffness [N/m] and damping [N s/m] of one inside spring of each kind, in the
 * order the accel kernel takes them (uStructuralX, uStructuralY, uShear, uBendX, uBendY).
 * @param {import('./params.js').FlagParams} params
 * @returns {{ structuralX: [number, number], structuralY: [number, number], shear: [number, number], bendX: [number, number], bendY: [number, number] }}
 */
export function springConstants(params) {
  const [wx, wy, wd] = springWeights(params);
  const { structural, shear, bend } = params.springs;
  /** @param {{ stiffnessNPerM: number, dampingNsPerM: number }} g @param {number} w */
  const scaled = (g, w) =>
    /** @type {[number, number]} */ ([g.stiffnessNPerM * w, g.dampingNsPerM * w]);
  return {
    structuralX: scaled(structural, wx),
    structuralY: scaled(structural, wy),
    shear: scaled(shear, wd),
    bendX: scaled(bend, wx),
    bendY: scaled(bend, wy),
  };
}

/**
 * The stiffness [N/m] of every spring of one offset (SPRING_OFFSETS entry) as a function
 * of its first end, for the energy and the tests.
 * @param {import('./params.js').FlagParams} params
 * @param {{ group: 'structural' | 'shear' | 'bend', rest: 0 | 1 | 2 }} offset
 */
export function springStiffness(params, { group, rest }) {
  const k = params.springs[group].stiffnessNPerM * springWeights(params)[rest];
  const { cols, rows } = params;
  return (/** @type {number} */ i, /** @type {number} */ j) =>
    k * boundaryFactor(rest, i, j, cols, rows);
}

/**
 * Radius of a corner pin [m]: a reinforced corner with its grommet, not a point. A point
 * (or the end of a pinned line) concentrates the pull of the flag in a few springs, so
 * their strain would grow as the grid is refined (without bounds for a point: the two
 * springs of one particle carry everything); a quarter disc of fixed radius has a smooth
 * rim, so the cloth around it strains the same on every grid.
 */
export const PIN_RADIUS_M = 0.1;

/**
 * Whether particle (i, j) is held: the whole pole edge (`pole`), the quarter discs of
 * radius PIN_RADIUS_M at the two ends of the hoist (`corners`) or at its top (`top`),
 * always including the corner particle itself (the whole disc on a coarse grid).
 * @param {'pole' | 'corners' | 'top'} pins
 * @param {number} i @param {number} j
 * @param {{ cols: number, rows: number, widthM: number, heightM: number }} params
 */
export function isPinned(pins, i, j, { cols, rows, widthM, heightM }) {
  if (pins === 'pole') return i === 0;
  const x = (i * widthM) / (cols - 1);
  const fromTop = (j * heightM) / (rows - 1);
  // A little slack, so that a particle on the rim is in on every platform.
  const r2 = PIN_RADIUS_M * PIN_RADIUS_M * (1 + 1e-9);
  if (x * x + fromTop * fromTop <= r2) return true;
  const fromBottom = heightM - fromTop;
  return pins === 'corners' && x * x + fromBottom * fromBottom <= r2;
}

/**
 * The rest state: flat in the x-y plane, top row at y = heightM, at rest.
 * @param {import('./params.js').FlagParams} params
 * @returns {{ position: Float32Array, velocity: Float32Array }}
 */
export function restState(params) {
  const { cols, rows, pins } = params;
  const [dx, dy] = restLengths(params);
  const position = new Float32Array(cols * rows * 4);
  const velocity = new Float32Array(cols * rows * 4);
  for (let j = 0; j < rows; j += 1) {
    for (let i = 0; i < cols; i += 1) {
      const o = 4 * (j * cols + i);
      position[o] = i * dx;
      position[o + 1] = (rows - 1 - j) * dy;
      position[o + 2] = 0;
      position[o + 3] = isPinned(pins, i, j, params) ? 0 : 1 / particleMassKg(params, i, j);
    }
  }
  return { position, velocity };
}

/**
 * Mass of one face [kg]: the cloth's mass over its (cols - 1) (rows - 1) faces. It is
 * also the mass of an inside particle (a quarter of each of its four faces).
 * @param {{ cols: number, rows: number, massKg: number }} params
 */
export function faceMassKg({ cols, rows, massKg }) {
  return massKg / ((cols - 1) * (rows - 1));
}

/**
 * Mass of particle (i, j) [kg]: a quarter of each face around it, so an inside particle
 * weighs one face's mass, an edge particle half of it and a corner a quarter, and the
 * particles sum to massKg. Every particle then feels the same acceleration from a
 * uniform pressure, which gets the same quarter shares of the faces (cpu.js accel).
 * @param {{ cols: number, rows: number, massKg: number }} params
 * @param {number} i @param {number} j
 */
export function particleMassKg(params, i, j) {
  const { cols, rows } = params;
  const across = i === 0 || i === cols - 1 ? 1 : 2;
  const down = j === 0 || j === rows - 1 ? 1 : 2;
  return (faceMassKg(params) * across * down) / 4;
}
