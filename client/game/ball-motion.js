/**
 * Where every ball is drawn, frame by frame: at rest where the room says, or along a
 * replayed shot. The physics is injected (`simulate`), so this module is pure logic over
 * time and unit-tested with a fake; the game screen passes shared/physics.
 *
 * The life of a shot, for every ball:
 *   shot (or, for the local player, the moment they shoot: "predicted") → simulate the
 *   shot locally from its hole tick and play it back on the hole clock (it starts when its
 *   tick began, so every screen draws it at the same moment as the movers' blades) →
 *   shotResult: compare the replay's hash
 *   with the server's; a mismatch snaps the ball to the server's position and is
 *   reported; water/out put the ball back where the shot started once the replay has
 *   reached the splash; a holed ball disappears once it has rolled in.
 */
import { createPlayback, sampleClock } from '../course/playback.js';

/**
 * @typedef {object} SimResult  the part of shared/physics simulateShot's result used here
 * @property {Float64Array | number[]} trajectory
 * @property {string} hash
 * @property {number} x
 * @property {number} y
 * @property {string} outcome
 */

/**
 * @typedef {object} Motion
 * @property {number | null} shotId     null while predicted (not yet confirmed by the server)
 * @property {{ x: number, y: number }} start
 * @property {{ vx: number, vy: number }} velocity
 * @property {number} tick              the hole tick it starts at
 * @property {SimResult} result
 * @property {import('../course/playback.js').Playback} playback
 * @property {{ x: number, y: number } | null} final  where the server says the ball rests
 * @property {boolean} holed
 */

/**
 * @param {object} options
 * @param {(start: { x: number, y: number }, velocity: { vx: number, vy: number },
 *   startTick: number) => SimResult} options.simulate  from the shot's hole tick (the movers' clock)
 * @param {(report: { shotId: number, hash: string, x: number, y: number, playerId: string }) => void} options.onMismatch
 */
export function createBallMotion({ simulate, onMismatch }) {
  /** @type {Map<string, Motion>} */
  const motions = new Map();
  /** Positions of balls at rest (from the room), by player id. */
  const rest = new Map();
  /** @type {Set<string>} */
  const holed = new Set();

  /**
   * @param {{ x: number, y: number }} start
   * @param {{ vx: number, vy: number }} velocity
   * @param {number} tick
   * @param {number} startMs
   * @param {number | null} shotId
   * @returns {Motion}
   */
  function begin(start, velocity, tick, startMs, shotId) {
    const result = simulate(start, velocity, tick);
    return {
      shotId,
      start: { x: start.x, y: start.y },
      velocity: { vx: velocity.vx, vy: velocity.vy },
      tick,
      result,
      playback: createPlayback(result.trajectory, startMs),
      final: null,
      holed: false,
    };
  }

  return {
    /**
     * Resets to a room's balls (holeStart, welcome, snapshot). Shots in flight in the
     * snapshot are replayed from where they are now: from the time their tick began.
     * @param {Array<{ id: string, ball: { x: number, y: number }, holeStatus: string | null,
     *   shot: any }>} players
     * @param {(tick: number) => number} tickStartMs  when a hole tick began, on the local clock
     */
    reset(players, tickStartMs) {
      motions.clear();
      rest.clear();
      holed.clear();
      for (const p of players) {
        rest.set(p.id, { x: p.ball.x, y: p.ball.y });
        if (p.holeStatus === 'holed') holed.add(p.id);
        if (p.shot) {
          const m = begin(
            p.shot.start,
            p.shot.velocity,
            p.shot.tick,
            tickStartMs(p.shot.tick),
            p.shot.shotId,
          );
          motions.set(p.id, m);
        }
      }
    },

    /** Adds or moves a resting ball (a player joined, a reconnect snapshot). */
    place(playerId, position) {
      if (!motions.has(playerId)) rest.set(playerId, { x: position.x, y: position.y });
    },

    /** @param {string} playerId */
    remove(playerId) {
      motions.delete(playerId);
      rest.delete(playerId);
      holed.delete(playerId);
    },

    /**
     * The local player shot: start moving at once, before the server has answered.
     * @param {string} playerId
     * @param {{ x: number, y: number }} start
     * @param {{ vx: number, vy: number }} velocity
     * @param {number} tick     the hole tick it was shot at (sent with it)
     * @param {number} startMs  when that tick began, on the local clock
     */
    predict(playerId, start, velocity, tick, startMs) {
      motions.set(playerId, begin(start, velocity, tick, startMs, null));
    },

    /**
     * The server refused the local player's shot: back to where it started.
     * @param {string} playerId
     */
    cancelPrediction(playerId) {
      const m = motions.get(playerId);
      if (m && m.shotId === null) {
        motions.delete(playerId);
        rest.set(playerId, { ...m.start });
      }
    },

    /**
     * A `shot` message. A prediction with exactly the same start, velocity and tick is the
     * same shot: it keeps rolling undisturbed. Anything else is replayed from the message.
     * @param {{ shotId: number, playerId: string, start: { x: number, y: number },
     *   velocity: { vx: number, vy: number }, tick: number }} shot
     * @param {number} startMs  when the shot's tick began, on the local clock
     */
    shot(shot, startMs) {
      const current = motions.get(shot.playerId);
      const same =
        current &&
        current.shotId === null &&
        current.start.x === shot.start.x &&
        current.start.y === shot.start.y &&
        current.velocity.vx === shot.velocity.vx &&
        current.velocity.vy === shot.velocity.vy &&
        current.tick === shot.tick;
      if (same) {
        current.shotId = shot.shotId;
        return;
      }
      motions.set(shot.playerId, begin(shot.start, shot.velocity, shot.tick, startMs, shot.shotId));
    },

    /**
     * A `shotResult` message: confirm or snap.
     * @param {{ shotId: number, playerId: string, hash: string, ball: { x: number, y: number },
     *   outcome: string, holeStatus: string | null }} msg
     * @returns {{ matched: boolean | null }}  null when no replay of that shot was running
     */
    result(msg) {
      const m = motions.get(msg.playerId);
      if (msg.holeStatus === 'holed') holed.add(msg.playerId);
      if (!m || m.shotId !== msg.shotId) {
        motions.delete(msg.playerId);
        rest.set(msg.playerId, { ...msg.ball });
        return { matched: null };
      }
      if (m.result.hash !== msg.hash) {
        onMismatch({
          shotId: msg.shotId,
          hash: m.result.hash,
          x: m.result.x,
          y: m.result.y,
          playerId: msg.playerId,
        });
        motions.delete(msg.playerId);
        rest.set(msg.playerId, { ...msg.ball });
        return { matched: false };
      }
      m.final = { ...msg.ball };
      m.holed = msg.holeStatus === 'holed';
      return { matched: true };
    },

    /**
     * Where to draw each ball now; finished replays whose result is known come to rest.
     * @param {number} nowMs
     * @returns {Map<string, { x: number, y: number, moving: boolean, holed: boolean }>}
     */
    frame(nowMs) {
      /** @type {Map<string, { x: number, y: number, moving: boolean, holed: boolean }>} */
      const out = new Map();
      for (const [id, position] of rest) {
        out.set(id, { x: position.x, y: position.y, moving: false, holed: holed.has(id) });
      }
      for (const [id, m] of motions) {
        const p = sampleClock(m.playback, nowMs);
        if (p.done && m.final) {
          motions.delete(id);
          rest.set(id, m.final);
          out.set(id, { x: m.final.x, y: m.final.y, moving: false, holed: holed.has(id) });
        } else {
          // Still rolling, or stopped and waiting for the server's word (it is drawn where
          // the replay ended; the ball counts as moving until the result arrives).
          out.set(id, {
            x: p.x,
            y: p.y,
            moving: true,
            holed: p.done && m.result.outcome === 'holed',
          });
        }
      }
      return out;
    },

    /**
     * Every shot being played back now, by player id: the live motions, to read only (the
     * sounds follow them). A motion is the same object for as long as its replay plays.
     * @returns {ReadonlyMap<string, Motion>}
     */
    playing() {
      return motions;
    },

    /** @param {string} playerId */
    isMoving(playerId) {
      return motions.has(playerId);
    },
  };
}
