/**
 * A world: one level's static scene, checked and precomputed once, plus the scratch memory
 * every shot in it reuses (so no step allocates). Worlds hold no global state; a server can
 * keep one per room and simulate any number of shots in it, one at a time.
 */
import { buildGrid, cellGrid, QUERY_LENGTH, RAY_STRIDE } from './broadphase.js';
import { freeDistances } from './free-space.js';
import { MAX_TOUCHING } from './contact.js';
import { normalizeDefinition } from './definition.js';
import { DISCRETE_LINES_LENGTH } from './solver-discrete.js';
import { buildZones } from './events.js';
import { buildWallGeometry, maxAbs } from './geometry.js';
import { buildBumpers } from './bumpers.js';
import { buildTeleports } from './teleports.js';
import { buildOneWay } from './one-way.js';
import { buildMovers, moverExtent } from './movers.js';
import { buildSlopeScratch } from './solver-slope.js';
import { STATE_LENGTH } from './state.js';
import { lengthTolerance } from './tolerance.js';

/** Cells across one inflated ball diameter (2 r): of the wall grid, and of the free-space grid. */
const WALK_CELLS_PER_DIAMETER = 1;
const FREE_CELLS_PER_DIAMETER = 2;

/**
 * @typedef {{
 *   stamp: number, segStamp: Uint32Array, vertStamp: Uint32Array, edgeStamp: Uint32Array,
 *   ray: Float64Array, query: Float64Array, wallQuery: Float64Array, zoneOut: Float64Array,
 *   hitFeature: number,
 *   hitNormal: Float64Array, capNormal: Float64Array,
 *   normals: Float64Array, touchIds: Int32Array, kick: Float64Array, teleportFound: Int32Array,
 *   oneWayFound: Int32Array, oneWayNormal: Float64Array, wallTouching: number,
 *   impact: Float64Array, lines: Float64Array, contactTick: Int32Array,
 *   contacts: Float64Array, contactCount: number, contactsOmitted: number,
 *   events: Float64Array, eventCount: number, eventsOn: boolean,
 *   state: Float64Array }} Scratch
 *   events: kind t x y per event of the current shot, when it asked for them (state.js)
 *   touchIds: the feature ids of normals (contact.js); kick: a bumper impact's kick vector
 *   contacts: t x y per wall contact of the current shot (state.js, recordContact)
 *   contactTick: discrete solver only: the last tick each segment was in contact
 *
 * @typedef {{
 *   solver: 'swept' | 'discrete', radius: number, restitution: number,
 *   rollDecelPerS2: number, captureSpeed: number, sandDecelMultiplier: number,
 *   cup: import('./definition.js').Cup | null, bounds: import('./definition.js').Bounds | null,
 *   zones: import('./definition.js').Zone[], segments: Float64Array, segmentCount: number,
 *   droppedSegments: { zeroLength: number, duplicate: number },
 *   scale: number, tolLen: number, coneTol: number,
 *   walls: import('./geometry.js').WallGeometry, wallGrid: import('./broadphase.js').Grid,
 *   freeGrid: import('./broadphase.js').Grid, wallFree: Float64Array,
 *   eventFree: Float64Array | null,
 *   zoneGeometry: import('./events.js').ZoneGeometry | null,
 *   bumpers: import('./bumpers.js').Bumpers | null, maxBumperSpeed: number,
 *   teleports: import('./teleports.js').Teleports | null,
 *   oneWay: import('./one-way.js').OneWayWalls | null,
 *   movers: import('./movers.js').Movers | null,
 *   slope: import('./solver-slope.js').SlopeScratch | null,
 *   scratch: Scratch }} World
 *   segments:  the walls as kept (x1 y1 x2 y2 each): what the client should draw
 *   scale:     largest absolute coordinate of the geometry, or the radius (tolerance.js)
 *   tolLen:    the length tolerance, scene units; coneTol = tolLen / radius
 *   freeGrid:  the cells over which free space is known (finer than the wall grid's)
 *   wallFree:  free distance of freeGrid's cells from the walls (free-space.js)
 *   eventFree: the same from walls, zone edges, cup and bounds (null without walls)
 *   slope:     the slope solver's scratch (solver-slope.js), null on a world without slopes
 *   movers:    the moving walls (movers.js), null on a world without them
 */

/**
 * Builds a world from a definition (see docs/physics.md and contracts):
 * { segments, radius, restitution?, rollDecelPerS2?, captureSpeed?, cup?, zones?,
 *   sandDecelMultiplier?, bounds?, solver? }. Zero-length and duplicate segments are dropped
 * (counted in droppedSegments). Throws a PhysicsDefinitionError naming an invalid field.
 * @param {object} definition
 * @returns {World}
 */
export function createWorld(definition) {
  const def = normalizeDefinition(definition);
  let scale = Math.max(def.radius, maxAbs(def.segments));
  for (const zone of def.zones) scale = Math.max(scale, maxAbs(zone.polygon));
  if (def.cup) scale = Math.max(scale, Math.abs(def.cup.x), Math.abs(def.cup.y), def.cup.r);
  for (const { segment } of def.oneWay) scale = Math.max(scale, ...segment.map(Math.abs));
  for (const { entry, exit } of def.teleports) {
    scale = Math.max(scale, Math.abs(entry.x), Math.abs(entry.y), entry.r);
    scale = Math.max(scale, Math.abs(exit.x), Math.abs(exit.y));
  }
  if (def.movers.length > 0) scale = Math.max(scale, moverExtent(def.movers));
  if (def.bounds) {
    const b = def.bounds;
    scale = Math.max(scale, Math.abs(b.minX), Math.abs(b.minY), Math.abs(b.maxX), Math.abs(b.maxY));
  }
  const tolLen = lengthTolerance(scale);
  const coneTol = tolLen / def.radius;
  const walls = buildWallGeometry(def.segments, coneTol);
  // Inflated by r plus a margin, so the cell under the centre lists every wall within
  // r + tolLen of it even after the rounding of the grid walk.
  const wallGrid = buildGrid(def.segments, def.radius + 2 * tolLen, WALK_CELLS_PER_DIAMETER);
  // Free space is tracked on a finer grid than the walk's: the finer, the closer to the walls
  // a piece of path is still known to be free.
  const freeGrid = cellGrid(def.segments, def.radius + 2 * tolLen, FREE_CELLS_PER_DIAMETER);
  const zoneGeometry = def.zones.length > 0 ? buildZones(def.zones, tolLen) : null;
  // Free space (free-space.js) over the wall grid's cells: from the walls alone, for the
  // wall query; and from everything a piece of path can meet (walls, zone edges, the cup, the
  // bounds' edges), for the swept solver's fast path.
  const wallReach = { coords: def.segments, inflate: def.radius + 2 * tolLen };
  const wallFree = freeDistances(freeGrid, [wallReach], false);
  /** @type {{ coords: ArrayLike<number>, inflate: number }[]} */
  const events = [wallReach];
  if (zoneGeometry) events.push({ coords: zoneGeometry.edge, inflate: 2 * tolLen });
  if (def.cup) {
    const { x, y, r } = def.cup;
    events.push({ coords: [x, y, x, y], inflate: r + 2 * tolLen });
  }
  for (const { entry } of def.teleports) {
    const { x, y, r } = entry;
    events.push({ coords: [x, y, x, y], inflate: r + 2 * tolLen });
  }
  if (def.oneWay.length > 0) {
    events.push({
      coords: def.oneWay.flatMap((w) => w.segment),
      inflate: def.radius + 2 * tolLen,
    });
  }
  if (def.bounds) {
    const { minX, minY, maxX, maxY } = def.bounds;
    const corners = [minX, minY, maxX, minY, maxX, maxY, minX, maxY, minX, minY];
    const edges = [];
    for (let i = 0; i < 8; i += 2) edges.push(...corners.slice(i, i + 4));
    events.push({ coords: edges, inflate: 2 * tolLen });
  }
  const eventFree = walls.segCount > 0 ? freeDistances(freeGrid, events, true) : null;

  /** @type {Scratch} */
  const scratch = {
    stamp: 0,
    segStamp: new Uint32Array(walls.segCount),
    vertStamp: new Uint32Array(walls.vertCount),
    edgeStamp: new Uint32Array(zoneGeometry ? zoneGeometry.edge.length / 4 : 0),
    ray: new Float64Array(RAY_STRIDE),
    // The solver's piece of path (its Q_SMIN is never set: 0) and the wall query along a line.
    query: new Float64Array(QUERY_LENGTH),
    wallQuery: new Float64Array(QUERY_LENGTH),
    zoneOut: new Float64Array(2),
    hitFeature: -1,
    hitNormal: new Float64Array(2),
    capNormal: new Float64Array(2),
    normals: new Float64Array(2 * MAX_TOUCHING),
    touchIds: new Int32Array(MAX_TOUCHING),
    teleportFound: new Int32Array(1),
    oneWayFound: new Int32Array(1),
    oneWayNormal: new Float64Array(2),
    kick: new Float64Array(2),
    impact: new Float64Array(3),
    wallTouching: 0,
    lines: new Float64Array(DISCRETE_LINES_LENGTH),
    contactTick: new Int32Array(walls.segCount),
    contacts: new Float64Array(3 * 64),
    contactCount: 0,
    contactsOmitted: 0,
    events: new Float64Array(4 * 64),
    eventCount: 0,
    eventsOn: false,
    state: new Float64Array(STATE_LENGTH),
  };

  return {
    solver: def.solver,
    radius: def.radius,
    restitution: def.restitution,
    rollDecelPerS2: def.rollDecelPerS2,
    captureSpeed: def.captureSpeed,
    sandDecelMultiplier: def.sandDecelMultiplier,
    cup: def.cup,
    bounds: def.bounds,
    zones: def.zones,
    segments: def.segments,
    segmentCount: walls.segCount,
    droppedSegments: { zeroLength: def.droppedZeroLength, duplicate: def.droppedDuplicate },
    scale,
    tolLen,
    coneTol,
    walls,
    wallGrid,
    freeGrid,
    wallFree,
    eventFree,
    zoneGeometry,
    bumpers: def.wallProperties ? buildBumpers(def.wallProperties, walls) : null,
    teleports: def.teleports.length > 0 ? buildTeleports(def.teleports) : null,
    oneWay: def.oneWay.length > 0 ? buildOneWay(def.oneWay) : null,
    movers: def.movers.length > 0 ? buildMovers(def.movers) : null,
    maxBumperSpeed: def.maxBumperSpeed,
    slope:
      zoneGeometry !== null && zoneGeometry.slopes
        ? buildSlopeScratch(walls, zoneGeometry.edge.length / 4)
        : null,
    scratch,
  };
}
