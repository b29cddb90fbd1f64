/**
 * The room registry: every live room by join code. The only process-wide game state; a
 * room directory shared between processes (for example in Redis) would replace this one
 * object when one host is not enough (docs/hosting.md, "Scaling out").
 */
import { ERROR } from '../../shared/protocol.js';
import { GameError } from '../../shared/game/game-error.js';
import { generateJoinCode } from './join-code.js';
import { newSecret } from './secrets.js';
import { Room } from './room.js';

export class Registry {
  /**
   * @param {object} deps
   * @param {import('./clock.js').Clock} deps.clock
   * @param {import('./room.js').RoomLimits} deps.limits
   * @param {number} deps.maxRooms
   * @param {ConstructorParameters<typeof Room>[0]['simulate']} deps.simulate
   * @param {() => import('./room.js').Course | null} deps.defaultCourse
   * @param {import('./room.js').RoomMetrics} [deps.metrics]
   * @param {any} [deps.log]
   * @param {() => string} [deps.newCode]    for tests
   * @param {() => string} [deps.newSecret]  for tests
   * @param {(code: string, createdAt: number) => import('./event-log.js').EventLog | null} [deps.eventLog]
   *   where each room's accepted events go (server/game/event-log.js); none by default
   */
  constructor(deps) {
    this.deps = deps;
    this.newCode = deps.newCode ?? (() => generateJoinCode());
    this.newSecret = deps.newSecret ?? newSecret;
    /** @type {Map<string, Room>} */
    this.rooms = new Map();
  }

  /**
   * Creates a room and seats its creator as host.
   * @param {import('./members.js').Connection} conn
   * @param {{ name: string }} who
   * @param {{ shareOrigin?: string, ref?: unknown }} [context]
   */
  create(conn, { name }, { shareOrigin, ref } = {}) {
    if (this.rooms.size >= this.deps.maxRooms) {
      throw new GameError(
        ERROR.SERVER_FULL,
        `this server holds its maximum of ${this.deps.maxRooms} rooms`,
      );
    }
    let code = this.newCode();
    // 7.3e8 codes: a collision is rare even with many rooms, but it must never pair two rooms.
    for (let tries = 0; this.rooms.has(code); tries += 1) {
      if (tries > 100) throw new GameError(ERROR.SERVER_FULL, 'no free join code');
      code = this.newCode();
    }
    const room = new Room({
      code,
      shareUrl: shareOrigin ? `${shareOrigin}/join/${code}` : undefined,
      clock: this.deps.clock,
      limits: this.deps.limits,
      course: this.deps.defaultCourse(),
      simulate: this.deps.simulate,
      newSecret: this.newSecret,
      eventLog: this.deps.eventLog?.(code, this.deps.clock.now()) ?? null,
      metrics: this.deps.metrics,
      log: this.deps.log,
      onDispose: (disposed) => {
        if (this.rooms.get(disposed.code) === disposed) this.rooms.delete(disposed.code);
      },
    });
    this.rooms.set(code, room);
    this.deps.log?.info({ event: 'room_created', room: code }, 'room created');
    const you = room.join(conn, { name }, ref);
    return { room, you };
  }

  /** @param {string} code  normalized (upper case) */
  get(code) {
    return this.rooms.get(code);
  }

  /**
   * Tokens start with their room's code (`CODE.secret`), so no second index is needed.
   * @param {string} token
   */
  roomForToken(token) {
    const dot = token.indexOf('.');
    return dot > 0 ? this.rooms.get(token.slice(0, dot)) : undefined;
  }

  get size() {
    return this.rooms.size;
  }

  /** Totals over all rooms, for /metrics. */
  stats() {
    let players = 0;
    let connected = 0;
    let spectators = 0;
    for (const room of this.rooms.values()) {
      const s = room.stats;
      players += s.players;
      connected += s.connected;
      spectators += s.spectators;
    }
    return { rooms: this.rooms.size, players, connected, spectators };
  }

  /** Shutdown: every room ends (their connections are closed by the caller first). */
  disposeAll() {
    for (const room of [...this.rooms.values()]) room.dispose();
  }
}
