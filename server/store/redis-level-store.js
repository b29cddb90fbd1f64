/**
 * The level store of a cluster: uploaded levels in Redis, shared by every process. Per level
 * one key holds its document (the level and its versions, JSON: server/store/level-doc.js)
 * and one key per version its bytes as uploaded, named by the version's address; one sorted
 * set holds the ids of the levels not deleted by first upload time (score: milliseconds;
 * equal times sort by id, as `byAge` does): the layout is server/cluster/keys.js. A level
 * stored before levels had versions is the same keys with a document in the older layout,
 * read as it is.
 *
 * Every write is one Lua script, so it is atomic: a put writes the document, the bytes and
 * the index entry together, and of two processes putting the same id at once exactly one
 * creates it. A replace or a remove is a compare-and-set: the new document is written only
 * if the stored one is still the one it was made from (otherwise it is made again from the
 * new one), so of two replaces at once, on any processes, each gets its own version.
 *
 * A damaged entry (a document that does not parse, or names another id) is skipped by every
 * method and logged with its key; the other levels are served. The client is the caller's
 * (ioredis), so that one connection serves every store of a process.
 */
import { versionAddress } from '../../shared/protocol.js';
import { byAge } from './level-store.js';
import { redisKeys } from '../cluster/keys.js';
import {
  isStorableLevelId,
  levelMeta,
  newLevelDoc,
  readLevelDoc,
  withDeleted,
  withVersion,
} from './level-doc.js';

/** KEYS: meta, svg, index; ARGV: meta JSON, svg bytes, score, id. 1 when created. */
const PUT = `
if redis.call('EXISTS', KEYS[1]) == 1 then return 0 end
redis.call('SET', KEYS[2], ARGV[2])
redis.call('SET', KEYS[1], ARGV[1])
redis.call('ZADD', KEYS[3], ARGV[3], ARGV[4])
return 1
`;

/**
 * KEYS: doc, svg of the new version, index; ARGV: the doc it was made from, the new doc, the
 * bytes, score, id. 1 when written, 0 when the stored doc has changed since (made again).
 */
const REPLACE = `
if redis.call('GET', KEYS[1]) ~= ARGV[1] then return 0 end
redis.call('SET', KEYS[2], ARGV[3])
redis.call('SET', KEYS[1], ARGV[2])
redis.call('ZADD', KEYS[3], ARGV[4], ARGV[5])
return 1
`;

/** KEYS: doc, index; ARGV: the doc it was made from, the new doc, id. As REPLACE. */
const REMOVE = `
if redis.call('GET', KEYS[1]) ~= ARGV[1] then return 0 end
redis.call('SET', KEYS[1], ARGV[2])
redis.call('ZREM', KEYS[2], ARGV[3])
return 1
`;

/**
 * Compare-and-set rounds before a change gives up (with an error): each lost round means
 * another process changed this level meanwhile, which only its owner can do.
 */
const MAX_ROUNDS = 16;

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
   * The document stored for id, or null when it is missing or damaged (logged).
   * @param {string} id
   * @param {string | null} text
   * @returns {import('./level-doc.js').LevelDoc | null}
   */
  function parseDoc(id, text) {
    if (text === null) return null;
    try {
      return readLevelDoc(id, JSON.parse(text));
    } catch (err) {
      log?.warn(
        { event: 'store_skipped', key: metaKey(id), err: String(err) },
        'unreadable level skipped',
      );
      return null;
    }
  }

  /**
   * Changes a level's document by compare-and-set until it holds: `change` makes the new
   * document from the stored one (null: no change, answered as `refused`), `write` runs the
   * script with the text it was made from.
   * @template T
   * @param {string} id
   * @param {(doc: import('./level-doc.js').LevelDoc) => import('./level-doc.js').LevelDoc | null} change
   * @param {(before: string, doc: import('./level-doc.js').LevelDoc) => Promise<unknown>} write
   * @param {(doc: import('./level-doc.js').LevelDoc) => T} answer
   * @param {T} refused
   * @returns {Promise<T>}
   */
  async function update(id, change, write, answer, refused) {
    for (let round = 0; round < MAX_ROUNDS; round += 1) {
      const before = await redis.get(metaKey(id));
      const stored = parseDoc(id, before);
      const doc = stored ? change(stored) : null;
      if (!doc || before === null) return refused;
      if ((await write(before, doc)) === 1) return answer(doc);
    }
    throw new Error(`level ${id} changed ${MAX_ROUNDS} times while it was being changed`);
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
          const doc = parseDoc(id, texts[k]);
          if (doc && doc.deletedAt === null) metas.push(/** @type {any} */ (levelMeta(doc)));
        });
      }
      return metas.sort(byAge);
    },

    async has(id) {
      return parseDoc(id, await redis.get(metaKey(id)))?.deletedAt === null;
    },

    async get(id, version) {
      const doc = parseDoc(id, await redis.get(metaKey(id)));
      const meta = doc ? levelMeta(doc, version) : null;
      if (!meta) return null;
      const key = svgKey(versionAddress(id, meta.version));
      const svg = await redis.getBuffer(key);
      if (svg === null) {
        log?.warn(
          { event: 'store_skipped', key, err: 'the level has no bytes' },
          'unreadable level skipped',
        );
        return null;
      }
      return { meta, svg: new Uint8Array(svg.buffer, svg.byteOffset, svg.byteLength) };
    },

    async put(meta, svg) {
      if (!isStorableLevelId(meta.id)) throw new Error(`bad level id "${meta.id}"`);
      const score = Date.parse(meta.createdAt);
      if (!Number.isFinite(score)) throw new Error(`bad createdAt "${meta.createdAt}"`);
      const created = await redis.eval(
        PUT,
        3,
        metaKey(meta.id),
        svgKey(meta.id),
        index,
        JSON.stringify(newLevelDoc(meta)),
        bytesOf(svg),
        score,
        meta.id,
      );
      return { created: created === 1 };
    },

    replace(id, content, svg, options) {
      return update(
        id,
        (doc) => withVersion(doc, content, options),
        (before, doc) =>
          redis.eval(
            REPLACE,
            3,
            metaKey(id),
            svgKey(versionAddress(id, doc.versions.length)),
            index,
            before,
            JSON.stringify(doc),
            bytesOf(svg),
            Date.parse(doc.createdAt),
            id,
          ),
        (doc) => ({ version: doc.versions.length }),
        null,
      );
    },

    remove(id, at = new Date().toISOString()) {
      return update(
        id,
        (doc) => withDeleted(doc, at),
        (before, doc) => redis.eval(REMOVE, 2, metaKey(id), index, before, JSON.stringify(doc), id),
        () => true,
        false,
      );
    },

    async size() {
      return redis.zcard(index);
    },
  };
}

/** @param {Uint8Array} svg */
const bytesOf = (svg) => Buffer.from(svg.buffer, svg.byteOffset, svg.byteLength);
