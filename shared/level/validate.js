/**
 * Checks on the assembled scene: the tee and the cup lie inside the viewBox,
 * clear of every wall and of each other, the cup is larger than the ball, and
 * neither sits in water. Then the route checks (reach.js), which only claim what
 * they prove: a gap that lets the ball off the page (a warning: it may be on
 * purpose), a cup no route reaches (an error: the hole cannot be finished), and,
 * when they cannot decide, a warning that says so.
 */
import { distanceToSegment, pointInPolygon, round6 } from './geometry.js';
import { problem, quote } from './problems.js';
import { checkRoutes, routeScene } from './reach.js';
import { ZONE_KIND } from '../zone-kinds.js';

/** @typedef {import('./problems.js').Problem} Problem */
/** @typedef {{ x: number, y: number, r: number }} Circle */
/** @typedef {{ id: string, segments: number[][] }} Wall */
/** @typedef {{ kind: string, id: string, polygon: number[][] }} Zone  kind: shared/zone-kinds.js */

/**
 * @param {{ viewBox: number[], ball: Circle, cup: Circle, walls: Wall[], zones: Zone[],
 *   teeId: string | null, cupId: string | null, reachability?: boolean,
 *   teleports?: import('./teleports.js').LevelTeleport[] }} scene  reachability:
 *   whether to run the grid checks (skipped when other errors make them meaningless)
 * @returns {{ errors: Problem[], warnings: Problem[] }}
 */
export function validatePlacement(scene) {
  const { viewBox, ball, cup, walls, zones } = scene;
  /** @type {Problem[]} */
  const errors = [];
  /** @type {Problem[]} */
  const warnings = [];
  const [vx, vy, vw, vh] = viewBox;
  const things = [
    { name: 'tee', circle: ball, id: scene.teeId },
    { name: 'cup', circle: cup, id: scene.cupId },
  ];
  for (const { name, circle, id } of things) {
    const at = `(${circle.x}, ${circle.y}) with radius ${circle.r}`;
    const label = `The ${name} circle${id ? ` ${quote(id)}` : ''}`;
    if (
      circle.x - circle.r < vx ||
      circle.y - circle.r < vy ||
      circle.x + circle.r > vx + vw ||
      circle.y + circle.r > vy + vh
    ) {
      errors.push(
        problem(
          'OUTSIDE_VIEWBOX',
          `${label} at ${at} is not entirely inside the page (viewBox ${viewBox.join(' ')}).`,
          id,
        ),
      );
    }
    let nearest = null;
    for (const wall of walls) {
      for (const s of wall.segments) {
        const d = distanceToSegment(circle.x, circle.y, s);
        if (d < circle.r && (!nearest || d < nearest.d)) nearest = { d, wall };
      }
    }
    if (nearest) {
      errors.push(
        problem(
          'OVERLAPS_WALL',
          `${label} at ${at} overlaps the wall ${quote(nearest.wall.id)}: its centre is ${round6(nearest.d)} from the wall line.`,
          id,
        ),
      );
    }
    for (const zone of zones) {
      // The tee and the cup must be clear of every zone that ends a shot (keepClear).
      if (ZONE_KIND[zone.kind]?.keepClear && pointInPolygon(circle.x, circle.y, zone.polygon)) {
        errors.push(
          problem(
            'IN_WATER',
            `${label} at ${at} is inside the ${zone.kind} ${quote(zone.id)}.`,
            id,
          ),
        );
      }
    }
  }
  // A teleporter's exit must leave the ball somewhere it can be (shared/physics/teleports.js).
  for (const tp of scene.teleports ?? []) {
    const { x, y } = tp.exit;
    const label = `The exit ${quote(tp.exitId)} of the teleporter ${quote(tp.id)} at (${x}, ${y})`;
    const blocked = (/** @type {string} */ why) =>
      errors.push(problem('TELEPORT_EXIT_BLOCKED', `${label} ${why}.`, tp.id));
    for (const wall of walls) {
      const d = Math.min(...wall.segments.map((s) => distanceToSegment(x, y, s)));
      if (d < ball.r) {
        blocked(
          `is ${round6(d)} from the wall ${quote(wall.id)}, closer than the ball's radius ${ball.r}`,
        );
        break;
      }
    }
    for (const other of scene.teleports ?? []) {
      const e = other.entry;
      if ((x - e.x) ** 2 + (y - e.y) ** 2 <= e.r * e.r) {
        blocked(`is inside the entry circle of the teleporter ${quote(other.id)}`);
      }
    }
    for (const zone of zones) {
      if (ZONE_KIND[zone.kind]?.keepClear && pointInPolygon(x, y, zone.polygon)) {
        blocked(`is inside the ${zone.kind} ${quote(zone.id)}`);
      }
    }
  }
  if (!(cup.r > ball.r)) {
    errors.push(
      problem(
        'CUP_TOO_SMALL',
        `The cup's radius (${cup.r}) must be larger than the ball's (${ball.r}, the tee circle's radius).`,
        scene.cupId,
      ),
    );
  }
  const gap = Math.sqrt((ball.x - cup.x) ** 2 + (ball.y - cup.y) ** 2);
  if (gap < ball.r + cup.r) {
    errors.push(
      problem(
        'TEE_ON_CUP',
        `The tee and the cup overlap (their centres are ${round6(gap)} apart).`,
        scene.teeId,
      ),
    );
  }
  if (errors.length > 0 || scene.reachability === false) return { errors, warnings };

  // One-way walls close a way in one direction only: the way off the page is looked for with
  // them as walls, and the cup without them, so that neither claim is ever false.
  const twoWay = walls.filter((w) => !(/** @type {any} */ (w).oneWay));
  const closed = checkRoutes(routeScene({ viewBox, ball, cup, walls, zones }));
  const routes =
    twoWay.length === walls.length
      ? closed
      : {
          ...checkRoutes(routeScene({ viewBox, ball, cup, walls: twoWay, zones })),
          open: closed.open,
          escape: closed.escape,
        };
  if (routes.open === 'yes' && routes.escape) {
    warnings.push(
      problem(
        'COURSE_OPEN',
        `The ball can roll from the tee off the page, for example near (${round6(routes.escape.x)}, ${round6(routes.escape.y)}).`,
        null,
      ),
    );
  }
  if (routes.cup === 'no' && (scene.teleports ?? []).length > 0) {
    // The route checker does not follow teleporters: a cup behind one is not an error.
    warnings.push(
      problem(
        'REACH_UNCHECKED',
        'The checker could not tell whether the ball can reach the cup: no way without a teleporter leads there, and it does not follow teleporters.',
        scene.cupId,
      ),
    );
  } else if (routes.cup === 'no') {
    errors.push(
      problem(
        'CUP_UNREACHABLE',
        'The ball cannot reach the cup: every way from the tee is closed by walls or water, or narrower than the ball.',
        scene.cupId,
      ),
    );
  }
  const undecided = [
    routes.open === 'unknown' ? 'whether the ball can roll off the page' : null,
    routes.cup === 'unknown' ? 'whether it can reach the cup' : null,
  ].filter(Boolean);
  if (undecided.length > 0) {
    let segments = 0;
    let length = 0;
    for (const w of walls) {
      for (const [x1, y1, x2, y2] of w.segments) {
        segments += 1;
        length += Math.sqrt((x2 - x1) ** 2 + (y2 - y1) ** 2);
      }
    }
    // reach.js: on its finest grid (cell c) the answer stays open for passages within about
    // 2.5 c of the ball's width.
    const why =
      routes.unknownBecause === 'narrow' && routes.cell !== null
        ? `a gap or passage is within about ${round6(Math.ceil(25 * routes.cell) / 10)} units of the ball's width (${round6(2 * ball.r)}), too close to call (or water shapes only just meet)`
        : `the walls (${segments} segments, ${Math.round(length / ball.r)} ball radii long) or the page (${Math.round(vw / ball.r)} × ${Math.round(vh / ball.r)} ball radii) are too large to check in time`;
    warnings.push(
      problem(
        'REACH_UNCHECKED',
        `The checker could not tell ${undecided.join(', nor ')}: ${why}.`,
        null,
      ),
    );
  }
  return { errors, warnings };
}
