/**
 * A replay checked by simulating it again: every shot from where the ball of its player then
 * was (the tee, the previous shot's end, or its start again after water or out of bounds, as
 * the game scores it: shared/game/scoring.js), with its velocity, in the hole's world and
 * with the hole's parameters. Each shot's end, outcome and state hash come out of the
 * physics alone; a shot whose hash or outcome differs from the stored one is where the
 * replay was changed (or where the physics differs), and the strokes counted from the
 * shots are checked against the stored results.
 */
import { scoreShot } from '../scoring.js';
import { HOLE_STATUS } from '../../protocol.js';

/**
 * @typedef {object} VerifiedShot
 * @property {number} index
 * @property {string} playerId
 * @property {{ x: number, y: number }} start
 * @property {{ x: number, y: number }} end      where the simulation stopped
 * @property {string} outcome
 * @property {string | null} hash
 * @property {boolean} ok   outcome and hash as stored
 */

/**
 * @param {import('./replay.js').HoleReplay} replay  checked (replay.js replayProblem)
 * @param {unknown} world  the level's compiled world (shared/physics createWorld)
 * @param {(world: unknown, state: { x: number, y: number, vx: number, vy: number },
 *   options: { dtS: number, maxTimeS: number, record: boolean, startTick: number }) => any} simulateShot
 *   startTick: the shot's hole tick (the movers' clock)
 * @returns {{ shots: VerifiedShot[], firstMismatch: number | null,
 *   scores: Array<{ playerId: string, strokes: number, status: string | null,
 *     stored: { strokes: number, status: string } | null, ok: boolean }>, ok: boolean }}
 */
export function verifyReplay(replay, world, simulateShot) {
  const { tee, dtS, maxTimeS } = replay.hole;
  /** @type {Map<string, { ball: { x: number, y: number }, strokes: number, status: string | null }>} */
  const players = new Map(
    replay.players.map((p) => [p.id, { ball: { x: tee.x, y: tee.y }, strokes: 0, status: null }]),
  );
  /** @type {VerifiedShot[]} */
  const shots = [];
  let firstMismatch = null;
  replay.shots.forEach((shot, index) => {
    const player = /** @type {NonNullable<ReturnType<typeof players.get>>} */ (
      players.get(shot.playerId)
    );
    const start = player.ball;
    const end = simulateShot(
      world,
      { x: start.x, y: start.y, vx: shot.vx, vy: shot.vy },
      { dtS, maxTimeS, record: false, startTick: shot.tick },
    );
    const hash = end.hash ?? null;
    const ok = end.outcome === shot.outcome && hash === shot.hash;
    if (!ok && firstMismatch === null) firstMismatch = index;
    const score = scoreShot({
      strokes: player.strokes + 1,
      maxStrokes: replay.maxStrokes,
      outcome: end.outcome,
    });
    player.strokes = score.strokes;
    player.status = score.status;
    player.ball = score.backToStart ? start : { x: end.x, y: end.y };
    shots.push({
      index,
      playerId: shot.playerId,
      start,
      end: { x: end.x, y: end.y },
      outcome: end.outcome,
      hash,
      ok,
    });
  });
  // A player the hole ended for without their ball in (timed out, absent, missed) scored
  // the cap by the rules, whatever their shots: only the others' strokes follow from them.
  const byRule = new Set([HOLE_STATUS.TIMEOUT, HOLE_STATUS.ABSENT, HOLE_STATUS.MISSED]);
  // A player who left before finishing has no result: their shots must not have finished.
  const scores = replay.players.map((p) => {
    const played = /** @type {NonNullable<ReturnType<typeof players.get>>} */ (players.get(p.id));
    const stored = replay.results.find((r) => r.playerId === p.id) ?? null;
    const ok =
      stored === null
        ? played.status === null
        : byRule.has(/** @type {any} */ (stored.status))
          ? played.status === null || played.status === HOLE_STATUS.CAPPED
          : stored.strokes === played.strokes && stored.status === played.status;
    return { playerId: p.id, strokes: played.strokes, status: played.status, stored, ok };
  });
  return {
    shots,
    firstMismatch,
    scores,
    ok: firstMismatch === null && scores.every((s) => s.ok),
  };
}
