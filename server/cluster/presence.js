/**
 * Which nodes of a cluster are still connected to Redis: a node that is killed (SIGKILL, an
 * out-of-memory kill, a machine gone) loses its connections at once (the kernel closes
 * them), long before its lease runs out. Each node names its connections after its lease key
 * (CLIENT SETNAME `<prefix>node:<ID>`), and each node's lease thread (lease-worker.js) lists
 * Redis's clients every PRESENCE_EVERY_MS: a node that holds a lease and has had no
 * connection at all for GRACE_MS, while its lease was not renewed, is dead, and its lease is
 * ended (room-directory.js `fence`) so that its rooms are adopted now rather than when the
 * lease runs out (1 to 1.5 s after a kill instead of 2.25 to 3 s, with the default lease).
 *
 * Nothing is taken for dead on this alone when it cannot be told: where Redis refuses CLIENT
 * LIST, or does not show this node's own connections by name (a proxy in between), only
 * leases say who is alive. A node that was only cut off for a moment (each of its three
 * connections would have to be gone for GRACE_MS) renews its lease when it is back, keeps
 * the rooms nobody took, and hands the others over: nothing is lost, since only a room's
 * owner may append to its log.
 */

/** How long a node with a lease must have had no connection to Redis before it is dead. */
export const GRACE_MS = 1000;

/** How often a node lists Redis's clients: a dead node is fenced within GRACE_MS and this. */
export const PRESENCE_EVERY_MS = GRACE_MS / 4;

/**
 * @param {object} deps
 * @param {import('ioredis').Redis} deps.redis
 * @param {ReturnType<typeof import('./room-directory.js').createRoomDirectory>} deps.directory
 * @param {string} deps.nodeId
 * @param {(id: string) => string} deps.nameOf  the connection name of a node (its lease key)
 * @param {any} deps.log
 */
export function createPresence({ redis, directory, nodeId, nameOf, log }) {
  /** Nodes seen with a lease and no connection: since when, and their lease's value then. */
  /** @type {Map<string, { since: number, lease: string }>} */
  const absent = new Map();
  let unavailable = false;

  return {
    /**
     * Ends the leases of the nodes that have had a lease and no connection to Redis for
     * GRACE_MS; returns them, with those seen without a connection whose lease has gone
     * meanwhile (another node ended it first, or it ran out): every node that has just died,
     * once, so that each live node adopts its share of the rooms now, not at its next sweep.
     * @returns {Promise<string[]>}
     */
    async sweep() {
      if (unavailable) return [];
      let list;
      try {
        list = /** @type {string} */ (await redis.client('LIST'));
      } catch (err) {
        unavailable = true;
        log.info(
          { event: 'presence_unavailable', err },
          'Redis refuses CLIENT LIST: a dead node is known when its lease runs out',
        );
        return [];
      }
      const names = new Set();
      for (const line of list.split('\n')) {
        const name = / name=(\S+)/.exec(line)?.[1];
        if (name) names.add(name);
      }
      if (!names.has(nameOf(nodeId))) return []; // names do not reach Redis: leases only
      const others = (await directory.nodes()).filter(
        (id) => id !== nodeId && !names.has(nameOf(id)),
      );
      for (const id of absent.keys()) if (!others.includes(id)) absent.delete(id);
      const leases = await directory.leasesOf(others);
      const now = Date.now();
      /** @type {string[]} */
      const dead = [];
      for (const [k, id] of others.entries()) {
        const lease = leases[k];
        const seen = absent.get(id);
        if (lease === null) {
          // Dead already: its lease was ended by another node, or ran out.
          if (absent.delete(id)) dead.push(id);
        } else if (!seen || seen.lease !== lease) {
          absent.set(id, { since: now, lease });
        } else if (now - seen.since >= GRACE_MS) {
          // Not ended: renewed meanwhile (the next sweep watches it afresh), or ended by
          // another node (the next sweep finds it without a lease).
          if (await directory.fence(id, lease)) {
            absent.delete(id);
            log.warn(
              { event: 'node_disconnected', node: id, ms: now - seen.since },
              `node ${id} has no connection to Redis left: taken for dead`,
            );
            dead.push(id);
          }
        }
      }
      return dead;
    },
  };
}
