/**
 * The modelled player: a good amateur who sees the hole whole but cannot play exactly what they
 * aim (aim.js PLAYER_MODEL: 2° and 5 %). At each resting place they choose the aim that is best
 * on average under their own error, then play it with a fresh error. Played to the cup (or the
 * cap) many times, from the same seed, it gives the expected strokes with a confidence interval.
 *
 * The choice, at a place (remembered for its ball-sized square, so later rounds that come to
 * rest there play the same aim): a fan of aims (and aims straight at the cup) is played once without
 * error, each landing valued by its strokes plus what is left from where it rests (`left`:
 * 1 + distance around the walls / LEFT_PER_STROKE_RADII ball radii, or 0 in the cup); the best few are each
 * played `samples` times with error, and the best mean wins. The value `left` only ranks aims;
 * the strokes counted are the ones actually played.
 */
import { aimedAt, aimGrid, playedShot } from './aim.js';

/** Ball radii of distance that the ranking counts as one more stroke. */
export const LEFT_PER_STROKE_RADII = 80;

/**
 * @typedef {{ rounds: number, directions: number, powers: number, aimedPowers: number,
 *   finalists: number, samples: number }} PlayerShape
 *   rounds played (each from the tee to the cup or the cap); the fan of aims tried at a place
 *   (plus aimedPowers straight at the cup); the aims then played with error, and how often each
 */

/** 1.96: the two-sided 95 % point of the normal, for the interval of the mean. */
const Z95 = 1.959963984540054;

/**
 * @param {import('./shooter.js').Shooter} shooter
 * @param {(x: number, y: number) => number} distance  to the cup around the walls
 * @param {import('./random.js').Random} random
 * @param {number} maxStrokes  the cap: a round ends there
 * @param {PlayerShape} shape
 * @returns {{ mean: number, low: number, high: number, rounds: number,
 *   best: Array<{ vx: number, vy: number }> | null } | null}  null when the budget ran out
 *   before a single round; best: the shots of the first round that holed in the fewest strokes
 *   with no penalty, as played (errors included), a proof like fewest.js's
 */
export function expectedStrokes(shooter, distance, random, maxStrokes, shape) {
  const perStroke = LEFT_PER_STROKE_RADII * shooter.radius;
  const fan = aimGrid(shape.directions, shape.powers);
  const played = new Float64Array(2);
  /**
   * The chosen aim per ball-sized square of the hole: a player who has been there before plays
   * the aim they chose then (the tee's is chosen once for every round).
   */
  const chosen = new Map();
  const r = shooter.radius;
  /** @param {import('./shooter.js').Landing} l */
  const value = (l) => l.strokes + (l.outcome === 'holed' ? 0 : 1 + distance(l.x, l.y) / perStroke);

  /**
   * @param {number} x
   * @param {number} y
   * @returns {[number, number] | null}  null when the budget ran out
   */
  const choose = (x, y) => {
    const key = `${Math.floor(x / r)},${Math.floor(y / r)}`;
    const known = chosen.get(key);
    if (known) return known;
    /** @type {Array<{ vx: number, vy: number, v: number, i: number }>} */
    const tried = [];
    for (const aims of [aimedAt({ x, y }, shooter.cup, shape.aimedPowers), fan]) {
      for (let i = 0; 2 * i < aims.length; i += 1) {
        const l = shooter.shoot(x, y, aims[2 * i], aims[2 * i + 1]);
        if (!l) return null;
        tried.push({ vx: aims[2 * i], vy: aims[2 * i + 1], v: value(l), i: tried.length });
      }
    }
    tried.sort((a, b) => a.v - b.v || a.i - b.i);
    let best = null;
    let bestMean = Infinity;
    for (const aim of tried.slice(0, shape.finalists)) {
      let sum = 0;
      for (let s = 0; s < shape.samples; s += 1) {
        playedShot(aim.vx, aim.vy, random, played);
        const l = shooter.shoot(x, y, played[0], played[1]);
        if (!l) return null;
        sum += value(l);
      }
      if (sum / shape.samples < bestMean) {
        bestMean = sum / shape.samples;
        best = /** @type {[number, number]} */ ([aim.vx, aim.vy]);
      }
    }
    if (best) chosen.set(key, best);
    return best;
  };

  const scores = [];
  /** @type {Array<{ vx: number, vy: number }> | null} */
  let best = null;
  for (let round = 0; round < shape.rounds; round += 1) {
    let x = shooter.tee.x;
    let y = shooter.tee.y;
    let strokes = 0;
    let spent = false;
    let clean = true;
    /** @type {Array<{ vx: number, vy: number }>} */
    const shots = [];
    while (strokes < maxStrokes) {
      const aim = choose(x, y);
      if (!aim) {
        spent = true;
        break;
      }
      playedShot(aim[0], aim[1], random, played);
      const l = shooter.shoot(x, y, played[0], played[1]);
      if (!l) {
        spent = true;
        break;
      }
      shots.push({ vx: played[0], vy: played[1] });
      strokes += l.strokes;
      if (l.strokes > 1) clean = false;
      if (l.outcome === 'holed') {
        if (clean && strokes <= maxStrokes && (!best || strokes < best.length)) best = shots;
        break;
      }
      x = l.x;
      y = l.y;
    }
    if (spent) break;
    scores.push(Math.min(strokes, maxStrokes));
  }
  if (scores.length === 0) return null;
  const n = scores.length;
  const mean = scores.reduce((a, b) => a + b, 0) / n;
  const variance = n > 1 ? scores.reduce((a, b) => a + (b - mean) * (b - mean), 0) / (n - 1) : 0;
  const half = (Z95 * Math.sqrt(variance)) / Math.sqrt(n);
  return {
    mean,
    low: Math.max(1, mean - half),
    high: Math.min(maxStrokes, mean + half),
    rounds: n,
    best,
  };
}
