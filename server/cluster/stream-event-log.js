/**
 * Rooms' event logs in Redis Streams, for a cluster: one stream a room, named by its code
 * and creation time as the file logs are (a code may be used again once its room has
 * ended; keys.js), one entry an event, its JSON in the field `e`. Any process can
 * read a room's log back and rebuild the room (tools/replay-room.js `rebuild`).
 *
 * `append` resolves once Redis has the event: the owner of a room carries out an event's
 * effects only then (an event is logged before anyone hears of it), but for the messages
 * that ride on the append (`riders`): Redis publishes them itself, in the same script, just
 * after storing the event. Appends made one after another on one connection are stored in
 * that order, awaited or not. A log that cannot be read back (an entry without the field, or
 * not JSON) is an error naming the key and the entry, never a room rebuilt from part of its
 * log.
 */

import { redisKeys } from './keys.js';

/**
 * What an append publishes once the event is in the log (ARGV from `first` on: channel,
 * message, ...): the messages that ride on it (a cluster's sends to other processes,
 * cluster-node.js), published in the same step, so that they go out only if the event was
 * stored. Returns the entry id, then how many subscribers heard each message.
 */
const PUBLISH_AFTER = (/** @type {number} */ first) => `
if #ARGV < ${first} then return id end
local out = { id }
for i = ${first}, #ARGV, 2 do out[#out + 1] = redis.call('PUBLISH', ARGV[i], ARGV[i + 1]) end
return out
`;

/**
 * KEYS: room, owned:me, log; ARGV: me, lease, code, event, then what rides on it. Appends
 * only while this node owns the room (taking a lapsed lease back if nobody else took the
 * room), so that a node that has lost a room can never write to its log after the new owner
 * has read it.
 */
const FENCED_APPEND = `
local owner = redis.call('GET', KEYS[1])
if owner ~= ARGV[1] then
  if owner or redis.call('SISMEMBER', KEYS[2], ARGV[3]) == 0 then
    return redis.error_reply('NOTOWNER room ' .. ARGV[3] .. ' is not owned by ' .. ARGV[1])
  end
  redis.call('SET', KEYS[1], ARGV[1], 'PX', ARGV[2])
end
local id = redis.call('XADD', KEYS[3], '*', 'e', ARGV[4])
${PUBLISH_AFTER(5)}`;

/** KEYS: log; ARGV: event, then what rides on it (a log with no owner: tests, tools). */
const PLAIN_APPEND = `
local id = redis.call('XADD', KEYS[1], '*', 'e', ARGV[1])
${PUBLISH_AFTER(2)}`;

/**
 * A message that rides on an append.
 * @typedef {object} Rider
 * @property {string} channel
 * @property {string} text
 * @property {(heard: number) => void} heard  once the append has been stored: how many
 *   subscribers heard the message (never called if the append failed: nothing was sent)
 */

/** Entries read at once. */
const PAGE = 1000;

/** A stored log that does not read back as a room's events. */
export class RoomLogError extends Error {
  /**
   * @param {string} key
   * @param {string} entry  the stream entry id
   * @param {string} why
   */
  constructor(key, entry, why) {
    super(`room log ${key}, entry ${entry}: ${why}`);
    this.key = key;
    this.entry = entry;
  }
}

/**
 * @param {object} options
 * @param {import('ioredis').Redis} options.redis
 * @param {string} [options.prefix]  what every key starts with (keys.js)
 * @param {{ nodeId: string, leaseMs: number }} [options.owner]  a cluster node: it appends
 *   only to the logs of rooms it owns (room-directory.js); without it, appends are not fenced
 */
export function createStreamEventLogs({ redis, prefix, owner }) {
  /** Whether Redis answers now: a room does not apply what it cannot log (log-gate.js). */
  const ready = () => redis.status === 'ready';
  const keys = redisKeys(prefix);
  const keyOf = keys.log;
  const r = /** @type {any} */ (redis);
  if (!r.flagstickAPPEND) {
    redis.defineCommand('flagstickAPPEND', { numberOfKeys: 3, lua: FENCED_APPEND });
    redis.defineCommand('flagstickPLAINAPPEND', { numberOfKeys: 1, lua: PLAIN_APPEND });
  }

  return {
    keyOf,

    /**
     * A room's log to append to.
     * @param {string} code
     * @param {number} createdAt
     */
    open(code, createdAt) {
      const key = keyOf(code, createdAt);
      return {
        key,
        ready,
        /**
         * @param {Record<string, any>} event
         * @param {Rider[]} [riders]  published once the event is stored, in the same step
         * @returns {Promise<string>}  the entry's id
         */
        async append(event, riders = []) {
          const text = JSON.stringify(event);
          const rides = riders.flatMap(({ channel, text: message }) => [channel, message]);
          let answer;
          if (!owner) answer = await r.flagstickPLAINAPPEND(key, text, ...rides);
          else {
            const { nodeId, leaseMs } = owner;
            const fence = [keys.room(code), keys.owned(nodeId), key];
            answer = await r.flagstickAPPEND(...fence, nodeId, leaseMs, code, text, ...rides);
          }
          if (riders.length === 0) return /** @type {string} */ (answer);
          riders.forEach((rider, i) => rider.heard(Number(answer[i + 1])));
          return /** @type {string} */ (answer[0]);
        },
      };
    },

    /**
     * Every event of a room's log, in order.
     * @param {string} code
     * @param {number} createdAt
     * @returns {Promise<Array<{ entry: string, event: Record<string, any> }>>}
     */
    async read(code, createdAt) {
      const key = keyOf(code, createdAt);
      /** @type {Array<{ entry: string, event: Record<string, any> }>} */
      const events = [];
      let from = '-';
      for (;;) {
        const page = await redis.xrange(key, from, '+', 'COUNT', PAGE);
        for (const [entry, fields] of page) {
          let text = null;
          for (let k = 0; k + 1 < fields.length; k += 2)
            if (fields[k] === 'e') text = fields[k + 1];
          if (text === null) {
            throw new RoomLogError(key, entry, 'the entry has no event (field "e")');
          }
          let event;
          try {
            event = JSON.parse(text);
          } catch (err) {
            throw new RoomLogError(
              key,
              entry,
              `not a JSON event: ${/** @type {Error} */ (err).message}`,
            );
          }
          if (event === null || typeof event !== 'object' || Array.isArray(event)) {
            throw new RoomLogError(key, entry, 'the event is not a JSON object');
          }
          events.push({ entry, event });
        }
        if (page.length < PAGE) return events;
        from = `(${page[page.length - 1][0]}`;
      }
    },

    /**
     * Removes a room's log (its room has ended and its log is kept elsewhere, or not at all).
     * @param {string} code
     * @param {number} createdAt
     */
    async remove(code, createdAt) {
      await redis.del(keyOf(code, createdAt));
    },
  };
}
