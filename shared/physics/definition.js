/**
 * The world definition: its documented defaults, and the one check at the boundary.
 *
 * `normalizeDefinition` checks everything createWorld is given, fills in the defaults, and
 * returns clean typed data; nothing past it checks again. An invalid field throws a
 * PhysicsDefinitionError naming it (`segments[3][2]`, `cup.r`, ...).
 */
import { PhysicsDefinitionError } from './errors.js';
import { ZONE_KIND, ZONE_KINDS } from '../zone-kinds.js';
import { plural } from '../plural.js';
import { normalizeMovers } from './movers.js';

export const SOLVERS = Object.freeze(['swept', 'discrete']);
export { ZONE_KINDS };

/**
 * Defaults of the optional fields, with their units. `segments` and `radius` are required.
 * The game derives its own defaults in ball radii and passes them explicitly; these only
 * keep a bare definition (a test, the CLI) meaningful.
 */
export const DEFAULTS = Object.freeze({
  /** k, dimensionless: the normal velocity is reversed and scaled by k at every contact. */
  restitution: 0.8,
  /** a, scene units / s^2: 0 means the ball never slows down on its own. */
  rollDecelPerS2: 0,
  /** scene units / s: the cup captures a ball whose speed is at most this. */
  captureSpeed: 0,
  /** Multiplier of a while the ball's centre is inside a sand zone (dimensionless). */
  sandDecelMultiplier: 4,
  /** 'swept' (exact continuous collision) or 'discrete' (the seed's algorithm). */
  solver: 'swept',
  /**
   * scene units / s: the speed a bumper (a wall with a restitution above 1, or a kick) may
   * give the ball at most, so that a bumper slot cannot make it overflow. Walls of the
   * world's own restitution and no kick never reach it.
   */
  maxBumperSpeed: 1e9,
});

/** A wall's restitution lies in [0, MAX_WALL_RESTITUTION]: above 1 a wall gives energy. */
export const MAX_WALL_RESTITUTION = 2;

/**
 * @typedef {{ x: number, y: number, r: number }} Cup
 * @typedef {{ minX: number, minY: number, maxX: number, maxY: number }} Bounds
 * @typedef {{ kind: string, polygon: Float64Array, decelMultiplier: number, gx: number, gy: number }} Zone  kind: shared/zone-kinds.js
 *   polygon: x0 y0 x1 y1 ...; decelMultiplier: the zone's multiplier of a (sand: the zone's
 *   own `decelMultiplier`, else the world's sandDecelMultiplier; slope: its own, else 1; water:
 *   1, as it ends the shot); gx, gy: a slope's acceleration (0 for other kinds)
 * @typedef {{ entry: Cup, exit: { x: number, y: number } }} Teleport  entry: x, y, r
 * @typedef {{ segment: [number, number, number, number], restitution: number, kick: number }} OneWayWall
 *   a wall passable along n = (y1 - y2, x2 - x1) / L (one-way.js)
 * @typedef {{ restitution: Float64Array, kick: Float64Array }} WallProperties  per kept
 *   segment, in segment order: its restitution k and its kick u (scene units / s)
 * @typedef {{
 *   segments: Float64Array, droppedZeroLength: number, droppedDuplicate: number,
 *   wallProperties: WallProperties | null, oneWay: OneWayWall[],
 *   radius: number, restitution: number, rollDecelPerS2: number, captureSpeed: number,
 *   cup: Cup | null, zones: Zone[], sandDecelMultiplier: number, bounds: Bounds | null,
 *   solver: 'swept' | 'discrete', maxBumperSpeed: number, teleports: Teleport[],
 *   movers: import('./movers.js').Mover[] }} Definition
 *   wallProperties: null when every wall has the world's restitution and no kick (then
 *   nothing of bumpers is computed at all)
 */

/**
 * The largest magnitude any number of a world or a shot may have. The solvers square
 * coordinate differences and multiply such squares (a capsule's quadratic), so up to about
 * 1e77 they stay finite; far below that, 1e15 scene units is still a billion times any
 * course (levels stop at 1e6), and a wall at 1e154 would square to Infinity and vanish.
 */
export const MAX_MAGNITUDE = 1e15;

/**
 * @param {unknown} value
 * @param {string} field
 * @param {{ min?: number, max?: number, above?: number }} [range]
 * @returns {number}
 */
export function finiteNumber(value, field, range = {}) {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new PhysicsDefinitionError(field, `must be a finite number (got ${describe(value)})`);
  }
  if (!(value >= -MAX_MAGNITUDE && value <= MAX_MAGNITUDE)) {
    throw new PhysicsDefinitionError(
      field,
      `must be within -1e15 to 1e15 (got ${value}); larger numbers overflow the geometry`,
    );
  }
  if (range.above !== undefined && !(value > range.above)) {
    throw new PhysicsDefinitionError(field, `must be greater than ${range.above} (got ${value})`);
  }
  if (range.min !== undefined && value < range.min) {
    throw new PhysicsDefinitionError(field, `must be at least ${range.min} (got ${value})`);
  }
  if (range.max !== undefined && value > range.max) {
    throw new PhysicsDefinitionError(field, `must be at most ${range.max} (got ${value})`);
  }
  // Normalize -0 to 0 so that equal geometry is bit-equal (dedupe keys, hashes).
  return value + 0;
}

/** @param {unknown} value */
function describe(value) {
  if (typeof value === 'number') return String(value);
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  if (typeof value === 'string') return `the string ${JSON.stringify(value.slice(0, 40))}`;
  return typeof value;
}

/**
 * @param {unknown} value
 * @param {string} field
 * @returns {Record<string, unknown>}
 */
function object(value, field) {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    throw new PhysicsDefinitionError(field, `must be an object (got ${describe(value)})`);
  }
  return /** @type {Record<string, unknown>} */ (value);
}

/**
 * @param {unknown} value
 * @param {string} field
 * @returns {unknown[]}
 */
function array(value, field) {
  if (!Array.isArray(value)) {
    throw new PhysicsDefinitionError(field, `must be an array (got ${describe(value)})`);
  }
  return value;
}

/**
 * @param {Record<string, unknown>} def
 * @param {string} key
 * @param {unknown} fallback
 */
function optional(def, key, fallback) {
  return def[key] === undefined ? fallback : def[key];
}

/**
 * The walls given with properties of their own: `walls: [{ segment, restitution?, kick? }]`,
 * after the plain `segments`. Each becomes a segment with its restitution (the world's by
 * default) and kick (0 by default).
 * @param {unknown} value
 * @param {number} restitution  the world's
 * @returns {Array<{ seg: unknown, field: string, k: number, u: number, oneWay: boolean }>}
 */
function wallEntries(value, restitution) {
  return array(value, 'walls').map((item, j) => {
    const field = `walls[${j}]`;
    const wall = object(item, field);
    if (wall.oneWay !== undefined && wall.oneWay !== true && wall.oneWay !== false) {
      throw new PhysicsDefinitionError(
        `${field}.oneWay`,
        `must be true or false (got ${describe(wall.oneWay)})`,
      );
    }
    for (const key of Object.keys(wall)) {
      if (!['segment', 'restitution', 'kick', 'oneWay'].includes(key)) {
        throw new PhysicsDefinitionError(
          `${field}.${key}`,
          'is not a wall field (segment, restitution, kick, oneWay)',
        );
      }
    }
    return {
      seg: wall.segment,
      field: `${field}.segment`,
      k: finiteNumber(optional(wall, 'restitution', restitution), `${field}.restitution`, {
        min: 0,
        max: MAX_WALL_RESTITUTION,
      }),
      u: finiteNumber(optional(wall, 'kick', 0), `${field}.kick`, { min: 0 }),
      oneWay: wall.oneWay === true,
    };
  });
}

/**
 * Checks the walls and drops the degenerate ones: zero-length segments, and duplicates (the
 * same two endpoints in either order), keeping the first occurrence so indices stay in input
 * order. Overlapping collinear pieces are kept: they are harmless to both solvers.
 * @param {unknown} value  `segments`
 * @param {unknown} wallsValue  `walls` (undefined: none)
 * @param {number} restitution  the world's
 */
function normalizeSegments(value, wallsValue, restitution) {
  const plain = array(value, 'segments').map((seg, i) => ({
    seg,
    field: `segments[${i}]`,
    k: restitution,
    u: 0,
    oneWay: false,
  }));
  const list =
    wallsValue === undefined || wallsValue === null
      ? plain
      : [...plain, ...wallEntries(wallsValue, restitution)];
  const out = new Float64Array(list.length * 4);
  const ks = new Float64Array(list.length);
  const us = new Float64Array(list.length);
  const seen = new Set();
  let kept = 0;
  let zeroLength = 0;
  let duplicate = 0;
  let bumpers = false;
  /** @type {OneWayWall[]} */
  const oneWay = [];
  for (const { seg: value, field, k, u, oneWay: passable } of list) {
    const seg = array(value, field);
    if (seg.length !== 4) {
      throw new PhysicsDefinitionError(
        field,
        `must be [x1, y1, x2, y2] (got ${plural(seg.length, 'item')})`,
      );
    }
    const x1 = finiteNumber(seg[0], `${field}[0]`);
    const y1 = finiteNumber(seg[1], `${field}[1]`);
    const x2 = finiteNumber(seg[2], `${field}[2]`);
    const y2 = finiteNumber(seg[3], `${field}[3]`);
    if (passable) {
      // Its direction is its way through (one-way.js): it needs one.
      if (x1 === x2 && y1 === y2) {
        throw new PhysicsDefinitionError(field, 'a one-way wall must have a length');
      }
      oneWay.push({ segment: [x1, y1, x2, y2], restitution: k, kick: u });
      continue;
    }
    if (x1 === x2 && y1 === y2) {
      zeroLength++;
      continue;
    }
    const forward = x1 < x2 || (x1 === x2 && y1 < y2);
    const key = forward ? `${x1},${y1},${x2},${y2}` : `${x2},${y2},${x1},${y1}`;
    if (seen.has(key)) {
      duplicate++;
      continue;
    }
    seen.add(key);
    out.set([x1, y1, x2, y2], kept * 4);
    ks[kept] = k;
    us[kept] = u;
    bumpers ||= k !== restitution || u !== 0;
    kept++;
  }
  return {
    segments: out.slice(0, kept * 4),
    droppedZeroLength: zeroLength,
    droppedDuplicate: duplicate,
    wallProperties: bumpers ? { restitution: ks.slice(0, kept), kick: us.slice(0, kept) } : null,
    oneWay,
  };
}

/**
 * @param {unknown} value
 * @param {number} sandDecelMultiplier  the default multiplier of a sand zone
 * @returns {Zone[]}
 */
function normalizeZones(value, sandDecelMultiplier) {
  const list = array(value, 'zones');
  return list.map((item, z) => {
    const field = `zones[${z}]`;
    const zone = object(item, field);
    if (!ZONE_KINDS.includes(/** @type {string} */ (zone.kind))) {
      throw new PhysicsDefinitionError(
        `${field}.kind`,
        `must be one of ${ZONE_KINDS.map((k) => `"${k}"`).join(', ')} (got ${describe(zone.kind)})`,
      );
    }
    const points = array(zone.polygon, `${field}.polygon`);
    /** @type {number[]} */
    const coords = [];
    for (let p = 0; p < points.length; p++) {
      const pf = `${field}.polygon[${p}]`;
      const point = array(points[p], pf);
      if (point.length !== 2) {
        throw new PhysicsDefinitionError(
          pf,
          `must be [x, y] (got ${plural(point.length, 'item')})`,
        );
      }
      const x = finiteNumber(point[0], `${pf}[0]`);
      const y = finiteNumber(point[1], `${pf}[1]`);
      const n = coords.length;
      // Repeated points (including a closing copy of the first) add zero-length edges only.
      if (n >= 2 && coords[n - 2] === x && coords[n - 1] === y) continue;
      coords.push(x, y);
    }
    if (coords.length >= 4 && coords[0] === coords.at(-2) && coords[1] === coords.at(-1)) {
      coords.length -= 2;
    }
    if (coords.length < 6) {
      throw new PhysicsDefinitionError(`${field}.polygon`, 'must have at least 3 distinct points');
    }
    // The zone's own multiplier of a, when it has one (checked on water too, where it has no
    // effect because water ends the shot, so a typo is still reported).
    const own =
      zone.decelMultiplier === undefined
        ? undefined
        : finiteNumber(zone.decelMultiplier, `${field}.decelMultiplier`, { min: 0 });
    const kind = /** @type {string} */ (zone.kind);
    // A slope's acceleration g (docs/physics.md, "Slopes"); no other kind has one.
    let gx = 0;
    let gy = 0;
    if (ZONE_KIND[kind].pulls) {
      const g = array(zone.g, `${field}.g`);
      if (g.length !== 2) {
        throw new PhysicsDefinitionError(
          `${field}.g`,
          `must be [gx, gy] (got ${plural(g.length, 'item')})`,
        );
      }
      gx = finiteNumber(g[0], `${field}.g[0]`);
      gy = finiteNumber(g[1], `${field}.g[1]`);
    } else if (zone.g !== undefined) {
      throw new PhysicsDefinitionError(`${field}.g`, `only a slope has g (this zone is ${kind})`);
    }
    return {
      kind,
      polygon: Float64Array.from(coords),
      // A kind that slows the ball (shared/zone-kinds.js) by its own multiplier or the world's
      // (a slope's own multiplier defaults to 1: it is ground that tilts).
      decelMultiplier: ZONE_KIND[kind].slows
        ? (own ?? (ZONE_KIND[kind].pulls ? 1 : sandDecelMultiplier))
        : 1,
      gx,
      gy,
    };
  });
}

/**
 * Teleporters, each checked where its exit leaves the ball: never inside an entry circle,
 * within the ball's radius of a wall (it would start overlapping it), or in water.
 * @param {unknown} value
 * @param {{ segments: Float64Array, radius: number, zones: Zone[] }} world
 * @returns {Teleport[]}
 */
function normalizeTeleports(value, { segments, radius, zones }) {
  const list = array(value, 'teleports').map((item, i) => {
    const field = `teleports[${i}]`;
    const t = object(item, field);
    const entry = object(t.entry, `${field}.entry`);
    const exit = object(t.exit, `${field}.exit`);
    return {
      entry: {
        x: finiteNumber(entry.x, `${field}.entry.x`),
        y: finiteNumber(entry.y, `${field}.entry.y`),
        r: finiteNumber(entry.r, `${field}.entry.r`, { above: 0 }),
      },
      exit: {
        x: finiteNumber(exit.x, `${field}.exit.x`),
        y: finiteNumber(exit.y, `${field}.exit.y`),
      },
    };
  });
  list.forEach(({ exit }, i) => {
    const field = `teleports[${i}].exit`;
    const at = `(${exit.x}, ${exit.y})`;
    list.forEach(({ entry }, j) => {
      const dx = exit.x - entry.x;
      const dy = exit.y - entry.y;
      if (dx * dx + dy * dy <= entry.r * entry.r) {
        throw new PhysicsDefinitionError(
          field,
          `${at} is inside the entry circle of teleports[${j}]: the ball would teleport again at once`,
        );
      }
    });
    for (let k = 0; k < segments.length / 4; k++) {
      const [x1, y1, x2, y2] = segments.subarray(4 * k, 4 * k + 4);
      const ex = x2 - x1;
      const ey = y2 - y1;
      const f = Math.max(
        0,
        Math.min(1, ((exit.x - x1) * ex + (exit.y - y1) * ey) / (ex * ex + ey * ey)),
      );
      const dx = exit.x - x1 - f * ex;
      const dy = exit.y - y1 - f * ey;
      if (dx * dx + dy * dy < radius * radius) {
        throw new PhysicsDefinitionError(
          field,
          `${at} is closer than the ball's radius ${radius} to the wall [${x1}, ${y1}, ${x2}, ${y2}]: the ball would arrive inside it`,
        );
      }
    }
    zones.forEach((zone, z) => {
      if (zone.kind === 'water' && insidePolygon(zone.polygon, exit.x, exit.y)) {
        throw new PhysicsDefinitionError(field, `${at} is in the water of zones[${z}]`);
      }
    });
  });
  return list;
}

/**
 * Even-odd point in polygon (x0 y0 x1 y1 ...), for the checks above.
 * @param {Float64Array} poly
 * @param {number} x
 * @param {number} y
 */
function insidePolygon(poly, x, y) {
  let inside = false;
  const n = poly.length / 2;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const xi = poly[2 * i];
    const yi = poly[2 * i + 1];
    const xj = poly[2 * j];
    const yj = poly[2 * j + 1];
    if (yi > y !== yj > y && x < xi + ((y - yi) * (xj - xi)) / (yj - yi)) inside = !inside;
  }
  return inside;
}

/**
 * @param {unknown} input  the createWorld argument
 * @returns {Definition}
 */
export function normalizeDefinition(input) {
  const def = object(input, 'definition');
  if (def.segments === undefined) {
    throw new PhysicsDefinitionError('segments', 'is required (an array of [x1, y1, x2, y2])');
  }
  if (def.radius === undefined) {
    throw new PhysicsDefinitionError('radius', 'is required (the ball radius, scene units)');
  }
  const radius = finiteNumber(def.radius, 'radius', { above: 0 });
  const restitution = finiteNumber(
    optional(def, 'restitution', DEFAULTS.restitution),
    'restitution',
    { min: 0, max: 1 },
  );
  const walls = normalizeSegments(def.segments, def.walls, restitution);
  const maxBumperSpeed = finiteNumber(
    optional(def, 'maxBumperSpeed', DEFAULTS.maxBumperSpeed),
    'maxBumperSpeed',
    { above: 0 },
  );
  const rollDecelPerS2 = finiteNumber(
    optional(def, 'rollDecelPerS2', DEFAULTS.rollDecelPerS2),
    'rollDecelPerS2',
    { min: 0 },
  );
  const captureSpeed = finiteNumber(
    optional(def, 'captureSpeed', DEFAULTS.captureSpeed),
    'captureSpeed',
    { min: 0 },
  );
  const sandDecelMultiplier = finiteNumber(
    optional(def, 'sandDecelMultiplier', DEFAULTS.sandDecelMultiplier),
    'sandDecelMultiplier',
    { min: 0 },
  );

  /** @type {Cup | null} */
  let cup = null;
  if (def.cup !== undefined && def.cup !== null) {
    const c = object(def.cup, 'cup');
    cup = {
      x: finiteNumber(c.x, 'cup.x'),
      y: finiteNumber(c.y, 'cup.y'),
      r: finiteNumber(c.r, 'cup.r', { above: 0 }),
    };
  }

  /** @type {Bounds | null} */
  let bounds = null;
  if (def.bounds !== undefined && def.bounds !== null) {
    const b = object(def.bounds, 'bounds');
    const minX = finiteNumber(b.minX, 'bounds.minX');
    const minY = finiteNumber(b.minY, 'bounds.minY');
    const maxX = finiteNumber(b.maxX, 'bounds.maxX', { above: minX });
    const maxY = finiteNumber(b.maxY, 'bounds.maxY', { above: minY });
    bounds = { minX, minY, maxX, maxY };
  }

  const zones =
    def.zones === undefined || def.zones === null
      ? []
      : normalizeZones(def.zones, sandDecelMultiplier);

  const teleports =
    def.teleports === undefined || def.teleports === null
      ? []
      : normalizeTeleports(def.teleports, { segments: walls.segments, radius, zones });

  const solver = optional(def, 'solver', DEFAULTS.solver);
  if (!SOLVERS.includes(/** @type {string} */ (solver))) {
    throw new PhysicsDefinitionError(
      'solver',
      `must be "swept" or "discrete" (got ${describe(solver)})`,
    );
  }

  const movers =
    def.movers === undefined || def.movers === null
      ? []
      : normalizeMovers(def.movers, finiteNumber, restitution);
  if (movers.length > 0 && solver === 'discrete') {
    throw new PhysicsDefinitionError(
      'movers',
      "need the swept solver: the seed's solver has no moving walls",
    );
  }
  if (movers.length > 0 && zones.some((z) => z.gx !== 0 || z.gy !== 0)) {
    throw new PhysicsDefinitionError('movers', 'cannot yet share a world with slopes');
  }

  if (solver === 'discrete' && zones.some((z) => z.gx !== 0 || z.gy !== 0)) {
    throw new PhysicsDefinitionError(
      'solver',
      "slopes need the swept solver: the seed's solver has no model of a ball pressed into a wall",
    );
  }

  return {
    ...walls,
    radius,
    restitution,
    rollDecelPerS2,
    captureSpeed,
    cup,
    zones,
    sandDecelMultiplier,
    bounds,
    solver: /** @type {'swept' | 'discrete'} */ (solver),
    maxBumperSpeed,
    teleports,
    movers,
  };
}
