/**
 * Whether a player may shoot now, and if not, why: the one rule the server refuses a
 * `shot` with and the client's HUD shows, in the order of docs/protocol.md. It reads the
 * fields the server's match state and a client's room snapshot share (`phase`,
 * `options.mode`, `hole.deadline`, `turn`; a player's `holeStatus` and `shot`), so the two
 * cannot disagree.
 */
import { ERROR, PHASE } from '../protocol.js';
import { modePolicy } from './modes/index.js';

/**
 * The hole time limit has run out (it runs from the first hole-out: hole.deadline).
 * @param {{ deadline?: number | null } | null | undefined} hole
 * @param {number} now  server ms
 */
export function isTimeUp(hole, now) {
  return typeof hole?.deadline === 'number' && now >= hole.deadline;
}

/**
 * @typedef {{ code: string, message: string, field?: string }} Refusal
 */

/**
 * @param {{ phase: string, hole?: { deadline?: number | null } | null,
 *   options: { mode: string }, turn?: { playerId: string | null } | null }} room
 * @param {{ id: string, holeStatus: string | null, shot?: unknown }} player
 * @param {number} now  server ms
 * @returns {Refusal | null}  null when the player may shoot
 */
export function shotRefusal(room, player, now) {
  if (room.phase !== PHASE.PLAYING || !room.hole) {
    return { code: ERROR.NOT_PLAYING, message: `no hole is being played (phase ${room.phase})` };
  }
  if (isTimeUp(room.hole, now)) {
    return { code: ERROR.TIME_UP, message: 'the hole time limit ran out' };
  }
  if (player.holeStatus) {
    return { code: ERROR.HOLE_DONE, message: `you are done with this hole (${player.holeStatus})` };
  }
  const byMode = modePolicy(room.options.mode)?.shotRefusal(room, player) ?? null;
  if (byMode) return byMode;
  if (player.shot) return { code: ERROR.BALL_MOVING, message: 'your ball is still moving' };
  return null;
}
