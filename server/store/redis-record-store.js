/**
 * The record store of a cluster: the records in Redis, shared by every node (layout in
 * server/cluster/keys.js). A change is a compare-and-set: the document is read, changed by
 * the rules (server/records/tables.js, run here and nowhere else), and written by one Lua
 * script only if it is still the one read; otherwise it is read again and the change made
 * again on the newer one, so two nodes recording the same hole's record at once both count.
 * The same script keeps the set of replays the tables point at (which the replay retention
 * keeps) in step with the tables.
 */
import { redisKeys } from '../cluster/keys.js';
import { readTables, readBest, replayIdsOf } from '../records/tables.js';
import { BEST_TTL_S } from './record-store.js';

/**
 * KEYS: document, kept set; ARGV: the text read ('' = none), the new text, ttl in seconds
 * (0 = none), how many replay ids to remove from the kept set, those, then those to add.
 * 1 when written, 0 when the document changed since it was read.
 */
const COMPARE_AND_SET = `
local current = redis.call('GET', KEYS[1])
if (current or '') ~= ARGV[1] then return 0 end
if tonumber(ARGV[3]) > 0 then
  redis.call('SET', KEYS[1], ARGV[2], 'EX', ARGV[3])
else
  redis.call('SET', KEYS[1], ARGV[2])
end
local removed = tonumber(ARGV[4])
for i = 5, 4 + removed do redis.call('SREM', KEYS[2], ARGV[i]) end
for i = 5 + removed, #ARGV do redis.call('SADD', KEYS[2], ARGV[i]) end
return 1
`;

/** Tries of a compare-and-set before giving up (each lost try means another node wrote). */
const MAX_TRIES = 20;

/**
 * @param {object} options
 * @param {import('ioredis').Redis} options.redis
 * @param {string} [options.prefix]
 * @param {{ warn: Function }} [options.log]
 * @returns {import('./record-store.js').RecordStore}
 */
export function createRedisRecordStore({ redis, prefix, log }) {
  const keys = redisKeys(prefix);
  const r = /** @type {any} */ (redis);
  if (!r.flagstickRecordSet) {
    redis.defineCommand('flagstickRecordSet', { numberOfKeys: 2, lua: COMPARE_AND_SET });
  }

  /**
   * @template T
   * @param {string} key
   * @param {(value: unknown) => T | null} read
   * @param {(doc: T | null) => T} change
   * @param {(doc: T | null) => Set<string>} replays
   * @param {number} ttlS
   * @returns {Promise<{ before: T | null, after: T }>}
   */
  async function update(key, read, change, replays, ttlS) {
    for (let tries = 0; tries < MAX_TRIES; tries += 1) {
      const text = (await redis.get(key)) ?? '';
      let before = null;
      if (text !== '') {
        try {
          before = read(JSON.parse(text));
        } catch {
          // damaged: reported below
        }
        if (before === null)
          log?.warn({ event: 'record_unreadable', key }, 'damaged record replaced');
      }
      const after = change(before);
      const next = JSON.stringify(after);
      // A change that changes nothing (a finish that places in no table) is not written: as
      // if written now. A document that expires is written all the same, which renews it.
      if (ttlS === 0 && next === text) return { before, after };
      const was = replays(before);
      const now = replays(after);
      const removed = [...was].filter((id) => !now.has(id));
      const added = [...now].filter((id) => !was.has(id));
      const written = await r.flagstickRecordSet(
        key,
        keys.recordedReplays,
        text,
        next,
        ttlS,
        removed.length,
        ...removed,
        ...added,
      );
      if (written === 1) return { before, after };
    }
    throw new Error(`the record ${key} kept changing: gave up after ${MAX_TRIES} tries`);
  }

  const none = () => new Set();
  return {
    kind: 'redis',
    async tables(levelId) {
      const text = await redis.get(keys.records(levelId));
      if (text === null) return null;
      try {
        return readTables(JSON.parse(text));
      } catch {
        return null;
      }
    },
    async updateTables(levelId, change) {
      const { after } = await update(keys.records(levelId), readTables, change, replayIdsOf, 0);
      return after;
    },
    updateBest(levelId, who, change) {
      return update(keys.best(levelId, who), readBest, change, none, BEST_TTL_S);
    },
    async keptAmong(replayIds) {
      if (replayIds.length === 0) return new Set();
      const member = await redis.smismember(keys.recordedReplays, ...replayIds);
      return new Set(replayIds.filter((_, i) => member[i] === 1));
    },
  };
}
