/**
 * The exact event-driven reference for bench/physics.js (and a cross-check in the tests):
 * the model of docs/physics.md solved from event to event with no time step at all, written
 * independently of shared/physics and as plainly as possible: every wall, every zone edge,
 * every event tested by brute force with textbook formulas, no grid, no tolerances beyond
 * skipping the feature just left. It is slow and only handles what the bench scenes contain
 * (no sliding contact, no exactly simultaneous contacts), which is why it is not the solver.
 */

// Bound once: a global lookup per call is slow in VM contexts such as the test runner's.
const { abs, hypot, max, min, sqrt } = Math;

/**
 * @param {{ segments: number[][], radius: number, restitution: number, rollDecelPerS2: number,
 *   captureSpeed?: number, cup?: { x: number, y: number, r: number } | null,
 *   zones?: { kind: string, polygon: number[][] }[], sandDecelMultiplier?: number,
 *   walls?: { segment: number[], restitution?: number, kick?: number, oneWay?: boolean }[],
 *   maxBumperSpeed?: number,
 *   teleports?: { entry: { x: number, y: number, r: number }, exit: { x: number, y: number } }[] }} def
 * @param {{ x: number, y: number, vx: number, vy: number }} shot
 * @param {{ maxTimeS: number, maxEvents?: number }} options
 */
export function referenceShot(def, shot, { maxTimeS, maxEvents = 100000 }) {
  const r = def.radius;
  const zones = def.zones ?? [];
  const sandMult = def.sandDecelMultiplier ?? 4;
  const maxSpeed = def.maxBumperSpeed ?? 1e9;
  // Every wall with its restitution k and kick u (docs/physics.md, "Bumpers"): the plain
  // segments have the world's k and no kick; a wall end takes the largest k and u of the
  // walls that end there.
  const walls = [
    ...def.segments.map((segment) => ({ segment, k: def.restitution, u: 0 })),
    ...(def.walls ?? [])
      .filter((w) => !w.oneWay)
      .map((w) => ({
        segment: w.segment,
        k: w.restitution ?? def.restitution,
        u: w.kick ?? 0,
      })),
  ];
  const endOf = (x, y) => {
    let k = 0;
    let u = 0;
    for (const w of walls) {
      const [x1, y1, x2, y2] = w.segment;
      if ((x1 === x && y1 === y) || (x2 === x && y2 === y)) {
        k = max(k, w.k);
        u = max(u, w.u);
      }
    }
    return { k, u };
  };
  const scale = max(r, ...walls.flatMap((w) => w.segment).map((v) => abs(v)));
  const eps = 1e-12 * scale;
  let px = shot.x;
  let py = shot.y;
  let vx = shot.vx;
  let vy = shot.vy;
  let t = 0;
  const contacts = [];
  const teleports = [];
  const finish = (outcome) => ({ outcome, x: px, y: py, vx, vy, t, contacts, teleports });
  for (let event = 0; event < maxEvents; event++) {
    const s0 = hypot(vx, vy);
    if (s0 === 0) return finish(inCup(def, px, py) ? 'holed' : 'rest');
    const ux = vx / s0;
    const uy = vy / s0;

    // Zone crossings along the whole ray; membership at the midpoint of the first interval.
    const crossings = [];
    for (const zone of zones) {
      const poly = zone.polygon;
      for (let i = 0; i < poly.length; i++) {
        const [ax, ay] = poly[i];
        const [bx, by] = poly[(i + 1) % poly.length];
        const s = raySegment(px, py, ux, uy, ax, ay, bx, by);
        if (s !== null && s > eps) crossings.push(s);
      }
    }
    const firstCrossing = crossings.length ? min(...crossings) : Infinity;
    const probe = Number.isFinite(firstCrossing) ? firstCrossing / 2 : 1;
    const kinds = zones
      .filter((z) => pointInPolygon(z.polygon, px + ux * probe, py + uy * probe))
      .map((z) => z.kind);
    if (kinds.includes('water')) return finish('water');
    const a = def.rollDecelPerS2 * (kinds.includes('sand') ? sandMult : 1);

    // Candidate events, as distances along the ray.
    const timeLeft = maxTimeS - t;
    const sStop = a > 0 ? (s0 * s0) / (2 * a) : Infinity;
    const sTime = a > 0 && timeLeft >= s0 / a ? sStop : s0 * timeLeft - 0.5 * a * timeLeft ** 2;
    let best = min(sStop, sTime);
    let kind = best === sStop ? 'stop' : 'time';
    if (firstCrossing < best) {
      best = firstCrossing;
      kind = 'zone';
    }
    let normal = null;
    let bump = { k: def.restitution, u: 0 };
    let feature = 'face';
    for (const wall of walls) {
      const [x1, y1, x2, y2] = wall.segment;
      const len = hypot(x2 - x1, y2 - y1);
      const tx = (x2 - x1) / len;
      const ty = (y2 - y1) / len;
      for (const side of [1, -1]) {
        // Face: the line offset by r on this side; the ball must approach it.
        const nx = -ty * side;
        const ny = tx * side;
        const closing = -(ux * nx + uy * ny);
        if (closing <= 0) continue;
        const gap = (px - x1) * nx + (py - y1) * ny - r;
        if (gap < -eps) continue;
        const s = gap / closing;
        const lambda = (px + ux * s - x1) * tx + (py + uy * s - y1) * ty;
        if (lambda < 0 || lambda > len) continue;
        if (s > eps && s < best) {
          best = s;
          kind = 'wall';
          normal = [nx, ny];
          bump = wall;
          feature = 'face';
        }
      }
      for (const [ex, ey] of [
        [x1, y1],
        [x2, y2],
      ]) {
        const s = circleHit(px, py, ux, uy, ex, ey, r);
        if (s > eps && s < best) {
          best = s;
          kind = 'wall';
          normal = [(px + ux * s - ex) / r, (py + uy * s - ey) / r];
          bump = endOf(ex, ey);
          feature = 'end';
        }
      }
    }
    if (def.cup) {
      const sCup = cupDistance(def, px, py, ux, uy, s0, a);
      if (sCup <= best) {
        best = sCup;
        kind = 'cup';
      }
    }
    // One-way walls: met only from the side n = (y1 - y2, x2 - x1) / L points to, moving
    // against n: the face offset r along n, and the halves of the end circles on that side.
    for (const wall of def.walls ?? []) {
      if (!wall.oneWay) continue;
      const [x1, y1, x2, y2] = wall.segment;
      const len = hypot(x2 - x1, y2 - y1);
      const tx = (x2 - x1) / len;
      const ty = (y2 - y1) / len;
      const nx = -ty;
      const ny = tx;
      const closing = -(ux * nx + uy * ny);
      if (closing <= 0) continue;
      const d0 = (px - x1) * nx + (py - y1) * ny;
      if (d0 <= 0) continue;
      const bumpOf = { k: wall.restitution ?? def.restitution, u: wall.kick ?? 0 };
      const sFace = max(0, (d0 - r) / closing);
      const lambda = (px + ux * sFace - x1) * tx + (py + uy * sFace - y1) * ty;
      if (lambda >= 0 && lambda <= len) {
        if (sFace < best && (sFace > eps || d0 <= r)) {
          best = sFace;
          kind = 'wall';
          normal = [nx, ny];
          bump = bumpOf;
          feature = 'face';
        }
        continue;
      }
      for (const [ex, ey] of [
        [x1, y1],
        [x2, y2],
      ]) {
        const s = circleHit(px, py, ux, uy, ex, ey, r);
        // Only the half of the end circle on the side n points to.
        const cx = px + ux * s - ex;
        const cy = py + uy * s - ey;
        if (s > eps && s < best && cx * nx + cy * ny > 0) {
          best = s;
          kind = 'wall';
          normal = [cx / r, cy / r];
          bump = bumpOf;
          feature = 'end';
        }
      }
    }
    // Teleporters: the first entry into an entry circle from outside (docs/physics.md).
    let through = null;
    for (const tp of def.teleports ?? []) {
      const { x, y, r: R } = tp.entry;
      const mx = px - x;
      const my = py - y;
      const c = mx * mx + my * my - R * R;
      if (c < -eps * R) continue; // inside: it has to leave first
      const b = mx * ux + my * uy;
      const disc = b * b - c;
      if (b >= 0 || disc <= 0) continue;
      const s = max(0, -b - sqrt(disc));
      if (s < best) {
        best = s;
        kind = 'teleport';
        through = tp;
      }
    }

    // Advance.
    const dt =
      kind === 'stop'
        ? s0 / a
        : kind === 'time'
          ? timeLeft
          : a > 0
            ? (s0 - sqrt(max(0, s0 * s0 - 2 * a * best))) / a
            : best / s0;
    px += ux * best;
    py += uy * best;
    t += dt;
    const s1 = kind === 'stop' ? 0 : max(0, s0 - a * dt);
    vx = ux * s1;
    vy = uy * s1;
    if (kind === 'stop') return finish(inCup(def, px, py) ? 'holed' : 'rest');
    if (kind === 'time') return finish('timeout');
    if (kind === 'cup') {
      vx = 0;
      vy = 0;
      return finish('holed');
    }
    if (kind === 'teleport') {
      px = through.exit.x;
      py = through.exit.y;
      teleports.push({ t, x: px, y: py });
      continue;
    }
    if (kind === 'wall') {
      // v' = v - (1 + k)(v . n) n + u n, at most maxBumperSpeed fast.
      const [nx, ny] = /** @type {number[]} */ (normal);
      const vn = vx * nx + vy * ny;
      vx += -(1 + bump.k) * vn * nx + bump.u * nx;
      vy += -(1 + bump.k) * vn * ny + bump.u * ny;
      const speed = hypot(vx, vy);
      if (speed > maxSpeed) {
        vx *= maxSpeed / speed;
        vy *= maxSpeed / speed;
      }
      contacts.push({ t, x: px, y: py, vx, vy, feature });
    }
  }
  return finish('events');
}

/**
 * Distance along the ray p + u s to where the centre first comes within r of the point e,
 * moving towards it; Infinity if it never does.
 */
function circleHit(px, py, ux, uy, ex, ey, r) {
  const mx = px - ex;
  const my = py - ey;
  const b = mx * ux + my * uy;
  const disc = b * b - (mx * mx + my * my - r * r);
  if (b >= 0 || disc <= 0) return Infinity;
  return -b - sqrt(disc);
}

/** Distance along the ray to the segment (a point crossing), or null. */
function raySegment(px, py, ux, uy, ax, ay, bx, by) {
  const ex = bx - ax;
  const ey = by - ay;
  const denom = ux * ey - uy * ex;
  if (denom === 0) return null;
  const qx = ax - px;
  const qy = ay - py;
  const s = (qx * ey - qy * ex) / denom;
  const l = (qx * uy - qy * ux) / denom;
  return l >= 0 && l <= 1 ? s : null;
}

function pointInPolygon(poly, x, y) {
  let inside = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const [xi, yi] = poly[i];
    const [xj, yj] = poly[j];
    if (yi > y !== yj > y && x < xi + ((y - yi) * (xj - xi)) / (yj - yi)) inside = !inside;
  }
  return inside;
}

function inCup(def, x, y) {
  return !!def.cup && hypot(x - def.cup.x, y - def.cup.y) <= def.cup.r;
}

function cupDistance(def, px, py, ux, uy, s0, a) {
  const cup = def.cup;
  const mx = px - cup.x;
  const my = py - cup.y;
  const b = mx * ux + my * uy;
  const disc = b * b - (mx * mx + my * my - cup.r * cup.r);
  if (disc < 0) return Infinity;
  const sIn = max(0, -b - sqrt(disc));
  const sOut = -b + sqrt(disc);
  if (sOut < 0) return Infinity;
  const cap = def.captureSpeed ?? 0;
  let s = sIn;
  if (s0 > cap) {
    if (!(a > 0)) return Infinity;
    s = max(s, (s0 * s0 - cap * cap) / (2 * a));
  }
  return s <= sOut ? s : Infinity;
}
