/**
 * The level store of a cluster: uploaded levels in Redis, shared by every process. Per level
 * two keys, its bytes as uploaded and its metadata (JSON), and one sorted set of the ids by
 * upload time (score: milliseconds; equal times sort by id, as `byAge` does): the layout is
 * server/cluster/keys.js. A put is one Lua script, so it is
 * atomic: the metadata and the index entry exist together or not at all, and of two
 * processes putting the same id at once exactly one creates it.
 *
 * A damaged entry (metadata that does not parse, or names another id) is skipped by every
 * method and logged with its key; the other levels are served. The client is the caller's
 * (ioredis), so that one connection serves every store of a process.
 */
import { LEVEL_ID_PATTERN } from '../../shared/protocol.js';
import { byAge } from './level-store.js';
import { redisKeys } from '../cluster/keys.js';

/** KEYS: meta, svg, index; ARGV: meta JSON, svg bytes, score, id. 1 when created. */
const PUT = `
if redis.call('EXISTS', KEYS[1]) == 1 then return 0 end
redis.call('SET', KEYS[2], ARGV[2])
redis.call('SET', KEYS[1], ARGV[1])
redis.call('ZADD', KEYS[3], ARGV[3], ARGV[4])
return 1
`;

/** Metadata read at once by `list`. */
const BATCH = 500;

/**
 * @param {object} options
 * @param {import('ioredis').Redis} options.redis
 * @param {string} [options.prefix]  what every key starts with (server/cluster/keys.js)
 * @param {{ warn: Function }} [options.log]
 * @returns {import('./level-store.js').LevelStore}
 */
export function createRedisLevelStore({ redis, prefix, log }) {
  const keys = redisKeys(prefix);
  const index = keys.levels;
  const metaKey = keys.levelMeta;
  const svgKey = keys.levelSvg;

  /**
   * The metadata stored for id, or null when it is missing or damaged (logged).
   * @param {string} id
   * @param {string | null} text
   * @returns {import('./level-store.js').LevelMeta | null}
   */
  function parseMeta(id, text) {
    if (text === null) return null;
    try {
      const meta = JSON.parse(text);
      if (meta?.id !== id || typeof meta.createdAt !== 'string') {
        throw new Error('the metadata does not match its key');
      }
      return meta;
    } catch (err) {
      log?.warn(
        { event: 'store_skipped', key: metaKey(id), err: String(err) },
        'unreadable level skipped',
      );
      return null;
    }
  }

  return {
    kind: 'redis',

    async list() {
      const ids = await redis.zrange(index, 0, -1);
      /** @type {import('./level-store.js').LevelMeta[]} */
      const metas = [];
      for (let at = 0; at < ids.length; at += BATCH) {
        const batch = ids.slice(at, at + BATCH);
        const texts = await redis.mget(batch.map(metaKey));
        batch.forEach((id, k) => {
          const meta = parseMeta(id, texts[k]);
          if (meta) metas.push(meta);
        });
      }
      return metas.sort(byAge);
    },

    async has(id) {
      return parseMeta(id, await redis.get(metaKey(id))) !== null;
    },

    async get(id) {
      const [text, svg] = await redis.mgetBuffer(metaKey(id), svgKey(id));
      const meta = parseMeta(id, text === null ? null : text.toString('utf8'));
      if (!meta) return null;
      if (svg === null) {
        log?.warn(
          { event: 'store_skipped', key: svgKey(id), err: 'the level has no bytes' },
          'unreadable level skipped',
        );
        return null;
      }
      return { meta, svg: new Uint8Array(svg.buffer, svg.byteOffset, svg.byteLength) };
    },

    async put(meta, svg) {
      if (!LEVEL_ID_PATTERN.test(meta.id)) throw new Error(`bad level id "${meta.id}"`);
      const score = Date.parse(meta.createdAt);
      if (!Number.isFinite(score)) throw new Error(`bad createdAt "${meta.createdAt}"`);
      const created = await redis.eval(
        PUT,
        3,
        metaKey(meta.id),
        svgKey(meta.id),
        index,
        JSON.stringify(meta),
        Buffer.from(svg.buffer, svg.byteOffset, svg.byteLength),
        score,
        meta.id,
      );
      return { created: created === 1 };
    },

    async size() {
      return redis.zcard(index);
    },
  };
}
