/**
 * One room: its roster (seats, spectators, host), its options and course, and the game
 * played in it. The lifecycle is explicit: `join`, `resume`, `disconnect`, `leave`,
 * `handle` (the in-room messages) and `dispose`, each a method, with no sockets inside:
 * a connection is anything with `send(text)` and `close(code, reason)`, and time comes
 * from an injected clock, so tests drive whole games in memory.
 *
 * The room is the authority: it checks each shot, simulates it to its end with the shared
 * physics, broadcasts the shot at once and its result when the ball would come to rest in
 * real time (docs/protocol.md, "The model").
 */
import {
  SERVER,
  ERROR,
  CLOSE,
  PHASE,
  MODE,
  ROLE,
  LEAVE_REASON,
  DEFAULT_OPTIONS,
  SHARE_PATH_PREFIX,
  encodeMessage,
} from '../../shared/protocol.js';
import {
  PLAYER_COLORS,
  checkShotVector,
  shotVelocity,
  scoreShot,
  timeoutScore,
  missedScore,
  isHoleOver,
  isCourseOver,
  nextTurnSeat,
  buildScoreboard,
} from '../../shared/game/index.js';
import { GameError } from './game-error.js';
import { JsonText, holeText, messageText, objectText } from './message-text.js';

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
 * @typedef {object} RoomLimits
 * @property {number} maxPlayers        seats the server allows per room (1 to 8)
 * @property {number} maxSpectators
 * @property {number} reconnectGraceMs  how long a dropped player's seat is kept
 * @property {number} emptyTtlMs        how long a room with no connection lives
 * @property {number} hostHandoverMs    how long a dropped host keeps the role
 * @property {number} betweenHolesMs    pause between holeEnd and the next holeStart
 */

/**
 * @typedef {object} RoomMetrics
 * @property {() => void} shotAccepted
 * @property {(code: string) => void} shotRejected
 * @property {(seconds: number) => void} simulated
 * @property {() => void} replayMismatch
 */

const noMetrics = /** @type {RoomMetrics} */ ({
  shotAccepted() {},
  shotRejected() {},
  simulated() {},
  replayMismatch() {},
});

/** How many finished shots the room remembers for `desync` reports. */
const RECENT_SHOTS = 256;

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
   * @param {(room: Room) => void} [deps.onDispose]
   * @param {RoomMetrics} [deps.metrics]
   * @param {{ info: Function, warn: Function, error: Function, debug: Function }} [deps.log]
   */
  constructor(deps) {
    this.code = deps.code;
    this.sharePath = `${SHARE_PATH_PREFIX}${deps.code}`;
    this.shareUrl = deps.shareUrl ?? this.sharePath;
    this.clock = deps.clock;
    this.limits = deps.limits;
    this.simulate = deps.simulate;
    this.newSecret = deps.newSecret;
    this.onDispose = deps.onDispose ?? (() => {});
    this.metrics = deps.metrics ?? noMetrics;
    this.log = deps.log;
    this.disposed = false;

    this.options = { ...DEFAULT_OPTIONS, maxPlayers: deps.limits.maxPlayers };
    /** @type {Course | null} */
    this.course = deps.course;
    this.phase = PHASE.LOBBY;

    /** @type {Map<string, Player>} by id */
    this.players = new Map();
    /** @type {Map<string, Player>} by reconnect token */
    this.tokens = new Map();
    /** @type {Map<Connection, Member>} every attached connection */
    this.members = new Map();
    /** @type {Set<Spectator>} */
    this.spectators = new Set();
    /** @type {string | null} */
    this.hostId = null;
    this.idSeq = 0;
    this.shotSeq = 0;

    this.holeIndex = -1;
    /** @type {HoleState | null} */
    this.hole = null;
    /** @type {{ playerId: string | null, deadline: number | null, timer: unknown }} */
    this.turn = { playerId: null, deadline: null, timer: null };
    /** @type {number | null} */
    this.nextHoleAt = null;
    this.betweenTimer = null;
    this.emptyTimer = null;
    /** @type {Map<number, { hash: string | null, reported: Set<Connection> }>} */
    this.recentShots = new Map();
    this.#updateEmpty();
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
    if (spectator) {
      if (this.spectators.size >= this.limits.maxSpectators) {
        throw new GameError(ERROR.SPECTATORS_FULL, `room ${this.code} has no spectator place left`);
      }
      const watcher = { id: `s${++this.idSeq}`, name, conn };
      this.spectators.add(watcher);
      this.members.set(conn, { role: ROLE.SPECTATOR, spectator: watcher });
      this.#welcome(conn, { id: watcher.id, role: ROLE.SPECTATOR, name }, ref);
      this.#broadcast({ type: SERVER.SPECTATORS, count: this.spectators.size }, conn);
      this.#updateEmpty();
      return { id: watcher.id, role: ROLE.SPECTATOR };
    }
    if (this.players.size >= this.options.maxPlayers) {
      throw new GameError(
        ERROR.ROOM_FULL,
        `room ${this.code} is full (${this.options.maxPlayers} players)`,
      );
    }
    const seat = this.#freeSeat();
    const token = `${this.code}.${this.newSecret()}`;
    /** @type {Player} */
    const player = {
      id: `p${++this.idSeq}`,
      name: this.#uniqueName(name),
      color: PLAYER_COLORS[seat],
      seat,
      token,
      conn,
      expiresAt: null,
      expiryTimer: null,
      hostTimer: null,
      ball: this.hole ? { ...this.hole.def.physics.tee } : { x: 0, y: 0 },
      shot: null,
      shotTimer: null,
      strokes: 0,
      status: null,
      scores: [],
      statuses: [],
    };
    this.#resetScores(player, this.hole?.course ?? this.course);
    // Holes played before a late joiner came score the cap ("missed").
    const missedUpTo = this.phase === PHASE.PLAYING ? this.holeIndex : this.#finishedHoles();
    for (let i = 0; i < missedUpTo; i += 1)
      this.#record(player, i, missedScore(this.options.maxStrokes));
    if (this.phase !== PHASE.PLAYING && this.hole) {
      player.status = player.statuses[this.holeIndex] ?? null;
      player.strokes = player.scores[this.holeIndex] ?? 0;
    } else if (this.hole?.timeUp) {
      this.#timeOut(player); // too late for this hole: it ends when the rolling balls stop
    }
    this.players.set(player.id, player);
    this.tokens.set(token, player);
    this.members.set(conn, { role: ROLE.PLAYER, player });
    if (this.hostId === null) this.hostId = player.id;
    this.#welcome(conn, { id: player.id, role: ROLE.PLAYER, name: player.name, token }, ref);
    this.#broadcast({ type: SERVER.PLAYER_JOINED, player: this.#playerView(player) }, conn);
    this.log?.info({ event: 'player_joined', room: this.code, player: player.id }, 'player joined');
    if (this.phase === PHASE.PLAYING && this.options.mode === MODE.TURNS && !this.turn.playerId) {
      this.#advanceTurn(-1);
    }
    this.#updateEmpty();
    return { id: player.id, role: ROLE.PLAYER, token };
  }

  /**
   * Gives a dropped (or still connected) seat to a new connection.
   * @param {Connection} conn
   * @param {string} token
   * @param {unknown} [ref]
   */
  resume(conn, token, ref) {
    this.#alive();
    const player = this.tokens.get(token);
    if (!player) throw new GameError(ERROR.TOKEN_INVALID, 'reconnect token unknown or expired');
    const previous = player.conn;
    if (previous) {
      this.members.delete(previous);
      previous.close(CLOSE.REPLACED, 'seat resumed on another connection');
    }
    this.#clearTimer(player, 'expiryTimer');
    this.#clearTimer(player, 'hostTimer');
    player.conn = conn;
    player.expiresAt = null;
    this.members.set(conn, { role: ROLE.PLAYER, player });
    this.#welcome(conn, { id: player.id, role: ROLE.PLAYER, name: player.name, token }, ref);
    if (!previous) {
      this.#broadcast(
        { type: SERVER.PLAYER_CONNECTION, playerId: player.id, connected: true, expiresAt: null },
        conn,
      );
    }
    // No host, or a host away past the hand-over time with no one else here to take over.
    const host = this.hostId ? this.players.get(this.hostId) : undefined;
    if (!host || (host !== player && !host.conn && !host.hostTimer)) this.#setHost(player.id);
    if (this.phase === PHASE.PLAYING && this.options.mode === MODE.TURNS && !this.turn.playerId) {
      this.#advanceTurn(player.seat - 1);
    }
    this.#updateEmpty();
    return { id: player.id, role: ROLE.PLAYER, token };
  }

  /**
   * The connection went away without `leave`: the seat waits for a `resume`.
   * @param {Connection} conn
   */
  disconnect(conn) {
    const member = this.members.get(conn);
    if (!member || this.disposed) return;
    this.members.delete(conn);
    if (member.spectator) {
      this.spectators.delete(member.spectator);
      this.#broadcast({ type: SERVER.SPECTATORS, count: this.spectators.size });
      this.#updateEmpty();
      return;
    }
    const player = /** @type {Player} */ (member.player);
    player.conn = null;
    player.expiresAt = this.clock.now() + this.limits.reconnectGraceMs;
    player.expiryTimer = this.clock.setTimeout(() => {
      player.expiryTimer = null;
      this.#removePlayer(player, LEAVE_REASON.EXPIRED);
    }, this.limits.reconnectGraceMs);
    this.#broadcast({
      type: SERVER.PLAYER_CONNECTION,
      playerId: player.id,
      connected: false,
      expiresAt: player.expiresAt,
    });
    if (this.hostId === player.id) {
      player.hostTimer = this.clock.setTimeout(() => {
        player.hostTimer = null;
        this.#passHost();
      }, this.limits.hostHandoverMs);
    }
    if (this.turn.playerId === player.id && !player.shot) this.#advanceTurn(player.seat);
    this.#updateEmpty();
  }

  /**
   * Gives the seat up for good (or stops watching); answers `left`.
   * @param {Connection} conn
   * @param {unknown} [ref]
   */
  leave(conn, ref) {
    const member = this.members.get(conn);
    if (!member) throw new GameError(ERROR.NOT_IN_ROOM, 'not in a room');
    this.#send(conn, { type: SERVER.LEFT, ...(ref === undefined ? {} : { ref }) });
    if (member.spectator) {
      this.disconnect(conn);
      return;
    }
    this.members.delete(conn);
    const player = /** @type {Player} */ (member.player);
    player.conn = null;
    this.#removePlayer(player, LEAVE_REASON.LEFT);
  }

  /**
   * The in-room messages, already checked against their schema.
   * @param {Connection} conn
   * @param {{ type: string, ref?: unknown } & Record<string, any>} msg
   */
  handle(conn, msg) {
    this.#alive();
    const member = this.members.get(conn);
    if (!member) throw new GameError(ERROR.NOT_IN_ROOM, 'not in this room');
    switch (msg.type) {
      case 'sync':
        conn.send(
          messageText(SERVER.SNAPSHOT, { room: this.#snapshotText(), ref: msg.ref ?? undefined }),
        );
        return;
      case 'desync':
        this.#desync(conn, msg.shotId, msg.hash);
        return;
    }
    if (!member.player) {
      throw new GameError(ERROR.NOT_A_PLAYER, `spectators cannot send ${msg.type}`);
    }
    switch (msg.type) {
      case 'configure':
        this.#configure(member.player, msg);
        return;
      case 'start':
        this.#start(member.player);
        return;
      case 'shot':
        this.#shoot(member.player, msg.vx, msg.vy);
        return;
      default:
        throw new GameError(ERROR.UNKNOWN_TYPE, `${msg.type} is not a room message`);
    }
  }

  /** Ends the room: every timer stops, every connection is closed with 4011. */
  dispose() {
    if (this.disposed) return;
    this.disposed = true;
    for (const player of this.players.values()) {
      this.#clearTimer(player, 'expiryTimer');
      this.#clearTimer(player, 'hostTimer');
      this.#clearTimer(player, 'shotTimer');
    }
    this.#clearHoleTimers();
    this.#clear('betweenTimer');
    this.#clear('emptyTimer');
    for (const conn of this.members.keys()) conn.close(CLOSE.ROOM_CLOSED, 'room closed');
    this.members.clear();
    this.log?.info({ event: 'room_disposed', room: this.code }, 'room disposed');
    this.onDispose(this);
  }

  // ---------------------------------------------------------------- views

  /** Counts for metrics. */
  get stats() {
    let connected = 0;
    for (const player of this.players.values()) if (player.conn) connected += 1;
    return { players: this.players.size, connected, spectators: this.spectators.size };
  }

  /** The full state of the room, as sent in welcome and snapshot. */
  snapshot() {
    return this.#snapshotMembers(this.#holeView());
  }

  /** The snapshot's text, with the hole's cached text spliced in (message-text.js). */
  #snapshotText() {
    return new JsonText(objectText(this.#snapshotMembers(this.#holeText())));
  }

  /** @param {unknown} hole  the Hole object, or its text */
  #snapshotMembers(hole) {
    return {
      code: this.code,
      sharePath: this.sharePath,
      shareUrl: this.shareUrl,
      phase: this.phase,
      hostId: this.hostId,
      options: { ...this.options },
      course: this.#courseView(),
      players: this.#seated().map((p) => this.#playerView(p)),
      spectators: this.spectators.size,
      hole,
      turn: this.#turnView(),
      scoreboard: this.holeIndex >= 0 ? this.#scoreboard() : null,
      nextHoleAt: this.nextHoleAt,
      serverTime: this.clock.now(),
    };
  }

  #courseView() {
    if (!this.course) return null;
    return {
      id: this.course.id,
      name: this.course.name,
      holes: this.course.holes.map((h) => ({ levelId: h.levelId, name: h.name, par: h.par })),
    };
  }

  /** @param {Player} p */
  #playerView(p) {
    return {
      id: p.id,
      name: p.name,
      color: p.color,
      seat: p.seat,
      host: p.id === this.hostId,
      connected: p.conn !== null,
      ball: { x: p.ball.x, y: p.ball.y },
      shot: p.shot ? this.#shotView(p.shot, true) : null,
      strokes: p.strokes,
      holeStatus: p.status,
      scores: [...p.scores],
      total: p.scores.reduce((sum, s) => sum + (s ?? 0), 0),
    };
  }

  /**
   * @param {Shot} shot
   * @param {boolean} [withElapsed]
   */
  #shotView(shot, withElapsed = false) {
    const view = {
      shotId: shot.shotId,
      playerId: shot.playerId,
      hole: shot.hole,
      start: { ...shot.start },
      vector: { ...shot.vector },
      velocity: { ...shot.velocity },
      tick: shot.tick,
      startedAt: shot.startedAt,
      strokes: shot.strokes,
    };
    if (withElapsed) return { ...view, elapsedMs: this.clock.now() - shot.startedAt };
    return view;
  }

  /** The Hole object; parsed from its text, so both views can never differ. */
  #holeView() {
    const text = this.#holeText();
    return text && JSON.parse(text.text);
  }

  /** The Hole object's text, made once per hole and deadline (message-text.js). */
  #holeText() {
    if (!this.hole) return null;
    const hole = this.hole;
    hole.text ??= holeText(hole.def, {
      index: this.holeIndex,
      count: hole.count,
      startedAt: hole.startedAt,
      deadline: hole.deadline,
    });
    return hole.text;
  }

  #turnView() {
    if (this.options.mode !== MODE.TURNS || this.phase !== PHASE.PLAYING) return null;
    return { playerId: this.turn.playerId, deadline: this.turn.deadline };
  }

  #scoreboard() {
    const holes = this.hole ? this.hole.course.holes : /** @type {Course} */ (this.course).holes;
    return buildScoreboard(
      holes,
      this.#seated().map((p) => ({
        playerId: p.id,
        name: p.name,
        color: p.color,
        scores: p.scores,
        statuses: p.statuses,
      })),
    );
  }

  // ---------------------------------------------------------------- roster

  #seated() {
    return [...this.players.values()].sort((a, b) => a.seat - b.seat);
  }

  #freeSeat() {
    const taken = new Set([...this.players.values()].map((p) => p.seat));
    let seat = 0;
    while (taken.has(seat)) seat += 1;
    return seat;
  }

  /** @param {string} name */
  #uniqueName(name) {
    const taken = new Set([...this.players.values()].map((p) => p.name.toLowerCase()));
    if (!taken.has(name.toLowerCase())) return name;
    for (let n = 2; ; n += 1) {
      const candidate = `${name} (${n})`;
      if (!taken.has(candidate.toLowerCase())) return candidate;
    }
  }

  /**
   * @param {Connection} conn
   * @param {{ id: string, role: string, name: string, token?: string }} you
   * @param {unknown} ref
   */
  #welcome(conn, you, ref) {
    conn.send(
      messageText(SERVER.WELCOME, {
        you,
        room: this.#snapshotText(),
        serverTime: this.clock.now(),
        ref: ref ?? undefined,
      }),
    );
  }

  /**
   * @param {Player} player
   * @param {string} reason
   */
  #removePlayer(player, reason) {
    if (!this.players.has(player.id)) return;
    this.#clearTimer(player, 'expiryTimer');
    this.#clearTimer(player, 'hostTimer');
    this.#clearTimer(player, 'shotTimer');
    player.shot = null;
    this.players.delete(player.id);
    this.tokens.delete(player.token);
    this.#broadcast({ type: SERVER.PLAYER_LEFT, playerId: player.id, reason });
    this.log?.info({ event: 'player_left', room: this.code, player: player.id, reason }, 'left');
    if (this.hostId === player.id) this.#passHost();
    if (this.players.size === 0 && this.phase !== PHASE.LOBBY) {
      this.#backToLobby();
    } else if (this.phase === PHASE.PLAYING) {
      if (this.turn.playerId === player.id) this.#advanceTurn(player.seat);
      this.#checkHoleEnd();
    }
    this.#updateEmpty();
  }

  /**
   * The host role goes to the first connected player by seat, or, when the host is gone for
   * good and no one is connected, to the first seated player. A host who is only away keeps
   * the role while no one else is connected.
   */
  #passHost() {
    const current = this.hostId ? this.players.get(this.hostId) : undefined;
    if (current?.conn) return; // came back in time
    const others = this.#seated().filter((p) => p !== current);
    const next = others.find((p) => p.conn) ?? (current ? undefined : others[0]);
    if (next) this.#setHost(next.id);
    else if (!current) this.#setHost(null);
  }

  /** @param {string | null} id */
  #setHost(id) {
    if (this.hostId === id) return;
    this.hostId = id;
    this.#broadcast({ type: SERVER.HOST_CHANGED, hostId: id });
  }

  #updateEmpty() {
    if (this.disposed) return;
    if (this.members.size > 0) {
      this.#clear('emptyTimer');
    } else if (!this.emptyTimer) {
      this.emptyTimer = this.clock.setTimeout(() => {
        this.emptyTimer = null;
        this.dispose();
      }, this.limits.emptyTtlMs);
    }
  }

  // ---------------------------------------------------------------- host actions

  /**
   * @param {Player} player
   * @param {Record<string, any>} msg  schema-checked; `course` already resolved to a Course
   */
  #configure(player, msg) {
    this.#requireHost(player, 'configure');
    if (this.phase !== PHASE.LOBBY && this.phase !== PHASE.FINISHED) {
      throw new GameError(ERROR.WRONG_PHASE, 'options can change only between courses');
    }
    const next = { ...this.options };
    for (const key of ['mode', 'maxStrokes', 'holeTimeLimitS', 'turnTimeLimitS', 'maxPlayers']) {
      if (msg[key] !== undefined) /** @type {any} */ (next)[key] = msg[key];
    }
    if (next.maxPlayers > this.limits.maxPlayers) {
      throw new GameError(
        ERROR.BAD_OPTIONS,
        `maxPlayers: this server allows at most ${this.limits.maxPlayers}`,
        { field: 'maxPlayers' },
      );
    }
    if (next.maxPlayers < this.players.size) {
      throw new GameError(
        ERROR.BAD_OPTIONS,
        `maxPlayers: ${this.players.size} players are already seated`,
        { field: 'maxPlayers' },
      );
    }
    this.options = next;
    if (msg.course !== undefined) this.course = msg.course;
    this.#broadcast({
      type: SERVER.OPTIONS,
      options: { ...this.options },
      course: this.#courseView(),
    });
  }

  /** @param {Player} player */
  #start(player) {
    this.#requireHost(player, 'start');
    if (this.phase !== PHASE.LOBBY && this.phase !== PHASE.FINISHED) {
      throw new GameError(ERROR.WRONG_PHASE, 'a course is already being played');
    }
    if (!this.course || this.course.holes.length === 0) {
      throw new GameError(ERROR.NO_COURSE, 'no course chosen: configure a course first');
    }
    for (const p of this.players.values()) this.#resetScores(p, this.course);
    this.recentShots.clear();
    this.log?.info({ event: 'course_started', room: this.code }, 'course started');
    this.#startHole(0, this.course);
  }

  /**
   * @param {Player} player
   * @param {string} what
   */
  #requireHost(player, what) {
    if (player.id !== this.hostId) throw new GameError(ERROR.NOT_HOST, `only the host may ${what}`);
  }

  // ---------------------------------------------------------------- holes

  /**
   * @param {number} index
   * @param {Course} course  the course being played (kept even if the host configures another)
   */
  #startHole(index, course) {
    this.#clear('betweenTimer');
    this.#clearHoleTimers();
    const def = course.holes[index];
    this.holeIndex = index;
    this.phase = PHASE.PLAYING;
    this.nextHoleAt = null;
    this.hole = {
      def,
      course,
      count: course.holes.length,
      startedAt: this.clock.now(),
      deadline: null,
      deadlineTimer: null,
      timeUp: false,
      text: null,
    };
    for (const p of this.players.values()) {
      this.#clearTimer(p, 'shotTimer');
      p.shot = null;
      p.ball = { ...def.physics.tee };
      p.strokes = 0;
      p.status = null;
    }
    this.turn = { playerId: null, deadline: null, timer: null };
    if (this.options.mode === MODE.TURNS) this.#pickTurn(-1);
    this.#broadcastText(
      messageText(SERVER.HOLE_START, {
        hole: this.#holeText(),
        players: this.#seated().map((p) => this.#playerView(p)),
        turn: this.#turnView(),
      }),
    );
    // Turn-based: the first turn is announced like every other (docs/protocol.md), so a
    // client may follow `turn` messages alone; holeStart.turn carries the same.
    if (this.options.mode === MODE.TURNS) {
      this.#broadcast({
        type: SERVER.TURN,
        playerId: this.turn.playerId,
        deadline: this.turn.deadline,
      });
    }
  }

  #checkHoleEnd() {
    if (this.phase !== PHASE.PLAYING) return;
    const players = [...this.players.values()].map((p) => ({
      status: p.status,
      moving: p.shot !== null,
    }));
    if (isHoleOver(players)) this.#endHole();
  }

  #endHole() {
    const hole = /** @type {HoleState} */ (this.hole);
    this.#clearHoleTimers();
    const results = this.#seated().map((p) => ({
      playerId: p.id,
      strokes: p.strokes,
      status: p.status,
    }));
    const last = isCourseOver(this.holeIndex, hole.count);
    this.phase = last ? PHASE.FINISHED : PHASE.BETWEEN;
    this.nextHoleAt = last ? null : this.clock.now() + this.limits.betweenHolesMs;
    const scoreboard = this.#scoreboard();
    this.#broadcast({
      type: SERVER.HOLE_END,
      index: this.holeIndex,
      results,
      scoreboard,
      nextHoleAt: this.nextHoleAt,
    });
    if (last) {
      this.log?.info({ event: 'course_finished', room: this.code }, 'course finished');
      this.#broadcast({ type: SERVER.COURSE_END, scoreboard });
      return;
    }
    const next = this.holeIndex + 1;
    this.betweenTimer = this.clock.setTimeout(() => {
      this.betweenTimer = null;
      this.#startHole(next, hole.course);
    }, this.limits.betweenHolesMs);
  }

  #backToLobby() {
    for (const p of this.players.values()) this.#clearTimer(p, 'shotTimer');
    this.#clearHoleTimers();
    this.#clear('betweenTimer');
    this.phase = PHASE.LOBBY;
    this.hole = null;
    this.holeIndex = -1;
    this.nextHoleAt = null;
  }

  /** First hole-out: the others have holeTimeLimitS seconds left. */
  #startHoleTimer() {
    const hole = /** @type {HoleState} */ (this.hole);
    const limitMs = this.options.holeTimeLimitS * 1000;
    if (hole.deadline !== null || limitMs <= 0) return;
    hole.deadline = this.clock.now() + limitMs;
    hole.text = null;
    hole.deadlineTimer = this.clock.setTimeout(() => {
      hole.deadlineTimer = null;
      this.#timeUp();
    }, limitMs);
    this.#broadcast({ type: SERVER.HOLE_TIMER, deadline: hole.deadline, remainingMs: limitMs });
  }

  /** The hole time limit ran out: shots rolling now finish; everyone else is timed out. */
  #timeUp() {
    const hole = /** @type {HoleState} */ (this.hole);
    hole.timeUp = true;
    for (const p of this.players.values()) {
      if (p.status === null && !p.shot) this.#timeOut(p);
    }
    this.#advanceTurn(-1); // announces that no one has the turn any more
    this.#checkHoleEnd();
  }

  /** @param {Player} p */
  #timeOut(p) {
    const score = timeoutScore(this.options.maxStrokes);
    p.strokes = score.strokes;
    p.status = score.status;
    this.#record(p, this.holeIndex, score);
  }

  #clearHoleTimers() {
    if (this.hole?.deadlineTimer) {
      this.clock.clearTimeout(this.hole.deadlineTimer);
      this.hole.deadlineTimer = null;
    }
    if (this.turn.timer) this.clock.clearTimeout(this.turn.timer);
    this.turn.timer = null;
  }

  // ---------------------------------------------------------------- turns

  /**
   * Gives the turn to the next player after `afterSeat` who can shoot, and announces it.
   * @param {number} afterSeat
   */
  #advanceTurn(afterSeat) {
    if (this.phase !== PHASE.PLAYING || this.options.mode !== MODE.TURNS) return;
    this.#pickTurn(afterSeat);
    this.#broadcast({
      type: SERVER.TURN,
      playerId: this.turn.playerId,
      deadline: this.turn.deadline,
    });
  }

  /** @param {number} afterSeat */
  #pickTurn(afterSeat) {
    if (this.hole?.timeUp) return this.#setTurn(null);
    const candidates = [...this.players.values()].map((p) => ({
      seat: p.seat,
      canShoot: p.status === null && p.conn !== null && p.shot === null,
    }));
    const seat = nextTurnSeat(candidates, afterSeat);
    const player = seat === null ? null : this.#seated().find((p) => p.seat === seat);
    this.#setTurn(player ? player.id : null);
  }

  /** @param {string | null} playerId */
  #setTurn(playerId) {
    if (this.turn.timer) this.clock.clearTimeout(this.turn.timer);
    const limitMs = this.options.turnTimeLimitS * 1000;
    this.turn = { playerId, deadline: null, timer: null };
    if (playerId && limitMs > 0) {
      this.turn.deadline = this.clock.now() + limitMs;
      this.turn.timer = this.clock.setTimeout(() => {
        this.turn.timer = null;
        const player = this.players.get(playerId);
        // The turn passes on without a stroke; a shot already rolling keeps it.
        if (player && !player.shot) this.#advanceTurn(player.seat);
      }, limitMs);
    }
  }

  // ---------------------------------------------------------------- shots

  /**
   * @param {Player} player
   * @param {number} vx
   * @param {number} vy
   */
  #shoot(player, vx, vy) {
    const refusal = this.#shotRefusal(player, vx, vy);
    if (refusal) {
      this.metrics.shotRejected(refusal.code);
      throw new GameError(
        refusal.code,
        refusal.message,
        refusal.field ? { field: refusal.field } : {},
      );
    }
    const hole = /** @type {HoleState} */ (this.hole);
    const { physics, world } = hole.def;
    const now = this.clock.now();
    player.strokes += 1;
    /** @type {Shot} */
    const shot = {
      shotId: ++this.shotSeq,
      playerId: player.id,
      hole: this.holeIndex,
      start: { x: player.ball.x, y: player.ball.y },
      vector: { x: vx, y: vy },
      velocity: shotVelocity(vx, vy, physics.maxShotSpeed),
      tick: Math.floor((now - hole.startedAt) / (physics.dtS * 1000)),
      startedAt: now,
      strokes: player.strokes,
      result: null,
    };
    player.shot = shot;
    if (this.turn.timer) {
      this.clock.clearTimeout(this.turn.timer);
      this.turn.timer = null;
    }
    this.metrics.shotAccepted();
    // Broadcast before simulating: the others' replay starts from these numbers alone, so
    // the simulation's cost never delays them.
    this.#broadcast({ type: SERVER.SHOT, shot: this.#shotView(shot) });

    const began = process.hrtime.bigint();
    try {
      shot.result = this.simulate(
        world,
        { x: shot.start.x, y: shot.start.y, vx: shot.velocity.vx, vy: shot.velocity.vy },
        { dtS: physics.dtS, maxTimeS: physics.maxTimeS, record: false },
      );
    } catch (err) {
      // A physics failure must not take the room down: the ball stays where it was.
      this.log?.error({ event: 'simulation_failed', room: this.code, err }, 'simulation failed');
      shot.result = { x: shot.start.x, y: shot.start.y, t: 0, outcome: 'rest', hash: null };
    }
    this.metrics.simulated(Number(process.hrtime.bigint() - began) / 1e9);
    const restMs = Math.max(0, Math.round(shot.result.t * 1000));
    player.shotTimer = this.clock.setTimeout(() => {
      player.shotTimer = null;
      this.#finishShot(player, shot);
    }, restMs);
  }

  /**
   * The checks of docs/protocol.md, in its order.
   * @param {Player} player
   * @param {number} vx
   * @param {number} vy
   * @returns {{ code: string, message: string, field?: string } | null}
   */
  #shotRefusal(player, vx, vy) {
    if (this.phase !== PHASE.PLAYING || !this.hole) {
      return { code: ERROR.NOT_PLAYING, message: `no hole is being played (phase ${this.phase})` };
    }
    if (this.hole.timeUp) return { code: ERROR.TIME_UP, message: 'the hole time limit ran out' };
    if (player.status !== null) {
      return { code: ERROR.HOLE_DONE, message: `you are done with this hole (${player.status})` };
    }
    if (this.options.mode === MODE.TURNS && this.turn.playerId !== player.id) {
      return { code: ERROR.NOT_YOUR_TURN, message: 'it is not your turn' };
    }
    if (player.shot) return { code: ERROR.BALL_MOVING, message: 'your ball is still moving' };
    return checkShotVector(vx, vy);
  }

  /**
   * The ball has come to rest in real time: score the shot and announce it.
   * @param {Player} player
   * @param {Shot} shot
   */
  #finishShot(player, shot) {
    if (player.shot !== shot) return;
    const result = shot.result;
    player.shot = null;
    const score = scoreShot({
      strokes: player.strokes,
      maxStrokes: this.options.maxStrokes,
      outcome: result.outcome,
    });
    player.strokes = score.strokes;
    player.ball = score.backToStart ? { ...shot.start } : { x: result.x, y: result.y };
    if (score.status) {
      player.status = score.status;
      this.#record(player, this.holeIndex, score);
    } else if (this.hole?.timeUp) {
      this.#timeOut(player);
    }
    this.#remember(shot.shotId, result.hash ?? null);
    this.#broadcast({
      type: SERVER.SHOT_RESULT,
      shotId: shot.shotId,
      playerId: player.id,
      outcome: result.outcome,
      end: { x: result.x, y: result.y },
      ball: { ...player.ball },
      hash: result.hash ?? null,
      t: result.t,
      penalty: score.penalty,
      strokes: player.strokes,
      holeStatus: player.status,
    });
    if (score.status === 'holed') this.#startHoleTimer();
    if (this.options.mode === MODE.TURNS && this.turn.playerId === player.id) {
      this.#advanceTurn(player.seat);
    }
    this.#checkHoleEnd();
  }

  /**
   * @param {number} shotId
   * @param {string | null} hash
   */
  #remember(shotId, hash) {
    this.recentShots.set(shotId, { hash, reported: new Set() });
    if (this.recentShots.size > RECENT_SHOTS) {
      this.recentShots.delete(this.recentShots.keys().next().value);
    }
  }

  /**
   * A client's replay disagreed: count it once per connection and shot, if it really does.
   * @param {Connection} conn
   * @param {number} shotId
   * @param {string} hash
   */
  #desync(conn, shotId, hash) {
    const known = this.recentShots.get(shotId);
    if (!known) throw new GameError(ERROR.UNKNOWN_SHOT, `shot ${shotId} is not known`);
    if (known.reported.has(conn) || known.hash === hash) return;
    known.reported.add(conn);
    this.metrics.replayMismatch();
    this.log?.warn(
      { event: 'replay_mismatch', room: this.code, shotId, server: known.hash, client: hash },
      'client replay disagreed',
    );
  }

  // ---------------------------------------------------------------- helpers

  /**
   * @param {Player} p
   * @param {Course | null} course
   */
  #resetScores(p, course) {
    const count = course ? course.holes.length : 0;
    p.scores = new Array(count).fill(null);
    p.statuses = new Array(count).fill(null);
  }

  /** Holes already finished: all of them before the current, plus it once it ended. */
  #finishedHoles() {
    if (this.holeIndex < 0) return 0;
    return this.phase === PHASE.PLAYING ? this.holeIndex : this.holeIndex + 1;
  }

  /**
   * @param {Player} p
   * @param {number} index
   * @param {{ strokes: number, status: any }} score
   */
  #record(p, index, score) {
    p.scores[index] = score.strokes;
    p.statuses[index] = score.status;
  }

  /**
   * @param {Player} p
   * @param {'expiryTimer' | 'hostTimer' | 'shotTimer'} key
   */
  #clearTimer(p, key) {
    if (p[key]) this.clock.clearTimeout(p[key]);
    p[key] = null;
  }

  /** @param {'betweenTimer' | 'emptyTimer'} key */
  #clear(key) {
    if (this[key]) this.clock.clearTimeout(this[key]);
    this[key] = null;
  }

  #alive() {
    if (this.disposed) throw new GameError(ERROR.ROOM_NOT_FOUND, `room ${this.code} is closed`);
  }

  /**
   * @param {Connection} conn
   * @param {object} msg
   */
  #send(conn, msg) {
    conn.send(encodeMessage(/** @type {any} */ (msg)));
  }

  /**
   * Encodes once and sends the same text to every attached connection.
   * @param {object} msg
   * @param {Connection} [except]
   */
  #broadcast(msg, except) {
    if (this.members.size === 0) return;
    this.#broadcastText(encodeMessage(/** @type {any} */ (msg)), except);
  }

  /**
   * @param {string} text  one encoded message
   * @param {Connection} [except]
   */
  #broadcastText(text, except) {
    for (const conn of this.members.keys()) if (conn !== except) conn.send(text);
  }
}

/**
 * @typedef {object} Shot
 * @property {number} shotId
 * @property {string} playerId
 * @property {number} hole
 * @property {{ x: number, y: number }} start
 * @property {{ x: number, y: number }} vector
 * @property {{ vx: number, vy: number }} velocity
 * @property {number} tick
 * @property {number} startedAt
 * @property {number} strokes
 * @property {any} result
 */

/**
 * @typedef {object} Player
 * @property {string} id
 * @property {string} name
 * @property {string} color
 * @property {number} seat
 * @property {string} token
 * @property {Connection | null} conn
 * @property {number | null} expiresAt
 * @property {unknown} expiryTimer
 * @property {unknown} hostTimer
 * @property {{ x: number, y: number }} ball
 * @property {Shot | null} shot
 * @property {unknown} shotTimer
 * @property {number} strokes
 * @property {string | null} status
 * @property {Array<number | null>} scores
 * @property {Array<string | null>} statuses
 */

/**
 * @typedef {{ id: string, name: string, conn: Connection }} Spectator
 * @typedef {{ role: string, player?: Player, spectator?: Spectator }} Member
 * @typedef {{ def: HoleDef, course: Course, count: number, startedAt: number,
 *   deadline: number | null, deadlineTimer: unknown, timeUp: boolean,
 *   text: JsonText | null }} HoleState
 *   text: the Hole object's JSON, made on first use and after the deadline is set
 */
