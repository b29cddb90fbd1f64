/**
 * The game itself: options and course, the start, each hole from its start to its end,
 * shots and their rest, the hole time limit. Each handler checks everything it refuses
 * for before it changes anything.
 *
 * Rules (docs/protocol.md, "Game rules"): strokes count every accepted shot plus 1 for
 * water or out of bounds, capped at maxStrokes; the hole time limit runs from the first
 * hole-out; a hole ends when every player still waited for is done and no ball rolls, and
 * a player still away then scores the cap ("absent"); late joiners score the cap for the
 * holes they missed.
 *
 * @typedef {import('./state.js').MatchState} MatchState
 * @typedef {import('./state.js').Player} Player
 * @typedef {import('../modes/index.js').MatchContext} MatchContext
 */
import { ERROR, PHASE, SERVER } from '../../protocol.js';
import { GameError } from '../game-error.js';
import { checkShotVector, shotVelocity } from '../shot.js';
import { absentScore, isCourseOver, isHoleOver, scoreShot, timeoutScore } from '../scoring.js';
import { holeCountRefusal, optionsRefusal, OPTION_KEYS } from '../options.js';
import { shotRefusal, isTimeUp } from '../shootability.js';
import { modePolicy } from '../modes/index.js';
import { ANNOUNCE, announcementText, scoreName } from '../announcements.js';
import { TIMER } from './effects.js';
import { holeReplay } from '../replay/replay.js';
import { shotRestAt, shotTick } from '../hole-clock.js';
import { frozenCourse, isWaitedFor, playerById, recordScore, resetScores } from './state.js';
import { courseView, holeView, playerView, scoreboardView, shotView, turnView } from './views.js';

/** @param {MatchContext} ctx */
const policy = (ctx) =>
  /** @type {import('../modes/index.js').ModePolicy} */ (modePolicy(ctx.state.options.mode));

/**
 * An `announcement` to everyone (but `except`), with its sentence.
 * @param {MatchContext} ctx
 * @param {import('../announcements.js').Announcement} a
 * @param {string} [except]
 */
export function announce(ctx, a, except) {
  ctx.fx.broadcast({ type: SERVER.ANNOUNCEMENT, ...a, text: announcementText(a) }, except);
}

/**
 * A player's events come from a seat: an id that is not seated is a broken event.
 * @param {MatchState} state
 * @param {string} playerId
 */
function seated(state, playerId) {
  const player = playerById(state, playerId);
  if (!player) throw new GameError(ERROR.NOT_IN_ROOM, `${playerId} has no seat in this room`);
  return player;
}

/**
 * The checks a host action passes before anything else (the shell asks before it spends
 * time resolving a course).
 * @param {MatchState} state
 * @param {string} playerId
 * @param {string} what
 * @returns {GameError | null}
 */
export function hostActionRefusal(state, playerId, what) {
  if (!playerById(state, playerId)) {
    return new GameError(ERROR.NOT_IN_ROOM, `${playerId} has no seat in this room`);
  }
  if (state.hostId !== playerId) return new GameError(ERROR.NOT_HOST, `only the host may ${what}`);
  if (state.phase !== PHASE.LOBBY && state.phase !== PHASE.FINISHED) {
    return new GameError(
      ERROR.WRONG_PHASE,
      what === 'start'
        ? 'a course is already being played'
        : 'options can change only between courses',
    );
  }
  return null;
}

/**
 * @param {MatchContext} ctx
 * @param {{ playerId: string, options?: Record<string, unknown>,
 *   course?: import('./state.js').CourseInfo }} event
 */
export function configure(ctx, { playerId, options = {}, course }) {
  const { state } = ctx;
  const refusal = hostActionRefusal(state, playerId, 'configure');
  if (refusal) throw refusal;
  const next = { ...state.options };
  for (const key of OPTION_KEYS) {
    if (options[key] !== undefined) /** @type {any} */ (next)[key] = options[key];
  }
  const bad =
    optionsRefusal(next, {
      serverMaxPlayers: state.limits.maxPlayers,
      seated: state.players.length,
    }) ?? (course === undefined ? null : holeCountRefusal(course.holes.length));
  if (bad) throw new GameError(bad.code, bad.message, { field: bad.field });
  state.options = next;
  if (course !== undefined) state.course = frozenCourse(course);
  ctx.fx.broadcast({
    type: SERVER.OPTIONS,
    options: { ...state.options },
    course: courseView(state),
  });
}

/**
 * @param {MatchContext} ctx
 * @param {{ playerId: string }} event
 */
export function start(ctx, { playerId }) {
  const { state } = ctx;
  const refusal = hostActionRefusal(state, playerId, 'start');
  if (refusal) throw refusal;
  const course = state.course;
  if (!course || course.holes.length === 0) {
    throw new GameError(ERROR.NO_COURSE, 'no course chosen: configure a course first');
  }
  state.played = course;
  state.departed = [];
  state.kept = [];
  state.courseStartedAt = ctx.at;
  for (const p of state.players) resetScores(p, course);
  startHole(ctx, 0);
}

/**
 * @param {MatchContext} ctx
 * @param {number} index
 */
function startHole(ctx, index) {
  const { state, fx, at } = ctx;
  const course = /** @type {import('./state.js').CourseInfo} */ (state.played);
  const info = course.holes[index];
  fx.cancel(TIMER.NEXT_HOLE);
  fx.cancel(TIMER.HOLE_DEADLINE);
  state.phase = PHASE.PLAYING;
  state.nextHoleAt = null;
  state.hole = {
    index,
    count: course.holes.length,
    startedAt: at,
    deadline: null,
    levelId: info.levelId,
    name: info.name,
    par: info.par,
    tee: { x: info.tee.x, y: info.tee.y },
    dtS: info.dtS,
    maxTimeS: info.maxTimeS,
    maxShotSpeed: info.maxShotSpeed,
    shots: [],
  };
  for (const p of state.players) {
    if (p.shot) fx.cancel(TIMER.shot(p.id));
    p.shot = null;
    p.ball = { x: info.tee.x, y: info.tee.y };
    p.strokes = 0;
    p.holeStatus = null;
  }
  state.turn = null;
  policy(ctx).holeStarting(ctx);
  fx.broadcast({
    type: SERVER.HOLE_START,
    hole: holeView(state),
    players: state.players.map((p) => playerView(state, p, at)),
    turn: turnView(state),
  });
  policy(ctx).holeStarted(ctx);
}

/**
 * @param {MatchContext} ctx
 * @param {{ index: number }} event
 */
export function nextHole(ctx, { index }) {
  const { state } = ctx;
  if (state.phase === PHASE.BETWEEN && state.hole && state.hole.index + 1 === index) {
    startHole(ctx, index);
  }
}

/** @param {MatchContext} ctx */
export function checkHoleEnd(ctx) {
  const { state, at } = ctx;
  if (state.phase !== PHASE.PLAYING) return;
  const players = state.players.map((p) => ({
    status: p.holeStatus,
    moving: p.shot !== null,
    waitedFor: isWaitedFor(state, p, at),
  }));
  if (isHoleOver(players)) endHole(ctx);
}

/** @param {MatchContext} ctx */
function endHole(ctx) {
  const { state, fx, at } = ctx;
  const hole = /** @type {NonNullable<MatchState['hole']>} */ (state.hole);
  fx.cancel(TIMER.HOLE_DEADLINE);
  policy(ctx).holeEnded(ctx);
  for (const p of state.players) {
    if (p.holeStatus !== null) continue;
    const score = absentScore(state.options.maxStrokes); // nobody waited for them
    p.strokes = score.strokes;
    p.holeStatus = score.status;
    recordScore(p, hole.index, score);
  }
  const results = state.players.map((p) => ({
    playerId: p.id,
    strokes: p.strokes,
    status: p.holeStatus,
  }));
  const last = isCourseOver(hole.index, hole.count);
  state.phase = last ? PHASE.FINISHED : PHASE.BETWEEN;
  state.nextHoleAt = last ? null : at + state.limits.betweenHolesMs;
  const scoreboard = scoreboardView(state);
  const replay = holeReplay(state);
  const played = new Set(replay.players.map((p) => p.id));
  const identities = Object.fromEntries(
    [...state.players, ...state.departed]
      .filter((p) => played.has(p.id))
      .map((p) => [p.id, p.identityHash ?? null]),
  );
  fx.replay(replay, { at, index: hole.index, identities });
  fx.broadcast({
    type: SERVER.HOLE_END,
    index: hole.index,
    results,
    scoreboard,
    nextHoleAt: state.nextHoleAt,
  });
  if (last) {
    fx.broadcast({ type: SERVER.COURSE_END, scoreboard });
    return;
  }
  fx.timer(TIMER.NEXT_HOLE, /** @type {number} */ (state.nextHoleAt), {
    type: 'nextHole',
    index: hole.index + 1,
  });
}

/**
 * Everyone left during a course: the room goes back to the lobby.
 * @param {MatchContext} ctx
 */
export function backToLobby(ctx) {
  const { state, fx } = ctx;
  for (const p of state.players) if (p.shot) fx.cancel(TIMER.shot(p.id));
  fx.cancel(TIMER.HOLE_DEADLINE);
  fx.cancel(TIMER.NEXT_HOLE);
  policy(ctx).holeEnded(ctx);
  state.phase = PHASE.LOBBY;
  state.hole = null;
  state.played = null;
  state.nextHoleAt = null;
  state.departed = [];
  state.turn = null;
}

/**
 * What a shot would start from, or why it is refused: the shell asks before it simulates
 * (the simulation's result is part of the `shot` event).
 * @param {MatchState} state
 * @param {string} playerId
 * @param {number} vx
 * @param {number} vy
 * @param {number} at
 * @param {number} [requestedTick]  the hole tick the player shot at (shared/game/hole-clock.js)
 * @returns {{ refusal: { code: string, message: string, field?: string } } |
 *   { refusal: null, levelId: string, start: { x: number, y: number },
 *     velocity: { vx: number, vy: number }, dtS: number, maxTimeS: number, tick: number }}
 *   tick: the hole tick the shot starts at (the movers' clock: simulateShot's startTick)
 */
export function shotPlan(state, playerId, vx, vy, at, requestedTick) {
  const player = playerById(state, playerId);
  if (!player) {
    return {
      refusal: { code: ERROR.NOT_IN_ROOM, message: `${playerId} has no seat in this room` },
    };
  }
  const refusal = shotRefusal(state, player, at) ?? checkShotVector(vx, vy);
  if (refusal) return { refusal };
  const hole = /** @type {NonNullable<MatchState['hole']>} */ (state.hole);
  return {
    refusal: null,
    levelId: hole.levelId,
    start: { x: player.ball.x, y: player.ball.y },
    velocity: shotVelocity(vx, vy, hole.maxShotSpeed),
    dtS: hole.dtS,
    maxTimeS: hole.maxTimeS,
    tick: shotTick(hole, at, requestedTick),
  };
}

/**
 * @param {MatchContext} ctx
 * @param {{ playerId: string, vx: number, vy: number, tick?: number,
 *   result: import('./state.js').ShotResult }} event  tick: the hole tick the shell
 *   simulated the shot from (shotPlan's); a log written before the hole clock has none, and
 *   the tick is then the hole clock's at `at`
 */
export function shot(ctx, { playerId, vx, vy, tick, result }) {
  const { state, fx, at } = ctx;
  const plan = shotPlan(state, playerId, vx, vy, at, tick);
  if (plan.refusal) {
    const { code, message, field } = plan.refusal;
    throw new GameError(code, message, field ? { field } : {});
  }
  const player = seated(state, playerId);
  const hole = /** @type {NonNullable<MatchState['hole']>} */ (state.hole);
  player.strokes += 1;
  const shotState = {
    shotId: ++state.shotSeq,
    playerId,
    hole: hole.index,
    start: plan.start,
    vector: { x: vx, y: vy },
    velocity: plan.velocity,
    tick: plan.tick,
    startedAt: at,
    strokes: player.strokes,
    result: {
      x: result.x,
      y: result.y,
      t: result.t,
      outcome: result.outcome,
      hash: result.hash ?? null,
    },
  };
  player.shot = shotState;
  hole.shots.push({
    playerId,
    tick: shotState.tick,
    vx: plan.velocity.vx,
    vy: plan.velocity.vy,
    outcome: result.outcome,
    hash: result.hash ?? null,
  });
  policy(ctx).shotStarted(ctx, player);
  fx.broadcast({ type: SERVER.SHOT, shot: shotView(shotState) });
  // The ball comes to rest on every screen when it would in real time, on the hole clock.
  fx.timer(TIMER.shot(playerId), shotRestAt(hole, plan.tick, result.t, at), {
    type: 'shotEnd',
    playerId,
    shotId: shotState.shotId,
  });
}

/**
 * The ball has come to rest in real time: score the shot and tell everyone.
 * @param {MatchContext} ctx
 * @param {{ playerId: string, shotId: number }} event
 */
export function shotEnd(ctx, { playerId, shotId }) {
  const { state, fx, at } = ctx;
  const player = playerById(state, playerId);
  if (!player || !player.shot || player.shot.shotId !== shotId) return; // stale
  const hole = /** @type {NonNullable<MatchState['hole']>} */ (state.hole);
  const { result, start } = player.shot;
  player.shot = null;
  const score = scoreShot({
    strokes: player.strokes,
    maxStrokes: state.options.maxStrokes,
    outcome: result.outcome,
  });
  player.strokes = score.strokes;
  player.ball = score.backToStart ? { x: start.x, y: start.y } : { x: result.x, y: result.y };
  if (score.status) {
    player.holeStatus = score.status;
    recordScore(player, hole.index, score);
  } else if (isTimeUp(hole, at)) {
    timeOut(state, player);
  }
  fx.broadcast({
    type: SERVER.SHOT_RESULT,
    shotId,
    playerId,
    outcome: result.outcome,
    end: { x: result.x, y: result.y },
    ball: { x: player.ball.x, y: player.ball.y },
    hash: result.hash,
    t: result.t,
    penalty: score.penalty,
    strokes: player.strokes,
    holeStatus: player.holeStatus,
  });
  if (score.status === 'holed') {
    announce(ctx, {
      kind: ANNOUNCE.HOLED,
      playerId,
      name: player.name,
      strokes: player.strokes,
      score: scoreName(player.strokes, hole.par),
    });
    startHoleTimer(ctx);
  }
  policy(ctx).shotEnded(ctx, player);
  checkHoleEnd(ctx);
}

/**
 * First hole-out: the others have holeTimeLimitS seconds left.
 * @param {MatchContext} ctx
 */
function startHoleTimer(ctx) {
  const { state, fx, at } = ctx;
  const hole = /** @type {NonNullable<MatchState['hole']>} */ (state.hole);
  const limitMs = state.options.holeTimeLimitS * 1000;
  if (hole.deadline !== null || limitMs <= 0) return;
  hole.deadline = at + limitMs;
  fx.timer(TIMER.HOLE_DEADLINE, hole.deadline, { type: 'holeDeadline', index: hole.index });
  fx.broadcast({ type: SERVER.HOLE_TIMER, deadline: hole.deadline, remainingMs: limitMs });
}

/**
 * The hole time limit ran out: shots rolling now finish; everyone else is timed out.
 * @param {MatchContext} ctx
 * @param {{ index: number }} event
 */
export function holeDeadline(ctx, { index }) {
  const { state } = ctx;
  if (state.phase !== PHASE.PLAYING || !state.hole || state.hole.index !== index) return;
  for (const p of state.players) {
    if (p.holeStatus === null && !p.shot) timeOut(state, p);
  }
  policy(ctx).timeUp(ctx);
  checkHoleEnd(ctx);
}

/**
 * @param {MatchState} state
 * @param {Player} p
 */
export function timeOut(state, p) {
  const score = timeoutScore(state.options.maxStrokes);
  p.strokes = score.strokes;
  p.holeStatus = score.status;
  recordScore(p, /** @type {NonNullable<MatchState['hole']>} */ (state.hole).index, score);
}

/**
 * A timer of the mode policy (the turn deadline).
 * @param {MatchContext} ctx
 * @param {Record<string, any>} event
 */
export function modeTimer(ctx, event) {
  policy(ctx).timer(ctx, event);
}

/**
 * The shell kept a hole's replay and counted its records: the room remembers them for the
 * course, so that a snapshot (a reload, a late joiner) still names every hole's replay. A
 * hole of a course no longer played (the store answered after a rematch began) is not kept.
 * @param {MatchContext} ctx
 * @param {{ index: number, startedAt: number, replayId: string,
 *   records: import('./state.js').HoleKept['records'] }} event
 */
export function holeKept(ctx, { index, startedAt, replayId, records }) {
  const { state } = ctx;
  if (!state.played || startedAt < (state.courseStartedAt ?? 0)) return;
  if (index < 0 || index >= state.played.holes.length) return;
  const kept = (state.kept ?? []).filter((k) => k.index !== index);
  kept.push({ index, replayId, records: records.map((n) => ({ ...n })) });
  state.kept = kept.sort((a, b) => a.index - b.index);
}
