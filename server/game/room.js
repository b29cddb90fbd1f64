/**
 * One room: the shell around its Match (shared/game/match). The shell holds no game rule.
 * It turns socket messages and timers into events, appends each accepted event to the
 * room's event log, applies it, and carries out what the match asks (`out`): messages to
 * connections, timers to set or cancel.
 *
 *   socket message ─► event ─► apply(state, event) ─► log ─► out ─► sockets, timers
 *                               (refused: GameError to the sender, nothing logged)
 *
 * What stays here is what a process has and a log must not: connections and which member
 * each one is, the reconnect tokens (the match keeps only their hashes), the compiled
 * worlds the shots are simulated in, the clock's timer handles, the replay-mismatch
 * reports, and the empty-room timer. The lifecycle is explicit: `join`, `resume`,
 * `disconnect`, `leave`, `handle` (the in-room messages) and `dispose`. A connection is
 * anything with `send(text)` and `close(code, reason)`, and time comes from the injected
 * clock, so tests drive whole games in memory.
 */
import {
  SERVER,
  ERROR,
  CLOSE,
  ROLE,
  SHARE_PATH_PREFIX,
  encodeMessage,
} from '../../shared/protocol.js';
import { GameError, OPTION_KEYS } from '../../shared/game/index.js';
import {
  apply,
  hostActionRefusal,
  playerById,
  shotPlan,
  snapshotView,
  stateHash,
} from '../../shared/game/match/index.js';
import { JsonText, holeText, messageText, objectText } from './message-text.js';
import { hashToken as sha256Token } from './secrets.js';

/**
 * @typedef {object} Connection
 * @property {(text: string) => void} send
 * @property {(code: number, reason: string) => void} close
 */

/**
 * A hole ready to play: the level's name and par, its physics parameters (shared/game
 * holePhysics) and the compiled world (shared/physics createWorld).
 * @typedef {object} HoleDef
 * @property {string} levelId
 * @property {string} name
 * @property {number | null} par
 * @property {{ tee: { x: number, y: number }, dtS: number, maxTimeS: number,
 *   maxShotSpeed: number, world?: object }} physics  holePhysics's fields (`world`, the
 *   definition, may be left out when `worldText` has it)
 * @property {unknown} world      the compiled world the shots are simulated in
 * @property {string} [worldText] JSON of the world definition, made once (by the level check)
 */

/**
 * @typedef {object} Course
 * @property {string | null} id  a built-in course id, or null for a custom list
 * @property {string} name
 * @property {HoleDef[]} holes
 */

/**
 * @typedef {import('../../shared/game/match/state.js').MatchLimits & { emptyTtlMs: number }} RoomLimits
 *   the match's limits, and how long a room with no connection lives
 */

/**
 * @typedef {object} RoomMetrics
 * @property {() => void} shotAccepted
 * @property {(code: string) => void} shotRejected
 * @property {() => void} replayMismatch
 */

/** @typedef {{ append: (event: Record<string, any>) => void, close?: () => void }} EventLog */

const noMetrics = /** @type {RoomMetrics} */ ({
  shotAccepted() {},
  shotRejected() {},
  replayMismatch() {},
});

/** How many finished shots the room remembers for `desync` reports. */
const RECENT_SHOTS = 256;

/** @type {WeakMap<Course, import('../../shared/game/match/state.js').CourseInfo>} */
const courseInfos = new WeakMap();

/**
 * What the match needs of a course: ids, names, pars and each hole's shot parameters, never
 * its world. Made once per Course, so the default course is one object for every room.
 * @param {Course | null} course
 */
function courseInfo(course) {
  if (!course) return null;
  let info = courseInfos.get(course);
  if (!info) {
    info = {
      id: course.id,
      name: course.name,
      holes: course.holes.map((def) => ({
        levelId: def.levelId,
        name: def.name,
        par: def.par,
        tee: { x: def.physics.tee.x, y: def.physics.tee.y },
        dtS: def.physics.dtS,
        maxTimeS: def.physics.maxTimeS,
        maxShotSpeed: def.physics.maxShotSpeed,
      })),
    };
    courseInfos.set(course, info);
  }
  return info;
}

export class Room {
  /**
   * @param {object} deps
   * @param {string} deps.code
   * @param {string} [deps.shareUrl]       absolute share link, when the origin is known
   * @param {import('./clock.js').Clock} deps.clock
   * @param {RoomLimits} deps.limits
   * @param {Course | null} deps.course   the default course
   * @param {(world: unknown, state: { x: number, y: number, vx: number, vy: number },
   *   options: { dtS: number, maxTimeS: number, record: boolean }) => any} deps.simulate
   * @param {() => string} deps.newSecret  an unguessable string for reconnect tokens
   * @param {(token: string) => string} [deps.hashToken]
   * @param {EventLog | null} [deps.eventLog]  where accepted events go (none by default)
   * @param {(room: Room) => void} [deps.onDispose]
   * @param {RoomMetrics} [deps.metrics]
   * @param {{ info: Function, warn: Function, error: Function, debug: Function }} [deps.log]
   */
  constructor(deps) {
    this.code = deps.code;
    this.clock = deps.clock;
    this.limits = deps.limits;
    this.simulate = deps.simulate;
    this.newSecret = deps.newSecret;
    this.hashToken = deps.hashToken ?? sha256Token;
    this.eventLog = deps.eventLog ?? null;
    this.onDispose = deps.onDispose ?? (() => {});
    this.metrics = deps.metrics ?? noMetrics;
    this.log = deps.log;
    this.disposed = false;
    /** @type {Map<Connection, string>} member id of every attached connection */
    this.members = new Map();
    /** @type {Map<string, Connection>} */
    this.conns = new Map();
    /** @type {Map<string, unknown>} the match's timers by key */
    this.timers = new Map();
    /** @type {Map<string, HoleDef>} every hole this room has been given, by level id */
    this.defs = new Map();
    /** @type {Map<number, { hash: string | null, reported: Set<Connection> }>} */
    this.recentShots = new Map();
    this.emptyTimer = null;
    this.#remember(deps.course);
    const { maxPlayers, maxSpectators, reconnectGraceMs, hostHandoverMs, betweenHolesMs } =
      deps.limits;
    const matchLimits = {
      maxPlayers,
      maxSpectators,
      reconnectGraceMs,
      hostHandoverMs,
      betweenHolesMs,
      resumeGraceMs: deps.limits.resumeGraceMs,
    };
    const create = {
      type: 'create',
      at: this.clock.now(),
      code: deps.code,
      shareUrl: deps.shareUrl ?? `${SHARE_PATH_PREFIX}${deps.code}`,
      limits: matchLimits,
      course: courseInfo(deps.course),
    };
    this.state = apply(null, create).state;
    this.eventLog?.append(create);
    this.#updateEmpty();
  }

  get phase() {
    return this.state.phase;
  }

  get hostId() {
    return this.state.hostId;
  }

  /** The match state's fingerprint (shared/game/match/hash.js). */
  stateHash() {
    return stateHash(this.state);
  }

  // ---------------------------------------------------------------- lifecycle

  /**
   * Seats a player (or adds a spectator) and answers `welcome`.
   * @param {Connection} conn
   * @param {{ name: string, spectator?: boolean }} who
   * @param {unknown} [ref]
   * @returns {{ id: string, role: string, token?: string }}
   */
  join(conn, { name, spectator = false }, ref) {
    this.#alive();
    const token = spectator ? undefined : `${this.code}.${this.newSecret()}`;
    const event = spectator
      ? { type: 'join', at: this.clock.now(), name, spectator: true }
      : {
          type: 'join',
          at: this.clock.now(),
          name,
          tokenHash: this.hashToken(/** @type {string} */ (token)),
        };
    const id = this.#run(event, { conn, ref, token });
    this.log?.info({ event: 'player_joined', room: this.code, player: id }, 'player joined');
    return spectator ? { id, role: ROLE.SPECTATOR } : { id, role: ROLE.PLAYER, token };
  }

  /**
   * Gives a dropped (or still connected) seat to a new connection.
   * @param {Connection} conn
   * @param {string} token
   * @param {unknown} [ref]
   */
  resume(conn, token, ref) {
    this.#alive();
    const event = { type: 'resume', at: this.clock.now(), tokenHash: this.hashToken(token) };
    const id = this.#run(event, { conn, ref, token });
    return { id, role: ROLE.PLAYER, token };
  }

  /**
   * The connection went away without `leave`: the seat waits for a `resume`.
   * @param {Connection} conn
   */
  disconnect(conn) {
    const memberId = this.members.get(conn);
    if (memberId === undefined || this.disposed) return;
    this.#detach(conn);
    this.#run({ type: 'disconnect', at: this.clock.now(), memberId });
    this.#updateEmpty();
  }

  /**
   * Gives the seat up for good (or stops watching); answers `left`.
   * @param {Connection} conn
   * @param {unknown} [ref]
   */
  leave(conn, ref) {
    const memberId = this.members.get(conn);
    if (memberId === undefined) throw new GameError(ERROR.NOT_IN_ROOM, 'not in a room');
    this.#run({ type: 'leave', at: this.clock.now(), memberId }, { conn, ref });
    this.#detach(conn);
    this.log?.info({ event: 'player_left', room: this.code, player: memberId }, 'left');
    this.#updateEmpty();
  }

  /**
   * The in-room messages, already checked against their schema.
   * @param {Connection} conn
   * @param {{ type: string, ref?: unknown } & Record<string, any>} msg  a `configure`
   *   course already resolved to a Course
   */
  handle(conn, msg) {
    this.#alive();
    const memberId = this.members.get(conn);
    if (memberId === undefined) throw new GameError(ERROR.NOT_IN_ROOM, 'not in this room');
    if (msg.type === 'sync') {
      conn.send(
        messageText(SERVER.SNAPSHOT, { room: this.#roomText(), ref: msg.ref ?? undefined }),
      );
      return;
    }
    // Spectators may send only leave, sync and ping (docs/protocol.md).
    if (!playerById(this.state, memberId)) {
      throw new GameError(ERROR.NOT_A_PLAYER, `spectators cannot send ${msg.type}`);
    }
    const at = this.clock.now();
    switch (msg.type) {
      case 'desync':
        return this.#desync(conn, msg.shotId, msg.hash);
      case 'configure': {
        /** @type {Record<string, unknown>} */
        const options = {};
        for (const key of OPTION_KEYS) if (msg[key] !== undefined) options[key] = msg[key];
        /** @type {Record<string, any>} */
        const event = { type: 'configure', at, playerId: memberId, options };
        if (msg.course !== undefined) {
          this.#remember(msg.course);
          event.course = courseInfo(msg.course);
        }
        this.#run(event);
        return;
      }
      case 'start':
        this.#run({ type: 'start', at, playerId: memberId });
        this.log?.info({ event: 'course_started', room: this.code }, 'course started');
        return;
      case 'shot':
        return this.#shoot(memberId, msg.vx, msg.vy, at);
      default:
        throw new GameError(ERROR.UNKNOWN_TYPE, `${msg.type} is not a room message`);
    }
  }

  /**
   * Whether this connection may `configure` or `start` now, before a course is resolved.
   * @param {Connection} conn
   * @param {'configure' | 'start'} what
   */
  checkHostAction(conn, what) {
    this.#alive();
    const memberId = this.members.get(conn);
    if (memberId === undefined) throw new GameError(ERROR.NOT_IN_ROOM, 'not in this room');
    if (!playerById(this.state, memberId)) {
      throw new GameError(ERROR.NOT_A_PLAYER, `spectators cannot send ${what}`);
    }
    const refusal = hostActionRefusal(this.state, memberId, what);
    if (refusal) throw refusal;
  }

  /** Ends the room: every timer stops, every connection is closed with 4011. */
  dispose() {
    if (this.disposed) return;
    this.disposed = true;
    for (const handle of this.timers.values()) this.clock.clearTimeout(handle);
    this.timers.clear();
    if (this.emptyTimer) this.clock.clearTimeout(this.emptyTimer);
    this.emptyTimer = null;
    for (const conn of this.members.keys()) conn.close(CLOSE.ROOM_CLOSED, 'room closed');
    this.members.clear();
    this.conns.clear();
    this.eventLog?.close?.();
    this.log?.info({ event: 'room_disposed', room: this.code }, 'room disposed');
    this.onDispose(this);
  }

  // ---------------------------------------------------------------- views

  /** Counts for metrics. */
  get stats() {
    let connected = 0;
    for (const p of this.state.players) if (p.connected) connected += 1;
    return {
      players: this.state.players.length,
      connected,
      spectators: this.state.spectators.length,
    };
  }

  /** The full state of the room, as sent in welcome and snapshot. */
  snapshot() {
    return JSON.parse(this.#roomText().text);
  }

  /** The snapshot's text, with the hole's world spliced in (message-text.js). */
  #roomText() {
    return this.#snapshotText(snapshotView(this.state, this.clock.now()));
  }

  /** @param {Record<string, any>} snapshot */
  #snapshotText(snapshot) {
    return new JsonText(objectText({ ...snapshot, hole: this.#holeText(snapshot.hole) }));
  }

  /** @param {Record<string, any> | null} hole  a holeView */
  #holeText(hole) {
    if (!hole) return null;
    const def = this.defs.get(hole.levelId);
    return def ? holeText(def, hole) : hole;
  }

  // ---------------------------------------------------------------- the shell

  /**
   * Applies one event, logs it and carries out what the match asks. The reply (welcome,
   * left) goes to `from.conn`, which a join or resume attaches first.
   * @param {Record<string, any>} event
   * @param {{ conn?: Connection, ref?: unknown, token?: string }} [from]
   * @returns {string | undefined}  the member the reply is for
   */
  #run(event, from = {}) {
    const { out } = apply(this.state, event); // a GameError leaves the state as it was
    this.eventLog?.append(event);
    const reply = out.find((e) => e.kind === 'send' && e.reply);
    const replyTo = reply?.kind === 'send' ? reply.to : undefined;
    if (from.conn && replyTo !== undefined && (event.type === 'join' || event.type === 'resume')) {
      this.#attach(from.conn, replyTo);
    }
    for (const effect of out) {
      if (effect.kind === 'timer') this.#setTimer(effect.key, effect.at, effect.event);
      else if (effect.kind === 'cancel') this.#clearTimer(effect.key);
      else if (effect.reply) this.#reply(from, effect.message);
      else this.#broadcast(effect.message, effect.except);
    }
    return replyTo;
  }

  /**
   * @param {Connection} conn
   * @param {string} memberId
   */
  #attach(conn, memberId) {
    const previous = this.conns.get(memberId);
    if (previous && previous !== conn) {
      this.members.delete(previous);
      previous.close(CLOSE.REPLACED, 'seat resumed on another connection');
    }
    this.members.set(conn, memberId);
    this.conns.set(memberId, conn);
    this.#updateEmpty();
  }

  /** @param {Connection} conn */
  #detach(conn) {
    const memberId = this.members.get(conn);
    this.members.delete(conn);
    if (memberId !== undefined && this.conns.get(memberId) === conn) this.conns.delete(memberId);
  }

  /**
   * @param {{ conn?: Connection, ref?: unknown, token?: string }} from
   * @param {Record<string, any>} message
   */
  #reply(from, message) {
    if (!from.conn) return;
    const ref = from.ref ?? undefined;
    if (message.type === SERVER.WELCOME) {
      const you =
        from.token && message.you.role === ROLE.PLAYER
          ? { ...message.you, token: from.token }
          : message.you;
      from.conn.send(
        messageText(SERVER.WELCOME, {
          you,
          room: this.#snapshotText(message.room),
          serverTime: message.serverTime,
          ref,
        }),
      );
      return;
    }
    from.conn.send(encodeMessage({ ...message, ...(ref === undefined ? {} : { ref }) }));
  }

  /**
   * Encodes once and sends the same text to every attached connection.
   * @param {Record<string, any>} message
   * @param {string} [except]  a member id
   */
  #broadcast(message, except) {
    if (message.type === SERVER.SHOT_RESULT) this.#rememberShot(message.shotId, message.hash);
    if (message.type === SERVER.COURSE_END) {
      this.log?.info({ event: 'course_finished', room: this.code }, 'course finished');
    }
    if (this.members.size === 0) return;
    const { type, ...fields } = message;
    const text =
      type === SERVER.HOLE_START
        ? messageText(type, { ...fields, hole: this.#holeText(fields.hole) })
        : encodeMessage(/** @type {any} */ (message));
    const skip = except === undefined ? undefined : this.conns.get(except);
    for (const conn of this.members.keys()) if (conn !== skip) conn.send(text);
  }

  /**
   * @param {string} key
   * @param {number} at
   * @param {Record<string, any>} event
   */
  #setTimer(key, at, event) {
    this.#clearTimer(key);
    const handle = this.clock.setTimeout(
      () => {
        this.timers.delete(key);
        this.#fire({ ...event, at: this.clock.now() });
      },
      Math.max(0, at - this.clock.now()),
    );
    this.timers.set(key, handle);
  }

  /** @param {string} key */
  #clearTimer(key) {
    const handle = this.timers.get(key);
    if (handle === undefined) return;
    this.clock.clearTimeout(handle);
    this.timers.delete(key);
  }

  /** @param {Record<string, any>} event  a timer the match set, now due */
  #fire(event) {
    if (this.disposed) return;
    try {
      this.#run(event);
    } catch (err) {
      this.log?.error(
        { event: 'timer_failed', room: this.code, err, timer: event.type },
        'timer failed',
      );
    }
  }

  // ---------------------------------------------------------------- shots

  /**
   * Checks the shot, simulates it to its end, and lets the match take it with its result.
   * @param {string} playerId
   * @param {number} vx
   * @param {number} vy
   * @param {number} at
   */
  #shoot(playerId, vx, vy, at) {
    const plan = shotPlan(this.state, playerId, vx, vy, at);
    if (plan.refusal) {
      const { code, message, field } = plan.refusal;
      this.metrics.shotRejected(code);
      throw new GameError(code, message, field ? { field } : {});
    }
    const def = this.defs.get(plan.levelId);
    let result;
    try {
      if (!def) throw new Error(`no world for level ${plan.levelId}`);
      const end = this.simulate(
        def.world,
        { x: plan.start.x, y: plan.start.y, vx: plan.velocity.vx, vy: plan.velocity.vy },
        { dtS: plan.dtS, maxTimeS: plan.maxTimeS, record: false },
      );
      result = { x: end.x, y: end.y, t: end.t, outcome: end.outcome, hash: end.hash ?? null };
    } catch (err) {
      // A physics failure must not take the room down: the ball stays where it was.
      this.log?.error({ event: 'simulation_failed', room: this.code, err }, 'simulation failed');
      result = { x: plan.start.x, y: plan.start.y, t: 0, outcome: 'rest', hash: null };
    }
    this.#run({ type: 'shot', at, playerId, vx, vy, result });
    this.metrics.shotAccepted();
  }

  /**
   * @param {number} shotId
   * @param {string | null} hash
   */
  #rememberShot(shotId, hash) {
    this.recentShots.set(shotId, { hash, reported: new Set() });
    if (this.recentShots.size > RECENT_SHOTS) {
      this.recentShots.delete(/** @type {number} */ (this.recentShots.keys().next().value));
    }
  }

  /**
   * A client's replay disagreed: count it once per connection and shot, if it really does.
   * A shot still rolling has no result to disagree with yet: UNKNOWN_SHOT.
   * @param {Connection} conn
   * @param {number} shotId
   * @param {string} hash
   */
  #desync(conn, shotId, hash) {
    const known = this.recentShots.get(shotId);
    if (!known)
      throw new GameError(ERROR.UNKNOWN_SHOT, `shot ${shotId} has no result yet or is not known`);
    if (known.reported.has(conn) || known.hash === hash) return;
    known.reported.add(conn);
    this.metrics.replayMismatch();
    this.log?.warn(
      { event: 'replay_mismatch', room: this.code, shotId, server: known.hash, client: hash },
      'client replay disagreed',
    );
  }

  // ---------------------------------------------------------------- helpers

  /** @param {Course | null} course */
  #remember(course) {
    for (const def of course?.holes ?? []) this.defs.set(def.levelId, def);
  }

  #updateEmpty() {
    if (this.disposed) return;
    if (this.members.size > 0) {
      if (this.emptyTimer) this.clock.clearTimeout(this.emptyTimer);
      this.emptyTimer = null;
    } else if (!this.emptyTimer) {
      this.emptyTimer = this.clock.setTimeout(() => {
        this.emptyTimer = null;
        this.dispose();
      }, this.limits.emptyTtlMs);
    }
  }

  #alive() {
    if (this.disposed) throw new GameError(ERROR.ROOM_NOT_FOUND, `room ${this.code} is closed`);
  }
}
