/**
 * Game modes as policies: how a mode decides who may shoot, behind one small interface.
 * The match calls these hooks at the moments a mode may care about and branches on the
 * mode nowhere else; a new mode is one module here, registered below, plus its tests.
 *
 * Every hook gets the match's context { state, fx, at } (shared/game/match): the state to
 * change, the Effects to send messages and set timers with, and the event's time.
 *
 * @typedef {{ state: import('../match/state.js').MatchState,
 *   fx: import('../match/effects.js').Effects, at: number }} MatchContext
 * @typedef {import('../match/state.js').Player} Player
 *
 * @typedef {object} ModePolicy
 * @property {string} name    the wire value of `options.mode`
 * @property {string} label   for people (the lobby's choice)
 * @property {string} description  one sentence for people: how the mode plays
 * @property {boolean} usesTurnTimeLimit  whether `turnTimeLimitS` means anything here
 * @property {(room: { turn?: { playerId: string | null } | null },
 *   player: { id: string }) => { code: string, message: string } | null} shotRefusal
 *   why this mode does not let the player shoot now (after the checks every mode shares)
 * @property {(state: import('../match/state.js').MatchState) =>
 *   { playerId: string | null, deadline: number | null } | null} view  the wire's `turn`
 * @property {(ctx: MatchContext) => void} holeStarting  before holeStart is sent
 * @property {(ctx: MatchContext) => void} holeStarted   after holeStart is sent
 * @property {(ctx: MatchContext, player: Player) => void} shotStarted
 * @property {(ctx: MatchContext, player: Player) => void} shotEnded
 * @property {(ctx: MatchContext, player: Player, afterSeat: number) => void} playerReady
 *   joined or came back: may be given the turn (after `afterSeat` in seat order)
 * @property {(ctx: MatchContext, player: Player) => void} playerAway  dropped and no longer waited for
 * @property {(ctx: MatchContext, player: Player) => void} playerGone  left the seat for good
 * @property {(ctx: MatchContext) => void} timeUp      the hole time limit ran out
 * @property {(ctx: MatchContext) => void} holeEnded   also when a course is abandoned
 * @property {(ctx: MatchContext, event: Record<string, any>) => boolean} timer
 *   a timer event this mode set; false when it is not this mode's
 */
import { simultaneous } from './simultaneous.js';
import { turns } from './turns.js';

/** @type {Readonly<Record<string, ModePolicy>>} */
export const MODE_POLICIES = Object.freeze({
  [simultaneous.name]: simultaneous,
  [turns.name]: turns,
});

/** The modes, in the order a lobby offers them. */
export const MODE_NAMES = Object.freeze(Object.keys(MODE_POLICIES));

/**
 * @param {string} name
 * @returns {ModePolicy | null}
 */
export function modePolicy(name) {
  return Object.hasOwn(MODE_POLICIES, name) ? MODE_POLICIES[name] : null;
}
