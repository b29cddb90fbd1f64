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

/** Rooms looked up (and their logs read) at once while adopting a dead node's rooms. */
const ADOPT_AT_ONCE = 256;

/**
 * Rebuild work one turn of the event loop may take. A rebuild is synchronous (the room's
 * events applied again: about 0.7 ms for a room an hour into play), and a thousand of them
 * answered by Redis at once would hold the event loop for most of a second: the node's own
 * leases would wait, and its players. So rebuilds run while the turn's budget lasts, then the
 * event loop runs before the next. A budget in time, not a number of rooms at once: under a
 * reconnect storm a turn of the event loop takes hundreds of milliseconds, and rebuilding two
 * rooms a turn (as this once did) took seconds for a dead node's thousand rooms, while the
 * players of every one of them waited.
 */
const REBUILD_BUDGET_MS = 100;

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
      }
    })();
    adopting.set(code, work);
    return work;
  }

  /** @type {Array<() => void>} rebuilds waiting for a turn of the event loop */
  const queue = [];
  let scheduled = false;
  /**
   * Runs `work` (synchronous) on a later turn of the event loop, in order with the others,
   * as many a turn as REBUILD_BUDGET_MS allows.
   * @template T
   * @param {() => T} work
   * @returns {Promise<T>}
   */
  function rebuildSoon(work) {
    return new Promise((resolve, reject) => {
      queue.push(() => {
        try {
          resolve(work());
        } catch (err) {
          reject(err);
        }
      });
      if (!scheduled) {
        scheduled = true;
        setImmediate(runQueue);
      }
    });
  }
  function runQueue() {
    const start = performance.now();
    while (queue.length > 0 && performance.now() - start < REBUILD_BUDGET_MS) {
      /** @type {() => void} */ (queue.shift())();
    }
    scheduled = queue.length > 0;
    if (scheduled) setImmediate(runQueue);
  }

  /**
   * Adopts these rooms, those it can (a few at a time), in an order of its own: the nodes
   * adopting a dead node's rooms at once each take what they reach first, so that a node
   * that rebuilds faster takes more, and two nodes seldom ask for the same room.
   * @param {string[]} all
   */
  async function adoptAll(all) {
    const codes = shuffled(all);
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

/**
 * A copy in random order (Fisher–Yates).
 * @template T
 * @param {T[]} items
 */
function shuffled(items) {
  const out = [...items];
  for (let i = out.length - 1; i > 0; i -= 1) {
    const j = Math.floor(Math.random() * (i + 1));
    [out[i], out[j]] = [out[j], out[i]];
  }
  return out;
}
