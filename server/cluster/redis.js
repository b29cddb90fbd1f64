/**
 * One process's connection to Redis, made for a game that must never wait on it: while
 * Redis is away every command fails at once (no offline queue, no retry of a command sent
 * before the connection dropped), so a shot is refused instead of hanging; the connection
 * comes back by itself (a reconnect every 100 ms to 1 s), with no restart. `ready()` says
 * whether Redis answers now (for /healthz and for refusing before applying an event), and
 * `rttMs()` the last round trip of a PING (for /metrics).
 *
 * An outage is logged once when it starts and once when it ends, not at every reconnect.
 */
import Redis from 'ioredis';

/** How often the round trip is measured while connected. */
const PING_EVERY_MS = 5000;

/**
 * @param {string} url  redis://host:port[/db]
 * @param {{ log?: { info: Function, warn: Function }, pingEveryMs?: number, name?: string }}
 *   [options]  pingEveryMs 0: no round trips measured (a subscriber connection); name: the
 *   connection's name in Redis (CLIENT SETNAME: a cluster node's, presence.js)
 */
export function connectRedis(url, { log, pingEveryMs = PING_EVERY_MS, name } = {}) {
  const redis = new Redis(url, {
    ...(name ? { connectionName: name } : {}),
    enableOfflineQueue: false,
    maxRetriesPerRequest: 0,
    retryStrategy: (times) => Math.min(100 * times, 1000),
    // A connection that cannot be made in this time counts as failed, and is retried.
    connectTimeout: 2000,
  });
  let ready = false;
  let down = false;
  let since = 0;
  /** @type {number | null} */
  let rtt = null;
  const where = url.replace(/\/\/[^@/]*@/, '//'); // no password in the logs

  redis.on('ready', () => {
    ready = true;
    since = Date.now();
    if (down) log?.info({ event: 'redis_back', redis: where }, 'Redis is back');
    down = false;
    if (pingEveryMs > 0) measure();
  });
  const lost = (/** @type {unknown} */ err) => {
    ready = false;
    if (down) return;
    down = true;
    log?.warn({ event: 'redis_down', redis: where, err: String(err ?? 'closed') }, 'Redis is away');
  };
  redis.on('error', lost);
  redis.on('close', () => lost('connection closed'));

  async function measure() {
    if (!ready) return;
    const start = performance.now();
    try {
      await redis.ping();
      rtt = performance.now() - start;
    } catch {
      // Counted as an outage by the connection's own events.
    }
  }
  const pinger = pingEveryMs > 0 ? setInterval(measure, pingEveryMs) : null;
  pinger?.unref();

  return {
    redis,
    /** Whether Redis answers now. */
    ready: () => ready,
    /** The last PING round trip, ms (null before the first). */
    rttMs: () => rtt,
    /** When the connection last became ready (epoch ms; 0 before it ever did). */
    readySince: () => since,
    /** Settles once the connection is ready (the first time). */
    whenReady: () =>
      ready ? Promise.resolve() : new Promise((resolve) => redis.once('ready', resolve)),
    async close() {
      if (pinger) clearInterval(pinger);
      redis.removeAllListeners('close');
      try {
        await redis.quit();
      } catch {
        redis.disconnect();
      }
    },
  };
}

/**
 * Runs `fn`, whose commands on this connection go out in one socket write (the socket corked
 * while it runs, so no command waits: unlike ioredis's auto-pipelining, which holds them to
 * the end of the event loop's turn). For a burst of commands made at once: a relayed batch of
 * shots, each appended to its room's log, or a batch published to every node.
 * @template T
 * @param {import('ioredis').Redis} redis
 * @param {() => T} fn
 * @returns {T}
 */
export function inOneWrite(redis, fn) {
  const stream = /** @type {any} */ (redis).stream;
  if (redis.status !== 'ready' || typeof stream?.cork !== 'function') return fn();
  stream.cork();
  try {
    return fn();
  } finally {
    stream.uncork();
  }
}
