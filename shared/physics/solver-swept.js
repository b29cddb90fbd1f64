/**
 * Solver "swept" (the default): exact continuous collision.
 *
 * Within a step the ball's centre follows straight pieces of path. On each piece the speed
 * falls as s0 - a t and the distance covered is s(t) = s0 t - a t^2 / 2 (kinematics.js), so a
 * piece is fully described by its start, its direction and its length. The piece ends at the
 * nearest of: the end of the step, the stop (s0^2 / 2a), a zone-edge crossing, leaving the
 * bounds, the first contact with a wall capsule (capsule.js, found through the grid walk of
 * broadphase.js), or being holed (events.js). The solver advances exactly to that event,
 * handles it, and starts the next piece with the time left in the step. Nothing is rounded to
 * the step, so the results do not depend on dt beyond floating-point rounding.
 *
 * Between events the ball moves along one line from its anchor (state.js), and what is found
 * out about that line is kept until it changes (newLine): how far it runs through free space
 * (FREE_TO) and where it first meets a wall (WALL_CLEAR, WALL_HIT, wallsAhead). Walls are
 * tested from the anchor, so a contact's distance along the line is the same whichever step
 * asks; a step that lies in known territory needs no query at all, and a line of flight costs
 * about one wall query however many steps it takes.
 *
 * Bounded work: a step resolves at most MAX_ELASTIC_CONTACTS contacts with the world's
 * restitution; later contacts in the same step are perfectly inelastic (k = 0), which ends
 * the endless bouncing of a perfectly elastic ball in a slot barely wider than itself, or
 * the inelastic collapse into the apex of a wedge, within a few more contacts. A step that
 * still needs more than MAX_PIECES pieces stops there and the ball waits out the step's
 * remaining time where it is (counted in the result as a limited step). The ball only ever
 * moves to the first contact, so neither limit can make it penetrate a wall.
 */
import { capNormalValid, capToi, faceToi, slidesAlongIncidentFace } from './capsule.js';
import { gatherTouching, nextStamp, resolveImpact } from './contact.js';
import { bumperImpact, kicked } from './bumpers.js';
import { teleportDistance } from './teleports.js';
import { oneWayContact } from './one-way.js';
import { moverCanReach, moverImpact, moverTime, moverToi } from './mover-contact.js';
import * as moverCodes from './mover-contact.js';
import * as geometryLayout from './geometry.js';
import { distanceIn, stopsWithin, timeToCover } from './kinematics.js';
import * as kinematicsConstants from './kinematics.js';
import { rayBegin, rayNext } from './broadphase.js';
import { freeDistanceAt, pointIsFree } from './free-space.js';
import * as queryLayout from './broadphase.js';
import { boundsExitDistance, cupDistance, insideCup, zoneAt, zoneCrossings } from './events.js';
import * as eventCodes from './events.js';
import { anchor, recordContact, recordEvent } from './state.js';
import { slopePiece, SLOPE_CONTINUE } from './solver-slope.js';
import * as stateLayout from './state.js';

// Constants are bound here once as module-local constants: V8 compiles those into the
// code, but reads an imported binding from its module cell at every use, and a step
// uses dozens (docs/physics.md, "Speed").
const { SEG_STRIDE } = geometryLayout;
const { NEVER } = kinematicsConstants;
const {
  Q_AT_X,
  Q_AT_Y,
  Q_DECEL,
  Q_LIMIT,
  Q_PX,
  Q_PY,
  Q_RESULT,
  Q_SMAX,
  Q_SPEED,
  Q_TOI,
  Q_UX,
  Q_UY,
  Q_SMIN,
} = queryLayout;
const { ZONE_WATER } = eventCodes;
const { MOVER_HIT, MOVER_NONE } = moverCodes;
const { EVENT_TELEPORT, EVENT_ZONE } = stateLayout;
const {
  AA,
  AS,
  AT,
  AX,
  AY,
  DT,
  EVENT_T,
  HOLED,
  IN_WATER,
  LIMITED,
  MODE,
  MOVING,
  OUT_OF_BOUNDS,
  RESTING,
  SPEED,
  T_NOW,
  UX,
  UY,
  X,
  Y,
  ZONE_DECEL,
  ZONE_GX,
  ZONE_GY,
  ZONE_STALE,
  FREE_TO,
  WALL_CLEAR,
  WALL_HIT,
} = stateLayout;

// The only Math functions used here (docs/physics.md, determinism), bound once: a global
// lookup per call is slow in VM contexts such as the test runner's.
const { floor, max, min, sqrt } = Math;

/** Contacts per step resolved with the world's restitution; later ones use k = 0. */
export const MAX_ELASTIC_CONTACTS = 64;
/** Pieces of path per step before the step gives up its remaining time. */
export const MAX_PIECES = 256;

// What ends a piece of path.
const END_OF_STEP = 0;
const STOP = 1;
const ZONE_CROSSING = 2;
const LEAVE_BOUNDS = 3;
const WALL = 4;
const CUP = 5;
const TELEPORT = 6;
const ONE_WAY = 7;
const MOVER = 8;
const MOVER_SAFE = 9;

/**
 * Nearest wall contact along the wall query's path (scratch.wallQuery, broadphase.js): the
 * ray p + u s from the origin p, over the part sMin <= s <= sMax, through the cells that part
 * crosses. Every feature is tested from the origin, so a feature's distance does not depend on
 * which part is asked about. Ties go to the lower feature id (faces before vertex circles),
 * so the result does not depend on the order cells are visited. Writes the distance to the
 * contact from the origin (Infinity if none) into q[Q_RESULT] and the feature and its contact
 * normal into the world's scratch (hitFeature, hitNormal).
 *
 * A part in free space (free-space.js) meets nothing. A short part (its bounding box at most
 * SHORT_CELLS cells across) has the cells of its box tested, which is cheaper than walking
 * them; a longer one is walked in order (the DDA), stopping after the cell in which a contact
 * is found. Walls and vertices already tested in this query (stamp) are skipped, and cheap
 * separating-axis tests drop most of the others before their time of impact is computed. One
 * function walks the cells and tests their walls, so what the tests need is loaded once per
 * query, not once per cell.
 * @param {import('./world.js').World} w
 */
export function nearestWallHit(w) {
  const sc = w.scratch;
  const grid = w.wallGrid;
  const q = sc.wallQuery;
  // The best contact so far lives in q[Q_RESULT], hitFeature and hitNormal rather than in
  // locals: doubles carried around a loop across calls would be boxed.
  q[Q_RESULT] = NEVER;
  sc.hitFeature = -1;
  const px = q[Q_PX];
  const py = q[Q_PY];
  const ux = q[Q_UX];
  const uy = q[Q_UY];
  const sMin = q[Q_SMIN];
  const sMax = q[Q_SMAX];
  const fx = px + ux * sMin;
  const fy = py + uy * sMin;
  q[Q_AT_X] = fx;
  q[Q_AT_Y] = fy;
  if (pointIsFree(w.freeGrid, w.wallFree, q)) return;
  const stamp = nextStamp(w);
  const ex = px + ux * sMax;
  const ey = py + uy * sMax;
  const nx = grid.nx;
  const ix0 = max(0, floor((min(fx, ex) - grid.x0) * grid.invH));
  const ix1 = min(nx - 1, floor((max(fx, ex) - grid.x0) * grid.invH));
  const iy0 = max(0, floor((min(fy, ey) - grid.y0) * grid.invH));
  const iy1 = min(grid.ny - 1, floor((max(fy, ey) - grid.y0) * grid.invH));
  // A short part visits the cells of its box, row by row; a longer one walks them in order.
  const walk = !(ix1 - ix0 < SHORT_CELLS && iy1 - iy0 < SHORT_CELLS);
  const it = sc.ray;
  if (walk) rayBegin(grid, it, q);
  let boxX = ix0;
  let boxY = iy0;
  const cellStart = grid.cellStart;
  const items = grid.cellItems;
  const hitNormal = sc.hitNormal;
  const capNormal = sc.capNormal;
  const { seg, segVert, vertXY, vertCap, segCount } = w.walls;
  const r = w.radius;
  const reach = r + 2 * w.tolLen;
  const segStamp = sc.segStamp;
  const vertStamp = sc.vertStamp;
  for (;;) {
    let cell;
    if (walk) {
      cell = rayNext(grid, it);
      if (cell < 0 || it[10] > q[Q_RESULT]) return;
    } else {
      if (boxY > iy1) return;
      cell = boxY * nx + boxX;
      if (++boxX > ix1) {
        boxX = ix0;
        boxY++;
      }
    }
    for (let k = cellStart[cell], end = cellStart[cell + 1]; k < end; k++) {
      const i = items[k];
      if (segStamp[i] === stamp) continue;
      segStamp[i] = stamp;
      // A path that stays more than r from the segment's line on one side, over the part
      // queried up to the query's limit, meets neither its face nor its vertex circles (both
      // lie within r of the line): the common case, settled with two dot products.
      const o = i * SEG_STRIDE;
      const dp = seg[o + 4] * px + seg[o + 5] * py + seg[o + 6];
      const du = seg[o + 4] * ux + seg[o + 5] * uy;
      const limit = min(q[Q_RESULT], sMax);
      const d0 = dp + du * sMin;
      const d1 = dp + du * limit;
      if ((d0 > r && d1 > r) || (d0 < -r && d1 < -r)) continue;
      // Nor does one whose segment lies wholly more than r to one side of the path's line, or
      // wholly behind or beyond the part queried (the same test on the path's own axes; the
      // margin covers the faces' ends, extended by tolLen, and rounding). In a field of short
      // walls most candidates end here, before any time of impact is computed.
      const ax = seg[o] - px;
      const ay = seg[o + 1] - py;
      const bx = seg[o + 2] - px;
      const by = seg[o + 3] - py;
      const ha = ax * uy - ay * ux;
      const hb = bx * uy - by * ux;
      if ((ha > reach && hb > reach) || (ha < -reach && hb < -reach)) continue;
      const ta = ax * ux + ay * uy;
      const tb = bx * ux + by * uy;
      if ((ta < sMin - reach && tb < sMin - reach) || (ta > limit + reach && tb > limit + reach)) {
        continue;
      }
      q[Q_LIMIT] = limit;
      if (
        faceToi(w, i, q) &&
        (q[Q_TOI] < q[Q_RESULT] || (q[Q_TOI] === q[Q_RESULT] && i < sc.hitFeature))
      ) {
        const side = dp >= 0 ? 1 : -1;
        q[Q_RESULT] = q[Q_TOI];
        sc.hitFeature = i;
        hitNormal[0] = side * seg[o + 4];
        hitNormal[1] = side * seg[o + 5];
      }
      for (let e = 0; e < 2; e++) {
        // The vertex circle, unless its centre (this end, offset h along the path's normal and
        // t along it) is out of reach of the part queried, as above.
        const h = e === 0 ? ha : hb;
        const tv = e === 0 ? ta : tb;
        if (h > reach || h < -reach || tv < sMin - reach || tv > limit + reach) continue;
        const v = segVert[2 * i + e];
        if (vertStamp[v] === stamp) continue;
        vertStamp[v] = stamp;
        if (vertCap[v] === 0) continue;
        q[Q_LIMIT] = min(q[Q_RESULT], sMax);
        if (!capToi(w, v, q)) continue;
        const feature = segCount + v;
        if (
          q[Q_TOI] > q[Q_RESULT] ||
          (q[Q_TOI] === q[Q_RESULT] && sc.hitFeature >= 0 && feature > sc.hitFeature)
        ) {
          continue;
        }
        if (slidesAlongIncidentFace(w, v, q)) continue;
        // Normal at the contact point: from the vertex to the centre at that moment.
        const mx = px + ux * q[Q_TOI] - vertXY[2 * v];
        const my = py + uy * q[Q_TOI] - vertXY[2 * v + 1];
        const m = sqrt(mx * mx + my * my);
        capNormal[0] = m > 0 ? mx / m : -ux;
        capNormal[1] = m > 0 ? my / m : -uy;
        if (!capNormalValid(w, v, capNormal, 0)) continue;
        q[Q_RESULT] = q[Q_TOI];
        sc.hitFeature = feature;
        hitNormal[0] = capNormal[0];
        hitNormal[1] = capNormal[1];
      }
    }
    if (walk && it[11] >= q[Q_RESULT]) return;
  }
}

/** Parts whose bounding box spans fewer cells than this per axis test the box's cells. */
const SHORT_CELLS = 2;

/**
 * Makes the current position the anchor of a new line of flight (state.js), which nothing is
 * yet known about.
 * @param {Float64Array} st
 */
function newLine(st) {
  anchor(st);
  st[FREE_TO] = -1;
  st[WALL_CLEAR] = 0;
  st[WALL_HIT] = NEVER;
}

/**
 * The first wall contact along the current line of flight (from the anchor, along u), made
 * known at least as far as the distance asked for in scratch.wallQuery[Q_SMAX] (from the
 * anchor, the ball being at wallQuery[Q_SMIN]): afterwards st[WALL_HIT] is the contact's
 * distance from the anchor if it lies within st[WALL_CLEAR], which reaches at least that far,
 * else Infinity. So walls are queried once per line rather than once per step: the part
 * already known is never asked about again, and a query looks LOOKAHEAD_CELLS cells further
 * than asked (but not past the stop), so that the next steps along a wall find it known.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 */
function wallsAhead(w, st) {
  const wq = w.scratch.wallQuery;
  wq[Q_PX] = st[AX];
  wq[Q_PY] = st[AY];
  wq[Q_UX] = st[UX];
  wq[Q_UY] = st[UY];
  wq[Q_SMIN] = max(wq[Q_SMIN], st[WALL_CLEAR]);
  const asked = wq[Q_SMAX];
  wq[Q_SMAX] = asked + LOOKAHEAD_CELLS * w.wallGrid.h;
  if (st[AA] > 0) wq[Q_SMAX] = max(asked, min(wq[Q_SMAX], (0.5 * st[AS] * st[AS]) / st[AA]));
  nearestWallHit(w);
  if (wq[Q_RESULT] <= wq[Q_SMAX]) {
    st[WALL_HIT] = wq[Q_RESULT];
    st[WALL_CLEAR] = wq[Q_RESULT];
  } else {
    st[WALL_CLEAR] = wq[Q_SMAX];
  }
}

/** Cells a wall query looks beyond the end of the piece that needs it (wallsAhead). */
const LOOKAHEAD_CELLS = 8;

/**
 * Advances the ball by step number `tick`, from tick dt to (tick + 1) dt (shot time), with
 * dt = st[DT] seconds.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st  ball state (state.js)
 * @param {number} tick
 * @returns {number} MOVING, or the event that ended the shot (state.js)
 */
export function stepSwept(w, st, tick) {
  const dtS = st[DT];
  const sc = w.scratch;
  const q = sc.query;
  const zg = w.zoneGeometry;
  const tolLen = w.tolLen;
  const tEndS = (tick + 1) * dtS;
  // The clock lives in st[T_NOW], not in a local carried around the loop (state.js).
  st[T_NOW] = tick * dtS;
  let contacts = 0;
  const slope = w.slope;
  for (let piece = 0; piece < MAX_PIECES; piece++) {
    if (slope !== null && (st[MODE] !== 0 || st[ZONE_GX] !== 0 || st[ZONE_GY] !== 0)) {
      // On a slope (solver-slope.js), or on a path begun there.
      const code = slopePiece(w, st, tEndS, MAX_ELASTIC_CONTACTS - contacts);
      contacts += slope.contacts;
      if (code !== SLOPE_CONTINUE) return code;
      continue;
    }
    const t = st[T_NOW];
    const px = st[X];
    const py = st[Y];
    const s0 = st[SPEED];
    if (s0 === 0) {
      if (w.cup !== null && insideCup(w.cup, px, py)) {
        st[EVENT_T] = t;
        return HOLED;
      }
      // At rest where a mover can reach it (movers.js): the shot goes on, the ball standing
      // still until a mover strikes it (mover-contact.js), or to the end of the step.
      if (w.movers === null || !moverCanReach(w, px, py)) {
        st[EVENT_T] = t;
        return RESTING;
      }
      const code = moverToi(w, st, t, tEndS, true);
      if (code === MOVER_NONE) {
        st[T_NOW] = tEndS;
        return MOVING;
      }
      st[T_NOW] = moverTime(w);
      if (code === MOVER_HIT) {
        moverImpact(w, st, contacts < MAX_ELASTIC_CONTACTS);
        newLine(st);
        recordContact(w, st);
        contacts++;
        if (zg !== null) st[ZONE_STALE] = 1;
      }
      if (st[T_NOW] >= tEndS) return MOVING;
      continue;
    }
    const ux = st[UX];
    const uy = st[UY];
    q[Q_PX] = px;
    q[Q_PY] = py;
    q[Q_UX] = ux;
    q[Q_UY] = uy;

    // Zones, when the membership may have changed: decide it for this piece, and find the next
    // crossing within the distance the ball can cover in the time left (at the smallest
    // deceleration any zone gives). The next zone crossing lives in zoneOut[0] (events.js), not
    // in a local that would start as NEVER: such a double is boxed by the engine.
    let zonesQueried = false;
    if (zg !== null && st[ZONE_STALE] !== 0) {
      const tau = tEndS - t;
      const aMin = w.rollDecelPerS2 * zg.minDecel;
      const reach = stopsWithin(s0, aMin, tau) ? (0.5 * s0 * s0) / aMin : distanceIn(s0, aMin, tau);
      q[Q_SMAX] = reach;
      zoneCrossings(zg, sc.ray, sc.edgeStamp, nextStamp(w), w, q, sc.zoneOut);
      zonesQueried = true;
      // A probe strictly between the crossings the piece starts on (within tolLen) and the
      // next one: never on an edge.
      const far = min(sc.zoneOut[0], max(reach, 4 * tolLen));
      const probe = tolLen + 0.5 * (far - tolLen);
      q[Q_AT_X] = px + ux * probe;
      q[Q_AT_Y] = py + uy * probe;
      const zone = zoneAt(zg, q);
      st[ZONE_DECEL] = zg.found[0];
      st[ZONE_STALE] = 0;
      if (zone === ZONE_WATER) {
        st[EVENT_T] = t;
        return IN_WATER;
      }
      // Onto a slope: its pieces are solver-slope.js's.
      st[ZONE_GX] = zg.found[1];
      st[ZONE_GY] = zg.found[2];
      if (st[ZONE_GX] !== 0 || st[ZONE_GY] !== 0) continue;
    }
    const a = w.rollDecelPerS2 * st[ZONE_DECEL];
    if (a !== st[AA]) {
      st[AA] = a;
      newLine(st);
    }
    // Free flight is measured from the anchor (state.js): sigma0 covered so far.
    const tA = st[AT];
    const sA = st[AS];
    const sigma0 = distanceIn(sA, a, t - tA);

    // The nearest event along the piece; on exact ties the later check loses.
    let s;
    let end;
    // From the anchor to the end of this step, or to the stop within it.
    let sEnd;
    if (stopsWithin(sA, a, tEndS - tA)) {
      sEnd = (0.5 * sA * sA) / a;
      end = STOP;
    } else {
      sEnd = distanceIn(sA, a, tEndS - tA);
      end = END_OF_STEP;
    }
    s = sEnd - sigma0;
    if (s < 0) s = 0;
    // The whole piece in free space (no wall, zone edge, cup or bound near it): no event. A
    // start in a cell of free distance F leaves the line free as far as F from there, which
    // st[FREE_TO] remembers for the next steps along the same line.
    if (sEnd > st[FREE_TO] && w.eventFree !== null) {
      freeDistanceAt(w.freeGrid, w.eventFree, q);
      st[FREE_TO] = sigma0 + q[Q_RESULT];
    }
    if (sEnd > st[FREE_TO]) {
      q[Q_SMAX] = s;
      if (zg !== null) {
        if (!zonesQueried) {
          zoneCrossings(zg, sc.ray, sc.edgeStamp, nextStamp(w), w, q, sc.zoneOut);
          if (sc.zoneOut[1] !== 0) {
            // The piece starts on a zone edge: decide the membership first (above).
            st[ZONE_STALE] = 1;
            continue;
          }
        }
        if (sc.zoneOut[0] < s) {
          s = sc.zoneOut[0];
          end = ZONE_CROSSING;
        }
      }
      if (w.bounds !== null) {
        boundsExitDistance(w.bounds, q);
        // Leaving means going more than tolLen beyond: a ball that stops on the line rests.
        if (q[Q_RESULT] < s - tolLen) {
          s = q[Q_RESULT];
          end = LEAVE_BOUNDS;
        }
      }
      // Walls: the first contact along the line (wallsAhead), known as far as this piece.
      if (st[WALL_HIT] === NEVER && st[WALL_CLEAR] < sigma0 + s) {
        const wq = sc.wallQuery;
        wq[Q_SMIN] = sigma0;
        wq[Q_SMAX] = sigma0 + s;
        wallsAhead(w, st);
      }
      if (st[WALL_HIT] - sigma0 < s) {
        s = max(0, st[WALL_HIT] - sigma0);
        end = WALL;
      }
      if (w.oneWay !== null) {
        // A one-way wall met from its stopping side (one-way.js); on a tie the others first.
        q[Q_LIMIT] = s;
        oneWayContact(w.oneWay, w.radius, tolLen, q, sc.oneWayFound, sc.oneWayNormal);
        if (q[Q_RESULT] < s) {
          s = q[Q_RESULT];
          end = ONE_WAY;
        }
      }
      if (w.cup !== null) {
        q[Q_SPEED] = s0;
        q[Q_DECEL] = a;
        cupDistance(w, q);
        if (q[Q_RESULT] <= s) {
          s = q[Q_RESULT];
          end = CUP;
        }
      }
      if (w.teleports !== null) {
        // A teleporter's entry (teleports.js); on a tie the wall, the cup or the step's end
        // comes first.
        q[Q_SMAX] = s;
        teleportDistance(w.teleports, q, tolLen, sc.teleportFound);
        if (q[Q_RESULT] < s) {
          s = q[Q_RESULT];
          end = TELEPORT;
        }
      }
    }

    // Movers (mover-contact.js): a contact before the event found, which the static checks
    // above cannot see. Ties go to the static event.
    let tMover = 0;
    if (w.movers !== null) {
      let tStatic;
      if (end === END_OF_STEP) tStatic = tEndS;
      else if (end === STOP) tStatic = min(tEndS, tA + sA / a);
      else {
        const sAt = end === WALL ? max(sigma0, st[WALL_HIT]) : sigma0 + s;
        tStatic = min(tEndS, tA + timeToCover(sA, a, sAt));
      }
      const code = moverToi(w, st, t, tStatic, false);
      if (code !== MOVER_NONE) {
        tMover = moverTime(w);
        end = code === MOVER_HIT ? MOVER : MOVER_SAFE;
      }
    }

    // Advance exactly to it, from the anchor.
    let sTotal;
    let tEvent;
    if (end === MOVER || end === MOVER_SAFE) {
      tEvent = tMover;
      sTotal = stopsWithin(sA, a, tEvent - tA)
        ? (0.5 * sA * sA) / a
        : distanceIn(sA, a, tEvent - tA);
    } else if (end === END_OF_STEP) {
      tEvent = tEndS;
      sTotal = sEnd;
    } else if (end === STOP) {
      tEvent = min(tEndS, tA + sA / a);
      sTotal = sEnd;
    } else {
      // A wall contact is known by its distance from the anchor (wallsAhead).
      sTotal = end === WALL ? max(sigma0, st[WALL_HIT]) : sigma0 + s;
      tEvent = min(tEndS, tA + timeToCover(sA, a, sTotal));
    }
    st[T_NOW] = tEvent;
    st[X] = st[AX] + ux * sTotal;
    st[Y] = st[AY] + uy * sTotal;
    const s1 = end === STOP ? 0 : sA - a * (tEvent - tA);
    st[SPEED] = s1 > 0 ? s1 : 0;

    switch (end) {
      case END_OF_STEP:
        return MOVING;
      case STOP:
        // Stopped where a mover can reach it: the shot goes on (above, s0 = 0).
        if (w.movers !== null && moverCanReach(w, st[X], st[Y])) {
          st[SPEED] = 0;
          break;
        }
        st[EVENT_T] = tEvent;
        return RESTING;
      case MOVER_SAFE:
        // No contact up to here, proved (mover-contact.js): the same line goes on.
        break;
      case MOVER:
        moverImpact(w, st, contacts < MAX_ELASTIC_CONTACTS);
        newLine(st);
        recordContact(w, st);
        contacts++;
        if (zg !== null) st[ZONE_STALE] = 1;
        break;
      case ZONE_CROSSING:
        st[ZONE_STALE] = 1;
        if (sc.eventsOn) recordEvent(w, EVENT_ZONE, st[T_NOW], st[X], st[Y]);
        break;
      case LEAVE_BOUNDS:
        st[EVENT_T] = tEvent;
        return OUT_OF_BOUNDS;
      case CUP:
        st[SPEED] = 0;
        st[EVENT_T] = tEvent;
        return HOLED;
      case ONE_WAY: {
        // One impact with that wall alone: v' = v - (1 + k)(v . n) n + u n (bumpers.js).
        const ow = /** @type {import('./one-way.js').OneWayWalls} */ (w.oneWay);
        const i = sc.oneWayFound[0];
        const nx = sc.oneWayNormal[0];
        const ny = sc.oneWayNormal[1];
        const elastic = contacts < MAX_ELASTIC_CONTACTS;
        const k = elastic ? ow.k[i] : 0;
        const kick = sc.kick;
        const un = ux * nx + uy * ny;
        const speed = st[SPEED];
        const dx = ux - (1 + k) * un * nx;
        const dy = uy - (1 + k) * un * ny;
        kick[0] = elastic ? ow.u[i] * nx : 0;
        kick[1] = elastic ? ow.u[i] * ny : 0;
        kicked(speed, dx, dy, kick, w.maxBumperSpeed, sc.impact);
        st[UX] = sc.impact[0];
        st[UY] = sc.impact[1];
        st[SPEED] = sc.impact[2];
        newLine(st);
        recordContact(w, st);
        contacts++;
        if (zg !== null) st[ZONE_STALE] = 1;
        break;
      }
      case TELEPORT: {
        // To the exit, at this time, with the same velocity: a new line from there.
        const i = sc.teleportFound[0];
        const exit = /** @type {import('./teleports.js').Teleports} */ (w.teleports).exit;
        st[X] = exit[2 * i];
        st[Y] = exit[2 * i + 1];
        if (sc.eventsOn) recordEvent(w, EVENT_TELEPORT, st[T_NOW], st[X], st[Y]);
        newLine(st);
        if (zg !== null) st[ZONE_STALE] = 1;
        break;
      }
      default: {
        // WALL: every feature touching the ball here takes part in one impact.
        const n = gatherTouching(w, st);
        const io = sc.impact;
        io[0] = ux;
        io[1] = uy;
        const elastic = contacts < MAX_ELASTIC_CONTACTS;
        const bumpers = w.bumpers;
        if (bumpers === null) {
          io[2] = elastic ? w.restitution : 0;
          resolveImpact(sc.normals, n, io);
          st[UX] = io[0];
          st[UY] = io[1];
          st[SPEED] *= io[2];
        } else {
          // Walls of their own restitution and kick (bumpers.js).
          const kick = sc.kick;
          bumperImpact(bumpers, sc.normals, sc.touchIds, n, ux, uy, io, kick);
          if (!elastic) {
            io[2] = 0;
            kick[0] = 0;
            kick[1] = 0;
          }
          resolveImpact(sc.normals, n, io);
          kicked(st[SPEED] * io[2], io[0], io[1], kick, w.maxBumperSpeed, io);
          st[UX] = io[0];
          st[UY] = io[1];
          st[SPEED] = io[2];
        }
        newLine(st);
        recordContact(w, st);
        contacts++;
        // The direction changed: a zone edge under the contact point must be re-decided.
        if (zg !== null) st[ZONE_STALE] = 1;
      }
    }
    if (tEvent >= tEndS) return MOVING;
  }
  // Out of work: the ball waits where it is for the rest of the step, so its free flight
  // starts again from here at the end of the step.
  st[LIMITED]++;
  st[T_NOW] = tEndS;
  newLine(st);
  st[MODE] = 0;
  return MOVING;
}
