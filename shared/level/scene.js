/**
 * Gameplay objects to the physics scene, in root user units: the tee and cup
 * circles, wall segments per source element, sand and water polygons.
 */
import { NS, attr } from './dom.js';
import { flattenSubpath } from './flatten.js';
import { dedupe, mergeCollinear, polylineSegments, round6, signedArea } from './geometry.js';
import { parseLength, parseNumber } from './numbers.js';
import { problem, quote } from './problems.js';
import { geometryIsFinite, shapeGeometry } from './shapes.js';
import { apply, isSimilarity } from './transform.js';

/** @typedef {import('./problems.js').Problem} Problem */
/** @typedef {import('./parse.js').GameplayObject} GameplayObject */
/** @typedef {import('./flatten.js').Polyline} Polyline */
/** @typedef {import('./geometry.js').Segment} Segment */
/** @typedef {import('./geometry.js').Point} Point */
/** @typedef {{ x: number, y: number, r: number }} Circle */

/**
 * The circle an object draws, in root units.
 * Accepts <circle>, <ellipse> with equal radii, and the full-circle arc paths
 * older Inkscape versions wrote (sodipodi:type="arc").
 * @param {GameplayObject} obj
 * @param {{ maxCoordinate: number }} limits
 * @returns {{ circle: Circle } | { error: Problem }}
 */
export function circleOf(obj, limits) {
  const { el, id } = obj;
  /** @type {{ code: string, text: string } | null} */
  let bad = null;
  /**
   * @param {string} name
   * @param {string | null} [ns]
   */
  const len = (name, ns = null) => {
    const t = attr(el, name, ns);
    if (t === null || t.trim() === '') return 0;
    const v = parseLength(t);
    if ('error' in v) {
      bad ??=
        v.error === 'unit'
          ? {
              code: 'UNIT_UNSUPPORTED',
              text: `${name}=${quote(t)} uses a unit without a fixed size.`,
            }
          : { code: 'NUMBER_INVALID', text: `${name}=${quote(t)} is not a number.` };
      return NaN;
    }
    return v.value;
  };
  let local = null;
  if (el.localName === 'circle')
    local = { cx: len('cx'), cy: len('cy'), rx: len('r'), ry: len('r') };
  else if (el.localName === 'ellipse') {
    const rx = attr(el, 'rx') === null ? len('ry') : len('rx');
    const ry = attr(el, 'ry') === null ? rx : len('ry');
    local = { cx: len('cx'), cy: len('cy'), rx, ry };
  } else if (el.localName === 'path' && attr(el, 'type', NS.sodipodi) === 'arc') {
    const start = attr(el, 'start', NS.sodipodi);
    const end = attr(el, 'end', NS.sodipodi);
    const full =
      start === null ||
      end === null ||
      Math.abs(Math.abs(parseNumber(end) - parseNumber(start)) - 2 * Math.PI) < 1e-6;
    if (full) {
      const rx = len('rx', NS.sodipodi);
      local = {
        cx: len('cx', NS.sodipodi),
        cy: len('cy', NS.sodipodi),
        rx,
        ry: len('ry', NS.sodipodi),
      };
    }
  }
  if (bad) {
    const b = /** @type {{ code: string, text: string }} */ (bad);
    return { error: problem(b.code, `${obj.describe}: ${b.text}`, id) };
  }
  const what = obj.describe;
  if (
    !local ||
    Math.abs(local.rx - local.ry) > 1e-9 * Math.max(Math.abs(local.rx), Math.abs(local.ry))
  ) {
    return {
      error: problem(
        'CIRCLE_REQUIRED',
        `${what} is not a circle; the ${obj.kind} must be one circle.`,
        id,
      ),
    };
  }
  if (![local.cx, local.cy, local.rx].every(Number.isFinite)) {
    return {
      error: problem(
        'COORDINATE_OUT_OF_RANGE',
        `${what} has a centre or radius that is not finite.`,
        id,
      ),
    };
  }
  if (!(local.rx > 0)) {
    return { error: problem('SHAPE_DEGENERATE', `${what} has radius ${local.rx}.`, id) };
  }
  const m = obj.ctm;
  if (!isSimilarity(m)) {
    return {
      error: problem(
        'CIRCLE_DISTORTED',
        `${what} is stretched into an ellipse by a transform.`,
        id,
      ),
    };
  }
  const [x, y] = apply(m, local.cx, local.cy);
  const r = local.rx * Math.sqrt(m[0] * m[0] + m[1] * m[1]);
  if (![x, y, r].every((v) => Number.isFinite(v) && Math.abs(v) < limits.maxCoordinate)) {
    return {
      error: problem(
        'COORDINATE_OUT_OF_RANGE',
        `${what} lies at (${x}, ${y}) with radius ${r}, beyond ±${limits.maxCoordinate}.`,
        id,
      ),
    };
  }
  return { circle: { x: round6(x), y: round6(y), r: round6(r) } };
}

/**
 * An object's outline as polylines in root units.
 * Flattening stops at the first curve that cannot follow the tolerance within
 * limits.maxSegmentsPerCurve pieces (CURVE_TOO_FINE), or as soon as the file's budget is
 * spent (TOO_MANY_SEGMENTS): either way the object gives no outline.
 * @param {GameplayObject} obj
 * @param {number} tol  flattening tolerance, root units
 * @param {{ maxPathChars: number, maxCoordinate: number, maxSegmentsPerCurve: number,
 *   maxSegments: number }} limits
 * @param {import('./flatten.js').Budget} budget  pieces left for the whole file
 * @param {string} [tolWhat]  where `tol` comes from, for messages
 * @returns {{ polylines: Polyline[], empty?: string } | { error: Problem }}
 */
export function outlineOf(obj, tol, limits, budget, tolWhat = '1/20 of the ball radius') {
  const geometry = shapeGeometry(obj.el, limits);
  if ('error' in geometry) {
    return {
      error: problem(geometry.error.code, `${obj.describe}: ${geometry.error.what}`, obj.id),
    };
  }
  if (!geometryIsFinite(geometry.subpaths)) {
    return {
      error: problem(
        'COORDINATE_OUT_OF_RANGE',
        `${obj.describe} has a coordinate that is not finite (such as 1e999).`,
        obj.id,
      ),
    };
  }
  /** @type {Polyline[]} */
  const polylines = [];
  for (const sub of geometry.subpaths) {
    const line = flattenSubpath(sub, obj.ctm, tol, limits.maxSegmentsPerCurve, budget);
    if ('stop' in line) {
      if (line.stop === 'budget') {
        return {
          error: problem(
            'TOO_MANY_SEGMENTS',
            `The walls and zones flatten to more than ${limits.maxSegments} segments (reached at ${obj.describe}).`,
            obj.id,
          ),
        };
      }
      const what = sub.items[line.item].kind === 'A' ? 'an arc' : 'a curve';
      return {
        error: problem(
          'CURVE_TOO_FINE',
          `${obj.describe} has ${what} too large for the ball: following it within ${Number(tol.toPrecision(3))} units (${tolWhat}) takes more than ${limits.maxSegmentsPerCurve} segments.`,
          obj.id,
        ),
      };
    }
    polylines.push(line);
  }
  for (const line of polylines) {
    for (const [x, y] of line.points) {
      if (!(Math.abs(x) < limits.maxCoordinate && Math.abs(y) < limits.maxCoordinate)) {
        return {
          error: problem(
            'COORDINATE_OUT_OF_RANGE',
            `${obj.describe} reaches (${x}, ${y}) after its transforms, beyond ±${limits.maxCoordinate}.`,
            obj.id,
          ),
        };
      }
    }
  }
  return geometry.empty ? { polylines, empty: geometry.empty } : { polylines };
}

/**
 * Wall segments of one object.
 * @param {Polyline[]} polylines
 * @returns {Segment[]}
 */
export function wallSegments(polylines) {
  // One polyline is the common case (a line, a rect, a simple path): no copy.
  if (polylines.length === 1) return polylineSegments(polylines[0].points, polylines[0].closed);
  /** @type {Segment[]} */
  const out = [];
  for (const line of polylines) {
    for (const segment of polylineSegments(line.points, line.closed)) out.push(segment);
  }
  return out;
}

/**
 * Closed outlines of a sand or water object as polygons (first point not
 * repeated). An outline whose ends meet within `closeTol` counts as closed.
 * @param {GameplayObject} obj
 * @param {Polyline[]} polylines
 * @param {number} closeTol
 * @returns {{ polygons: Point[][], warning?: Problem } | { error: Problem }}
 */
export function zonePolygons(obj, polylines, closeTol) {
  const polygons = [];
  for (const line of polylines) {
    if (line.points.length < 2) continue; // a lone moveto draws nothing
    const first = line.points[0];
    const last = line.points[line.points.length - 1];
    const meets =
      Math.abs(first[0] - last[0]) <= closeTol && Math.abs(first[1] - last[1]) <= closeTol;
    if (!line.closed && !meets) {
      return {
        error: problem(
          'ZONE_NOT_CLOSED',
          `${obj.describe} is not a closed shape: its outline ends at (${round6(last[0])}, ${round6(last[1])}), away from its start (${round6(first[0])}, ${round6(first[1])}).`,
          obj.id,
        ),
      };
    }
    const ring = mergeCollinear(
      dedupe(line.closed ? line.points : line.points.slice(0, -1), true),
      true,
    ).map(([x, y]) => /** @type {Point} */ ([round6(x), round6(y)]));
    const clean = dedupe(ring, true);
    if (clean.length < 3 || Math.abs(signedArea(clean)) <= closeTol * closeTol) {
      return { error: problem('ZONE_DEGENERATE', `${obj.describe} encloses no area.`, obj.id) };
    }
    polygons.push(clean);
  }
  if (polygons.length === 0)
    return { error: problem('ZONE_DEGENERATE', `${obj.describe} encloses no area.`, obj.id) };
  if (polygons.length > 1) {
    return {
      polygons,
      warning: problem(
        'ZONE_MULTIPLE_OUTLINES',
        `${obj.describe} has ${polygons.length} outlines; each becomes its own ${obj.kind} zone.`,
        obj.id,
      ),
    };
  }
  return { polygons };
}

/**
 * The id a wall or zone reports: the element's own, else a path-like name
 * that cannot clash with an XML id ("walls/path[2]": "/" and "[" are not
 * allowed in ids).
 * @param {GameplayObject} obj
 * @param {Map<string, number>} counters
 */
export function reportedId(obj, counters) {
  if (obj.id) return obj.id;
  const key = `${obj.kind}/${obj.el.localName}`;
  const n = (counters.get(key) ?? 0) + 1;
  counters.set(key, n);
  return `${key}[${n}]`;
}
