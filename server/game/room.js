/**
 * One room: the shell around its Match (shared/game/match). The shell holds no game rule.
 * It turns socket messages and timers into events, appends each accepted event to the
 * room's event log, applies it, and carries out what the match asks (`out`): messages to
 * connections, timers to set or cancel.
 *
 *   socket message ─► event ─► apply(state, event) ─► log ─► out ─► sockets, timers
 *                       (refused: GameError to the sender, nothing logged; out waits for the log)
 *
 * What stays here is what a process has and a log must not: connections (members.js),
 * reconnect tokens (the match keeps their hashes), the compiled worlds shots are simulated
 * in, timer handles, replay reports and the empty-room timer. The lifecycle is explicit
 * (`join`, `resume`, `disconnect`, `leave`, `handle`, `dispose`) and time comes from the
 * injected clock, so tests drive whole games in memory.
 */
import { SERVER, ERROR, CLOSE, ROLE, SHARE_PATH_PREFIX } from '../../shared/protocol.js';
import { GameError, OPTION_KEYS } from '../../shared/game/index.js';
import {
  apply,
  hostActionRefusal,
  playerById,
  shotPlan,
  snapshotView,
  stateHash,
} from '../../shared/game/match/index.js';
import { roomText, serverMessageText } from './message-text.js';
import { hashToken as sha256Token } from './secrets.js';
import { courseInfo } from './course-info.js';
import { MatchTimers } from './match-timers.js';
import { EmptyTimer } from './empty-timer.js';
import { LogGate } from './log-gate.js';
import { LoggedEffects } from './logged-effects.js';
import { Members, sendNow } from './members.js';
import { ReplayReports } from './replay-reports.js';
import { simulatePlannedShot } from './shot-simulation.js';

/** @typedef {import('./members.js').Connection} Connection */
/** @typedef {import('./course-info.js').HoleDef} HoleDef */
/** @typedef {import('./course-info.js').Course} Course */
/** @typedef {import('./event-log.js').EventLog} EventLog */
/** @typedef {import('./event-log.js').Send} Send */
/**
 * A hole's replay once kept: its id, and what its finishes set (server/records/records.js).
 * @typedef {{ replayId: string, records: import('../records/records.js').RecordNews[] }} HoleKept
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
 * @property {() => void} [roomCreated]  the registry opened a new room (not one adopted)
 */

const noMetrics = /** @type {RoomMetrics} */ ({
  shotAccepted() {},
  shotRejected() {},
  replayMismatch() {},
});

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
   * @param {{ state: any, timers: Array<{ key: string, at: number, event: any }>,
   *   defs: HoleDef[] }} [deps.restored]  a room rebuilt from its log (no create is logged)
   * @param {(room: Room, reason: string) => void} [deps.onDispose]
   * @param {(replay: import('../../shared/game/replay/replay.js').HoleReplay,
   *   def: HoleDef | undefined, finish: { at: number, identities: Record<string, string | null> })
   *   => Promise<HoleKept | null> | HoleKept | null | void} [deps.onReplay]  a hole has ended:
   *   its replay, to keep and count for the records; settles, once stored, with the id it is
   *   kept under and the records it set (which the hole's end names), or gives them at once
   * @param {RoomMetrics} [deps.metrics]
   * @param {{ info: Function, warn: Function, error: Function, debug: Function }} [deps.log]
   */
  constructor(deps) {
    const { emptyTtlMs, ...limits } = deps.limits;
    this.code = deps.code;
    this.clock = deps.clock;
    this.simulate = deps.simulate;
    this.newSecret = deps.newSecret;
    this.hashToken = deps.hashToken ?? sha256Token;
    this.eventLog = deps.eventLog ?? null;
    this.onDispose = deps.onDispose ?? (() => {});
    this.onReplay = deps.onReplay ?? (() => {});
    this.metrics = deps.metrics ?? noMetrics;
    this.log = deps.log;
    this.disposed = false;
    /** @type {unknown} a restored room's grace for its members to come back */
    this.returning = null;
    this.members = new Members();
    this.gate = new LogGate(this.eventLog, this.clock, (event) => {
      if (!this.disposed) this.#run(event);
    });
    this.gate.onFailed = (err, event) =>
      this.log?.error({ event: 'event_failed', room: this.code, err, type: event.type }, 'failed');
    this.timers = new MatchTimers(this.clock, (event) => this.gate.submit(event));
    /** @type {Map<string, HoleDef>} every hole this room has been given, by level id */
    this.defs = new Map();
    this.reports = new ReplayReports(this.metrics, this.log, this.code);
    this.effects = new LoggedEffects((err) => {
      this.log?.error({ event: 'room_log_failed', room: this.code, err }, 'event log failed');
      // A cluster's room is rebuilt from its log by whoever its clients resume at.
      this.dispose(this.eventLog?.rebuildable ? 'handover' : 'log_failed');
    });
    this.empty = new EmptyTimer(this.clock, emptyTtlMs, () => this.dispose('ended'));
    this.#remember(deps.course);
    for (const def of deps.restored?.defs ?? []) this.defs.set(def.levelId, def);
    if (deps.restored) {
      // Rebuilt from its log by another process (server/cluster/cluster-node.js): the timers
      // it was waiting for are set again. Its members' sockets died with that process; their
      // clients come back by themselves, so a player counts as connected for a reload's grace
      // (the turn and the hole wait for them as for a reload), then as dropped.
      this.state = deps.restored.state;
      for (const { key, at, event } of deps.restored.timers) this.timers.set(key, at, event);
      for (const { id } of this.state.spectators) this.#drop(id);
      this.returning = this.clock.setTimeout(() => {
        for (const p of this.state.players)
          if (p.connected && !this.members.has(p.id)) this.#drop(p.id);
      }, this.state.limits.resumeGraceMs);
    } else {
      const create = {
        type: 'create',
        at: this.clock.now(),
        code: deps.code,
        shareUrl: deps.shareUrl ?? `${SHARE_PATH_PREFIX}${deps.code}`,
        limits,
        course: courseInfo(deps.course),
      };
      this.state = apply(null, create).state;
      this.effects.after(this.eventLog?.append(create), () => {});
    }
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

  /**
   * Seats a player (or adds a spectator) and answers `welcome`.
   * @param {Connection} conn
   * @param {{ name: string, spectator?: boolean, identity?: string }} who  identity: the
   *   device's identity token (shared/protocol.js IDENTITY_PATTERN), for personal bests
   * @param {unknown} [ref]
   * @returns {{ id: string, role: string, token?: string }}
   */
  join(conn, { name, spectator = false, identity }, ref) {
    this.#alive();
    this.gate.check();
    const token = spectator ? undefined : `${this.code}.${this.newSecret()}`;
    const seat = token
      ? {
          tokenHash: this.hashToken(token),
          ...(identity ? { identityHash: this.hashToken(`identity:${identity}`) } : {}),
        }
      : { spectator: true };
    const id = this.#run(
      { type: 'join', at: this.clock.now(), name, ...seat },
      { conn, ref, token },
    );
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
    this.gate.check();
    const event = { type: 'resume', at: this.clock.now(), tokenHash: this.hashToken(token) };
    const id = this.#run(event, { conn, ref, token });
    return { id, role: ROLE.PLAYER, token };
  }

  /**
   * The connection went away without `leave`: the seat waits for a `resume`.
   * @param {Connection} conn
   */
  disconnect(conn) {
    const memberId = this.members.idOf(conn);
    if (memberId === undefined || this.disposed) return;
    this.members.detach(conn);
    this.gate.submit({ type: 'disconnect', at: this.clock.now(), memberId });
    this.#updateEmpty();
  }

  /**
   * Gives the seat up for good (or stops watching); answers `left`.
   * @param {Connection} conn
   * @param {unknown} [ref]
   */
  leave(conn, ref) {
    const memberId = this.members.idOf(conn);
    if (memberId === undefined) throw new GameError(ERROR.NOT_IN_ROOM, 'not in a room');
    this.gate.check();
    this.#run({ type: 'leave', at: this.clock.now(), memberId }, { conn, ref });
    this.members.detach(conn);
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
    if (msg.type === 'sync') {
      this.#member(conn);
      const room = snapshotView(this.state, this.clock.now());
      conn.send(this.#text({ type: SERVER.SNAPSHOT, room, ref: msg.ref ?? undefined }));
      return;
    }
    const memberId = this.#player(conn, msg.type);
    if (msg.type !== 'desync') this.gate.check();
    const at = this.clock.now();
    switch (msg.type) {
      case 'desync':
        return this.reports.report(conn, msg.shotId, msg.hash);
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
        return this.#shoot(memberId, msg.vx, msg.vy, msg.tick, at);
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
    const refusal = hostActionRefusal(this.state, this.#player(conn, what), what);
    if (refusal) throw refusal;
  }

  /** @param {Connection} conn */
  #member(conn) {
    this.#alive();
    const memberId = this.members.idOf(conn);
    if (memberId === undefined) throw new GameError(ERROR.NOT_IN_ROOM, 'not in this room');
    return memberId;
  }

  /**
   * The seat of a connection; spectators may send only leave, sync and ping.
   * @param {Connection} conn
   * @param {string} what  the message
   */
  #player(conn, what) {
    const memberId = this.#member(conn);
    if (!playerById(this.state, memberId)) {
      throw new GameError(ERROR.NOT_A_PLAYER, `spectators cannot send ${what}`);
    }
    return memberId;
  }

  /**
   * Ends the room here: every timer stops, every connection is closed. `ended` (the room
   * has ended: 4011), `log_failed` (4011), `shutdown` (a lone server stops: 4011), or
   * `handover` (a cluster node gives the room to another: 1001, the clients resume there).
   * @param {'ended' | 'log_failed' | 'shutdown' | 'handover'} [reason]
   */
  dispose(reason = 'ended') {
    if (this.disposed) return;
    this.disposed = true;
    this.timers.clear();
    if (this.returning) this.clock.clearTimeout(this.returning);
    this.gate.stop();
    this.empty.stop();
    if (reason === 'handover')
      this.members.closeAll(CLOSE.GOING_AWAY, 'room moving to another server');
    else this.members.closeAll(CLOSE.ROOM_CLOSED, 'room closed');
    this.eventLog?.close?.();
    this.log?.info({ event: 'room_disposed', room: this.code, reason }, 'room disposed');
    this.onDispose(this, reason);
  }

  /** Counts for metrics. */
  get stats() {
    const { players, spectators } = this.state;
    const connected = players.filter((p) => p.connected).length;
    return { players: players.length, connected, spectators: spectators.length };
  }

  /** The full state of the room, as sent in welcome and snapshot. */
  snapshot() {
    return JSON.parse(roomText(snapshotView(this.state, this.clock.now()), this.defOf).text);
  }

  /** @param {string} levelId */
  defOf = (levelId) => this.defs.get(levelId);

  /** @param {Record<string, any>} message  one of the Match's */
  #text(message) {
    return serverMessageText(message, this.defOf);
  }

  /**
   * Applies one event, logs it and, once it is logged, carries out what the match asks
   * (logged-effects.js). The reply (welcome, left) goes to `from.conn`, which a join or
   * resume attaches at once, to hear nothing before its welcome (members.js).
   *
   * With a log that can send (a cluster's, event-log.js `appendSending`), nothing waiting
   * before this event, and no replay to store first, the effects are carried out at once
   * and only the sends wait: those to other processes ride on the append (published once
   * the event is stored), the rest go once it is.
   * @param {Record<string, any>} event
   * @param {{ conn?: Connection, ref?: unknown, token?: string }} [from]
   * @returns {string | undefined}  the member the reply is for
   */
  #run(event, from = {}) {
    const { out } = apply(this.state, event); // a GameError leaves the state as it was
    const log = this.eventLog;
    const sending =
      log?.appendSending && this.effects.settled && !out.some((e) => e.kind === 'replay');
    const logged = sending ? undefined : log?.append(event);
    const reply = out.find((e) => e.kind === 'send' && e.reply);
    const replyTo = reply?.kind === 'send' ? reply.to : undefined;
    const seats = event.type === 'join' || event.type === 'resume';
    if (from.conn && replyTo !== undefined && seats) {
      const replaced = this.members.attach(from.conn, replyTo);
      replaced?.close(CLOSE.REPLACED, 'seat resumed on another connection');
      this.#updateEmpty();
    }
    const carryOut = (/** @type {(conn: Connection, text: string) => void} */ send) => {
      if (this.disposed) return;
      if (from.conn) this.members.welcomed(from.conn);
      // A welcome goes only to a connection still attached (it may have dropped meanwhile).
      if (seats && from.conn && this.members.idOf(from.conn) !== replyTo) from = {};
      this.#carryOut(out, from, 0, null, send);
    };
    if (!sending) {
      this.effects.after(logged, () => carryOut(sendNow));
      return replyTo;
    }
    /** @type {Send[]} */
    const sends = [];
    carryOut((conn, text) => sends.push([conn, text]));
    const done = /** @type {Required<EventLog>} */ (log).appendSending(event, sends);
    this.effects.after(done.logged, () => {
      if (this.disposed) return;
      for (const [conn, text] of done.later) conn.send(text);
    });
    return replyTo;
  }

  /**
   * Carries out an event's effects from `start` on. A hole's replay is stored before the
   * rest (the hole's end, which names it, then never names one that cannot be fetched yet);
   * the rest waits for it in the effects' queue, so that later events still come after.
   * @param {import('../../shared/game/match/effects.js').Effect[]} out
   * @param {{ conn?: Connection, ref?: unknown, token?: string }} from
   * @param {number} start
   * @param {HoleKept | null} kept  the replay stored for this event, if any
   * @param {(conn: Connection, text: string) => void} [send]  how its texts go (at once)
   */
  #carryOut(out, from, start, kept, send = sendNow) {
    for (let k = start; k < out.length; k += 1) {
      const effect = out[k];
      if (effect.kind === 'timer') this.timers.set(effect.key, effect.at, effect.event);
      else if (effect.kind === 'cancel') this.timers.cancel(effect.key);
      else if (effect.kind === 'replay') {
        const { replay, at, index, identities } = effect;
        const stored = this.onReplay(replay, this.defOf(replay.levelId), { at, identities });
        if (!stored) continue;
        /** @param {HoleKept | null} done */
        const carryOn = (done) => {
          if (this.disposed) return;
          // The room remembers it (its log too), for the snapshots of the rest of the course.
          if (done) {
            const { replayId, records } = done;
            const { startedAt } = replay;
            const event = { type: 'holeKept', at: this.clock.now(), index, startedAt };
            this.gate.submit({ ...event, replayId, records });
          }
          this.#carryOut(out, from, k + 1, done);
        };
        if (!('then' in stored)) return carryOn(stored); // kept at once (a store in memory)
        /** @type {HoleKept | null} */
        let done = null;
        // A replay that could not be stored is not named; it never takes the room down.
        const settled = stored.then(
          (value) => (done = value),
          () => null,
        );
        this.effects.after(settled, () => carryOn(done));
        return;
      } else if (kept && effect.message.type === SERVER.HOLE_END) {
        // The hole's end names its replay and the records it set.
        this.#broadcast({ ...effect.message, replayId: kept.replayId, records: kept.records });
      } else if (effect.reply) this.#reply(from, effect.message, send);
      else this.#broadcast(effect.message, effect.except, send);
    }
  }

  /**
   * The direct answer to the member whose event this is, with what only the shell knows:
   * the request's `ref`, and in a player's welcome the reconnect token.
   * @param {{ conn?: Connection, ref?: unknown, token?: string }} from
   * @param {Record<string, any>} message
   * @param {(conn: Connection, text: string) => void} [send]
   */
  #reply(from, message, send = sendNow) {
    if (!from.conn) return;
    const reply = { ...message, ref: from.ref ?? undefined };
    if (message.type === SERVER.WELCOME && from.token && message.you.role === ROLE.PLAYER) {
      reply.you = { ...message.you, token: from.token };
    }
    send(from.conn, this.#text(reply));
  }

  /**
   * Encodes once and sends the same text to every attached connection.
   * @param {Record<string, any>} message
   * @param {string} [except]  a member id
   * @param {(conn: Connection, text: string) => void} [send]
   */
  #broadcast(message, except, send = sendNow) {
    if (message.type === SERVER.SHOT_RESULT) this.reports.remember(message.shotId, message.hash);
    if (message.type === SERVER.COURSE_END) {
      this.log?.info({ event: 'course_finished', room: this.code }, 'course finished');
    }
    if (this.members.size > 0) this.members.sendAll(this.#text(message), except, send);
  }

  /**
   * Checks the shot, simulates it to its end, and lets the match take it with its result.
   * @param {string} playerId
   * @param {number} vx
   * @param {number} vy
   * @param {number | undefined} tick  the hole tick the player shot at, if they said
   * @param {number} at
   */
  #shoot(playerId, vx, vy, tick, at) {
    const plan = shotPlan(this.state, playerId, vx, vy, at, tick);
    if (plan.refusal) {
      const { code, message, field } = plan.refusal;
      this.metrics.shotRejected(code);
      throw new GameError(code, message, field ? { field } : {});
    }
    const { result, error } = simulatePlannedShot(this.simulate, this.defs.get(plan.levelId), plan);
    if (error) {
      this.log?.error(
        { event: 'simulation_failed', room: this.code, err: error },
        'simulation failed',
      );
    }
    this.#run({ type: 'shot', at, playerId, vx, vy, tick: plan.tick, result });
    this.metrics.shotAccepted();
  }

  /** @param {Course | null} course */
  #remember(course) {
    for (const def of course?.holes ?? []) this.defs.set(def.levelId, def);
  }

  /** @param {string} memberId  a member with no connection here */
  #drop(memberId) {
    this.gate.submit({ type: 'disconnect', at: this.clock.now(), memberId });
  }

  #updateEmpty() {
    if (!this.disposed) this.empty.update(this.members.size === 0);
  }

  #alive() {
    if (this.disposed) throw new GameError(ERROR.ROOM_NOT_FOUND, `room ${this.code} is closed`);
  }
}
