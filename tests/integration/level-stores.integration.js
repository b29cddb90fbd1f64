/**
 * The level-store contract (tests/helpers/level-store-contract.js) for the Redis store,
 * against a real redis-server started for this file (tests/helpers/redis-server.js). Each
 * test gets its own key prefix, so the tests never see each other's levels.
 */
import Redis from 'ioredis';
import { createRedisLevelStore } from '../../server/store/redis-level-store.js';
import { content, levelStoreContract, meta } from '../helpers/level-store-contract.js';
import { useRedis } from '../helpers/use-redis.js';

/** This file's redis-server and a client of it. */
const db = useRedis();

let tests = 0;
levelStoreContract('the Redis store', {
  setup: async () => `test${(tests += 1)}:`,
  open: async (prefix, log) => createRedisLevelStore({ redis: db.redis, prefix, log }),
  damage: async (prefix, id) => {
    await db.redis.set(`${prefix}level:${id}:meta`, '{ broken');
  },
  // What the store wrote before levels had versions: the metadata, the bytes, the index.
  writeOldLayout: async (prefix, meta, svg) => {
    await db.redis.set(`${prefix}level:${meta.id}:meta`, JSON.stringify(meta));
    await db.redis.set(`${prefix}level:${meta.id}:svg`, svg);
    await db.redis.zadd(`${prefix}levels`, Date.parse(meta.createdAt), meta.id);
  },
  teardown: async () => {},
});

test('two processes share one Redis store: what one puts, the other lists and gets', async () => {
  const other = new Redis(db.server.url);
  try {
    const mine = createRedisLevelStore({ redis: db.redis, prefix: 'shared:' });
    const theirs = createRedisLevelStore({ redis: other, prefix: 'shared:' });
    await mine.put(meta('u-a'), Buffer.from('<svg/>'));
    expect((await theirs.list()).map((m) => m.id)).toEqual(['u-a']);
    expect(await theirs.put(meta('u-a'), Buffer.from('<svg other/>'))).toEqual({ created: false });
    expect(Buffer.from(/** @type {any} */ (await theirs.get('u-a')).svg).toString()).toBe('<svg/>');
  } finally {
    other.disconnect();
  }
});

test('a level written by a put is whole: its metadata, bytes and index entry together', async () => {
  const store = createRedisLevelStore({ redis: db.redis, prefix: 'whole:' });
  await store.put(meta('u-a'), Buffer.from('<svg/>'));
  const keys = (await db.redis.keys('whole:*')).sort();
  expect(keys).toEqual(['whole:level:u-a:meta', 'whole:level:u-a:svg', 'whole:levels']);
  expect(await db.redis.zscore('whole:levels', 'u-a')).toBe(
    String(Date.parse('2026-01-01T00:00:00.000Z')),
  );
});

test('metadata naming another id is damage too: skipped, naming its key', async () => {
  const warnings = [];
  const store = createRedisLevelStore({
    redis: db.redis,
    prefix: 'swap:',
    log: { warn: (o) => warnings.push(o) },
  });
  await store.put(meta('u-a'), Buffer.from('<svg/>'));
  await db.redis.set('swap:level:u-a:meta', JSON.stringify(meta('u-b')));
  expect(await store.list()).toEqual([]);
  expect(await store.get('u-a')).toBeNull();
  expect(warnings.map((w) => w.key)).toEqual(['swap:level:u-a:meta', 'swap:level:u-a:meta']);
});

test('a version is its own key, by its address; a remove keeps every version and leaves the index', async () => {
  const store = createRedisLevelStore({ redis: db.redis, prefix: 'versions:' });
  await store.put(meta('u-a'), Buffer.from('<svg/>'));
  await store.replace('u-a', content('Two'), Buffer.from('<svg 2/>'));
  expect((await db.redis.keys('versions:*')).sort()).toEqual([
    'versions:level:u-a-v2:svg',
    'versions:level:u-a:meta',
    'versions:level:u-a:svg',
    'versions:levels',
  ]);
  expect(await db.redis.get('versions:level:u-a-v2:svg')).toBe('<svg 2/>');
  await store.remove('u-a');
  expect(await db.redis.zcard('versions:levels')).toBe(0);
  expect(await db.redis.exists('versions:level:u-a:svg', 'versions:level:u-a-v2:svg')).toBe(2);
});

test('two processes replacing one level at once each get their own version', async () => {
  const other = new Redis(db.server.url);
  try {
    const mine = createRedisLevelStore({ redis: db.redis, prefix: 'race:' });
    const theirs = createRedisLevelStore({ redis: other, prefix: 'race:' });
    await mine.put(meta('u-a'), Buffer.from('<svg/>'));
    const answers = await Promise.all(
      Array.from({ length: 6 }, (_, k) =>
        (k % 2 ? mine : theirs).replace('u-a', content(`V${k}`), Buffer.from(`<svg ${k}/>`)),
      ),
    );
    expect(answers.map((a) => a?.version).sort()).toEqual([2, 3, 4, 5, 6, 7]);
    for (let version = 2; version <= 7; version += 1) {
      const got = /** @type {any} */ (await theirs.get('u-a', version));
      expect(Buffer.from(got.svg).toString()).toBe(`<svg ${got.meta.name.slice(1)}/>`);
    }
  } finally {
    other.disconnect();
  }
});
