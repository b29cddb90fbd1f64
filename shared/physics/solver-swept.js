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
 * Bounded work: a step resolves at most MAX_ELASTIC_CONTACTS contacts with the world's
 * restitution; later contacts in the same step are perfectly inelastic (k = 0), which ends
 * the endless bouncing of a perfectly elastic ball in a slot barely wider than itself, or
 * the inelastic collapse into the apex of a wedge, within a few more contacts. A step that
 * still needs more than MAX_PIECES pieces stops there and the ball waits out the step's
 * remaining time where it is (counted in the result as a limited step). The ball only ever
 * moves to the first contact, so neither limit can make it penetrate a wall.
 */
import { capNormalValid, capToi, faceToi, NO_HIT, slidesAlongIncidentFace } from './capsule.js';
import { gatherTouching, nextStamp, resolveImpact } from './contact.js';
import { SEG_STRIDE } from './geometry.js';
import { distanceIn, stopsWithin, timeToCover } from './kinematics.js';
import { rayBegin, rayNext } from './broadphase.js';
import {
  boundsExitDistance,
  cupDistance,
  insideCup,
  ZONE_SAND,
  ZONE_WATER,
  zoneAt,
  zoneCrossings,
} from './events.js';
import {
  anchor,
  AA,
  AS,
  AT,
  AX,
  AY,
  EVENT_T,
  HOLED,
  IN_WATER,
  LIMITED,
  MOVING,
  OUT_OF_BOUNDS,
  recordContact,
  RESTING,
  SPEED,
  UX,
  UY,
  X,
  Y,
  ZONE,
  ZONE_STALE,
} from './state.js';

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

/**
 * Nearest wall contact along p + u s, 0 <= s <= sMax, over the cells the path crosses.
 * Ties go to the lower feature id (faces before vertex circles), so the result does not
 * depend on the order cells are visited. Leaves the feature and its contact normal in the
 * world's scratch (hitFeature, hitNormal).
 * @param {import('./world.js').World} w
 * @param {number} px
 * @param {number} py
 * @param {number} ux
 * @param {number} uy
 * @param {number} sMax
 * @returns {number} the distance to the contact, or Infinity
 */
export function nearestWallHit(w, px, py, ux, uy, sMax) {
  const sc = w.scratch;
  const grid = w.wallGrid;
  const it = sc.ray;
  const { seg, segVert, vertXY, vertCap, segCount } = w.walls;
  const r = w.radius;
  const tolLen = w.tolLen;
  const segStamp = sc.segStamp;
  const vertStamp = sc.vertStamp;
  const stamp = nextStamp(w);
  let best = Infinity;
  let bestFeature = -1;
  let bestNx = 0;
  let bestNy = 0;
  rayBegin(grid, it, px, py, ux, uy, sMax);
  let cell;
  while ((cell = rayNext(grid, it)) >= 0) {
    if (it[10] > best) break;
    for (let k = grid.cellStart[cell], end = grid.cellStart[cell + 1]; k < end; k++) {
      const i = grid.cellItems[k];
      if (segStamp[i] === stamp) continue;
      segStamp[i] = stamp;
      const limit = best < sMax ? best : sMax;
      const sFace = faceToi(seg, i, r, tolLen, px, py, ux, uy, limit);
      if (sFace !== NO_HIT && (sFace < best || (sFace === best && i < bestFeature))) {
        const o = i * SEG_STRIDE;
        const side = seg[o + 4] * px + seg[o + 5] * py + seg[o + 6] >= 0 ? 1 : -1;
        best = sFace;
        bestFeature = i;
        bestNx = side * seg[o + 4];
        bestNy = side * seg[o + 5];
      }
      for (let e = 0; e < 2; e++) {
        const v = segVert[2 * i + e];
        if (vertStamp[v] === stamp) continue;
        vertStamp[v] = stamp;
        if (vertCap[v] === 0) continue;
        const vx = vertXY[2 * v];
        const vy = vertXY[2 * v + 1];
        const sCap = capToi(vx, vy, r, px, py, ux, uy, best < sMax ? best : sMax);
        if (sCap === NO_HIT || sCap > best || (sCap === best && segCount + v > bestFeature)) {
          continue;
        }
        if (slidesAlongIncidentFace(w.walls, v, r, tolLen, px, py, ux, uy)) continue;
        // Normal at the contact point: from the vertex to the centre at that moment.
        const mx = px + ux * sCap - vx;
        const my = py + uy * sCap - vy;
        const m = Math.sqrt(mx * mx + my * my);
        const nx = m > 0 ? mx / m : -ux;
        const ny = m > 0 ? my / m : -uy;
        if (!capNormalValid(w.walls, v, nx, ny, w.coneTol)) continue;
        best = sCap;
        bestFeature = segCount + v;
        bestNx = nx;
        bestNy = ny;
      }
    }
    if (it[11] >= best) break;
  }
  sc.hitFeature = bestFeature;
  sc.hitNormal[0] = bestNx;
  sc.hitNormal[1] = bestNy;
  return best;
}

/**
 * Advances the ball by one step, from tStartS to tEndS (shot time, seconds).
 * @param {import('./world.js').World} w
 * @param {Float64Array} st  ball state (state.js)
 * @param {number} tStartS
 * @param {number} tEndS
 * @returns {number} MOVING, or the event that ended the shot (state.js)
 */
export function stepSwept(w, st, tStartS, tEndS) {
  const sc = w.scratch;
  const zg = w.zoneGeometry;
  const tolLen = w.tolLen;
  let t = tStartS;
  let k = w.restitution;
  let contacts = 0;
  for (let piece = 0; piece < MAX_PIECES; piece++) {
    const px = st[X];
    const py = st[Y];
    const s0 = st[SPEED];
    if (s0 === 0) {
      st[EVENT_T] = t;
      return w.cup !== null && insideCup(w.cup, px, py) ? HOLED : RESTING;
    }
    const ux = st[UX];
    const uy = st[UY];
    const tau = tEndS - t;

    // Zones: decide the membership of this piece if it may have changed, and find the next
    // crossing within the distance the ball can cover in the time left (at the smallest
    // deceleration any zone gives).
    let sZone = Infinity;
    if (zg !== null) {
      const aMin = w.rollDecelPerS2 * Math.min(1, w.sandDecelMultiplier);
      const reach = stopsWithin(s0, aMin, tau) ? (0.5 * s0 * s0) / aMin : distanceIn(s0, aMin, tau);
      zoneCrossings(
        zg,
        sc.ray,
        sc.edgeStamp,
        nextStamp(w),
        tolLen,
        px,
        py,
        ux,
        uy,
        reach,
        sc.zoneOut,
      );
      sZone = sc.zoneOut[0];
      if (st[ZONE_STALE] !== 0 || sc.zoneOut[1] !== 0) {
        // A probe strictly between the crossings the piece starts on (within tolLen) and the
        // next one: never on an edge.
        const far = Math.min(sZone, Math.max(reach, 4 * tolLen));
        const probe = tolLen + 0.5 * (far - tolLen);
        st[ZONE] = zoneAt(zg, px + ux * probe, py + uy * probe);
        st[ZONE_STALE] = 0;
        if (st[ZONE] === ZONE_WATER) {
          st[EVENT_T] = t;
          return IN_WATER;
        }
      }
    }
    const a = w.rollDecelPerS2 * (st[ZONE] === ZONE_SAND ? w.sandDecelMultiplier : 1);
    if (a !== st[AA]) anchor(st, t, a);
    // Free flight is measured from the anchor (state.js): sigma0 covered so far.
    const tA = st[AT];
    const sA = st[AS];
    const sigma0 = distanceIn(sA, a, t - tA);

    // The nearest event along the piece; on exact ties the later check loses.
    let s;
    let end;
    if (stopsWithin(sA, a, tEndS - tA)) {
      s = (0.5 * sA * sA) / a - sigma0;
      end = STOP;
    } else {
      s = distanceIn(sA, a, tEndS - tA) - sigma0;
      end = END_OF_STEP;
    }
    if (s < 0) s = 0;
    if (sZone < s) {
      s = sZone;
      end = ZONE_CROSSING;
    }
    if (w.bounds !== null) {
      const sOut = boundsExitDistance(w.bounds, px, py, ux, uy);
      if (sOut < s) {
        s = sOut;
        end = LEAVE_BOUNDS;
      }
    }
    const sWall = nearestWallHit(w, px, py, ux, uy, s);
    if (sWall < s) {
      s = sWall;
      end = WALL;
    }
    if (w.cup !== null) {
      const sCup = cupDistance(w.cup, w.captureSpeed, px, py, ux, uy, s0, a);
      if (sCup <= s) {
        s = sCup;
        end = CUP;
      }
    }

    // Advance exactly to it, from the anchor.
    let sTotal;
    if (end === END_OF_STEP) {
      t = tEndS;
      sTotal = distanceIn(sA, a, tEndS - tA);
    } else if (end === STOP) {
      t = Math.min(tEndS, tA + sA / a);
      sTotal = (0.5 * sA * sA) / a;
    } else {
      sTotal = sigma0 + s;
      t = Math.min(tEndS, tA + timeToCover(sA, a, sTotal));
    }
    st[X] = st[AX] + ux * sTotal;
    st[Y] = st[AY] + uy * sTotal;
    const s1 = end === STOP ? 0 : sA - a * (t - tA);
    st[SPEED] = s1 > 0 ? s1 : 0;

    switch (end) {
      case END_OF_STEP:
        return MOVING;
      case STOP:
        st[EVENT_T] = t;
        return RESTING;
      case ZONE_CROSSING:
        st[ZONE_STALE] = 1;
        break;
      case LEAVE_BOUNDS:
        st[EVENT_T] = t;
        return OUT_OF_BOUNDS;
      case CUP:
        st[SPEED] = 0;
        st[EVENT_T] = t;
        return HOLED;
      default: {
        // WALL: every feature touching the ball here takes part in one impact.
        const n = gatherTouching(
          w,
          st[X],
          st[Y],
          sc.hitFeature,
          sc.hitNormal[0],
          sc.hitNormal[1],
          sc.normals,
        );
        resolveImpact(sc.normals, n, ux, uy, k, sc.impact);
        st[UX] = sc.impact[0];
        st[UY] = sc.impact[1];
        st[SPEED] *= sc.impact[2];
        anchor(st, t, a);
        recordContact(w, t, st[X], st[Y]);
        if (++contacts >= MAX_ELASTIC_CONTACTS) k = 0;
        // The direction changed: a zone edge under the contact point must be re-decided.
        if (zg !== null) st[ZONE_STALE] = 1;
      }
    }
    if (t >= tEndS) return MOVING;
  }
  // Out of work: the ball waits where it is for the rest of the step, so its free flight
  // starts again from here at the end of the step.
  st[LIMITED]++;
  anchor(st, tEndS, st[AA]);
  return MOVING;
}
