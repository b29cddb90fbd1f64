/**
 * The replay store of a cluster: replays in Redis, shared by every process (layout in
 * server/cluster/keys.js). A put and a removal are one Lua script each, so the indexes and
 * the size in all never drift, whichever nodes put and prune at once; the retention
 * (replay-store.js) reads the oldest ids from the sorted sets instead of the whole index.
 */
import { redisKeys } from '../cluster/keys.js';
import { checkReplayId, keptOf, prunePasses, idsOf } from './replay-store.js';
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

/** The oldest replays looked at at once while the size in all is over. */
const BYTES_BATCH = 64;

/** Replays of a level looked at beyond those it has too many of, for the kept among them. */
const LEVEL_MARGIN = 64;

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
   * A pass of the retention (replay-store.js `prunePasses`: the puts of a burst share it):
   * each level put has its surplus forgotten in one burst of commands, then the oldest go
   * while the size in all is over.
   * @param {Map<string, Set<string>>} puts
   */
  async function pass(puts) {
    const justPut = idsOf(puts);
    for (const levelId of puts.keys()) await pruneLevel(levelId, justPut);
    await pruneBytes(justPut);
  }
  const prune = prunePasses(pass, log);

  /**
   * At most perLevel of one level: the oldest go, but kept ones, which stay at the front of
   * the order and are stepped over. The oldest are read a page at a time, those to forget and
   * a few more (a record points at few replays of a level), not the whole index.
   * @param {string} levelId
   * @param {string[]} justPut
   */
  async function pruneLevel(levelId, justPut) {
    const ofLevel = keys.replaysOfLevel(levelId);
    let over = (await redis.zcard(ofLevel)) - perLevel;
    let skip = 0;
    while (over > 0) {
      const ids = await redis.zrange(ofLevel, skip, skip + over + LEVEL_MARGIN - 1);
      if (ids.length === 0) return;
      const kept = await keptOf(retention, ids, justPut);
      const doomed = ids.filter((id) => !kept.has(id)).slice(0, over);
      await Promise.all(doomed.map((id) => forget(id, levelId)));
      over -= doomed.length;
      // Short of them: every replay of the page that is not kept has gone, the kept stay first.
      skip += ids.length - doomed.length;
    }
  }

  /**
   * Then the oldest, whatever their level, while the size in all is over; kept ones stay
   * at the front of the order and are stepped over.
   * @param {string[]} justPut
   */
  async function pruneBytes(justPut) {
    let skip = 0;
    for (;;) {
      let bytes = Number(await redis.get(keys.replayBytes)) || 0;
      if (bytes <= maxBytes) return;
      const ids = await redis.zrange(keys.replaysByTime, skip, skip + BYTES_BATCH - 1);
      if (ids.length === 0) return;
      const kept = await keptOf(retention, ids, justPut);
      const doomed = ids.filter((id) => !kept.has(id));
      skip += ids.length - doomed.length;
      if (doomed.length === 0) continue;
      const sizes = await redis.hmget(keys.replaySizes, ...doomed);
      const chosen = [];
      for (const [k, id] of doomed.entries()) {
        if (bytes <= maxBytes) break;
        chosen.push(id);
        bytes -= Number(sizes[k]) || 0;
      }
      const levels = await Promise.all(chosen.map(levelOf));
      await Promise.all(chosen.map((id, k) => forget(id, levels[k])));
      if (chosen.length < doomed.length) return;
    }
  }

  /** @param {string} id  the level a stored replay is of ('' when it does not read) */
  async function levelOf(id) {
    try {
      return JSON.parse((await redis.get(keys.replay(id))) ?? '{}').levelId ?? '';
    } catch {
      return ''; // a damaged entry: removed all the same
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
