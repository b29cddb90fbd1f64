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

/** Rooms looked up at once while adopting a dead node's rooms. */
const ADOPT_AT_ONCE = 32;

/**
 * Rooms rebuilt at once. A rebuild is synchronous work (the room's events applied again), and
 * a thousand of them answered by Redis in one read would hold the event loop for seconds: the
 * node's own lease would lapse. A few at a time, with the event loop let run in between.
 */
const REBUILDS_AT_ONCE = 2;

/**
 * @param {object} deps
 * @param {ReturnType<typeof import('./room-directory.js').createRoomDirectory>} deps.directory
 * @param {ReturnType<typeof import('./stream-event-log.js').createStreamEventLogs>} deps.logs
 * @param {any} deps.log
 * @param {() => { registry: import('../game/registry.js').Registry | null,
 *   catalog: { resolveCourse: (spec: any, options?: { deleted?: boolean }) => Promise<any> } | null }} deps.parts
 * @param {() => void} deps.adopted  counts a room adopted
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
      let slot = false;
      try {
        const entries = await logs.read(code, createdAt);
        await rebuildSlot(); // reading waits on Redis; rebuilding is what holds the loop
        slot = true;
        const restored = restore(entries.map((e) => e.event));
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
        adopted();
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
        if (slot) freeSlot();
      }
    })();
    adopting.set(code, work);
    return work;
  }

  let rebuilding = 0;
  /** @type {Array<() => void>} */
  const waitingToRebuild = [];
  /** Waits for a rebuild slot (REBUILDS_AT_ONCE), on a later turn of the event loop. */
  async function rebuildSlot() {
    await new Promise((resolve) => setImmediate(resolve));
    if (rebuilding < REBUILDS_AT_ONCE) {
      rebuilding += 1;
      return;
    }
    await new Promise((resolve) => waitingToRebuild.push(() => resolve(undefined))); // handed over
  }
  /** A rebuild is done: its slot goes to the next waiting one, or is free. */
  function freeSlot() {
    const next = waitingToRebuild.shift();
    if (next) setImmediate(next);
    else rebuilding -= 1;
  }

  /**
   * Adopts these rooms, those it can (a few at a time).
   * @param {string[]} codes
   */
  async function adoptAll(codes) {
    for (let k = 0; k < codes.length; k += ADOPT_AT_ONCE) {
      await Promise.all(
        codes.slice(k, k + ADOPT_AT_ONCE).map(async (code) => {
          const where = await directory.locate(code, true).catch(() => null);
          if (where && (where.status === 'adopted' || where.status === 'mine')) {
            if (!parts().registry?.get(code)) await adopt(code, where.createdAt).catch(() => null);
          }
        }),
      );
    }
  }

  return { adopt, adoptAll, adopting };
}
