/**
 * The replay store of a cluster: replays in Redis, shared by every process (layout in
 * server/cluster/keys.js). A put and a removal are one Lua script each, so the indexes and
 * the size in all never drift, whichever nodes put and prune at once; the retention
 * (replay-store.js) reads the oldest ids from the sorted sets instead of the whole index.
 */
import { redisKeys } from '../cluster/keys.js';
import { checkReplayId, keptOf } from './replay-store.js';
import { REPLAY_ID_PATTERN } from '../../shared/protocol.js';

/** KEYS: replay, byTime, ofLevel, sizes, bytes; ARGV: json, at, id, size. 1 when created. */
const PUT = `
if redis.call('EXISTS', KEYS[1]) == 1 then return 0 end
redis.call('SET', KEYS[1], ARGV[1])
redis.call('ZADD', KEYS[2], ARGV[2], ARGV[3])
redis.call('ZADD', KEYS[3], ARGV[2], ARGV[3])
redis.call('HSET', KEYS[4], ARGV[3], ARGV[4])
redis.call('INCRBY', KEYS[5], ARGV[4])
return 1
`;

/** KEYS: replay, byTime, ofLevel, sizes, bytes; ARGV: id. Removes it once. */
const FORGET = `
if redis.call('DEL', KEYS[1]) == 0 then return 0 end
redis.call('ZREM', KEYS[2], ARGV[1])
redis.call('ZREM', KEYS[3], ARGV[1])
local size = tonumber(redis.call('HGET', KEYS[4], ARGV[1]) or '0')
redis.call('HDEL', KEYS[4], ARGV[1])
redis.call('DECRBY', KEYS[5], size)
return 1
`;

/**
 * @param {object} options
 * @param {import('ioredis').Redis} options.redis
 * @param {import('./replay-store.js').Retention} options.retention
 * @param {string} [options.prefix]
 * @param {{ warn: Function }} [options.log]
 * @returns {import('./replay-store.js').ReplayStore}
 */
export function createRedisReplayStore({ redis, retention, prefix, log }) {
  const keys = redisKeys(prefix);
  const r = /** @type {any} */ (redis);
  if (!r.flagstickReplayPut) {
    redis.defineCommand('flagstickReplayPut', { numberOfKeys: 5, lua: PUT });
    redis.defineCommand('flagstickReplayForget', { numberOfKeys: 5, lua: FORGET });
  }
  const { perLevel, maxBytes } = retention;
  /**
   * @param {string} id
   * @param {string} levelId
   */
  const forget = (id, levelId) =>
    r.flagstickReplayForget(
      keys.replay(id),
      keys.replaysByTime,
      keys.replaysOfLevel(levelId),
      keys.replaySizes,
      keys.replayBytes,
      id,
    );

  /**
   * @param {string} levelId
   * @param {string} justPut
   */
  async function prune(levelId, justPut) {
    const ofLevel = keys.replaysOfLevel(levelId);
    const over = (await redis.zcard(ofLevel)) - perLevel;
    if (over > 0) {
      const oldest = await redis.zrange(ofLevel, 0, over - 1 + 1000);
      const kept = await keptOf(retention, oldest, justPut);
      let left = over;
      for (const id of oldest) {
        if (left === 0) break;
        if (kept.has(id)) continue;
        await forget(id, levelId);
        left -= 1;
      }
    }
    // Then the oldest, whatever their level, while the size in all is over; kept ones stay
    // at the front of the order and are stepped over.
    let skip = 0;
    while ((Number(await redis.get(keys.replayBytes)) || 0) > maxBytes) {
      const [id] = await redis.zrange(keys.replaysByTime, skip, skip);
      if (id === undefined) break;
      if ((await keptOf(retention, [id], justPut)).has(id)) {
        skip += 1;
        continue;
      }
      let level = '';
      try {
        level = JSON.parse((await redis.get(keys.replay(id))) ?? '{}').levelId ?? '';
      } catch {
        // a damaged entry: removed all the same
      }
      await forget(id, level);
    }
  }

  return {
    kind: 'redis',
    async put(replay) {
      checkReplayId(replay.id);
      const text = JSON.stringify(replay);
      const created =
        (await r.flagstickReplayPut(
          keys.replay(replay.id),
          keys.replaysByTime,
          keys.replaysOfLevel(replay.levelId),
          keys.replaySizes,
          keys.replayBytes,
          text,
          replay.startedAt,
          replay.id,
          Buffer.byteLength(text),
        )) === 1;
      if (created) await prune(replay.levelId, replay.id);
      return { created };
    },
    async get(id) {
      if (!REPLAY_ID_PATTERN.test(id)) return null;
      const text = await redis.get(keys.replay(id));
      if (text === null) return null;
      try {
        const replay = JSON.parse(text);
        return replay.id === id ? replay : null;
      } catch (err) {
        log?.warn(
          { event: 'replay_unreadable', key: keys.replay(id), err },
          'stored replay skipped',
        );
        return null;
      }
    },
    async stats() {
      const [count, bytes] = await Promise.all([
        redis.zcard(keys.replaysByTime),
        redis.get(keys.replayBytes),
      ]);
      return { count, bytes: Number(bytes) || 0 };
    },
  };
}
