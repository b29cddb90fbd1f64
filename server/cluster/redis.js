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
 * @param {{ log?: { info: Function, warn: Function }, pingEveryMs?: number }} [options]
 */
export function connectRedis(url, { log, pingEveryMs = PING_EVERY_MS } = {}) {
  const redis = new Redis(url, {
    enableOfflineQueue: false,
    maxRetriesPerRequest: 0,
    retryStrategy: (times) => Math.min(100 * times, 1000),
    // A connection that cannot be made in this time counts as failed, and is retried.
    connectTimeout: 2000,
  });
  let ready = false;
  let down = false;
  /** @type {number | null} */
  let rtt = null;
  const where = url.replace(/\/\/[^@/]*@/, '//'); // no password in the logs

  redis.on('ready', () => {
    ready = true;
    if (down) log?.info({ event: 'redis_back', redis: where }, 'Redis is back');
    down = false;
    measure();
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
  const pinger = setInterval(measure, pingEveryMs);
  pinger.unref();

  return {
    redis,
    /** Whether Redis answers now. */
    ready: () => ready,
    /** The last PING round trip, ms (null before the first). */
    rttMs: () => rtt,
    async close() {
      clearInterval(pinger);
      redis.removeAllListeners('close');
      try {
        await redis.quit();
      } catch {
        redis.disconnect();
      }
    },
  };
}
