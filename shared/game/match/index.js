/**
 * The Match: the whole game as one pure, event-sourced state machine.
 *
 *   apply(state, event) -> { state, out }
 *
 * `event` is plain JSON (events.js); `out` lists the messages to send, to whom, and the
 * timers to set or cancel (effects.js). Nothing inside reads a clock, sets a timer or draws
 * a random number: time, join codes, token hashes and ids arrive in events. Applying a
 * room's events in order from its `create` rebuilds the room exactly (stateHash).
 *
 * `apply` takes the state it is given and returns the next one: it changes it in place (a
 * room's state is owned by one shell), and it checks everything it refuses for before it
 * changes anything, so a refused event (a GameError with the protocol's code) leaves the
 * state as it was and is not logged.
 *
 * The server's Room (server/game/room.js) is the shell: sockets and timers in, events to
 * the log and to `apply`, `out` to sockets and timers. The client uses the same rules
 * (shared/game/shootability.js, the views) on its snapshot.
 */
import { ERROR } from '../../protocol.js';
import { GameError } from '../game-error.js';
import { checkPlayerName } from '../player-name.js';
import { Effects } from './effects.js';
import { eventProblem } from './events.js';
import { initialState } from './state.js';
import * as roster from './roster.js';
import * as play from './play.js';

export { EVENT_TYPES, eventProblem } from './events.js';
export { TIMER } from './effects.js';
export { stateHash, canonicalJson } from './hash.js';
export { snapshotView, holeView, scoreboardView, playerView } from './views.js';
export { hostActionRefusal, shotPlan } from './play.js';
export { playerById, STATE_VERSION } from './state.js';

/** @typedef {import('./state.js').MatchState} MatchState */
/** @typedef {import('./effects.js').Effect} Effect */

/** @type {Record<string, (ctx: import('../modes/index.js').MatchContext, event: any) => void>} */
const HANDLERS = {
  join(ctx, event) {
    const checked = checkPlayerName(event.name);
    if (!checked.ok) {
      throw new GameError(ERROR.BAD_MESSAGE, `name: ${checked.message}`, { field: 'name' });
    }
    roster.join(ctx, { ...event, name: checked.name });
  },
  resume: roster.resume,
  disconnect: roster.disconnect,
  leave: roster.leave,
  reconnectExpiry: roster.reconnectExpiry,
  hostHandover: roster.hostHandover,
  resumeGraceEnd: roster.resumeGraceEnd,
  configure: play.configure,
  start: play.start,
  shot: play.shot,
  shotEnd: play.shotEnd,
  holeDeadline: play.holeDeadline,
  nextHole: play.nextHole,
  turnDeadline: play.modeTimer,
  holeKept: play.holeKept,
};

/**
 * @param {MatchState | null | undefined} state  null before `create`
 * @param {Record<string, any>} event
 * @returns {{ state: MatchState, out: Effect[] }}
 */
export function apply(state, event) {
  const problem = eventProblem(event);
  if (problem) throw new GameError(ERROR.BAD_MESSAGE, `event: ${problem}`);
  if (event.type === 'create') {
    if (state) throw new GameError(ERROR.BAD_MESSAGE, 'event: create: the match exists already');
    return { state: initialState(/** @type {any} */ (event)), out: [] };
  }
  if (!state) throw new GameError(ERROR.BAD_MESSAGE, `event: ${event.type} before create`);
  const fx = new Effects();
  HANDLERS[event.type]({ state, fx, at: event.at }, event);
  return { state, out: fx.out };
}
