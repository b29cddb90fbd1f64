/**
 * Checks on the assembled scene: the tee and the cup lie inside the viewBox,
 * clear of every wall and of each other, the cup is larger than the ball, and
 * neither sits in water. Then warnings from the reachability grid: a gap that
 * lets the ball off the page, a cup no route reaches.
 */
import { distanceToSegment, pointInPolygon, round6 } from './geometry.js';
import { problem, quote } from './problems.js';
import { buildGrid, flood, reaches } from './reach.js';

/** @typedef {import('./problems.js').Problem} Problem */
/** @typedef {{ x: number, y: number, r: number }} Circle */
/** @typedef {{ id: string, segments: number[][] }} Wall */
/** @typedef {{ kind: 'sand' | 'water', id: string, polygon: number[][] }} Zone */

/**
 * @param {{ viewBox: number[], ball: Circle, cup: Circle, walls: Wall[], zones: Zone[],
 *   teeId: string | null, cupId: string | null, reachability?: boolean }} scene  reachability:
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
      if (zone.kind === 'water' && pointInPolygon(circle.x, circle.y, zone.polygon)) {
        errors.push(
          problem('IN_WATER', `${label} at ${at} is inside the water ${quote(zone.id)}.`, id),
        );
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

  const grid = buildGrid(
    walls.flatMap((w) => w.segments),
    viewBox,
    ball.r,
  );
  if (grid) {
    const { steps, escape } = flood(grid, ball.x, ball.y);
    if (escape) {
      warnings.push(
        problem(
          'COURSE_OPEN',
          `The ball can roll from the tee off the page, for example past (${round6(escape.x)}, ${round6(escape.y)}).`,
          null,
        ),
      );
    }
    if (!reaches(grid, steps, cup.x, cup.y, cup.r)) {
      warnings.push(
        problem(
          'CUP_UNREACHABLE',
          'No route at least one ball wide leads from the tee to the cup.',
          scene.cupId,
        ),
      );
    }
  }
  return { errors, warnings };
}
