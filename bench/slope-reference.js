/**
 * An independent numerical reference for the ball physics on slopes, written from the model
 * text of docs/physics.md alone ("The model (both solvers)" with "Slopes", the cone impact of
 * "Impact with everything touching", "Tolerances"), without reading shared/physics. It is
 * meant to check the production solver, which uses a closed-form curve and another event
 * method, to within 1e-8 of the course size. bench/physics-reference.js is the same for flat
 * courses, event to event along straight lines.
 *
 * Method: numerical ODE integration, one mode at a time,
 *   free    (x, y, vx, vy)  dv/dt = g - a_eff v / |v|
 *   line    (s, V)          the same where v is parallel to g (a start from rest, flat ground):
 *                           the straight line, one coordinate along it
 *   face    (lambda, V)     a slide along a wall face, the centre on the line r from it:
 *                           dV/dt = g . t - a_eff sign(V)
 *   circle  (phi, omega)    a slide round a wall end, the centre on the circle of radius r
 *                           about the vertex: r domega/dt = g . t - a_eff sign(omega)
 * with the Dormand-Prince 8(5,3) Runge-Kutta pair (Hairer's DOP853; its coefficients as in
 * SciPy, rounded to doubles), adaptive, the local error of a step held to 1e-15 S in position
 * and 1e-15 S per second in velocity (plus 1e-15 relative). A step never reaches a stop: it
 * is at most half the time the current deceleration would take to stop the ball (a lower
 * bound of the true time), so a stop is approached geometrically and only its last 1e-15 S
 * (and about 1e-12 s) is taken at the current deceleration.
 * Events are located by root finding on the integrated solution: the state at any time inside
 * a step is the same Runge-Kutta step taken again from the step's start with the shorter
 * length, and the step is bisected until the first moment an event condition holds is
 * bracketed to 1e-15 S of path and 1e-14 s. A part of a step is passed over only where a
 * rigorous bound shows nothing can happen in it: the path lies in a box around its chord
 * whose size follows from the largest acceleration across and along the chord (the turning of
 * the velocity bounded by a Gronwall estimate). Every wall, zone edge, the cup and the bounds
 * are tested by brute force; no grid.
 *
 * Events: a wall contact (the centre reaching a capsule, a face or a wall end where it is part
 * of the outline, moving into it faster than 2^-40 |v|), a change of surface (a zone edge), the
 * cup, the bounds, a slide reaching its face's end, a slide round an end leaving the circle
 * (N = -g . n - V^2 / r < 0) or reaching a neighbouring face, a stop, the time limit. After
 * each event the state is resolved afresh from position and velocity alone: the cup, water,
 * the bounds; the cone impact with every feature touching (repeated while one is still moved
 * into; after 64 at one instant, inelastic and without kicks); which pressed features hold the
 * ball (SLIDE_HOP_S); then the mode: a slide, free flight, or at rest (rest if the force felt,
 * g projected onto the cone of the touching normals, is at most a_eff, else a start along it).
 *
 * Tolerances (S = the largest absolute coordinate of the walls, zones, cup, shot, or r):
 * touching 2^-40 S, tangent motion 2^-40 (a cosine), a wall end's outline arc 2^-40 S / r;
 * events 1e-15 S and 1e-14 s; integration 1e-15 S per step. Measured: the closed forms of
 * tests/unit/physics/slope-reference.test.js to about 1e-14 S; a run at 10 times tighter
 * tolerances to about 1e-13 S (growing only where convex corners amplify differences).
 *
 * Not handled: one-way walls and teleporters (refused); the production solver's per-step
 * budgets (MAX_ELASTIC_CONTACTS, MAX_PIECES: here 64 elastic impacts at one instant); events
 * that accumulate (1000 pieces in a row each moving the centre less than 1e-9 S, e.g. a crease:
 * a zone edge between two slopes that both pull towards it) are refused with an Error whose
 * code is SLOPE_REFERENCE_ZENO, a ball that starts overlapping a wall with one whose code is
 * SLOPE_REFERENCE_OVERLAP. Slow next to the solver (milliseconds a shot); plain code, meant
 * to be read.
 */

// Bound once: a global lookup per call is slow in VM contexts such as the test runner's.
const { abs, atan2, cos, expm1, max, min, sin, sqrt, PI } = Math;

/** docs/physics.md, "Slopes": a pressed ball that would land again within this is held. */
const SLIDE_HOP_S = 2 ** -10;
/** The model's relative tolerance (touching, tangent directions), docs/physics.md. */
const REL_TOL = 2 ** -40;
const DIR_TOL = REL_TOL;
/** Event location: the first moment an event holds is bracketed to this (times S). */
const EVENT_REL = 1e-15;
/** ... and to this many seconds. */
const EVENT_TIME_S = 1e-14;
/** The last stretch before a stop, taken at the current deceleration: shorter than the event
 * tolerance in length, and its duration known to this (seconds). */
const STOP_TIME_S = 1e-12;
/** Integration: local error per step, times S (positions) and S per second (velocities). */
const ATOL_REL = 1e-15;
const RTOL = 1e-15;
const H_MAX_S = 0.5;
const H_START_S = 1e-3;
/** Impacts at one instant before the rest are inelastic (the solver's budget is per step). */
const ELASTIC_IMPACTS = 64;
/** More than this many pieces in a row, each moving less than ZENO_REL S: refused. */
const ZENO_PIECES = 1000;
const ZENO_REL = 1e-9;
/** Normals closer than this are one feature (a face and the end circle it joins). */
const SAME_NORMAL = 1e-9;

// Dormand-Prince 8(5,3) (DOP853, Hairer, Norsett & Wanner), 12 stages; the coefficients as in
// SciPy's dop853_coefficients.py, rounded to doubles.
const DP_A = [
  [],
  [0.05260015195876773],
  [0.0197250569845379, 0.0591751709536137],
  [0.02958758547680685, 0, 0.08876275643042054],
  [0.2413651341592667, 0, -0.8845494793282861, 0.924834003261792],
  [0.037037037037037035, 0, 0, 0.17082860872947386, 0.12546768756682242],
  [0.037109375, 0, 0, 0.17025221101954405, 0.06021653898045596, -0.017578125],
  [
    0.03709200011850479, 0, 0, 0.17038392571223998, 0.10726203044637328, -0.015319437748624402,
    0.008273789163814023,
  ],
  [
    0.6241109587160757, 0, 0, -3.3608926294469414, -0.868219346841726, 27.59209969944671,
    20.154067550477894, -43.48988418106996,
  ],
  [
    0.47766253643826434, 0, 0, -2.4881146199716677, -0.590290826836843, 21.230051448181193,
    15.279233632882423, -33.28821096898486, -0.020331201708508627,
  ],
  [
    -0.9371424300859873, 0, 0, 5.186372428844064, 1.0914373489967295, -8.149787010746927,
    -18.52006565999696, 22.739487099350505, 2.4936055526796523, -3.0467644718982196,
  ],
  [
    2.273310147516538, 0, 0, -10.53449546673725, -2.0008720582248625, -17.9589318631188,
    27.94888452941996, -2.8589982771350235, -8.87285693353063, 12.360567175794303,
    0.6433927460157636,
  ],
];
const DP_B = [
  0.054293734116568765, 0, 0, 0, 0, 4.450312892752409, 1.8915178993145003, -5.801203960010585,
  0.3111643669578199, -0.1521609496625161, 0.20136540080403034, 0.04471061572777259,
];
/** The 3rd-order error weights: B less the embedded 3rd-order weights. */
const DP_E3 = DP_B.slice();
DP_E3[0] -= 0.2440944881889764;
DP_E3[8] -= 0.7338466882816118;
DP_E3[11] -= 0.022058823529411766;
const DP_E5 = [
  0.01312004499419488, 0, 0, 0, 0, -1.2251564463762044, -0.4957589496572502, 1.6643771824549864,
  -0.35032884874997366, 0.3341791187130175, 0.08192320648511571, -0.022355307863886294,
];

/**
 * @typedef {{ x: number, y: number, k: number, u: number,
 *   dirs: { w: Wall, tx: number, ty: number }[] }} Vertex  a wall end shared by identical
 *   coordinates; dirs are the unit directions from it into each segment that ends there
 * @typedef {{ x1: number, y1: number, x2: number, y2: number, len: number, tx: number,
 *   ty: number, nx: number, ny: number, k: number, u: number, v1: Vertex, v2: Vertex }} Wall
 * @typedef {{ water: boolean, a: number, gx: number, gy: number, key: string }} Surface
 * @typedef {{ kind: string, poly: number[][], m: number, gx: number, gy: number }} Zone
 * @typedef {{ r: number, a: number, walls: Wall[], zones: Zone[], edges: number[][],
 *   cup: { x: number, y: number, r: number } | null, capture: number, maxSpeed: number,
 *   bounds: { minX: number, minY: number, maxX: number, maxY: number } | null, S: number,
 *   touchTol: number, coneTol: number, eventTol: number, atolPos: number, atolVel: number
 *   }} World
 * @typedef {{ mode: 'free' | 'line' | 'face' | 'circle', surf: Surface, G: number,
 *   dir: number[], w: Wall | null, side: number, E: Vertex | null, ox: number, oy: number,
 *   skipWalls: Set<Wall>, skipVertices: Set<Vertex>, atol: number[] }} Piece
 *   dir: free flight, the direction of motion to use while the speed is exactly 0; a line,
 *   its direction (from its origin ox, oy); a slide, the sign (+1 or -1) of the motion along
 *   the face or around the circle while the speed is 0 (a start from rest)
 * @typedef {{ x: number, y: number, vx: number, vy: number, s: number, D: number,
 *   lam: number, phi: number, om: number, N: number }} Kin
 *   D: the deceleration along the motion (a_eff less the pull of g along it); N: the force
 *   the wall end pushes with, per unit mass, on a circle slide
 * @typedef {{ outcome: string, x: number, y: number, vx: number, vy: number, t: number }} Final
 */

/**
 * @param {{ segments: number[][], radius: number, restitution: number, rollDecelPerS2: number,
 *   captureSpeed?: number, cup?: { x: number, y: number, r: number } | null,
 *   zones?: { kind: string, polygon: number[][], decelMultiplier?: number, g?: number[] }[],
 *   sandDecelMultiplier?: number,
 *   walls?: { segment: number[], restitution?: number, kick?: number, oneWay?: boolean }[],
 *   maxBumperSpeed?: number, teleports?: unknown[],
 *   bounds?: { minX: number, minY: number, maxX: number, maxY: number } | null }} def
 * @param {{ x: number, y: number, vx: number, vy: number }} shot
 * @param {{ maxTimeS: number, maxEvents?: number }} options
 * @returns {{ outcome: string, x: number, y: number, vx: number, vy: number, t: number,
 *   contacts: { t: number, x: number, y: number }[] }}
 */
export function slopeReferenceShot(def, shot, { maxTimeS, maxEvents = 1e6 }) {
  const W = buildWorld(def, shot);
  /** @type {{ t: number, x: number, y: number }[]} */
  const contacts = [];
  let next = resolve(W, shot.x, shot.y, shot.vx, shot.vy, 0, contacts);
  let h = H_START_S;
  let quick = 0;
  let lastX = shot.x;
  let lastY = shot.y;
  for (let events = 0; !next.final; events++) {
    if (events > maxEvents) throw new Error(`slope-reference: more than ${maxEvents} events`);
    const run = runPiece(W, /** @type {Piece} */ (next.piece), next.y, next.t, maxTimeS, h);
    h = run.h;
    if (run.final) {
      next = { final: run.final, piece: null, y: [], t: run.final.t };
      break;
    }
    // Events accumulating (ZENO_PIECES pieces in a row, each moving the centre less than
    // ZENO_REL of the course): the model does not say what happens past that point (e.g. a
    // crease, a zone edge between two slopes that both pull towards it, crossed ever faster
    // until the ball only trembles on it). Refuse rather than hang.
    const moved = sqrt((run.kin.x - lastX) ** 2 + (run.kin.y - lastY) ** 2);
    quick = moved < ZENO_REL * W.S ? quick + 1 : 0;
    lastX = run.kin.x;
    lastY = run.kin.y;
    if (quick > ZENO_PIECES) {
      const err = new Error(
        `slope-reference: events accumulate at t = ${run.t} near (${run.kin.x}, ${run.kin.y}) ` +
          '(e.g. a crease between two slopes): the model gives no answer past it',
      );
      throw Object.assign(err, { code: 'SLOPE_REFERENCE_ZENO' });
    }
    const k = run.kin;
    next = resolve(W, k.x, k.y, k.vx, k.vy, run.t, contacts);
  }
  const f = /** @type {Final} */ (next.final);
  return { outcome: f.outcome, x: f.x, y: f.y, vx: f.vx, vy: f.vy, t: f.t, contacts };
}

// ---------------------------------------------------------------------------------------------
// The world

/** @returns {World} */
function buildWorld(def, shot) {
  const r = def.radius;
  const a = def.rollDecelPerS2;
  const k0 = def.restitution;
  if (!(r > 0) || !(a >= 0) || !(k0 >= 0)) throw new Error('slope-reference: bad radius/a/k');
  /** @type {Wall[]} */
  const walls = [];
  const seen = new Set();
  const add = (seg, k, u) => {
    const [x1, y1, x2, y2] = seg.map(Number);
    const len = Math.hypot(x2 - x1, y2 - y1);
    if (!(len > 0)) return; // zero-length: dropped
    if (seen.has(`${x1},${y1},${x2},${y2}`) || seen.has(`${x2},${y2},${x1},${y1}`)) return;
    seen.add(`${x1},${y1},${x2},${y2}`);
    const tx = (x2 - x1) / len;
    const ty = (y2 - y1) / len;
    const w = /** @type {Wall} */ ({ x1, y1, x2, y2, len, tx, ty, nx: -ty, ny: tx, k, u });
    walls.push(w);
  };
  for (const seg of def.segments) add(seg, k0, 0);
  if (def.teleports?.length) throw new Error('slope-reference: teleporters are not handled');
  for (const wall of def.walls ?? []) {
    if (wall.oneWay) throw new Error('slope-reference: one-way walls are not handled');
    add(wall.segment, wall.restitution ?? k0, wall.kick ?? 0);
  }
  // Wall ends with identical coordinates are one vertex: the largest k and kick of its walls.
  /** @type {Map<string, Vertex>} */
  const vertices = new Map();
  const vertexAt = (x, y) => {
    const key = `${x},${y}`;
    let v = vertices.get(key);
    if (!v) vertices.set(key, (v = { x, y, k: 0, u: 0, dirs: [] }));
    return v;
  };
  for (const w of walls) {
    w.v1 = vertexAt(w.x1, w.y1);
    w.v2 = vertexAt(w.x2, w.y2);
    w.v1.dirs.push({ w, tx: w.tx, ty: w.ty });
    w.v2.dirs.push({ w, tx: -w.tx, ty: -w.ty });
    for (const v of [w.v1, w.v2]) {
      v.k = max(v.k, w.k);
      v.u = max(v.u, w.u);
    }
  }
  const sandMult = def.sandDecelMultiplier ?? 4;
  /** @type {Zone[]} */
  const zones = (def.zones ?? []).map((z) => {
    if (z.kind !== 'sand' && z.kind !== 'water' && z.kind !== 'slope') {
      throw new Error(`slope-reference: unknown zone kind ${z.kind}`);
    }
    const slope = z.kind === 'slope';
    const m = z.decelMultiplier ?? (slope ? 1 : sandMult);
    const [gx, gy] = slope && z.g ? z.g : [0, 0];
    return { kind: z.kind, poly: z.polygon, m, gx, gy };
  });
  /** @type {number[][]} */
  const edges = [];
  for (const z of zones) {
    for (let i = 0; i < z.poly.length; i++) {
      const [ax, ay] = z.poly[i];
      const [bx, by] = z.poly[(i + 1) % z.poly.length];
      edges.push([ax, ay, bx, by]);
    }
  }
  const cup = def.cup ?? null;
  const bounds = def.bounds ?? null;
  const coords = [r, shot.x, shot.y];
  for (const w of walls) coords.push(w.x1, w.y1, w.x2, w.y2);
  for (const e of edges) coords.push(e[0], e[1]);
  if (cup) coords.push(cup.x, cup.y);
  let S = 0;
  for (const c of coords) S = max(S, abs(c));
  const touchTol = S * REL_TOL;
  // A ball that starts overlapping a wall (by more than 1024 touching tolerances) has no
  // meaning in the model (docs/physics.md, "Starting overlapped").
  for (const w of walls) {
    if (nearest(w, shot.x, shot.y).d < r - 1024 * touchTol) {
      const err = new Error(
        `slope-reference: the ball at (${shot.x}, ${shot.y}) overlaps the wall ` +
          `[${w.x1}, ${w.y1}, ${w.x2}, ${w.y2}]`,
      );
      throw Object.assign(err, { code: 'SLOPE_REFERENCE_OVERLAP' });
    }
  }
  return {
    r,
    a,
    walls,
    zones,
    edges,
    cup,
    capture: def.captureSpeed ?? 0,
    maxSpeed: def.maxBumperSpeed ?? 1e9,
    bounds,
    S,
    touchTol,
    coneTol: touchTol / r,
    eventTol: S * EVENT_REL,
    atolPos: S * ATOL_REL,
    atolVel: S * ATOL_REL,
  };
}

/**
 * The surface under a centre: water wins; otherwise the last sand or slope zone holding it
 * gives the deceleration multiplier and g; plain ground is m = 1, g = 0.
 * @param {World} W
 * @returns {Surface}
 */
function surfaceAt(W, x, y) {
  let water = false;
  let m = 1;
  let gx = 0;
  let gy = 0;
  for (const z of W.zones) {
    if (!pointInPolygon(z.poly, x, y)) continue;
    if (z.kind === 'water') water = true;
    else {
      m = z.m;
      gx = z.gx;
      gy = z.gy;
    }
  }
  const a = W.a * m;
  return { water, a, gx, gy, key: water ? 'water' : `${a}|${gx}|${gy}` };
}

/** Even-odd point in polygon. */
function pointInPolygon(poly, x, y) {
  let inside = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const [xi, yi] = poly[i];
    const [xj, yj] = poly[j];
    if (yi > y !== yj > y && x < xi + ((y - yi) * (xj - xi)) / (yj - yi)) inside = !inside;
  }
  return inside;
}

/** @param {World} W */
function inCup(W, x, y) {
  const c = W.cup;
  if (!c) return false;
  const dx = x - c.x;
  const dy = y - c.y;
  return sqrt(dx * dx + dy * dy) <= c.r;
}

/** @param {World} W */
function outside(W, x, y) {
  const b = W.bounds;
  return !!b && (x < b.minX || x > b.maxX || y < b.minY || y > b.maxY);
}

/**
 * Where the centre is relative to a wall: the nearest point of the segment (a point inside
 * it: the face; else one of its ends) and the distance to it.
 * @param {Wall} w
 */
function nearest(w, x, y) {
  const lam = (x - w.x1) * w.tx + (y - w.y1) * w.ty;
  let fx;
  let fy;
  let vtx = null;
  if (lam <= 0) {
    fx = w.x1;
    fy = w.y1;
    vtx = w.v1;
  } else if (lam >= w.len) {
    fx = w.x2;
    fy = w.y2;
    vtx = w.v2;
  } else {
    fx = w.x1 + lam * w.tx;
    fy = w.y1 + lam * w.ty;
  }
  const dx = x - fx;
  const dy = y - fy;
  const d = sqrt(dx * dx + dy * dy);
  return { lam, vtx, d, nx: d > 0 ? dx / d : 0, ny: d > 0 ? dy / d : 0 };
}

/**
 * A wall end's circle is part of the outline only where its normal points away from every
 * segment that ends there (n . t_j <= tol).
 * @param {Vertex} v
 */
function onOutline(v, nx, ny, tol) {
  for (const d of v.dirs) if (nx * d.tx + ny * d.ty > tol) return false;
  return true;
}

/**
 * Every feature touching a ball centred at (x, y) (gap at most the touching tolerance), one
 * per normal: a face and the end circle it meets there, or the ends of several walls at one
 * vertex, are one feature with the largest k and kick among them.
 * @param {World} W
 */
function touchingFeatures(W, x, y) {
  /** @type {{ nx: number, ny: number, k: number, u: number,
   *   members: { w: Wall, lam: number, vtx: Vertex | null }[] }[]} */
  const groups = [];
  for (const w of W.walls) {
    const f = nearest(w, x, y);
    if (f.d - W.r > W.touchTol || f.d === 0) continue;
    if (f.vtx && !onOutline(f.vtx, f.nx, f.ny, W.coneTol)) continue;
    const k = f.vtx ? f.vtx.k : w.k;
    const u = f.vtx ? f.vtx.u : w.u;
    const member = { w, lam: f.lam, vtx: f.vtx };
    const same = groups.find((g) => abs(g.nx - f.nx) + abs(g.ny - f.ny) <= SAME_NORMAL);
    if (same) {
      same.k = max(same.k, k);
      same.u = max(same.u, u);
      same.members.push(member);
    } else groups.push({ nx: f.nx, ny: f.ny, k, u, members: [member] });
  }
  return groups;
}

/**
 * The projection of (vx, vy) onto the cone {d : d . n_i >= 0}: the vector itself if it is in
 * the cone, else the nearest of its projections onto the cone's boundary lines that lie in the
 * cone, else 0 (brute force; exact for a 2D polyhedral cone).
 * @param {{ nx: number, ny: number }[]} normals
 * @returns {number[]}
 */
function coneProject(vx, vy, normals) {
  const size = sqrt(vx * vx + vy * vy);
  const inCone = (px, py) => normals.every((n) => px * n.nx + py * n.ny >= -1e-12 * size);
  if (inCone(vx, vy)) return [vx, vy];
  let best = [0, 0];
  let bestD = vx * vx + vy * vy;
  for (const n of normals) {
    const vn = vx * n.nx + vy * n.ny;
    const px = vx - vn * n.nx;
    const py = vy - vn * n.ny;
    if (vn * vn < bestD && inCone(px, py)) {
      best = [px, py];
      bestD = vn * vn;
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Resolving a state: outcomes, impacts, holding, the next mode

/**
 * @param {World} W
 * @param {{ t: number, x: number, y: number }[]} contacts
 * @returns {{ final: Final | null, piece: Piece | null, y: number[], t: number }}
 */
function resolve(W, x, y, vx, vy, t, contacts) {
  const done = (outcome, fvx, fvy) => ({
    final: { outcome, x, y, vx: fvx, vy: fvy, t },
    piece: null,
    y: [],
    t,
  });
  let s = sqrt(vx * vx + vy * vy);
  if (inCup(W, x, y) && s <= W.capture) return done('holed', 0, 0);
  const surf = surfaceAt(W, x, y);
  if (surf.water) return done('water', vx, vy);
  if (outside(W, x, y)) return done('out', vx, vy);
  const groups = touchingFeatures(W, x, y);

  // Impacts: the cone impact with every touching feature, while one is moved into.
  for (let n = 0; s > 0; n++) {
    const into = groups.filter((g) => vx * g.nx + vy * g.ny < -DIR_TOL * s);
    if (!into.length) break;
    if (n > 10 * ELASTIC_IMPACTS) throw new Error('slope-reference: impacts do not settle');
    const [cx, cy] = coneProject(vx, vy, groups);
    let k = 0;
    let ux = 0;
    let uy = 0;
    if (n < ELASTIC_IMPACTS) {
      for (const g of into) {
        k = max(k, g.k);
        ux += g.u * g.nx;
        uy += g.u * g.ny;
      }
    }
    vx = cx + k * (cx - vx) + ux;
    vy = cy + k * (cy - vy) + uy;
    s = sqrt(vx * vx + vy * vy);
    if (s > W.maxSpeed) {
      vx *= W.maxSpeed / s;
      vy *= W.maxSpeed / s;
      s = W.maxSpeed;
    }
    contacts.push({ t, x, y });
  }
  if (inCup(W, x, y) && s <= W.capture) return done('holed', 0, 0);

  // Holding: a pressed feature (g . n < 0) that the ball leaves slower than a hop of
  // SLIDE_HOP_S; the ball loses its normal velocity.
  const { gx, gy, a } = surf;
  const held = groups.filter((g) => {
    const gn = gx * g.nx + gy * g.ny;
    return gn < 0 && vx * g.nx + vy * g.ny <= (-gn * SLIDE_HOP_S) / 2;
  });
  if (held.length === 1) {
    const vn = vx * held[0].nx + vy * held[0].ny;
    vx -= vn * held[0].nx;
    vy -= vn * held[0].ny;
    s = sqrt(vx * vx + vy * vy);
  } else if (held.length > 1) {
    vx = 0;
    vy = 0;
    s = 0;
  }

  if (s === 0) {
    if (inCup(W, x, y)) return done('holed', 0, 0);
    // At rest: the force felt is g projected onto the cone of the touching normals.
    const [fx, fy] = coneProject(gx, gy, groups);
    const F = sqrt(fx * fx + fy * fy);
    if (F <= a) return done('rest', 0, 0);
    const dx = fx / F;
    const dy = fy / F;
    const along = groups.find(
      (g) => gx * g.nx + gy * g.ny < 0 && abs(dx * g.nx + dy * g.ny) <= SAME_NORMAL,
    );
    if (along) return slide(W, surf, along, x, y, 0, 0, dx, dy, t);
    return flight(W, surf, x, y, 0, 0, dx, dy, t);
  }
  if (held.length === 1) return slide(W, surf, held[0], x, y, vx, vy, vx / s, vy / s, t);
  return flight(W, surf, x, y, vx, vy, vx / s, vy / s, t);
}

/**
 * A slide on a held feature, in the direction (dx, dy): along a face of it that goes on that
 * way, else around the wall end it touches (if the end can hold the ball: N >= 0), else free.
 * @param {World} W
 * @param {Surface} surf
 * @param {{ nx: number, ny: number, members: { w: Wall, lam: number, vtx: Vertex | null }[] }} g
 */
function slide(W, surf, g, x, y, vx, vy, dx, dy, t) {
  for (const m of g.members) {
    if (m.vtx) continue;
    const w = m.w;
    const sig = dx * w.tx + dy * w.ty > 0 ? 1 : -1;
    const lam = min(w.len, max(0, m.lam));
    if (sig > 0 ? lam < w.len : lam > 0) {
      const piece = makePiece(W, 'face', surf, [sig], w, g.nx * w.nx + g.ny * w.ny > 0 ? 1 : -1);
      return { final: null, piece, y: [lam, vx * w.tx + vy * w.ty], t };
    }
  }
  const end = g.members.find((m) => m.vtx);
  if (end) {
    const E = /** @type {Vertex} */ (end.vtx);
    const phi = atan2(y - E.y, x - E.x);
    const tx = -sin(phi);
    const ty = cos(phi);
    const vt = vx * tx + vy * ty;
    const N = -(surf.gx * cos(phi) + surf.gy * sin(phi)) - (vt * vt) / W.r;
    if (N >= 0) {
      const sig = dx * tx + dy * ty > 0 ? 1 : -1;
      const piece = makePiece(W, 'circle', surf, [sig], null, 0, E);
      return { final: null, piece, y: [phi, vt / W.r], t };
    }
    // The end cannot hold it: free, with the tangential velocity it slid with.
    return flight(W, surf, x, y, vt * tx, vt * ty, dx, dy, t);
  }
  return flight(W, surf, x, y, vx, vy, dx, dy, t);
}

/**
 * Free motion from (x, y) at (vx, vy) (or from rest, towards (dx, dy)). Where the velocity is
 * parallel to g (or 0, the start along g; or g = 0, flat ground) the path is the straight
 * line along it, integrated as one coordinate along the line: in the plane, a start from rest
 * would be stiff (the direction's rate G / |v| is unbounded as |v| -> 0) and an explicit
 * integrator turns the rounding of the direction into nonsense.
 * @param {World} W
 * @param {Surface} surf
 */
function flight(W, surf, x, y, vx, vy, dx, dy, t) {
  const s = sqrt(vx * vx + vy * vy);
  if (s === 0 || vx * surf.gy - vy * surf.gx === 0) {
    const d = s > 0 ? [vx / s, vy / s] : [dx, dy];
    const piece = makePiece(W, 'line', surf, d);
    piece.ox = x;
    piece.oy = y;
    return { final: null, piece, y: [0, s], t };
  }
  return { final: null, piece: makePiece(W, 'free', surf, [vx / s, vy / s]), y: [x, y, vx, vy], t };
}

/**
 * @param {World} W
 * @param {'free' | 'line' | 'face' | 'circle'} mode
 * @param {Surface} surf
 * @param {number[]} dir
 * @param {Wall | null} [w]
 * @param {number} [side]
 * @param {Vertex | null} [E]
 * @returns {Piece}
 */
function makePiece(W, mode, surf, dir, w = null, side = 0, E = null) {
  // The feature slid on is the constraint, not an obstacle: a face's wall and the wall ends
  // at its two ends (the slide's own end events handle them), or every wall at the vertex.
  const skipWalls = new Set();
  const skipVertices = new Set();
  if (w) {
    skipWalls.add(w);
    skipVertices.add(w.v1);
    skipVertices.add(w.v2);
  }
  if (E) for (const d of E.dirs) skipWalls.add(d.w);
  const atol =
    mode === 'free'
      ? [W.atolPos, W.atolPos, W.atolVel, W.atolVel]
      : mode === 'circle'
        ? [W.atolPos / W.r, W.atolVel / W.r]
        : [W.atolPos, W.atolVel];
  const G = sqrt(surf.gx * surf.gx + surf.gy * surf.gy);
  return { mode, surf, G, dir, w, side, E, ox: 0, oy: 0, skipWalls, skipVertices, atol };
}

// ---------------------------------------------------------------------------------------------
// The modes: derivative and kinematics

/**
 * @param {World} W
 * @param {Piece} P
 * @param {number[]} y
 * @returns {number[]}
 */
function derivative(W, P, y) {
  const { gx, gy, a } = P.surf;
  if (P.mode === 'free') {
    const s = sqrt(y[2] * y[2] + y[3] * y[3]);
    const ux = s > 0 ? y[2] / s : P.dir[0];
    const uy = s > 0 ? y[3] / s : P.dir[1];
    return [y[2], y[3], gx - a * ux, gy - a * uy];
  }
  if (P.mode === 'line') {
    const sig = y[1] < 0 ? -1 : 1;
    return [y[1], gx * P.dir[0] + gy * P.dir[1] - a * sig];
  }
  if (P.mode === 'face') {
    const w = /** @type {Wall} */ (P.w);
    const sig = y[1] > 0 ? 1 : y[1] < 0 ? -1 : P.dir[0];
    return [y[1], gx * w.tx + gy * w.ty - a * sig];
  }
  const sig = y[1] > 0 ? 1 : y[1] < 0 ? -1 : P.dir[0];
  const gt = -gx * sin(y[0]) + gy * cos(y[0]);
  return [y[1], (gt - a * sig) / W.r];
}

/**
 * @param {World} W
 * @param {Piece} P
 * @param {number[]} y
 * @returns {Kin}
 */
function kinematics(W, P, y) {
  const { gx, gy, a } = P.surf;
  if (P.mode === 'free') {
    const s = sqrt(y[2] * y[2] + y[3] * y[3]);
    const ux = s > 0 ? y[2] / s : P.dir[0];
    const uy = s > 0 ? y[3] / s : P.dir[1];
    return {
      x: y[0],
      y: y[1],
      vx: y[2],
      vy: y[3],
      s,
      D: a - gx * ux - gy * uy,
      lam: 0,
      phi: 0,
      om: 0,
      N: 0,
    };
  }
  if (P.mode === 'line') {
    const [dx, dy] = P.dir;
    const sig = y[1] < 0 ? -1 : 1;
    const k = { x: P.ox + y[0] * dx, y: P.oy + y[0] * dy, vx: y[1] * dx, vy: y[1] * dy };
    return { ...k, s: abs(y[1]), D: a - sig * (gx * dx + gy * dy), lam: 0, phi: 0, om: 0, N: 0 };
  }
  if (P.mode === 'face') {
    const w = /** @type {Wall} */ (P.w);
    const lam = y[0];
    const V = y[1];
    const sig = V > 0 ? 1 : V < 0 ? -1 : P.dir[0];
    return {
      x: w.x1 + lam * w.tx + W.r * P.side * w.nx,
      y: w.y1 + lam * w.ty + W.r * P.side * w.ny,
      vx: V * w.tx,
      vy: V * w.ty,
      s: abs(V),
      D: a - sig * (gx * w.tx + gy * w.ty),
      lam,
      phi: 0,
      om: 0,
      N: 0,
    };
  }
  const E = /** @type {Vertex} */ (P.E);
  const phi = y[0];
  const om = y[1];
  const c = cos(phi);
  const sn = sin(phi);
  const sig = om > 0 ? 1 : om < 0 ? -1 : P.dir[0];
  return {
    x: E.x + W.r * c,
    y: E.y + W.r * sn,
    vx: -W.r * om * sn,
    vy: W.r * om * c,
    s: W.r * abs(om),
    D: a - sig * (-gx * sn + gy * c),
    lam: 0,
    phi,
    om,
    N: -(gx * c + gy * sn) - W.r * om * om,
  };
}

/**
 * One Dormand-Prince 8(5,3) step of length h from y; with `errorNorm`, also the error
 * estimate (Hairer's combination of the 5th- and 3rd-order estimates) relative to the
 * tolerances (accept when <= 1).
 * @param {World} W
 * @param {Piece} P
 * @param {number[]} y
 * @param {number} h
 * @param {boolean} errorNorm
 */
function dopStep(W, P, y, h, errorNorm) {
  const n = y.length;
  /** @type {number[][]} */
  const K = [derivative(W, P, y)];
  const yt = new Array(n);
  for (let s = 1; s < 12; s++) {
    const row = DP_A[s];
    for (let i = 0; i < n; i++) {
      let acc = 0;
      for (let j = 0; j < s; j++) acc += row[j] * K[j][i];
      yt[i] = y[i] + h * acc;
    }
    K.push(derivative(W, P, yt));
  }
  const y1 = new Array(n);
  for (let i = 0; i < n; i++) {
    let acc = 0;
    for (let j = 0; j < 12; j++) acc += DP_B[j] * K[j][i];
    y1[i] = y[i] + h * acc;
  }
  if (!errorNorm) return { y: y1, err: 0 };
  let e5 = 0;
  let e3 = 0;
  for (let i = 0; i < n; i++) {
    const scale = P.atol[i] + RTOL * max(abs(y[i]), abs(y1[i]));
    let d5 = 0;
    let d3 = 0;
    for (let j = 0; j < 12; j++) {
      d5 += DP_E5[j] * K[j][i];
      d3 += DP_E3[j] * K[j][i];
    }
    e5 += (d5 / scale) ** 2;
    e3 += (d3 / scale) ** 2;
  }
  const err = e5 === 0 && e3 === 0 ? 0 : (abs(h) * e5) / sqrt(e5 + 0.01 * e3);
  return { y: y1, err };
}

// ---------------------------------------------------------------------------------------------
// Integrating a piece up to its first event

/**
 * @param {World} W
 * @param {Piece} P
 * @param {number[]} y0
 * @param {number} t0
 * @param {number} maxTimeS
 * @param {number} hStart
 * @returns {{ final: Final | null, kin: Kin, t: number, h: number }}
 */
function runPiece(W, P, y0, t0, maxTimeS, hStart) {
  let y = y0;
  let t = t0;
  let tLost = 0; // compensated (Kahan) summation of the steps
  let h = hStart;
  const { a } = P.surf;
  for (;;) {
    const k = kinematics(W, P, y);
    if (t >= maxTimeS) {
      return {
        final: { outcome: 'timeout', x: k.x, y: k.y, vx: k.vx, vy: k.vy, t: maxTimeS },
        kin: k,
        t,
        h,
      };
    }
    // Close to a stop (what is left of the path is below the event tolerance): stop at the
    // current deceleration, then resolve the ball at rest. In free flight the deceleration
    // falls towards a - G as the velocity turns down the slope, so the time left lies between
    // s / D and s / (a - G): take the middle once that is narrow (or the speed is too small to
    // integrate further).
    if (k.D > 0 && (k.s * k.s) / (2 * k.D) <= W.eventTol) {
      let tLeft = k.s / k.D;
      let narrow = true;
      if (P.mode === 'free') {
        const dMin = a - P.G;
        tLeft = dMin > 0 ? 0.5 * (k.s / k.D + k.s / dMin) : k.s / k.D;
        narrow = dMin > 0 ? tLeft - k.s / k.D <= STOP_TIME_S : k.s / k.D <= STOP_TIME_S;
        narrow ||= k.s <= 1000 * W.atolVel;
      }
      if (narrow) {
        const dist = (k.s * k.s) / (2 * k.D);
        const yStop =
          P.mode === 'free'
            ? [k.x + (dist * k.vx) / (k.s || 1), k.y + (dist * k.vy) / (k.s || 1), 0, 0]
            : P.mode === 'circle'
              ? [y[0] + (y[1] > 0 ? dist : -dist) / W.r, 0]
              : [y[0] + (y[1] < 0 ? -dist : dist), 0];
        const kStop = kinematics(W, P, yStop);
        return { final: null, kin: { ...kStop, vx: 0, vy: 0, s: 0 }, t: t + (tLeft - tLost), h };
      }
    }
    let hTry = min(h, H_MAX_S, maxTimeS - t);
    if (k.D > 0) hTry = min(hTry, (0.5 * k.s) / k.D);
    if (P.mode === 'circle') hTry = min(hTry, PI / 8 / (abs(k.om) + sqrt((P.G + a) / W.r)));
    let step;
    for (;;) {
      step = dopStep(W, P, y, hTry, true);
      if (step.err <= 1) break;
      hTry *= max(0.2, 0.9 * step.err ** (-1 / 8));
      if (!(hTry > 1e-300)) throw new Error('slope-reference: step size underflow');
    }
    const grow = step.err === 0 ? 10 : min(10, 0.9 * step.err ** (-1 / 8));
    const ev = firstEvent(W, P, y, hTry, step.y);
    if (ev) return { final: null, kin: ev.kin, t: t + (ev.tau - tLost), h: hTry };
    const atEnd = hTry === maxTimeS - t;
    y = step.y;
    if (atEnd) t = maxTimeS;
    else {
      const add = hTry - tLost;
      const sum = t + add;
      tLost = sum - t - add;
      t = sum;
    }
    h = hTry * grow;
  }
}

/**
 * The first moment in (0, h] at which an event holds, by bisection on re-integration: the
 * state at tau is the Runge-Kutta step of length tau from y0. A part of the step is skipped
 * only when no event holds at its end and `clear` proves that none can inside it.
 * @param {World} W
 * @param {Piece} P
 * @param {number[]} y0
 * @param {number} h
 * @param {number[]} y1
 * @returns {{ tau: number, kin: Kin } | null}
 */
function firstEvent(W, P, y0, h, y1) {
  const k0 = kinematics(W, P, y0);
  const k1 = kinematics(W, P, y1);
  /** @returns {{ tau: number, kin: Kin } | null} */
  const search = (ta, ka, tb, kb, firesB) => {
    if (!firesB && clear(W, P, ka, kb, tb - ta)) return null;
    const tm = 0.5 * (ta + tb);
    const chord = sqrt((kb.x - ka.x) ** 2 + (kb.y - ka.y) ** 2);
    if ((chord <= W.eventTol && tb - ta <= EVENT_TIME_S) || tm <= ta || tm >= tb) {
      return firesB ? { tau: tb, kin: kb } : null;
    }
    const km = kinematics(W, P, dopStep(W, P, y0, tm, false).y);
    return search(ta, ka, tm, km, fires(W, P, km)) ?? search(tm, km, tb, kb, firesB);
  };
  return search(0, k0, h, k1, fires(W, P, k1));
}

/**
 * Whether an event holds at a state: a wall moved into, another surface, the cup, out of the
 * bounds, a slide past its face's end, off its circle or onto a neighbouring face.
 * @param {World} W
 * @param {Piece} P
 * @param {Kin} k
 */
function fires(W, P, k) {
  for (const w of W.walls) {
    if (P.skipWalls.has(w)) continue;
    const f = nearest(w, k.x, k.y);
    if (f.d > W.r || f.d === 0) continue;
    if (f.vtx && (P.skipVertices.has(f.vtx) || !onOutline(f.vtx, f.nx, f.ny, 0))) continue;
    if (k.vx * f.nx + k.vy * f.ny < -DIR_TOL * k.s) return true;
  }
  if (W.zones.length && surfaceAt(W, k.x, k.y).key !== P.surf.key) return true;
  if (inCup(W, k.x, k.y) && k.s <= W.capture) return true;
  if (outside(W, k.x, k.y)) return true;
  if (P.mode === 'face') {
    const w = /** @type {Wall} */ (P.w);
    if (k.lam < 0 || k.lam > w.len) return true;
  }
  if (P.mode === 'circle') {
    if (k.N < 0) return true;
    const E = /** @type {Vertex} */ (P.E);
    const nx = cos(k.phi);
    const ny = sin(k.phi);
    for (const d of E.dirs) {
      // Past the end of the outline arc, moving on: onto that segment's face.
      if (nx * d.tx + ny * d.ty > 0 && k.om * (-ny * d.tx + nx * d.ty) > 0) return true;
    }
  }
  return false;
}

/**
 * Whether no event can hold anywhere inside a part of a step from state ka to kb lasting dt
 * (conservative: false when unsure). The path lies in a box around the chord ka -> kb.
 * @param {World} W
 * @param {Piece} P
 * @param {Kin} ka
 * @param {Kin} kb
 * @param {number} dt
 */
function clear(W, P, ka, kb, dt) {
  const box = pathBox(W, P, ka, kb, dt);
  const r = W.r;
  for (const w of W.walls) {
    if (P.skipWalls.has(w)) continue;
    // Quick: the box's circumscribed circle.
    if (pointSegDist(box.mx, box.my, w.x1, w.y1, w.x2, w.y2) - box.rad - r > 0) continue;
    if (boxSegDist(box, w.x1, w.y1, w.x2, w.y2) - r <= -W.touchTol) return false;
  }
  for (const e of W.edges) if (!edgeClear(W, box, e)) return false;
  const { G } = P;
  const { a } = P.surf;
  if (W.cup) {
    const sLow = 0.5 * (ka.s + kb.s - (G + a) * dt);
    if (!(boxPointDist(box, W.cup.x, W.cup.y) > W.cup.r || sLow > W.capture)) return false;
  }
  const b = W.bounds;
  if (b) {
    const tol = W.touchTol;
    for (const [x, y] of box.corners) {
      if (x < b.minX - tol || x > b.maxX + tol || y < b.minY - tol || y > b.maxY + tol)
        return false;
    }
  }
  if (P.mode === 'face') {
    const len = /** @type {Wall} */ (P.w).len;
    if (ka.lam < 0 || ka.lam > len || kb.lam < 0 || kb.lam > len) return false;
  }
  if (P.mode === 'circle') {
    // N and n . t_j are Lipschitz: |dN/dt| <= |omega| (3G + 2a), |d(n . t_j)/dphi| <= 1.
    const omMax = max(abs(ka.om), abs(kb.om)) + ((G + a) * dt) / (2 * r);
    const nLow = 0.5 * (ka.N + kb.N - omMax * (3 * G + 2 * a) * dt);
    if (nLow < -1e-13 * (G + 1)) return false;
    const dphi = abs(kb.phi - ka.phi);
    const E = /** @type {Vertex} */ (P.E);
    for (const d of E.dirs) {
      const fa = cos(ka.phi) * d.tx + sin(ka.phi) * d.ty;
      const fb = cos(kb.phi) * d.tx + sin(kb.phi) * d.ty;
      if (0.5 * (fa + fb + dphi) > 0) return false;
    }
  }
  return true;
}

/**
 * A box (a rectangle around the chord, half-widths ea along it beyond its ends and ep across
 * it) that holds the whole path between two states.
 * @param {World} W
 * @param {Piece} P
 * @param {Kin} ka
 * @param {Kin} kb
 * @param {number} dt
 */
function pathBox(W, P, ka, kb, dt) {
  if (P.mode === 'circle' && abs(kb.phi - ka.phi) > PI / 2) {
    const E = /** @type {Vertex} */ (P.E);
    return makeBox(E.x - W.r, E.y, E.x + W.r, E.y, 0, W.r);
  }
  let ea = 0;
  let ep = 0;
  if (P.mode === 'free') {
    // |p''| across the chord <= |g . c_perp| + a sin(angle of v to the chord); along it
    // <= |g . c| + a. The velocity turns at |v x g| / |v|^2 <= (|u_a x g| + G beta) / s_min
    // (beta: its angle to the start direction u_a), so beta <= |u_a x g| dt / s_min (e^x - 1)
    // / x with x = G dt / s_min (Gronwall), and the chord is within the headings' range.
    const { gx, gy, a } = P.surf;
    const G = P.G;
    const dx = kb.x - ka.x;
    const dy = kb.y - ka.y;
    const len = sqrt(dx * dx + dy * dy);
    const cx = len > 0 ? dx / len : 1;
    const cy = len > 0 ? dy / len : 0;
    const ux = ka.s > 0 ? ka.vx / ka.s : P.dir[0];
    const uy = ka.s > 0 ? ka.vy / ka.s : P.dir[1];
    const cross = abs(ux * gy - uy * gx);
    const sMin = 0.5 * (ka.s + kb.s - (G + a) * dt);
    let spread = 1;
    if (cross === 0) spread = 0;
    else if (sMin > 0) {
      const x = (G * dt) / sMin;
      if (x < 30) spread = min(1, 2 * ((cross * dt) / sMin) * (x > 0 ? expm1(x) / x : 1));
    }
    const bAcross = abs(-gx * cy + gy * cx) + a * spread;
    const bAlong = abs(gx * cx + gy * cy) + a;
    const margin = 1 + 1e-9;
    ea = ((bAlong * dt * dt) / 8) * margin;
    ep = ((bAcross * dt * dt) / 8) * margin;
  } else if (P.mode === 'circle') {
    // The arc between the two angles lies within its sagitta of the chord.
    const q = sin((kb.phi - ka.phi) / 4);
    ep = 2 * W.r * q * q * (1 + 1e-9);
  }
  return makeBox(ka.x, ka.y, kb.x, kb.y, ea, ep);
}

function makeBox(x1, y1, x2, y2, ea, ep) {
  const dx = x2 - x1;
  const dy = y2 - y1;
  const len = sqrt(dx * dx + dy * dy);
  const cx = len > 0 ? dx / len : 1;
  const cy = len > 0 ? dy / len : 0;
  const px = -cy;
  const py = cx;
  const corners = [
    [x1 - ea * cx - ep * px, y1 - ea * cy - ep * py],
    [x2 + ea * cx - ep * px, y2 + ea * cy - ep * py],
    [x2 + ea * cx + ep * px, y2 + ea * cy + ep * py],
    [x1 - ea * cx + ep * px, y1 - ea * cy + ep * py],
  ];
  const half = 0.5 * len + ea;
  return {
    ox: x1,
    oy: y1,
    cx,
    cy,
    len,
    ea,
    ep,
    corners,
    mx: 0.5 * (x1 + x2),
    my: 0.5 * (y1 + y2),
    rad: sqrt(half * half + ep * ep),
  };
}

function inBox(box, x, y) {
  const u = (x - box.ox) * box.cx + (y - box.oy) * box.cy;
  const w = -(x - box.ox) * box.cy + (y - box.oy) * box.cx;
  return u >= -box.ea && u <= box.len + box.ea && abs(w) <= box.ep;
}

function boxPointDist(box, x, y) {
  const u = (x - box.ox) * box.cx + (y - box.oy) * box.cy;
  const w = -(x - box.ox) * box.cy + (y - box.oy) * box.cx;
  const du = u < -box.ea ? -box.ea - u : u > box.len + box.ea ? u - box.len - box.ea : 0;
  const dw = max(0, abs(w) - box.ep);
  return sqrt(du * du + dw * dw);
}

function boxSegDist(box, x1, y1, x2, y2) {
  if (inBox(box, x1, y1) || inBox(box, x2, y2)) return 0;
  let d = Infinity;
  const c = box.corners;
  for (let i = 0; i < 4; i++) {
    const [ax, ay] = c[i];
    const [bx, by] = c[(i + 1) % 4];
    d = min(d, segSegDist(ax, ay, bx, by, x1, y1, x2, y2));
  }
  return d;
}

/**
 * A zone edge cannot be crossed inside the box: the box lies on one side of its line (to the
 * length tolerance), or away from the edge.
 * @param {World} W
 */
function edgeClear(W, box, e) {
  const [ax, ay, bx, by] = e;
  const ex = bx - ax;
  const ey = by - ay;
  const el = sqrt(ex * ex + ey * ey);
  if (!(el > 0)) return true;
  let lo = Infinity;
  let hi = -Infinity;
  for (const [x, y] of box.corners) {
    const sd = ((x - ax) * ey - (y - ay) * ex) / el;
    lo = min(lo, sd);
    hi = max(hi, sd);
  }
  if (hi <= W.touchTol || lo >= -W.touchTol) return true;
  return boxSegDist(box, ax, ay, bx, by) > 0;
}

function pointSegDist(px, py, ax, ay, bx, by) {
  const ex = bx - ax;
  const ey = by - ay;
  const l2 = ex * ex + ey * ey;
  let q = l2 > 0 ? ((px - ax) * ex + (py - ay) * ey) / l2 : 0;
  q = q < 0 ? 0 : q > 1 ? 1 : q;
  const dx = px - (ax + q * ex);
  const dy = py - (ay + q * ey);
  return sqrt(dx * dx + dy * dy);
}

function segSegDist(ax, ay, bx, by, cx, cy, dx, dy) {
  const o1 = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  const o2 = (bx - ax) * (dy - ay) - (by - ay) * (dx - ax);
  const o3 = (dx - cx) * (ay - cy) - (dy - cy) * (ax - cx);
  const o4 = (dx - cx) * (by - cy) - (dy - cy) * (bx - cx);
  if (o1 * o2 < 0 && o3 * o4 < 0) return 0;
  return min(
    pointSegDist(ax, ay, cx, cy, dx, dy),
    pointSegDist(bx, by, cx, cy, dx, dy),
    pointSegDist(cx, cy, ax, ay, bx, by),
    pointSegDist(dx, dy, ax, ay, bx, by),
  );
}
