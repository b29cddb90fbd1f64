/**
 * The analysis plays shots as the server does: the hole's physics from holePhysics
 * (shared/game/world.js), the swept solver, the game's time limit and penalties
 * (shared/game/scoring.js). It explores at a coarser step than the game's, EXPLORE_DT_S: the
 * swept solver is exact within a step, so the step only sets how often the path is sampled,
 * and the outcomes are the game's (docs/bench/analysis.md compares the two on every built-in
 * hole: no outcome differs, and the ends agree within 2e-11 of its size). Whatever the
 * analysis reports as a proof (the hole in one's shot, the fewest strokes' shots) is replayed
 * with the game's own step first (`confirm`), and only reported if the game holes it too.
 *
 * It counts what it simulates against a budget of work, measured in simulated steps, never
 * in wall-clock time, so that the analysis stops at the same shot on every machine and its
 * result is the same everywhere.
 */
import { holePhysics } from '../game/world.js';
import { scoreShot } from '../game/scoring.js';
import { createWorld, simulateShot } from '../physics/index.js';

/**
 * The step of the shots that explore, seconds: the coarsest the physics' tests hold to the
 * independent references (tests/unit/physics), a quarter of the game's 1/120 s.
 */
export const EXPLORE_DT_S = 1 / 30;

/**
 * Work of a shot, in units of a step of the game's dt on flat felt: a simulated step counts as
 * the game's steps it covers. A step on a hole with slopes costs up to about thirty times as
 * much (the curve is solved in closed form, with its events: docs/bench/analysis.md), and a
 * shot has a fixed cost besides its steps.
 */
export const WORK = Object.freeze({ step: 1, slopeStep: 32, shot: 40 });

/**
 * @typedef {object} Landing  where one shot leaves the ball, by the game's rules
 * @property {'rest' | 'holed' | 'water' | 'out' | 'timeout'} outcome
 * @property {number} x  where the next shot starts (back at the start after a penalty)
 * @property {number} y
 * @property {number} strokes  this stroke and its penalty strokes
 * @property {number} endX  where the ball ended (in the water, off the page: not where it
 *   plays from)
 * @property {number} endY
 */

/**
 * @typedef {object} Shooter
 * @property {import('../game/world.js').HolePhysics} hole  the level's physics (holePhysics)
 * @property {{ x: number, y: number }} tee
 * @property {{ x: number, y: number, r: number }} cup
 * @property {number} radius  the ball's
 * @property {(x: number, y: number, vx: number, vy: number) => Landing | null} shoot
 *   a shot vector (length at most 1, as the protocol's) from (x, y); null once the work
 *   budget is spent
 * @property {(shots: Array<{ vx: number, vy: number }>) => number | null} confirm  the
 *   strokes in which the shots, played from the tee one after the other with the game's own
 *   step, hole the ball with no penalty stroke; null when they do not (always played, so a
 *   proof is checked even when the budget is spent, and counted as work)
 * @property {() => number} shots  simulated so far
 * @property {() => number} work   spent so far
 * @property {() => boolean} spent
 * @property {(limit: number) => void} limitWork  a lower ceiling for what follows (a phase's
 *   share), never above the whole budget
 */

/**
 * @param {import('../game/world.js').LoadedLevel} level  a valid loadLevel result
 * @param {{ work: number, deadline?: number, now?: () => number }} budget  deadline: a time
 *   (ms, on `now`'s clock) after which no more shots are played, whatever work is left: a guard
 *   for a hole far costlier per step than any measured, so a server's level job never runs out
 *   of time; the analysis is then cut short where the clock says, and may differ between
 *   machines (it never triggers on the holes of docs/bench/analysis.md)
 * @returns {Shooter}
 */
export function createShooter(level, budget) {
  const hole = holePhysics(level);
  const world = createWorld(hole.world);
  const slopes = hole.world.zones.some((z) => z.g !== undefined);
  const perGameStep = slopes ? WORK.slopeStep : WORK.step;
  const exploreDtS = Math.max(hole.dtS, EXPLORE_DT_S);
  const explore = { dtS: exploreDtS, maxTimeS: hole.maxTimeS };
  const game = { dtS: hole.dtS, maxTimeS: hole.maxTimeS };
  /** Work of one step at each dt: the game's steps it covers. */
  const exploreStepWork = (perGameStep * exploreDtS) / hole.dtS;
  const shot = { x: 0, y: 0, vx: 0, vy: 0 };
  const total = budget.work;
  const deadline = budget.deadline ?? Infinity;
  const now = budget.now ?? (() => globalThis.performance.now());
  let ceiling = total;
  /** The deadline has passed: no more shots. */
  let late = false;
  let work = 0;
  let shots = 0;
  /**
   * One shot vector from (x, y) at a step, counted.
   * @param {number} x
   * @param {number} y
   * @param {number} vx
   * @param {number} vy
   * @param {{ dtS: number, maxTimeS: number }} options
   * @param {number} stepWork  the work of one of its steps
   */
  const play = (x, y, vx, vy, options, stepWork) => {
    shot.x = x;
    shot.y = y;
    shot.vx = vx * hole.maxShotSpeed;
    shot.vy = vy * hole.maxShotSpeed;
    const result = simulateShot(world, shot, options);
    shots += 1;
    work += WORK.shot + stepWork * result.steps;
    return result;
  };
  return {
    hole,
    tee: hole.tee,
    cup: { x: level.cup.x, y: level.cup.y, r: level.cup.r },
    radius: level.ball.r,
    shoot(x, y, vx, vy) {
      if (work >= ceiling || late) return null;
      if (deadline < Infinity && (shots & 31) === 0 && now() > deadline) {
        late = true;
        return null;
      }
      const result = play(x, y, vx, vy, explore, exploreStepWork);
      const score = scoreShot({ strokes: 1, maxStrokes: Infinity, outcome: result.outcome });
      const back = score.backToStart;
      return {
        outcome: result.outcome,
        x: back ? x : result.x,
        y: back ? y : result.y,
        strokes: score.strokes,
        endX: result.x,
        endY: result.y,
      };
    },
    confirm(list) {
      let x = hole.tee.x;
      let y = hole.tee.y;
      for (const [i, { vx, vy }] of list.entries()) {
        const result = play(x, y, vx, vy, game, perGameStep);
        if (result.outcome === 'holed') return i === list.length - 1 ? list.length : null;
        if (result.outcome !== 'rest') return null;
        x = result.x;
        y = result.y;
      }
      return null;
    },
    shots: () => shots,
    work: () => work,
    spent: () => late || work >= ceiling,
    limitWork(limit) {
      ceiling = Math.min(total, limit);
    },
  };
}
