/**
 * The wire's view of a match (docs/protocol.md, "Shared objects"): pure functions of the
 * state and the time. Secrets (token hashes) and bookkeeping (when a player dropped) stay
 * out. Hole views carry no `world`: the shell adds it (see effects.js).
 */
import { buildScoreboard } from '../scoring.js';
import { modePolicy } from '../modes/index.js';

/** @typedef {import('./state.js').MatchState} MatchState */
/** @typedef {import('./state.js').Player} Player */
/** @typedef {import('./state.js').Shot} Shot */

/**
 * @param {Shot} shot
 * @param {number} [at]  with a time: the snapshot's form, with how long it has been rolling
 */
export function shotView(shot, at) {
  const view = {
    shotId: shot.shotId,
    playerId: shot.playerId,
    hole: shot.hole,
    start: { x: shot.start.x, y: shot.start.y },
    vector: { x: shot.vector.x, y: shot.vector.y },
    velocity: { vx: shot.velocity.vx, vy: shot.velocity.vy },
    tick: shot.tick,
    startedAt: shot.startedAt,
    strokes: shot.strokes,
  };
  return at === undefined ? view : { ...view, elapsedMs: at - shot.startedAt };
}

/**
 * @param {MatchState} state
 * @param {Player} p
 * @param {number} at
 */
export function playerView(state, p, at) {
  return {
    id: p.id,
    name: p.name,
    color: p.color,
    seat: p.seat,
    host: p.id === state.hostId,
    connected: p.connected,
    ball: { x: p.ball.x, y: p.ball.y },
    shot: p.shot ? shotView(p.shot, at) : null,
    strokes: p.strokes,
    holeStatus: p.holeStatus,
    scores: [...p.scores],
    total: p.scores.reduce((/** @type {number} */ sum, s) => sum + (s ?? 0), 0),
  };
}

/**
 * The Hole object without its world.
 * @param {MatchState} state
 */
export function holeView(state) {
  const h = state.hole;
  if (!h) return null;
  return {
    index: h.index,
    count: h.count,
    startedAt: h.startedAt,
    deadline: h.deadline,
    levelId: h.levelId,
    name: h.name,
    par: h.par,
    tee: { x: h.tee.x, y: h.tee.y },
    dtS: h.dtS,
    maxTimeS: h.maxTimeS,
    maxShotSpeed: h.maxShotSpeed,
  };
}

/** @param {MatchState} state */
export function courseView(state) {
  const course = state.course;
  if (!course) return null;
  return {
    id: course.id,
    name: course.name,
    holes: course.holes.map((h) => ({ levelId: h.levelId, name: h.name, par: h.par })),
  };
}

/** @param {MatchState} state */
export function turnView(state) {
  return modePolicy(state.options.mode)?.view(state) ?? null;
}

/**
 * The scoreboard of the course being played: the seated players, then those who left
 * during it, marked `left` (shared/game/scoring.js ranks them after everyone who stayed).
 * @param {MatchState} state
 */
export function scoreboardView(state) {
  const course = state.played ?? state.course;
  const holes = course ? course.holes : [];
  /** @type {import('../scoring.js').ScoreRow[]} */
  const rows = state.players.map((p) => ({
    playerId: p.id,
    name: p.name,
    color: p.color,
    scores: p.scores,
    statuses: /** @type {any[]} */ (p.statuses),
  }));
  for (const d of state.departed) {
    rows.push({
      playerId: d.id,
      name: d.name,
      color: d.color,
      scores: d.scores,
      statuses: /** @type {any[]} */ (d.statuses),
      left: true,
    });
  }
  return buildScoreboard(holes, rows);
}

/**
 * The room snapshot of `welcome` and `snapshot`.
 * @param {MatchState} state
 * @param {number} at
 */
export function snapshotView(state, at) {
  return {
    code: state.code,
    sharePath: state.sharePath,
    shareUrl: state.shareUrl,
    phase: state.phase,
    hostId: state.hostId,
    options: { ...state.options },
    course: courseView(state),
    players: state.players.map((p) => playerView(state, p, at)),
    spectators: state.spectators.length,
    hole: holeView(state),
    turn: turnView(state),
    scoreboard: state.hole ? scoreboardView(state) : null,
    nextHoleAt: state.nextHoleAt,
    replays: (state.kept ?? []).map((k) => ({ ...k, records: k.records.map((n) => ({ ...n })) })),
    serverTime: at,
  };
}
