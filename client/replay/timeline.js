/**
 * A replay's timeline: every ball of a hole at any moment of it, as the replay page plays
 * it back (pure: data in, data out). Times are seconds from the hole's start.
 *
 * The replay keeps no positions, only each shot's hole tick and velocity (shared/game/replay),
 * so the timeline simulates the shots again, through verifyReplay (which knows where each
 * shot starts: the tee, the previous end, or the shot's own start again after water or out
 * of bounds) and keeps each shot's recorded trajectory on the way. Then:
 *   - a shot is hit at `shot.tick * hole.dtS` (the Match's hole ticks) and the ball follows
 *     its trajectory (client/course/playback.js) until the simulation's end, `t` later;
 *   - between two shots the ball rests where the last one left it: its end, or its start
 *     again when scoreShot says `backToStart` (water, out of bounds);
 *   - a stroke counts when the shot is hit, its penalty (and the cap) when it ends, as the
 *     Match counts them (scoreShot);
 *   - the timeline ends when the last shot does, and there the stored results stand (a
 *     player who ran out of time scored the cap, which no shot says).
 * A later shot of the same ball takes over from an earlier one even if that one had not
 * quite ended (the server's clock rounds to whole milliseconds, the ticks down to a step).
 *
 * With `maxIdleS`, a stretch in which no ball moves lasts at most that long: a hole may last
 * hours (no limit runs until someone holes out), and a viewer wants the shots, not the
 * waiting. Only the waiting is cut, never a rolling ball, so shots that overlapped still do;
 * each shot keeps its hole time as `holeS`.
 */
import { verifyReplay } from '@shared/game/replay/verify.js';
import { scoreShot } from '@shared/game/scoring.js';
import { plural } from '@shared/plural.js';
import { createPlayback, sampleAt } from '../course/playback.js';

/**
 * @typedef {{ x: number, y: number }} Point
 * @typedef {(start: Point, velocity: { vx: number, vy: number }, startTick?: number) =>
 *   { x: number, y: number, t: number, outcome: string, hash?: string,
 *     trajectory?: Float64Array | number[] }} Simulate
 *   one shot simulated to its end with `record: true` (client/game/replay.js createHoleReplay),
 *   from hole tick startTick (the movers' clock; 0 by default)
 */

/**
 * @typedef {object} TimelineShot
 * @property {number} index
 * @property {string} playerId
 * @property {number} holeS      when it was hit (s from the hole's start)
 * @property {number} startS     when it is hit in the playback (holeS, less the waiting cut)
 * @property {number} endS       when its simulation ends in the playback
 * @property {Point} start
 * @property {Point} end         where the simulation ended
 * @property {Point} rest        where the ball then rests: `end`, or `start` after a penalty
 * @property {string} outcome    the simulation's
 * @property {string | null} hash  the simulation's state hash
 * @property {{ outcome: string, hash: string | null }} stored  what the server's replay says
 * @property {boolean} ok        outcome and hash as stored
 * @property {number} strokes    the player's strokes once it ended (penalty and cap included)
 * @property {number} penalty
 * @property {string | null} status  the hole status it ended with (holed, capped) or null
 */

/**
 * @typedef {object} BallPosition
 * @property {string} playerId
 * @property {number} x
 * @property {number} y
 * @property {boolean} moving  on a shot's trajectory at that moment
 * @property {boolean} holed   in the cup
 */

/**
 * @typedef {object} Timeline
 * @property {number} durationS  when the last shot ended (0 without shots)
 * @property {Array<{ playerId: string, name: string, color: string }>} balls  in the replay's order
 * @property {TimelineShot[]} shots  in the order they were hit
 * @property {{ ok: boolean, firstMismatch: number | null,
 *   scores: ReturnType<typeof verifyReplay>['scores'] }} verified  verifyReplay's verdict
 * @property {(tS: number) => BallPosition[]} positionsAt  every ball, in `balls` order
 * @property {(tS: number) => Map<string, { strokes: number, status: string | null }>} scoresAt
 *   every player's strokes and hole status at that moment; the stored results at the end
 * @property {() => BallPosition[]} finalPositions  where every ball ends (= positionsAt(durationS))
 * @property {(tS: number) => number} holeTimeAt  the hole time (s from the hole's start: the
 *   movers' clock) at playback time tS; with the waiting cut, it jumps forward by each cut in
 *   the middle of the stretch it shortened, while no ball moves
 */

/**
 * When each shot is hit in a playback in which no stretch without a moving ball lasts more
 * than `maxIdleS` (pure), and where the playback skips hole time: each cut, at the middle of
 * the stretch it shortened, with the hole time cut so far from there on.
 * @param {Array<{ startS: number, durationS: number }>} shots  in the order they were hit
 * @param {number} maxIdleS
 * @returns {{ starts: number[], cuts: Array<{ atS: number, cutS: number }> }}  starts: each
 *   shot's start in the playback; cuts: in playback time order
 */
export function withIdleCut(shots, maxIdleS) {
  let busyUntilS = 0; // hole time until which some ball moves
  let cutS = 0; // the waiting cut so far
  /** @type {Array<{ atS: number, cutS: number }>} */
  const cuts = [];
  const starts = shots.map(({ startS, durationS }) => {
    if (startS - busyUntilS > maxIdleS) {
      cuts.push({
        atS: busyUntilS - cutS + maxIdleS / 2,
        cutS: startS - busyUntilS - maxIdleS + cutS,
      });
      cutS += startS - busyUntilS - maxIdleS;
    }
    busyUntilS = Math.max(busyUntilS, startS + durationS);
    return startS - cutS;
  });
  return { starts, cuts };
}

/**
 * @param {import('@shared/game/replay/replay.js').HoleReplay} replay  checked (replayProblem)
 * @param {Simulate} simulate  in the replay's level (its hash checked) with its hole parameters
 * @param {{ maxIdleS?: number }} [options]  the longest stretch without a moving ball
 *   (none by default: the hole's own pace)
 * @returns {Timeline}
 */
export function buildTimeline(replay, simulate, { maxIdleS = Infinity } = {}) {
  const { tee, dtS } = replay.hole;
  /** @type {Array<ReturnType<Simulate>>} */
  const results = [];
  // verifyReplay simulates every shot once, in order, from where its ball then was; the
  // trajectories are kept as it goes (its own options ask for none: `simulate` records).
  const verified = verifyReplay(replay, null, (_world, state, options) => {
    const result = simulate(
      { x: state.x, y: state.y },
      { vx: state.vx, vy: state.vy },
      options.startTick,
    );
    if (!result.trajectory) throw new TypeError('simulate must record the trajectory');
    results.push(result);
    return result;
  });
  if (results.length !== replay.shots.length) {
    throw new Error(
      `simulated ${results.length} of the replay's ${plural(replay.shots.length, 'shot')}`,
    );
  }

  /** @type {Map<string, { strokes: number, shots: TimelineShot[], playbacks: import('../course/playback.js').Playback[] }>} */
  const byPlayer = new Map(
    replay.players.map((p) => [p.id, { strokes: 0, shots: [], playbacks: [] }]),
  );
  const { starts, cuts } = withIdleCut(
    replay.shots.map((shot, i) => ({ startS: shot.tick * dtS, durationS: results[i].t })),
    maxIdleS,
  );
  /** @type {TimelineShot[]} */
  const shots = verified.shots.map((v, index) => {
    const stored = replay.shots[index];
    const result = results[index];
    const player = /** @type {NonNullable<ReturnType<typeof byPlayer.get>>} */ (
      byPlayer.get(v.playerId)
    );
    const score = scoreShot({
      strokes: player.strokes + 1,
      maxStrokes: replay.maxStrokes,
      outcome: v.outcome,
    });
    player.strokes = score.strokes;
    const startS = starts[index];
    /** @type {TimelineShot} */
    const shot = {
      index,
      playerId: v.playerId,
      holeS: stored.tick * dtS,
      startS,
      endS: startS + result.t,
      start: v.start,
      end: v.end,
      rest: score.backToStart ? v.start : v.end,
      outcome: v.outcome,
      hash: v.hash,
      stored: { outcome: stored.outcome, hash: stored.hash },
      ok: v.ok,
      strokes: score.strokes,
      penalty: score.penalty,
      status: score.status,
    };
    player.shots.push(shot);
    player.playbacks.push(createPlayback(/** @type {any} */ (result.trajectory), 0));
    return shot;
  });
  const durationS = shots.reduce((end, shot) => Math.max(end, shot.endS), 0);
  const stored = new Map(replay.results.map((r) => [r.playerId, r]));

  /**
   * The last shot of a player hit at or before tS (-1: none yet).
   * @param {TimelineShot[]} list
   * @param {number} tS
   */
  const lastHit = (list, tS) => {
    let i = -1;
    while (i + 1 < list.length && list[i + 1].startS <= tS) i++;
    return i;
  };

  /** @param {number} tS */
  function positionsAt(tS) {
    return replay.players.map((p) => {
      const { shots: list, playbacks } =
        /** @type {NonNullable<ReturnType<typeof byPlayer.get>>} */ (byPlayer.get(p.id));
      const i = lastHit(list, tS);
      if (i < 0) return { playerId: p.id, x: tee.x, y: tee.y, moving: false, holed: false };
      const shot = list[i];
      if (tS < shot.endS) {
        const at = sampleAt(playbacks[i], tS - shot.startS);
        return { playerId: p.id, x: at.x, y: at.y, moving: true, holed: false };
      }
      const holed = shot.outcome === 'holed';
      return { playerId: p.id, x: shot.rest.x, y: shot.rest.y, moving: false, holed };
    });
  }

  /** @param {number} tS */
  function scoresAt(tS) {
    /** @type {Map<string, { strokes: number, status: string | null }>} */
    const scores = new Map();
    for (const p of replay.players) {
      const final = stored.get(p.id);
      if (tS >= durationS && final) {
        scores.set(p.id, { strokes: final.strokes, status: final.status });
        continue;
      }
      const list = /** @type {NonNullable<ReturnType<typeof byPlayer.get>>} */ (byPlayer.get(p.id))
        .shots;
      const i = lastHit(list, tS);
      if (i < 0) scores.set(p.id, { strokes: 0, status: null });
      else if (tS >= list[i].endS) {
        scores.set(p.id, { strokes: list[i].strokes, status: list[i].status });
      } else {
        // Hit, not ended: the stroke counts, its penalty not yet.
        scores.set(p.id, { strokes: (i > 0 ? list[i - 1].strokes : 0) + 1, status: null });
      }
    }
    return scores;
  }

  return {
    durationS,
    balls: replay.players.map((p) => ({ playerId: p.id, name: p.name, color: p.color })),
    shots,
    verified: {
      ok: verified.ok,
      firstMismatch: verified.firstMismatch,
      scores: verified.scores,
    },
    positionsAt,
    scoresAt,
    finalPositions: () => positionsAt(durationS),
    holeTimeAt(tS) {
      let cutS = 0;
      for (const cut of cuts) {
        if (cut.atS > tS) break;
        cutS = cut.cutS;
      }
      return tS + cutS;
    },
  };
}
