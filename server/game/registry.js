/**
 * The room registry: every live room of this process by join code. The only process-wide
 * game state. In a cluster (server/cluster/) a code is claimed in the cluster's directory
 * before its room is made here, each room logs to its Redis stream, and rooms adopted from a
 * dead process are put here rebuilt (`restore`).
 */
import { ERROR } from '../../shared/protocol.js';
import { GameError } from '../../shared/game/game-error.js';
import { generateJoinCode } from './join-code.js';
import { newSecret } from './secrets.js';
import { Room } from './room.js';
import { plural } from '../../shared/plural.js';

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
   * @param {ConstructorParameters<typeof Room>[0]['onReplay']} [deps.onReplay]  a hole ended:
   *   its replay to store and count for the records (server/replays/, server/records/)
   * @param {(code: string, createdAt: number) => import('./event-log.js').EventLog | null} [deps.eventLog]
   *   where each room's accepted events go (server/game/event-log.js); none by default
   * @param {{ claim: (code: string, createdAt: number) => Promise<boolean>,
   *   openLog: (code: string, createdAt: number) => import('./event-log.js').EventLog,
   *   ended: (code: string, createdAt: number) => void }} [deps.cluster]  a cluster node:
   *   codes are claimed there (create answers a promise), logs are its streams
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
   * @param {{ name: string, identity?: string }} who
   * @param {{ shareOrigin?: string, ref?: unknown }} [context]
   */
  create(conn, who, { shareOrigin, ref } = {}) {
    this.#checkFull();
    const cluster = this.deps.cluster;
    if (cluster) {
      return (async () => {
        for (let tries = 0; ; tries += 1) {
          if (tries > 100) throw new GameError(ERROR.SERVER_FULL, 'no free join code');
          const code = this.newCode();
          const createdAt = this.deps.clock.now();
          if (this.rooms.has(code) || !(await cluster.claim(code, createdAt))) continue;
          try {
            this.#checkFull(); // other rooms may have been made while the claim was on its way
          } catch (err) {
            cluster.ended(code, createdAt); // the code is free again, not left claimed
            throw err;
          }
          return this.#open(code, createdAt, cluster.openLog(code, createdAt), conn, who, {
            shareOrigin,
            ref,
          });
        }
      })();
    }
    let code = this.newCode();
    // 7.3e8 codes: a collision is rare even with many rooms, but it must never pair two rooms.
    for (let tries = 0; this.rooms.has(code); tries += 1) {
      if (tries > 100) throw new GameError(ERROR.SERVER_FULL, 'no free join code');
      code = this.newCode();
    }
    const createdAt = this.deps.clock.now();
    const log = this.deps.eventLog?.(code, createdAt) ?? null;
    return this.#open(code, createdAt, log, conn, who, { shareOrigin, ref });
  }

  #checkFull() {
    if (this.rooms.size >= this.deps.maxRooms) {
      throw new GameError(
        ERROR.SERVER_FULL,
        `this server holds its maximum of ${plural(this.deps.maxRooms, 'room')}`,
      );
    }
  }

  /**
   * @param {string} code
   * @param {number} createdAt
   * @param {import('./event-log.js').EventLog | null} eventLog
   * @param {import('./members.js').Connection} conn
   * @param {{ name: string, identity?: string }} who
   * @param {{ shareOrigin?: string, ref?: unknown }} context
   */
  #open(code, createdAt, eventLog, conn, who, { shareOrigin, ref }) {
    const room = this.#room(code, createdAt, eventLog, {
      shareUrl: shareOrigin ? `${shareOrigin}/join/${code}` : undefined,
      course: this.deps.defaultCourse(),
    });
    this.deps.log?.info({ event: 'room_created', room: code }, 'room created');
    this.deps.metrics?.roomCreated?.();
    const you = room.join(conn, who, ref);
    return { room, you };
  }

  /**
   * Puts a room rebuilt from its log here (a cluster node adopting it).
   * @param {string} code
   * @param {number} createdAt
   * @param {NonNullable<ConstructorParameters<typeof Room>[0]['restored']>} restored
   */
  restore(code, createdAt, restored) {
    const cluster = /** @type {NonNullable<typeof this.deps.cluster>} */ (this.deps.cluster);
    this.rooms.get(code)?.dispose('handover');
    return this.#room(code, createdAt, cluster.openLog(code, createdAt), {
      course: null,
      restored,
    });
  }

  /**
   * @param {string} code
   * @param {number} createdAt
   * @param {import('./event-log.js').EventLog | null} eventLog
   * @param {{ shareUrl?: string, course: any, restored?: any }} made
   */
  #room(code, createdAt, eventLog, made) {
    const room = new Room({
      code,
      ...made,
      clock: this.deps.clock,
      limits: this.deps.limits,
      simulate: this.deps.simulate,
      newSecret: this.newSecret,
      eventLog,
      metrics: this.deps.metrics,
      log: this.deps.log,
      onReplay: this.deps.onReplay,
      onDispose: (disposed, reason) => {
        if (this.rooms.get(disposed.code) !== disposed) return;
        this.rooms.delete(disposed.code);
        if (reason === 'ended') this.deps.cluster?.ended(disposed.code, createdAt);
      },
    });
    this.rooms.set(code, room);
    return room;
  }

  /** The codes of the rooms here. */
  codes() {
    return [...this.rooms.keys()];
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
    for (const room of [...this.rooms.values()]) room.dispose('shutdown');
  }
}
