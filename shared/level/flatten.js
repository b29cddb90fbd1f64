/**
 * Curves and arcs to polylines in root user units, within a tolerance `tol`
 * (the largest distance between the curve and its polyline).
 *
 * Béziers are transformed first (an affine map of a Bézier is the Bézier of
 * the mapped control points) and cut into n equal parameter steps, n from
 * Wang's bound: a degree-k Bézier's polyline deviates by at most
 * k(k-1)/8 · max|Δ²P| / n², so n = ceil(sqrt(k(k-1)/8 · max|Δ²P| / tol)).
 *
 * Arcs are converted from endpoint to centre form in local coordinates (SVG 2,
 * "Elliptical arc implementation notes": out-of-range radii are scaled up, a
 * zero radius makes a line, equal endpoints omit the arc), sampled at equal
 * angle steps and then transformed, which is exact under any affine transform
 * (non-uniform scale and skew included). The image of a unit-circle chord's
 * sagitta 1 - cos(Δ/2) is stretched by at most σ_max · max(rx, ry), so that
 * radius R bounds the error and Δ = 2 acos(1 - tol / R), computed as
 * 4 asin(sqrt(tol / 2R)) (the same angle; it keeps its precision when tol / R is
 * far below the float epsilon, where 1 - tol / R rounds to 1).
 *
 * Work is bounded before it is done: each curve's piece count n is known before
 * any point is made, so a curve that needs more than `cap` pieces (it could not
 * stay within `tol`) and a file whose pieces would exceed the shared `budget`
 * are refused without computing a single extra point.
 */
import { apply, cosSinDeg, maxStretch } from './transform.js';

/** @typedef {import('./path.js').Point} Point */
/** @typedef {import('./path.js').Subpath} Subpath */
/** @typedef {import('./transform.js').Matrix} Matrix */
/** @typedef {{ points: Point[], closed: boolean }} Polyline */

/**
 * Pieces (segments) flattening may still make, shared by every object of one file:
 * `left` goes down as pieces are claimed.
 * @typedef {{ left: number }} Budget
 */

/**
 * Why flattening stopped: 'curve': one curve needs more than `cap` pieces to stay within
 * the tolerance; 'budget': the file's budget is spent.
 * @typedef {'curve' | 'budget'} Stop
 */

/**
 * Claims n pieces for one curve (NaN or Infinity count as too many).
 * @param {number} n
 * @param {number} cap
 * @param {Budget} budget
 * @returns {Stop | null}
 */
function claim(n, cap, budget) {
  if (!(n <= cap)) return 'curve';
  if (n > budget.left) return 'budget';
  budget.left -= n;
  return null;
}

/**
 * Wang's bound: the equal parameter steps a Bézier needs (not capped).
 * @param {number} deviation  max |second difference| of the control points
 * @param {number} factor  k(k-1)/8 for degree k
 * @param {number} tol
 */
function steps(deviation, factor, tol) {
  if (!(deviation > 0)) return 1;
  return Math.max(1, Math.ceil(Math.sqrt((factor * deviation) / tol)));
}

/**
 * @param {Point} a
 * @param {Point} b
 * @param {Point} c
 */
function secondDifference(a, b, c) {
  const x = a[0] - 2 * b[0] + c[0];
  const y = a[1] - 2 * b[1] + c[1];
  return Math.sqrt(x * x + y * y);
}

/**
 * Pushes the points after p0 of a cubic Bézier in root units, unless it needs more than
 * `cap` pieces or more than the budget holds (then it pushes nothing and says why).
 * @param {Point} p0
 * @param {Point} p1
 * @param {Point} p2
 * @param {Point} p3
 * @param {number} tol
 * @param {number} cap
 * @param {Budget} budget
 * @param {Point[]} out
 * @returns {Stop | null}
 */
export function flattenCubic(p0, p1, p2, p3, tol, cap, budget, out) {
  const dev = Math.max(secondDifference(p0, p1, p2), secondDifference(p1, p2, p3));
  const n = steps(dev, 6 / 8, tol);
  const stop = claim(n, cap, budget);
  if (stop) return stop;
  for (let i = 1; i < n; i += 1) {
    const t = i / n;
    const u = 1 - t;
    const a = u * u * u;
    const b = 3 * u * u * t;
    const c = 3 * u * t * t;
    const d = t * t * t;
    out.push([
      a * p0[0] + b * p1[0] + c * p2[0] + d * p3[0],
      a * p0[1] + b * p1[1] + c * p2[1] + d * p3[1],
    ]);
  }
  out.push(p3);
  return null;
}

/**
 * Pushes the points after p0 of a quadratic Bézier in root units (as flattenCubic).
 * @param {Point} p0
 * @param {Point} p1
 * @param {Point} p2
 * @param {number} tol
 * @param {number} cap
 * @param {Budget} budget
 * @param {Point[]} out
 * @returns {Stop | null}
 */
export function flattenQuadratic(p0, p1, p2, tol, cap, budget, out) {
  const n = steps(secondDifference(p0, p1, p2), 2 / 8, tol);
  const stop = claim(n, cap, budget);
  if (stop) return stop;
  for (let i = 1; i < n; i += 1) {
    const t = i / n;
    const u = 1 - t;
    out.push([
      u * u * p0[0] + 2 * u * t * p1[0] + t * t * p2[0],
      u * u * p0[1] + 2 * u * t * p1[1] + t * t * p2[1],
    ]);
  }
  out.push(p2);
  return null;
}

/**
 * Angle from u to v, radians in (-π, π].
 * @param {number} ux
 * @param {number} uy
 * @param {number} vx
 * @param {number} vy
 */
function angleBetween(ux, uy, vx, vy) {
  return Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy);
}

/**
 * @typedef {{ cx: number, cy: number, rx: number, ry: number, cos: number, sin: number,
 *   theta1: number, dtheta: number }} ArcCentre
 */

/**
 * SVG 2 endpoint-to-centre conversion (implementation notes, eqs. B.2.5.x).
 * @param {Point} p1  start
 * @param {number} rxIn
 * @param {number} ryIn
 * @param {number} rotationDeg  x-axis rotation φ
 * @param {boolean} largeArc  fA
 * @param {boolean} sweep  fS
 * @param {Point} p2  end
 * @returns {ArcCentre | 'omit' | 'line'}
 */
export function arcToCentre(p1, rxIn, ryIn, rotationDeg, largeArc, sweep, p2) {
  if (p1[0] === p2[0] && p1[1] === p2[1]) return 'omit';
  let rx = Math.abs(rxIn);
  let ry = Math.abs(ryIn);
  if (rx === 0 || ry === 0) return 'line';
  const [cos, sin] = cosSinDeg(rotationDeg % 360);
  // Step 1: (x1', y1') = R(-φ) · (p1 - p2) / 2
  const dx = (p1[0] - p2[0]) / 2;
  const dy = (p1[1] - p2[1]) / 2;
  const x1 = cos * dx + sin * dy;
  const y1 = -sin * dx + cos * dy;
  // Radii too small to join the endpoints are scaled up by sqrt(Λ).
  const lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
  if (lambda > 1) {
    const s = Math.sqrt(lambda);
    rx *= s;
    ry *= s;
  }
  // Step 2: the centre in the rotated frame; the sign picks one of the two ellipses.
  const rx2 = rx * rx;
  const ry2 = ry * ry;
  const num = rx2 * ry2 - rx2 * y1 * y1 - ry2 * x1 * x1;
  const den = rx2 * y1 * y1 + ry2 * x1 * x1;
  const coef = (largeArc === sweep ? -1 : 1) * Math.sqrt(Math.max(0, num / den));
  const cxp = (coef * rx * y1) / ry;
  const cyp = (-coef * ry * x1) / rx;
  // Step 3: back to the user frame.
  const cx = cos * cxp - sin * cyp + (p1[0] + p2[0]) / 2;
  const cy = sin * cxp + cos * cyp + (p1[1] + p2[1]) / 2;
  // Step 4: start angle and sweep.
  const ux = (x1 - cxp) / rx;
  const uy = (y1 - cyp) / ry;
  const vx = (-x1 - cxp) / rx;
  const vy = (-y1 - cyp) / ry;
  const theta1 = angleBetween(1, 0, ux, uy);
  let dtheta = angleBetween(ux, uy, vx, vy);
  if (!sweep && dtheta > 0) dtheta -= 2 * Math.PI;
  else if (sweep && dtheta < 0) dtheta += 2 * Math.PI;
  return { cx, cy, rx, ry, cos, sin, theta1, dtheta };
}

/**
 * A point on the arc's ellipse at parameter θ, local coordinates.
 * @param {ArcCentre} a
 * @param {number} theta
 * @returns {Point}
 */
export function arcPoint(a, theta) {
  const ct = Math.cos(theta);
  const st = Math.sin(theta);
  return [
    a.cx + a.rx * a.cos * ct - a.ry * a.sin * st,
    a.cy + a.rx * a.sin * ct + a.ry * a.cos * st,
  ];
}

/**
 * Pushes the points after the start of an arc given in centre form (local
 * coordinates), mapped by m (as flattenCubic: nothing when it stops).
 * @param {ArcCentre} a
 * @param {Point} endLocal  the exact end point, local
 * @param {Readonly<Matrix>} m
 * @param {number} tol
 * @param {number} cap
 * @param {Budget} budget
 * @param {Point[]} out
 * @returns {Stop | null}
 */
export function flattenArc(a, endLocal, m, tol, cap, budget, out) {
  const radius = maxStretch(m) * Math.max(a.rx, a.ry);
  // Sagitta of a step Δ: R (1 - cos(Δ/2)) = 2 R sin²(Δ/4) = tol. From tol ≥ 2R on any step
  // stays within tol; a half turn keeps the polyline from folding onto itself.
  const x = tol / radius;
  const stepMax = x >= 2 ? Math.PI : 4 * Math.asin(Math.sqrt(x / 2));
  const n = Math.max(1, Math.ceil(Math.abs(a.dtheta) / stepMax));
  const stop = claim(n, cap, budget);
  if (stop) return stop;
  for (let i = 1; i < n; i += 1) {
    const p = arcPoint(a, a.theta1 + (a.dtheta * i) / n);
    out.push(apply(m, p[0], p[1]));
  }
  out.push(apply(m, endLocal[0], endLocal[1]));
  return null;
}

/**
 * A subpath to a polyline in root units. A closed polyline does not repeat
 * its first point; its closing segment is implied.
 *
 * Every point claims one piece of `budget` (the start point too, for the closing segment),
 * so a polyline never has more points, or segments, than it claimed.
 * @param {Subpath} sub
 * @param {Readonly<Matrix>} m
 * @param {number} tol
 * @param {number} cap  segments per curve
 * @param {Budget} [budget]  shared by the whole file; unlimited when left out
 * @returns {Polyline | { stop: Stop, item: number }}  item: the index of the path item
 *   (0 the first after the start) where it stopped
 */
export function flattenSubpath(sub, m, tol, cap, budget = { left: Infinity }) {
  if (budget.left < 1) return { stop: 'budget', item: 0 };
  budget.left -= 1;
  /** @type {Point[]} */
  const points = [apply(m, sub.start[0], sub.start[1])];
  let local = sub.start;
  for (let i = 0; i < sub.items.length; i += 1) {
    const item = sub.items[i];
    const from = points[points.length - 1];
    /** @type {Stop | null} */
    let stop = null;
    switch (item.kind) {
      case 'L':
        stop = claim(1, cap, budget);
        if (!stop) points.push(apply(m, item.to[0], item.to[1]));
        break;
      case 'C':
        stop = flattenCubic(
          from,
          apply(m, item.c1[0], item.c1[1]),
          apply(m, item.c2[0], item.c2[1]),
          apply(m, item.to[0], item.to[1]),
          tol,
          cap,
          budget,
          points,
        );
        break;
      case 'Q':
        stop = flattenQuadratic(
          from,
          apply(m, item.c[0], item.c[1]),
          apply(m, item.to[0], item.to[1]),
          tol,
          cap,
          budget,
          points,
        );
        break;
      default: {
        const arc = arcToCentre(
          local,
          item.rx,
          item.ry,
          item.rotationDeg,
          item.largeArc,
          item.sweep,
          item.to,
        );
        if (arc === 'line') {
          stop = claim(1, cap, budget);
          if (!stop) points.push(apply(m, item.to[0], item.to[1]));
        } else if (arc !== 'omit') stop = flattenArc(arc, item.to, m, tol, cap, budget, points);
      }
    }
    if (stop) return { stop, item: i };
    local = item.to;
  }
  if (sub.closed && points.length > 1) {
    const [first, last] = [points[0], points[points.length - 1]];
    if (first[0] === last[0] && first[1] === last[1]) points.pop();
  }
  return { points, closed: sub.closed };
}
