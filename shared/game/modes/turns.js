/**
 * Turns: one shot at a time, in seat order among the players who can shoot (still playing
 * the hole, connected, ball at rest), wrapping round. The turn passes when the shot comes
 * to rest, when the turn time limit runs out without a shot, and when its holder leaves or
 * stays away longer than a reload (limits.resumeGraceMs): a quick reload keeps the turn and
 * its deadline. Players away are skipped. Every change is announced with a `turn` message,
 * and `turn { playerId: null }` says no one can shoot now (everyone is done or away, or the
 * hole time ran out).
 *
 * State: state.turn = { playerId, deadline, seq }; seq numbers the turns so that a turn
 * deadline that fires after its turn ended is recognised and ignored.
 *
 * @typedef {import('./index.js').MatchContext} MatchContext
 * @typedef {import('../match/state.js').Player} Player
 */
import { ERROR, PHASE, SERVER } from '../../protocol.js';
import { TIMER } from '../match/effects.js';

/**
 * @param {MatchContext} ctx
 * @param {string | null} playerId
 */
function setTurn(ctx, playerId) {
  const { state, fx, at } = ctx;
  fx.cancel(TIMER.TURN);
  const seq = (state.turn?.seq ?? 0) + 1;
  const limitMs = state.options.turnTimeLimitS * 1000;
  const deadline = playerId !== null && limitMs > 0 ? at + limitMs : null;
  state.turn = { playerId, deadline, seq };
  if (deadline !== null) fx.timer(TIMER.TURN, deadline, { type: 'turnDeadline', seq });
}

/** @param {MatchContext} ctx */
function announce(ctx) {
  const turn = /** @type {NonNullable<typeof ctx.state.turn>} */ (ctx.state.turn);
  ctx.fx.broadcast({ type: SERVER.TURN, playerId: turn.playerId, deadline: turn.deadline });
}

/**
 * The next player after `afterSeat` who can shoot, wrapping round (the same player again
 * when no one else can).
 * @param {MatchContext} ctx
 * @param {number} afterSeat  -1 to start from the lowest seat
 */
function nextPlayer(ctx, afterSeat) {
  const { state, at } = ctx;
  const deadline = state.hole?.deadline;
  if (typeof deadline === 'number' && at >= deadline) return null;
  const eligible = state.players.filter((p) => p.holeStatus === null && p.connected && !p.shot);
  if (eligible.length === 0) return null;
  return (eligible.find((p) => p.seat > afterSeat) ?? eligible[0]).id;
}

/**
 * @param {MatchContext} ctx
 * @param {number} afterSeat
 */
function advance(ctx, afterSeat) {
  if (ctx.state.phase !== PHASE.PLAYING) return;
  setTurn(ctx, nextPlayer(ctx, afterSeat));
  announce(ctx);
}

/**
 * @param {MatchContext} ctx
 * @param {Player} player
 */
const holds = (ctx, player) => ctx.state.turn?.playerId === player.id;

/** @type {import('./index.js').ModePolicy} */
export const turns = Object.freeze({
  name: 'turns',
  label: 'Turn-based',
  description: 'One shot at a time, in seat order.',
  usesTurnTimeLimit: true,
  shotRefusal: (room, player) =>
    room.turn?.playerId === player.id
      ? null
      : { code: ERROR.NOT_YOUR_TURN, message: 'it is not your turn' },
  view: (state) =>
    state.phase === PHASE.PLAYING && state.turn
      ? { playerId: state.turn.playerId, deadline: state.turn.deadline }
      : null,
  holeStarting(ctx) {
    setTurn(ctx, nextPlayer(ctx, -1));
  },
  holeStarted(ctx) {
    announce(ctx);
  },
  shotStarted(ctx, player) {
    // The shot uses the turn: its deadline no longer applies (the rest of the shot does).
    if (holds(ctx, player)) ctx.fx.cancel(TIMER.TURN);
  },
  shotEnded(ctx, player) {
    if (holds(ctx, player)) advance(ctx, player.seat);
  },
  playerReady(ctx, player, afterSeat) {
    if (ctx.state.phase === PHASE.PLAYING && !ctx.state.turn?.playerId) advance(ctx, afterSeat);
  },
  playerAway(ctx, player) {
    if (holds(ctx, player) && !player.shot) advance(ctx, player.seat);
  },
  playerGone(ctx, player) {
    if (holds(ctx, player)) advance(ctx, player.seat);
  },
  timeUp(ctx) {
    if (ctx.state.turn?.playerId === null) return;
    setTurn(ctx, null);
    announce(ctx);
  },
  holeEnded(ctx) {
    ctx.fx.cancel(TIMER.TURN);
  },
  timer(ctx, event) {
    if (event.type !== 'turnDeadline') return false;
    const turn = ctx.state.turn;
    if (!turn || turn.seq !== event.seq || turn.playerId === null) return true; // stale
    const holder = ctx.state.players.find((p) => p.id === turn.playerId);
    // The turn passes on without a stroke; a shot already rolling keeps it until it rests.
    if (holder && !holder.shot) advance(ctx, holder.seat);
    return true;
  },
});
