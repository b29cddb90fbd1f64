/**
 * The room directory of a cluster, in Redis: which rooms exist (code to creation time, which
 * names the room's log) and which process owns each (the layout is keys.js).
 *
 * Ownership is a lease: a room key holds the owner's node id and expires after `leaseMs`
 * unless the owner renews it, and every node holds a lease of its own, renewed by its
 * heartbeat. A node's set of owned codes outlives it, so that when its lease is gone the
 * other nodes know which rooms to adopt. Every change is one Lua script, atomic in Redis:
 * two nodes never both own a code, a code is never claimed while its room lives, and a node
 * never renews, releases or logs to (stream-event-log.js) a room it has lost.
 *
 * The scripts read keys they are not given (a node's lease, an owned set), which one Redis
 * allows and Redis Cluster would not: a Flagstick cluster runs on one Redis (docs/hosting.md).
 */
import { redisKeys } from './keys.js';

/** KEYS: room, rooms, owned:me, nodes; ARGV: code, me, lease, createdAt. */
const CLAIM = `
if redis.call('HEXISTS', KEYS[2], ARGV[1]) == 1 then return 0 end
if not redis.call('SET', KEYS[1], ARGV[2], 'PX', ARGV[3], 'NX') then return 0 end
redis.call('HSET', KEYS[2], ARGV[1], ARGV[4])
redis.call('SADD', KEYS[3], ARGV[1])
redis.call('SADD', KEYS[4], ARGV[2])
return 1
`;

/**
 * KEYS: owned:me, node:me, nodes, rooms; ARGV: me, lease, room key prefix, now, codes...
 * Renews this node's own lease (its heartbeat) and its rooms' in one round trip. The codes
 * are the rooms the node holds: per code 1 when it is still this node's (renewed, or taken
 * back if its lease ran out while nobody else took it: Redis was away), else 0 (and it leaves
 * the owned set). Every other code of the owned set is renewed as well (a room claimed in
 * bulk whose claim the node has not heard back yet, or one whose rebuild failed) and
 * returned, with its creation time, so that the node rebuilds it; one whose room has ended
 * leaves the set.
 */
const RENEW = `
redis.call('SET', KEYS[2], ARGV[4], 'PX', ARGV[2])
redis.call('SADD', KEYS[3], ARGV[1])
local kept = {}
local held = {}
for i = 5, #ARGV do
  held[ARGV[i]] = true
  local key = ARGV[3] .. ARGV[i]
  local owner = redis.call('GET', key)
  if owner == ARGV[1] then
    redis.call('PEXPIRE', key, ARGV[2])
    kept[i - 4] = 1
  elseif (not owner) and redis.call('SISMEMBER', KEYS[1], ARGV[i]) == 1 then
    redis.call('SET', key, ARGV[1], 'PX', ARGV[2])
    kept[i - 4] = 1
  else
    redis.call('SREM', KEYS[1], ARGV[i])
    kept[i - 4] = 0
  end
end
local unheld = {}
for _, code in ipairs(redis.call('SMEMBERS', KEYS[1])) do
  if not held[code] then
    local key = ARGV[3] .. code
    local owner = redis.call('GET', key)
    local createdAt = redis.call('HGET', KEYS[4], code)
    if (owner and owner ~= ARGV[1]) or not createdAt then
      redis.call('SREM', KEYS[1], code)
    else
      redis.call('SET', key, ARGV[1], 'PX', ARGV[2])
      table.insert(unheld, code)
      table.insert(unheld, createdAt)
    end
  end
end
return {kept, unheld}
`;

/** KEYS: room, rooms, owned:me; ARGV: code, me. The room has ended: 1 if it was ours. */
const RELEASE = `
local owner = redis.call('GET', KEYS[1])
if owner ~= ARGV[2] and (owner or redis.call('SISMEMBER', KEYS[3], ARGV[1]) == 0) then
  return 0
end
redis.call('DEL', KEYS[1])
redis.call('HDEL', KEYS[2], ARGV[1])
redis.call('SREM', KEYS[3], ARGV[1])
return 1
`;

/**
 * KEYS: room, rooms, owned:me; ARGV: code, me, lease, node prefix, owned prefix, mayAdopt.
 * Where a room is: {'none'} (no such room), {'mine', createdAt}, {'remote', createdAt,
 * owner} (a live node owns it), {'orphan', createdAt} (its owner is dead and mayAdopt is
 * not '1'), or {'adopted', createdAt}: this node owns it now and must rebuild it.
 */
const LOCATE = `
local createdAt = redis.call('HGET', KEYS[2], ARGV[1])
if not createdAt then return {'none'} end
local owner = redis.call('GET', KEYS[1])
if owner == ARGV[2] then return {'mine', createdAt} end
if owner and redis.call('EXISTS', ARGV[4] .. owner) == 1 then
  return {'remote', createdAt, owner}
end
if ARGV[6] ~= '1' then return {'orphan', createdAt} end
redis.call('SET', KEYS[1], ARGV[2], 'PX', ARGV[3])
if owner then redis.call('SREM', ARGV[5] .. owner, ARGV[1]) end
redis.call('SADD', KEYS[3], ARGV[1])
return {'adopted', createdAt}
`;

/**
 * KEYS: nodes; ARGV: me, node prefix, owned prefix. The dead nodes that still own rooms,
 * flattened as id, rooms...; a dead node that owns none is forgotten.
 */
const DEAD = `
local out = {}
for _, id in ipairs(redis.call('SMEMBERS', KEYS[1])) do
  if id ~= ARGV[1] and redis.call('EXISTS', ARGV[2] .. id) == 0 then
    local count = redis.call('SCARD', ARGV[3] .. id)
    if count == 0 then
      redis.call('SREM', KEYS[1], id)
    else
      table.insert(out, id)
      table.insert(out, count)
    end
  end
end
return out
`;

/**
 * KEYS: owned:dead, owned:me, rooms, node:dead; ARGV: me, lease, room key prefix, node prefix,
 * count. Takes up to `count` rooms of a dead node in one step (an adoption in bulk): each
 * leaves the dead node's owned set, and one whose lease is gone or held by a dead node is this
 * node's now (flattened as code, createdAt...). One that a live node took meanwhile (a resume
 * adopted it) stays that node's; one whose room has ended is only dropped. Nothing while the
 * node is alive again.
 */
const ADOPT = `
if redis.call('EXISTS', KEYS[4]) == 1 then return {} end
local out = {}
for _, code in ipairs(redis.call('SPOP', KEYS[1], ARGV[5])) do
  local key = ARGV[3] .. code
  local owner = redis.call('GET', key)
  local free = (not owner) or redis.call('EXISTS', ARGV[4] .. owner) == 0
  local createdAt = redis.call('HGET', KEYS[3], code)
  if free and createdAt then
    redis.call('SET', key, ARGV[1], 'PX', ARGV[2])
    redis.call('SADD', KEYS[2], code)
    table.insert(out, code)
    table.insert(out, createdAt)
  elseif free and owner then
    redis.call('DEL', key)
  end
end
return out
`;

/**
 * KEYS: node:id; ARGV: its lease's value when it was last seen. Ends a node's lease, unless
 * it has renewed it since (presence.js: a node with no connection to Redis left).
 */
const FENCE = `
if redis.call('GET', KEYS[1]) ~= ARGV[1] then return 0 end
redis.call('DEL', KEYS[1])
return 1
`;

/**
 * @typedef {{ status: 'none' } |
 *   { status: 'mine' | 'orphan' | 'adopted', createdAt: number } |
 *   { status: 'remote', createdAt: number, owner: string }} Location
 */

/**
 * A room this node owns and must rebuild, with its creation time, or the error that its
 * directory entry is (the room cannot be rebuilt: it is forgotten).
 * @typedef {{ code: string, createdAt: number, error?: undefined } |
 *   { code: string, createdAt?: undefined, error: DirectoryError }} Claimed
 */

/**
 * A directory entry that does not read as one: the key and what is wrong.
 */
export class DirectoryError extends Error {
  /**
   * @param {string} key
   * @param {string} why
   */
  constructor(key, why) {
    super(`${key}: ${why}`);
    this.key = key;
  }
}

/**
 * @param {object} options
 * @param {import('ioredis').Redis} options.redis
 * @param {string} options.nodeId
 * @param {string} [options.prefix]   what every key starts with (keys.js)
 * @param {number} [options.leaseMs]  how long a lease lasts without renewal
 */
export function createRoomDirectory({ redis, nodeId, prefix, leaseMs = 3000 }) {
  const keys = redisKeys(prefix);
  const r = /** @type {any} */ (redis);
  const scripts = { CLAIM: [4, CLAIM], RENEW: [4, RENEW], RELEASE: [3, RELEASE] };
  Object.assign(scripts, { LOCATE: [3, LOCATE], DEAD: [1, DEAD], ADOPT: [4, ADOPT] });
  Object.assign(scripts, { FENCE: [1, FENCE] });
  for (const [name, [numberOfKeys, lua]] of Object.entries(scripts)) {
    if (!r[`flagstick${name}`]) redis.defineCommand(`flagstick${name}`, { numberOfKeys, lua });
  }
  const roomPrefix = keys.room('');

  /**
   * @param {string} code
   * @param {string} text  a rooms hash value
   */
  function createdAtOf(code, text) {
    const createdAt = Number(text);
    if (!/^\d{1,15}$/.test(text) || !Number.isSafeInteger(createdAt)) {
      throw new DirectoryError(
        `${keys.rooms} field ${code}`,
        `the room's creation time ${JSON.stringify(text)} is not a time in ms`,
      );
    }
    return createdAt;
  }

  return {
    nodeId,
    leaseMs,

    /** This node stops: its lease goes now, so that the others adopt its rooms at once. */
    async leave() {
      await redis.del(keys.node(nodeId));
    },

    /**
     * The leases of these nodes: the value each was last renewed with (its time), or null
     * where it has none.
     * @param {string[]} ids
     * @returns {Promise<Array<string | null>>}
     */
    async leasesOf(ids) {
      return ids.length === 0 ? [] : redis.mget(ids.map((id) => keys.node(id)));
    },

    /**
     * Ends a node's lease as it was last seen (`lease`, its value): false if it has been
     * renewed since. The node is dead from then on, and its rooms are adopted.
     * @param {string} id
     * @param {string} lease
     */
    async fence(id, lease) {
      return (await r.flagstickFENCE(keys.node(id), lease)) === 1;
    },

    /** Every node that may still own rooms (live or not). */
    nodes() {
      return redis.smembers(keys.nodes);
    },

    /**
     * Whether a node holds a live lease.
     * @param {string} id
     */
    async alive(id) {
      return (await redis.exists(keys.node(id))) === 1;
    },

    /**
     * Creates a room under a code nobody uses: true, or false when the code is taken.
     * @param {string} code
     * @param {number} createdAt
     */
    async claim(code, createdAt) {
      const args = [keys.room(code), keys.rooms, keys.owned(nodeId), keys.nodes];
      return (await r.flagstickCLAIM(...args, code, nodeId, leaseMs, createdAt)) === 1;
    },

    /**
     * Renews this node's lease and its rooms' leases, in one round trip (the beat). `held`
     * are the rooms it holds; it learns which of them it no longer owns (`lost`), and which
     * rooms it owns but does not hold (`unheld`: to rebuild).
     * @param {string[]} held
     * @returns {Promise<{ lost: string[], unheld: Claimed[] }>}
     */
    async renew(held) {
      const [kept, flat] = /** @type {[number[], string[]]} */ (
        await r.flagstickRENEW(
          keys.owned(nodeId),
          keys.node(nodeId),
          keys.nodes,
          keys.rooms,
          nodeId,
          leaseMs,
          roomPrefix,
          String(Date.now()),
          ...held,
        )
      );
      return { lost: held.filter((_, k) => kept[k] !== 1), unheld: claimed(flat) };
    },

    /**
     * The room has ended: its code is free again. True if this node owned it.
     * @param {string} code
     */
    async release(code) {
      const args = [keys.room(code), keys.rooms, keys.owned(nodeId)];
      return (await r.flagstickRELEASE(...args, code, nodeId)) === 1;
    },

    /**
     * Forgets a room whose entry or log is broken, whoever owned it (the code is free).
     * @param {string} code
     * @param {string | null} [owner]
     */
    async forget(code, owner) {
      const tx = redis.multi().del(keys.room(code)).hdel(keys.rooms, code);
      if (owner) tx.srem(keys.owned(owner), code);
      await tx.srem(keys.owned(nodeId), code).exec();
    },

    /**
     * The node that owns a code, or null.
     * @param {string} code
     * @returns {Promise<string | null>}
     */
    owner(code) {
      return redis.get(keys.room(code));
    },

    /**
     * Where a room is, adopting it when its owner is dead and `mayAdopt`.
     * @param {string} code
     * @param {boolean} mayAdopt
     * @returns {Promise<Location>}
     */
    async locate(code, mayAdopt) {
      const args = [keys.room(code), keys.rooms, keys.owned(nodeId), code, nodeId, leaseMs];
      const reply = /** @type {string[]} */ (
        await r.flagstickLOCATE(...args, keys.nodePrefix, keys.ownedPrefix, mayAdopt ? '1' : '0')
      );
      const [status, createdAt, owner] = reply;
      if (status === 'none') return { status };
      const at = createdAtOf(code, createdAt);
      if (status === 'remote') return { status, createdAt: at, owner };
      return { status: /** @type {'mine' | 'orphan' | 'adopted'} */ (status), createdAt: at };
    },

    /**
     * The dead nodes that still own rooms, with how many.
     * @returns {Promise<Map<string, number>>}
     */
    async deadNodes() {
      const flat = /** @type {Array<string | number>} */ (
        await r.flagstickDEAD(keys.nodes, nodeId, keys.nodePrefix, keys.ownedPrefix)
      );
      /** @type {Map<string, number>} */
      const dead = new Map();
      for (let k = 0; k + 1 < flat.length; k += 2) dead.set(String(flat[k]), Number(flat[k + 1]));
      return dead;
    },

    /**
     * Takes up to `count` rooms of a dead node, in one step: those this node owns now, to
     * rebuild (none once the dead node has none left, or is alive again).
     * @param {string} dead
     * @param {number} count
     * @returns {Promise<Claimed[]>}
     */
    async adoptFrom(dead, count) {
      const args = [keys.owned(dead), keys.owned(nodeId), keys.rooms, keys.node(dead)];
      const flat = await r.flagstickADOPT(
        ...args,
        nodeId,
        leaseMs,
        roomPrefix,
        keys.nodePrefix,
        count,
      );
      return claimed(flat);
    },
  };

  /**
   * Codes with their creation times, as the scripts flatten them; a time that does not read
   * as one is the DirectoryError naming the field.
   * @param {string[]} flat
   * @returns {Claimed[]}
   */
  function claimed(flat) {
    /** @type {Claimed[]} */
    const out = [];
    for (let k = 0; k + 1 < flat.length; k += 2) {
      const code = String(flat[k]);
      try {
        out.push({ code, createdAt: createdAtOf(code, String(flat[k + 1])) });
      } catch (err) {
        out.push({ code, error: /** @type {DirectoryError} */ (err) });
      }
    }
    return out;
  }
}
