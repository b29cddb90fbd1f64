/**
 * How much a decoration path can cost to paint, read from its data in one linear scan without
 * building it: its bounding box, how many vertices it has (markers are drawn at each) and how
 * far its outline travels along x and along y (a rasterizer's work grows with the scanlines
 * every edge crosses: docs/bench/levels.md, "Render budget").
 *
 * Every figure is an upper bound: a curve counts its control polygon (a Bézier lies inside
 * the hull of its control points and travels no farther than them), and an arc counts the
 * whole ellipse it lies on, with the radii scaled up as SVG 2 scales radii too small for the
 * arc's chord (implementation notes, F.6.6). svg-path-parser, which the gameplay layers use,
 * reads about 3 µs per character; this scan is a few tens of ns, so any decoration fits.
 */

/**
 * @typedef {object} PathExtent
 * @property {number} minX  bounding box of every point and control point, local user units
 * @property {number} minY
 * @property {number} maxX
 * @property {number} maxY
 * @property {number} travelX  the sum of |Δx| over every edge of the control polygon
 * @property {number} travelY  the sum of |Δy|
 * @property {number} vertices  points a marker can be drawn at
 * @property {number} subpaths  moves (a start and an end marker each)
 * @property {number} edges  edges of the control polygon (an arc counts 4): each is clipped to
 *   the page, so no edge spans more rows than the page has
 */

/** Arguments per command. */
const ARGS = /** @type {Record<string, number>} */ ({
  m: 2,
  l: 2,
  h: 1,
  v: 1,
  c: 6,
  s: 4,
  q: 4,
  t: 2,
  a: 7,
  z: 0,
});

/** @returns {PathExtent} */
export function emptyExtent() {
  return {
    minX: Infinity,
    minY: Infinity,
    maxX: -Infinity,
    maxY: -Infinity,
    travelX: 0,
    travelY: 0,
    vertices: 0,
    subpaths: 0,
    edges: 0,
  };
}

/**
 * The extent of SVG path data, up to its first error (a browser draws the path up to there).
 * @param {string} d
 * @returns {PathExtent}
 */
export function pathExtent(d) {
  const e = emptyExtent();
  const n = d.length;
  let i = 0;
  /** @type {string | null} */
  let cmd = null;
  let x = 0;
  let y = 0;
  let startX = 0;
  let startY = 0;
  // The last control point, for the smooth curves S and T.
  let cx = 0;
  let cy = 0;
  const args = [0, 0, 0, 0, 0, 0, 0];

  const skip = () => {
    while (i < n) {
      const c = d.charCodeAt(i);
      if (c === 32 || c === 9 || c === 10 || c === 13 || c === 12 || c === 44) i += 1;
      else break;
    }
  };
  /** A number, or NaN (and i unchanged) when there is none. */
  const number = () => {
    const from = i;
    let c = d.charCodeAt(i);
    if (c === 43 || c === 45) i += 1; // + -
    let digits = 0;
    while (i < n && (c = d.charCodeAt(i)) >= 48 && c <= 57) ((i += 1), (digits += 1));
    if (d.charCodeAt(i) === 46) {
      i += 1;
      while (i < n && (c = d.charCodeAt(i)) >= 48 && c <= 57) ((i += 1), (digits += 1));
    }
    if (digits === 0) {
      i = from;
      return NaN;
    }
    c = d.charCodeAt(i);
    if (c === 101 || c === 69) {
      // An exponent only when digits follow (as in "1e5"; "1e" stops before the e).
      let j = i + 1;
      const sign = d.charCodeAt(j);
      if (sign === 43 || sign === 45) j += 1;
      const first = d.charCodeAt(j);
      if (first >= 48 && first <= 57) {
        i = j;
        while (i < n && (c = d.charCodeAt(i)) >= 48 && c <= 57) i += 1;
      }
    }
    return Number(d.slice(from, i));
  };
  /** An arc flag: a single 0 or 1, which need not be followed by a separator. */
  const flag = () => {
    const c = d.charCodeAt(i);
    if (c === 48 || c === 49) {
      i += 1;
      return c - 48;
    }
    return NaN;
  };
  /** @param {number} px @param {number} py */
  const point = (px, py) => {
    if (px < e.minX) e.minX = px;
    if (px > e.maxX) e.maxX = px;
    if (py < e.minY) e.minY = py;
    if (py > e.maxY) e.maxY = py;
  };
  /** @param {number} x0 @param {number} y0 @param {number} x1 @param {number} y1 */
  const edge = (x0, y0, x1, y1) => {
    e.edges += 1;
    e.travelX += Math.abs(x1 - x0);
    e.travelY += Math.abs(y1 - y0);
    point(x1, y1);
  };

  skip();
  while (i < n) {
    const c = d.charAt(i);
    if (ARGS[c.toLowerCase()] !== undefined) {
      if (cmd === null && e.vertices === 0 && c !== 'M' && c !== 'm') break; // must start with a move
      cmd = c;
      i += 1;
      skip();
    } else if (cmd === null) break; // data must start with a command
    const name = /** @type {string} */ (cmd);
    const low = name.toLowerCase();
    const rel = name !== name.toUpperCase();
    const count = ARGS[low];
    if (count === 0) {
      edge(x, y, startX, startY);
      x = cx = startX;
      y = cy = startY;
      e.vertices += 1;
      // After Z only a new command may follow.
      cmd = null;
      skip();
      const next = d.charAt(i);
      if (i < n && ARGS[next.toLowerCase()] === undefined) break;
      continue;
    }
    let ok = true;
    for (let k = 0; k < count; k += 1) {
      const v = low === 'a' && (k === 3 || k === 4) ? flag() : number();
      if (Number.isNaN(v) || !Number.isFinite(v)) {
        ok = false;
        break;
      }
      args[k] = v;
      skip();
    }
    if (!ok) break;
    const ox = rel ? x : 0;
    const oy = rel ? y : 0;
    let nx = x;
    let ny = y;
    switch (low) {
      case 'm':
        nx = ox + args[0];
        ny = oy + args[1];
        point(nx, ny);
        e.subpaths += 1;
        startX = nx;
        startY = ny;
        // Further pairs are implicit line-tos.
        cmd = rel ? 'l' : 'L';
        cx = nx;
        cy = ny;
        break;
      case 'l':
      case 't': {
        nx = ox + args[0];
        ny = oy + args[1];
        if (low === 't') {
          const qx = 2 * x - cx;
          const qy = 2 * y - cy;
          edge(x, y, qx, qy);
          edge(qx, qy, nx, ny);
          cx = qx;
          cy = qy;
        } else {
          edge(x, y, nx, ny);
          cx = nx;
          cy = ny;
        }
        break;
      }
      case 'h':
        nx = ox + args[0];
        edge(x, y, nx, ny);
        cx = nx;
        cy = ny;
        break;
      case 'v':
        ny = oy + args[0];
        edge(x, y, nx, ny);
        cx = nx;
        cy = ny;
        break;
      case 'c':
      case 's':
      case 'q': {
        let x1;
        let y1;
        let k = 0;
        if (low === 's') {
          x1 = 2 * x - cx;
          y1 = 2 * y - cy;
        } else {
          x1 = ox + args[0];
          y1 = oy + args[1];
          k = 2;
        }
        const x2 = ox + args[k];
        const y2 = oy + args[k + 1];
        edge(x, y, x1, y1);
        edge(x1, y1, x2, y2);
        if (low === 'q') {
          nx = x2;
          ny = y2;
          cx = x1;
          cy = y1;
        } else {
          nx = ox + args[k + 2];
          ny = oy + args[k + 3];
          edge(x2, y2, nx, ny);
          cx = x2;
          cy = y2;
        }
        break;
      }
      default: {
        // a: rx ry rotation large-arc sweep x y
        nx = ox + args[5];
        ny = oy + args[6];
        const radius = arcRadius(x, y, nx, ny, args[0], args[1], args[2]);
        if (radius === 0) edge(x, y, nx, ny);
        else {
          // The arc lies on an ellipse of that largest radius through both end points: within
          // 2R of each, and along it x and y each travel at most 4R.
          e.travelX += 4 * radius;
          e.travelY += 4 * radius;
          e.edges += 4;
          point(x - 2 * radius, y - 2 * radius);
          point(x + 2 * radius, y + 2 * radius);
          point(nx, ny);
        }
        cx = nx;
        cy = ny;
      }
    }
    x = nx;
    y = ny;
    e.vertices += 1;
  }
  return e;
}

/**
 * The larger radius of the ellipse an arc is drawn on, after SVG 2's correction of radii too
 * small for the chord (F.6.6: both are scaled by sqrt(Λ) when Λ > 1); 0 for a straight line.
 * @param {number} x0
 * @param {number} y0
 * @param {number} x1
 * @param {number} y1
 * @param {number} rxIn
 * @param {number} ryIn
 * @param {number} rotationDeg
 */
export function arcRadius(x0, y0, x1, y1, rxIn, ryIn, rotationDeg) {
  const rx = Math.abs(rxIn);
  const ry = Math.abs(ryIn);
  if (rx === 0 || ry === 0 || (x0 === x1 && y0 === y1)) return 0;
  const phi = (rotationDeg * Math.PI) / 180;
  const dx = (x0 - x1) / 2;
  const dy = (y0 - y1) / 2;
  const xp = Math.cos(phi) * dx + Math.sin(phi) * dy;
  const yp = -Math.sin(phi) * dx + Math.cos(phi) * dy;
  const lambda = (xp * xp) / (rx * rx) + (yp * yp) / (ry * ry);
  return Math.max(rx, ry) * Math.max(1, Math.sqrt(lambda));
}

/**
 * The extent of a points list (polyline, polygon): pairs of numbers, up to the first error.
 * @param {string} text
 * @param {boolean} closed  a polygon's last point joins its first
 * @returns {PathExtent}
 */
export function pointsExtent(text, closed) {
  const nums = text.match(/[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?/g) ?? [];
  const e = emptyExtent();
  let x0 = NaN;
  let y0 = NaN;
  let px = NaN;
  let py = NaN;
  for (let k = 0; k + 1 < nums.length; k += 2) {
    const x = Number(nums[k]);
    const y = Number(nums[k + 1]);
    if (!Number.isFinite(x) || !Number.isFinite(y)) break;
    if (Number.isNaN(px)) {
      x0 = x;
      y0 = y;
      e.minX = e.maxX = x;
      e.minY = e.maxY = y;
    } else {
      e.edges += 1;
      e.travelX += Math.abs(x - px);
      e.travelY += Math.abs(y - py);
      e.minX = Math.min(e.minX, x);
      e.maxX = Math.max(e.maxX, x);
      e.minY = Math.min(e.minY, y);
      e.maxY = Math.max(e.maxY, y);
    }
    px = x;
    py = y;
    e.vertices += 1;
  }
  if (e.vertices > 0) e.subpaths = 1;
  if (closed && e.vertices > 1) {
    e.edges += 1;
    e.travelX += Math.abs(px - x0);
    e.travelY += Math.abs(py - y0);
  }
  return e;
}
