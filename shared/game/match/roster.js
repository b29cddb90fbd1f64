/**
 * Who is in the room: seats, spectators, the host, dropped connections and their return.
 * Each handler checks everything it refuses for before it changes anything, so a refused
 * event leaves the state as it was.
 *
 * Rules (docs/protocol.md, "Game rules"):
 * - a dropped player keeps the seat, strokes and ball for limits.reconnectGraceMs; for the
 *   first limits.resumeGraceMs (a reload) the game still waits for them: their turn is
 *   kept and the hole does not end without them;
 * - a player who leaves, or whose seat expires, during a course keeps a row in its results;
 * - the host is the creator; when the host leaves, their seat expires, or they have been
 *   away for limits.hostHandoverMs, the first connected player by seat becomes host.
 *
 * @typedef {import('./state.js').MatchState} MatchState
 * @typedef {import('./state.js').Player} Player
 * @typedef {import('../modes/index.js').MatchContext} MatchContext
 */
import { ERROR, LIMITS, PHASE, ROLE, SERVER } from '../../protocol.js';
import { GameError } from '../game-error.js';
import { PLAYER_COLORS } from '../defaults.js';
import { missedScore } from '../scoring.js';
import { uniqueName } from '../player-name.js';
import { isTimeUp } from '../shootability.js';
import { modePolicy } from '../modes/index.js';
import { ANNOUNCE } from '../announcements.js';
import { TIMER } from './effects.js';
import { finishedHoles, playerById, recordScore, resetScores } from './state.js';
import { playerView, snapshotView } from './views.js';
import { announce, backToLobby, checkHoleEnd, timeOut } from './play.js';
import { plural } from '../../plural.js';

/** @param {MatchContext} ctx */
const policy = (ctx) =>
  /** @type {import('../modes/index.js').ModePolicy} */ (modePolicy(ctx.state.options.mode));

/**
 * @param {MatchContext} ctx
 * @param {string} memberId
 * @param {{ id: string, role: string, name: string }} you
 */
function welcome(ctx, memberId, you) {
  ctx.fx.reply(memberId, {
    type: SERVER.WELCOME,
    you,
    room: snapshotView(ctx.state, ctx.at),
    serverTime: ctx.at,
  });
}

/**
 * @param {MatchContext} ctx
 * @param {{ name: string, spectator?: boolean, tokenHash?: string, identityHash?: string }} event
 */
export function join(ctx, { name, spectator = false, tokenHash, identityHash }) {
  const { state, fx, at } = ctx;
  if (spectator) {
    if (state.spectators.length >= state.limits.maxSpectators) {
      throw new GameError(ERROR.SPECTATORS_FULL, `room ${state.code} has no spectator place left`);
    }
    const id = `s${++state.idSeq}`;
    state.spectators.push({ id, name });
    welcome(ctx, id, { id, role: ROLE.SPECTATOR, name });
    fx.broadcast({ type: SERVER.SPECTATORS, count: state.spectators.length }, id);
    return;
  }
  if (state.players.length >= state.options.maxPlayers) {
    throw new GameError(
      ERROR.ROOM_FULL,
      `room ${state.code} is full (${plural(state.options.maxPlayers, 'player')})`,
    );
  }
  if (typeof tokenHash !== 'string') throw new GameError(ERROR.BAD_MESSAGE, 'join: no tokenHash');
  const seat = freeSeat(state);
  const others = [...state.players, ...state.departed];
  const taken = others.map((p) => p.name);
  // One colour per player of the course: a seat freed by someone who left keeps their colour
  // on their row, so a newcomer gets one no row has (the seat's own once all are used).
  const used = new Set(others.map((p) => p.color));
  const color = used.has(PLAYER_COLORS[seat])
    ? (PLAYER_COLORS.find((c) => !used.has(c)) ?? PLAYER_COLORS[seat])
    : PLAYER_COLORS[seat];
  /** @type {Player} */
  const player = {
    id: `p${++state.idSeq}`,
    name: uniqueName(name, taken),
    color,
    seat,
    tokenHash,
    identityHash: identityHash ?? null,
    connected: true,
    awaySince: null,
    expiresAt: null,
    ball: state.hole ? { x: state.hole.tee.x, y: state.hole.tee.y } : { x: 0, y: 0 },
    shot: null,
    strokes: 0,
    holeStatus: null,
    scores: [],
    statuses: [],
  };
  resetScores(player, state.hole ? state.played : state.course);
  // Holes played before a late joiner came score the cap ("missed").
  const hole = state.hole;
  const missedUpTo = state.phase === PHASE.PLAYING && hole ? hole.index : finishedHoles(state);
  for (let i = 0; i < missedUpTo; i += 1) {
    recordScore(player, i, missedScore(state.options.maxStrokes));
  }
  if (state.phase !== PHASE.PLAYING && hole) {
    player.holeStatus = player.statuses[hole.index] ?? null;
    player.strokes = player.scores[hole.index] ?? 0;
  } else if (hole && isTimeUp(hole, at)) {
    timeOut(state, player); // too late for this hole: it ends when the rolling balls stop
  } else if (hole && holeIsFull(state)) {
    // So many have played this hole that it takes no one more: the next hole is theirs.
    const score = missedScore(state.options.maxStrokes);
    player.strokes = score.strokes;
    player.holeStatus = score.status;
    recordScore(player, hole.index, score);
  }
  state.players.push(player);
  state.players.sort((a, b) => a.seat - b.seat);
  if (state.hostId === null) state.hostId = player.id;
  welcome(ctx, player.id, { id: player.id, role: ROLE.PLAYER, name: player.name });
  fx.broadcast({ type: SERVER.PLAYER_JOINED, player: playerView(state, player, at) }, player.id);
  policy(ctx).playerReady(ctx, player, -1);
}

/**
 * Whether the hole being played has had LIMITS.maxPlayersPerHole players: those seated and
 * those who left it after a shot.
 * @param {MatchState} state
 */
function holeIsFull(state) {
  const hole = /** @type {NonNullable<MatchState['hole']>} */ (state.hole);
  const played = new Set(hole.shots.map((s) => s.playerId));
  for (const p of state.players) played.add(p.id);
  return played.size >= LIMITS.maxPlayersPerHole;
}

/** @param {MatchState} state */
function freeSeat(state) {
  const taken = new Set(state.players.map((p) => p.seat));
  let seat = 0;
  while (taken.has(seat)) seat += 1;
  return seat;
}

/**
 * A dropped (or still connected) seat on a new connection.
 * @param {MatchContext} ctx
 * @param {{ tokenHash: string }} event
 */
export function resume(ctx, { tokenHash }) {
  const { state, fx, at } = ctx;
  const player = state.players.find((p) => p.tokenHash === tokenHash);
  if (!player) throw new GameError(ERROR.TOKEN_INVALID, 'reconnect token unknown or expired');
  const wasConnected = player.connected;
  fx.cancel(TIMER.expiry(player.id));
  fx.cancel(TIMER.handover(player.id));
  fx.cancel(TIMER.grace(player.id));
  player.connected = true;
  player.awaySince = null;
  player.expiresAt = null;
  // No host, or a host away past the hand-over time with no one else here to take over:
  // decided before the welcome, so that it names the host as it is.
  const host = state.hostId ? playerById(state, state.hostId) : null;
  const hostLongAway =
    host !== null &&
    host !== player &&
    !host.connected &&
    host.awaySince !== null &&
    at - host.awaySince >= state.limits.hostHandoverMs;
  if (!host || hostLongAway) setHost(ctx, player.id, player.id);
  welcome(ctx, player.id, { id: player.id, role: ROLE.PLAYER, name: player.name });
  if (!wasConnected) {
    fx.broadcast(
      { type: SERVER.PLAYER_CONNECTION, playerId: player.id, connected: true, expiresAt: null },
      player.id,
    );
    announce(ctx, { kind: ANNOUNCE.BACK, playerId: player.id, name: player.name }, player.id);
  }
  policy(ctx).playerReady(ctx, player, player.seat - 1);
}

/**
 * The connection went away without `leave`: the seat waits for a `resume`.
 * @param {MatchContext} ctx
 * @param {{ memberId: string }} event
 */
export function disconnect(ctx, { memberId }) {
  const { state, fx, at } = ctx;
  if (removeSpectator(ctx, memberId)) return;
  const player = playerById(state, memberId);
  if (!player || !player.connected) return; // already away: nothing changes
  const { reconnectGraceMs, hostHandoverMs, resumeGraceMs } = state.limits;
  player.connected = false;
  player.awaySince = at;
  player.expiresAt = at + reconnectGraceMs;
  fx.timer(TIMER.expiry(player.id), player.expiresAt, {
    type: 'reconnectExpiry',
    playerId: player.id,
  });
  fx.broadcast({
    type: SERVER.PLAYER_CONNECTION,
    playerId: player.id,
    connected: false,
    expiresAt: player.expiresAt,
  });
  announce(ctx, { kind: ANNOUNCE.DISCONNECTED, playerId: player.id, name: player.name });
  if (state.hostId === player.id) {
    fx.timer(TIMER.handover(player.id), at + hostHandoverMs, {
      type: 'hostHandover',
      playerId: player.id,
    });
  }
  if (resumeGraceMs > 0) {
    fx.timer(TIMER.grace(player.id), at + resumeGraceMs, {
      type: 'resumeGraceEnd',
      playerId: player.id,
    });
  } else {
    stayedAway(ctx, player);
  }
}

/**
 * A dropped player is no longer waited for: their turn passes, and the hole may end.
 * @param {MatchContext} ctx
 * @param {Player} player
 */
function stayedAway(ctx, player) {
  if (ctx.state.phase !== PHASE.PLAYING) return;
  policy(ctx).playerAway(ctx, player);
  checkHoleEnd(ctx);
}

/**
 * @param {MatchContext} ctx
 * @param {{ playerId: string }} event
 */
export function resumeGraceEnd(ctx, { playerId }) {
  const player = playerById(ctx.state, playerId);
  if (player && !player.connected) stayedAway(ctx, player);
}

/**
 * @param {MatchContext} ctx
 * @param {{ playerId: string }} event
 */
export function reconnectExpiry(ctx, { playerId }) {
  const player = playerById(ctx.state, playerId);
  if (player && !player.connected) removePlayer(ctx, player, 'expired');
}

/**
 * @param {MatchContext} ctx
 * @param {{ playerId: string }} event
 */
export function hostHandover(ctx, { playerId }) {
  const player = playerById(ctx.state, playerId);
  if (player && !player.connected && ctx.state.hostId === playerId) passHost(ctx);
}

/**
 * Gives the seat up for good, or stops watching; answers `left`.
 * @param {MatchContext} ctx
 * @param {{ memberId: string }} event
 */
export function leave(ctx, { memberId }) {
  const player = playerById(ctx.state, memberId);
  const isSpectator = ctx.state.spectators.some((s) => s.id === memberId);
  if (!player && !isSpectator) throw new GameError(ERROR.NOT_IN_ROOM, 'not in this room');
  ctx.fx.reply(memberId, { type: SERVER.LEFT });
  if (player) removePlayer(ctx, player, 'left');
  else removeSpectator(ctx, memberId);
}

/**
 * @param {MatchContext} ctx
 * @param {string} memberId
 * @returns {boolean}  whether it was a spectator
 */
function removeSpectator(ctx, memberId) {
  const { state } = ctx;
  const i = state.spectators.findIndex((s) => s.id === memberId);
  if (i < 0) return false;
  state.spectators.splice(i, 1);
  ctx.fx.broadcast({ type: SERVER.SPECTATORS, count: state.spectators.length }, memberId);
  return true;
}

/**
 * @param {MatchContext} ctx
 * @param {Player} player
 * @param {'left' | 'expired'} reason
 */
function removePlayer(ctx, player, reason) {
  const { state, fx } = ctx;
  for (const key of [TIMER.expiry, TIMER.handover, TIMER.grace, TIMER.shot]) {
    fx.cancel(key(player.id));
  }
  player.shot = null;
  state.players = state.players.filter((p) => p !== player);
  // A course under way, or just finished, keeps the player's row in its results.
  if (state.phase !== PHASE.LOBBY && state.hole) {
    state.departed.push({
      id: player.id,
      name: player.name,
      color: player.color,
      seat: player.seat,
      reason,
      identityHash: player.identityHash ?? null,
      scores: player.scores,
      statuses: player.statuses,
    });
  }
  fx.broadcast({ type: SERVER.PLAYER_LEFT, playerId: player.id, reason }, player.id);
  announce(ctx, { kind: ANNOUNCE.LEFT, playerId: player.id, name: player.name, reason }, player.id);
  if (state.hostId === player.id) passHost(ctx);
  if (state.players.length === 0 && state.phase !== PHASE.LOBBY) {
    backToLobby(ctx);
  } else if (state.phase === PHASE.PLAYING) {
    policy(ctx).playerGone(ctx, player);
    checkHoleEnd(ctx);
  }
}

/**
 * The host role goes to the first connected player by seat, or, when the host is gone for
 * good and no one is connected, to the first seated player. A host who is only away keeps
 * the role while no one else is connected.
 * @param {MatchContext} ctx
 */
function passHost(ctx) {
  const { state } = ctx;
  const current = state.hostId ? playerById(state, state.hostId) : null;
  if (current?.connected) return; // came back in time
  const others = state.players.filter((p) => p !== current);
  const next = others.find((p) => p.connected) ?? (current ? undefined : others[0]);
  if (next) setHost(ctx, next.id);
  else if (!current) setHost(ctx, null);
}

/**
 * @param {MatchContext} ctx
 * @param {string | null} id
 * @param {string} [except]  a member who learns it otherwise (from the welcome)
 */
function setHost(ctx, id, except) {
  if (ctx.state.hostId === id) return;
  ctx.state.hostId = id;
  ctx.fx.broadcast({ type: SERVER.HOST_CHANGED, hostId: id }, except);
}
