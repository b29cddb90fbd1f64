/**
 * The fewest strokes: a breadth-first search over resting places, depth by depth. Depth 1 is
 * where the tee scan's shots rest; from the most promising places of each depth (nearest the
 * cup around the walls, distance.js, one per ball-sized cell) a fan of shots is played, and the
 * first that holes ends the search. Penalty shots never join the frontier (they play again
 * from the same place, a stroke later).
 *
 * What it returns is a proof by construction: the shot vectors, replayed from the tee with the
 * game's physics and step, hole the ball in that many strokes (confirmed before it is returned,
 * shooter.js `confirm`; tests/unit/analysis replays every one).
 * Fewer strokes may exist between the aims it tried; it never claims otherwise.
 */
import { aimGrid, aimedAt } from './aim.js';
import { SCAN_OUTCOMES } from './tee-scan.js';

/**
 * @typedef {{ beam: number, directions: number, powers: number, aimedPowers: number }} SearchShape
 *   places tried per depth, and the fan of aims from each (plus aimedPowers straight at the cup)
 */

/**
 * @typedef {object} Place  a resting place the search reached
 * @property {number} x
 * @property {number} y
 * @property {number} strokes  penalties included
 * @property {Array<{ vx: number, vy: number }>} shots  from the tee
 */

/**
 * @param {import('./shooter.js').Shooter} shooter
 * @param {import('./tee-scan.js').TeeScan} scan
 * @param {(x: number, y: number) => number} distance  to the cup around the walls
 * @param {number} maxStrokes
 * @param {SearchShape} shape
 * @returns {{ strokes: number | null, shots: Array<{ vx: number, vy: number }>,
 *   exhausted: boolean }}  exhausted: the budget ran out before an answer
 */
export function fewestStrokes(shooter, scan, distance, maxStrokes, shape) {
  const { aims, outcomes, landings } = scan;
  const holed = SCAN_OUTCOMES.indexOf('holed');
  const rest = SCAN_OUTCOMES.indexOf('rest');
  for (let i = 0; i < outcomes.length; i += 1) {
    if (outcomes[i] === holed && shooter.confirm([shotOf(aims, i)]) === 1) {
      return { strokes: 1, shots: [shotOf(aims, i)], exhausted: false };
    }
  }
  /** @type {Place[]} */
  let frontier = [];
  for (let i = 0; i < outcomes.length; i += 1) {
    if (outcomes[i] !== rest) continue;
    frontier.push({
      x: landings[2 * i],
      y: landings[2 * i + 1],
      strokes: 1,
      shots: [shotOf(aims, i)],
    });
  }
  const fan = aimGrid(shape.directions, shape.powers, 1 / (2 * shape.directions));
  /** Ball-sized cells already expanded, at any depth. */
  const seen = new Set();
  for (let depth = 1; depth < maxStrokes && frontier.length > 0; depth += 1) {
    const places = promising(frontier, distance, shooter.radius, seen, shape.beam);
    /** @type {Place[]} */
    const next = [];
    for (const place of places) {
      for (const aims of [aimedAt(place, shooter.cup, shape.aimedPowers), fan]) {
        for (let i = 0; 2 * i < aims.length; i += 1) {
          const landing = shooter.shoot(place.x, place.y, aims[2 * i], aims[2 * i + 1]);
          if (!landing) return { strokes: null, shots: [], exhausted: true };
          if (landing.outcome === 'holed' && place.strokes + landing.strokes <= maxStrokes) {
            const shots = [...place.shots, shotOf(aims, i)];
            const strokes = shooter.confirm(shots);
            if (strokes !== null) return { strokes, shots, exhausted: false };
            continue;
          }
          if (landing.outcome !== 'rest') continue;
          next.push({
            x: landing.x,
            y: landing.y,
            strokes: place.strokes + 1,
            shots: [...place.shots, shotOf(aims, i)],
          });
        }
      }
    }
    frontier = next;
  }
  return { strokes: null, shots: [], exhausted: false };
}

/**
 * The beam: the places nearest the cup, one per ball-sized cell not expanded before, in order
 * of distance (ties: the order they were found, so the search is the same everywhere).
 * @param {Place[]} frontier
 * @param {(x: number, y: number) => number} distance
 * @param {number} r
 * @param {Set<string>} seen
 * @param {number} beam
 */
function promising(frontier, distance, r, seen, beam) {
  const ranked = frontier
    .map((place, i) => ({ place, i, d: distance(place.x, place.y) }))
    .filter((p) => p.d < Infinity)
    .sort((a, b) => a.d - b.d || a.i - b.i);
  const out = [];
  for (const { place } of ranked) {
    const key = `${Math.floor(place.x / r)},${Math.floor(place.y / r)}`;
    if (seen.has(key)) continue;
    seen.add(key);
    out.push(place);
    if (out.length === beam) break;
  }
  return out;
}

/**
 * @param {Float64Array} aims
 * @param {number} i
 */
function shotOf(aims, i) {
  return { vx: aims[2 * i], vy: aims[2 * i + 1] };
}
