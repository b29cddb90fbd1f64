/**
 * Adopting rooms (server/cluster/cluster-node.js): a room this node now owns, whose owner
 * died or stopped, rebuilt from its stream with the Match's `restore` (its state and the
 * timers it was waiting for) and put in the registry. A log that does not rebuild the room
 * (an entry that does not parse, an event the Match refuses, a level that is gone) closes
 * that room, logged with its key (`room_unrecoverable`), and no other.
 */
import { ERROR } from '../../shared/protocol.js';
import { GameError } from '../../shared/game/game-error.js';
import { restore, RebuildError } from '../../shared/game/match/rebuild.js';
import { RoomLogError } from './stream-event-log.js';

/** Rooms taken in one step (and their logs read at once) while adopting a dead node's. */
const ADOPT_AT_ONCE = 256;

/**
 * Rebuild work one turn of the event loop may take. A rebuild is synchronous (the room's
 * events applied again: about 0.15 ms on an idle core for a room of 30 to 40 events, and up
 * to several times that on a starved one), so a thousand rooms answered by Redis at once
 * would hold the event loop for a second or more, and every other player of this node would
 * wait (its leases do not: lease-keeper.js). So a room is rebuilt as soon as its log is read
 * while the turn's budget lasts, and the rest wait for the next turns. A budget in time, not
 * a number of rooms, and a large one: the rooms rebuilt are what the dead node's players all
 * wait for, and under their reconnect storm a turn of the event loop takes 0.2 to 1.6 s
 * (seen in bench:cluster at 15,000 players); with 100 ms a turn, a thousand rooms took
 * seconds.
 */
const REBUILD_BUDGET_MS = 500;

/**
 * @param {object} deps
 * @param {ReturnType<typeof import('./room-directory.js').createRoomDirectory>} deps.directory
 * @param {ReturnType<typeof import('./stream-event-log.js').createStreamEventLogs>} deps.logs
 * @param {any} deps.log
 * @param {() => { registry: import('../game/registry.js').Registry | null,
 *   catalog: { resolveCourse: (spec: any, options?: { deleted?: boolean }) => Promise<any> } | null }} deps.parts
 * @param {(code: string) => void} deps.adopted  a room adopted: in the registry, rebuilt
 */
export function createAdoption({ directory, logs, log, parts, adopted }) {
  /** Rooms being rebuilt here, by code. */
  /** @type {Map<string, Promise<import('../game/room.js').Room | null>>} */
  const adopting = new Map();

  /**
   * Rebuilds a room this node now owns from its stream.
   * @param {string} code
   * @param {number} createdAt
   * @returns {Promise<import('../game/room.js').Room | null>}
   */
  function adopt(code, createdAt) {
    const known = adopting.get(code);
    if (known) return known;
    const work = (async () => {
      const began = Date.now();
      try {
        const entries = await logs.read(code, createdAt);
        // Reading waits on Redis; rebuilding is what holds the event loop.
        const restored = await rebuildSoon(() => restore(entries.map((e) => e.event)));
        if (restored.state.code !== code) {
          throw new RoomLogError(logs.keyOf(code, createdAt), entries[0].entry, 'not this room');
        }
        const course = restored.state.course;
        // The versions its log names, even of a level deleted since: the room plays on.
        const defs = course
          ? (
              await /** @type {any} */ (parts().catalog).resolveCourse(
                course.id ? { id: course.id } : { holes: course.holes.map((h) => h.levelId) },
                { deleted: true },
              )
            ).holes
          : [];
        const room = /** @type {any} */ (parts().registry).restore(code, createdAt, {
          ...restored,
          defs,
        });
        adopted(code);
        log.info(
          { event: 'room_adopted', room: code, events: entries.length, ms: Date.now() - began },
          'room adopted',
        );
        return room;
      } catch (err) {
        const key = logs.keyOf(code, createdAt);
        const lasting = err instanceof GameError && !(/** @type {any} */ (err).retryAfterMs > 0);
        if (err instanceof RoomLogError || err instanceof RebuildError || lasting) {
          // A log that does not rebuild the room: the room is closed, every other goes on.
          log.error(
            { event: 'room_unrecoverable', room: code, key, err },
            `room ${code} lost: ${err.message}`,
          );
          await directory.forget(code).catch(() => {});
          return null;
        }
        log.warn({ event: 'room_adoption_failed', room: code, key, err }, 'adoption failed');
        throw new GameError(ERROR.SERVICE_UNAVAILABLE, `room ${code} is moving: try again shortly`);
      } finally {
        adopting.delete(code);
      }
    })();
    adopting.set(code, work);
    return work;
  }

  /** @type {Array<() => void>} rebuilds waiting for a turn of the event loop */
  const queue = [];
  /** Rebuild time spent in this turn of the event loop, ms. */
  let spent = 0;
  let turnEnds = false;
  /**
   * Runs `work` (synchronous) now if this turn's budget lasts and nothing waits, else on a
   * later turn, in order with the others, as many a turn as REBUILD_BUDGET_MS allows.
   * @template T
   * @param {() => T} work
   * @returns {Promise<T>}
   */
  function rebuildSoon(work) {
    return new Promise((resolve, reject) => {
      const run = () => {
        const start = performance.now();
        try {
          resolve(work());
        } catch (err) {
          reject(err);
        } finally {
          spent += performance.now() - start;
        }
      };
      if (queue.length === 0 && spent < REBUILD_BUDGET_MS) run();
      else queue.push(run);
      if (!turnEnds) {
        turnEnds = true;
        setImmediate(nextTurn);
      }
    });
  }
  /** The end of a turn of the event loop: a new budget, for the rebuilds that wait first. */
  function nextTurn() {
    spent = 0;
    while (queue.length > 0 && spent < REBUILD_BUDGET_MS)
      /** @type {() => void} */ (queue.shift())();
    turnEnds = queue.length > 0 || spent > 0;
    if (turnEnds) setImmediate(nextTurn);
  }

  /** @param {string} code */
  const held = (code) => Boolean(parts().registry?.get(code)) || adopting.has(code);

  /**
   * Rebuilds rooms this node owns in the directory and does not hold (taken from a dead
   * node, or its own whose rebuild or log failed); one whose directory entry is broken is
   * closed, logged with its key. Resolves with how many it rebuilt.
   * @param {import('./room-directory.js').Claimed[]} rooms
   */
  async function rebuild(rooms) {
    let count = 0;
    await Promise.all(
      rooms.map(async ({ code, createdAt, error }) => {
        if (error) {
          log.error(
            { event: 'room_unrecoverable', room: code, key: error.key, err: error },
            error.message,
          );
          await directory.forget(code).catch(() => {});
        } else if (!held(code) && (await adopt(code, createdAt).catch(() => null))) {
          count += 1;
        }
      }),
    );
    return count;
  }

  /**
   * Adopts a dead node's rooms, ADOPT_AT_ONCE at a time (one step in Redis takes them, their
   * logs are read at once, then rebuilt): the nodes adopting a dead node's rooms each take
   * what they reach, so that a node that rebuilds faster takes more, and no room is asked
   * for twice. Logs what it did.
   * @param {string} dead
   * @param {number} rooms  how many the dead node owns
   */
  async function adoptFrom(dead, rooms) {
    const began = Date.now();
    let taken = 0;
    let rebuilt = 0;
    for (;;) {
      const claimed = await directory.adoptFrom(dead, ADOPT_AT_ONCE);
      if (claimed.length === 0) break;
      if (taken === 0) {
        log.warn(
          { event: 'node_dead', node: dead, rooms },
          `node ${dead} is gone: adopting its rooms`,
        );
      }
      taken += claimed.length;
      rebuilt += await rebuild(claimed);
    }
    if (taken === 0) return;
    log.warn(
      { event: 'rooms_adopted', node: dead, rooms: taken, rebuilt, ms: Date.now() - began },
      `adopted ${rebuilt} of ${taken} rooms taken from node ${dead}`,
    );
  }

  return { adopt, adoptFrom, rebuild, adopting };
}
