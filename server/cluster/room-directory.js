/**
 * The room directory of a cluster, in Redis: which process owns each join code. Ownership is
 * a lease (a room key holds the owner's node id and expires after `leaseMs`; the layout is
 * keys.js) that the owner renews on every heartbeat; a node itself holds a lease too,
 * so that a room whose owner has died can be taken over before its own lease runs out. Every
 * change is one command or one Lua script, so it is atomic: two nodes never both own a code,
 * and a node never renews or releases a code it has lost.
 *
 * Codes are unique across the cluster: `claim` fails for a code that any live node owns.
 */

/** KEYS: room keys; ARGV: node id, lease ms. 1 per key still ours (and renewed), else 0. */
const RENEW = `
local kept = {}
for i, key in ipairs(KEYS) do
  if redis.call('GET', key) == ARGV[1] then
    redis.call('PEXPIRE', key, ARGV[2])
    kept[i] = 1
  else
    kept[i] = 0
  end
end
return kept
`;

/** KEYS: room key; ARGV: node id. 1 when it was ours and is gone. */
const RELEASE = `
if redis.call('GET', KEYS[1]) == ARGV[1] then return redis.call('DEL', KEYS[1]) end
return 0
`;

/**
 * KEYS: room key; ARGV: node id, lease ms, node key prefix. Takes the room over when its
 * owner's node lease is gone (or when nobody owns it): 1, else 0. It reads a key it is not
 * given (the owner's node lease), which one Redis allows and Redis Cluster would not: the
 * cluster runs on one Redis (docs/hosting.md).
 */
const TAKE_OVER = `
local owner = redis.call('GET', KEYS[1])
if owner == ARGV[1] then
  redis.call('PEXPIRE', KEYS[1], ARGV[2])
  return 1
end
if owner and redis.call('EXISTS', ARGV[3] .. owner) == 1 then return 0 end
redis.call('SET', KEYS[1], ARGV[1], 'PX', ARGV[2])
return 1
`;

import { redisKeys } from './keys.js';

/**
 * @param {object} options
 * @param {import('ioredis').Redis} options.redis
 * @param {string} options.nodeId
 * @param {string} [options.prefix]   what every key starts with (keys.js)
 * @param {number} [options.leaseMs]  how long a lease lasts without renewal
 */
export function createRoomDirectory({ redis, nodeId, prefix, leaseMs = 5000 }) {
  const keys = redisKeys(prefix);
  const roomKey = keys.room;
  const nodePrefix = keys.nodePrefix;

  return {
    nodeId,
    leaseMs,

    /** Renews this node's own lease: it is alive. */
    async heartbeat() {
      await redis.set(keys.node(nodeId), String(Date.now()), 'PX', leaseMs);
    },

    /** This node ends: its lease goes now, so its rooms can be taken over at once. */
    async leave() {
      await redis.del(keys.node(nodeId));
    },

    /**
     * Whether a node holds a live lease.
     * @param {string} id
     */
    async alive(id) {
      return (await redis.exists(keys.node(id))) === 1;
    },

    /**
     * Owns a code nobody owns: true, or false when it is taken.
     * @param {string} code
     */
    async claim(code) {
      return (await redis.set(roomKey(code), nodeId, 'PX', leaseMs, 'NX')) === 'OK';
    },

    /**
     * Renews the leases of these codes; returns the codes this node no longer owns.
     * @param {string[]} codes
     * @returns {Promise<string[]>}
     */
    async renew(codes) {
      if (codes.length === 0) return [];
      const kept = /** @type {number[]} */ (
        await redis.eval(RENEW, codes.length, ...codes.map(roomKey), nodeId, leaseMs)
      );
      return codes.filter((_, k) => kept[k] !== 1);
    },

    /**
     * Gives a code up, if this node owns it.
     * @param {string} code
     */
    async release(code) {
      return (await redis.eval(RELEASE, 1, roomKey(code), nodeId)) === 1;
    },

    /**
     * The node that owns a code, or null.
     * @param {string} code
     * @returns {Promise<string | null>}
     */
    owner(code) {
      return redis.get(roomKey(code));
    },

    /**
     * Owns a code whose owner is dead (its node lease gone) or that nobody owns: true; false
     * while its owner is alive.
     * @param {string} code
     */
    async takeOver(code) {
      return (await redis.eval(TAKE_OVER, 1, roomKey(code), nodeId, leaseMs, nodePrefix)) === 1;
    },
  };
}
