/**
 * A real cluster for the tests: one redis-server (tests/helpers/redis-server.js) and any
 * number of real server processes (`node server/index.js` with REDIS_URL), each its own
 * process so that a test can kill one with SIGKILL or stop it with SIGTERM, and start more.
 */
import { startRedis } from './redis-server.js';
import { spawnServer } from './spawn-server.js';

/**
 * @param {{ nodes?: number, env?: Record<string, string>, persist?: boolean }} [options]
 *   persist: Redis keeps an append-only file, so that it can be stopped and started again
 */
export async function startCluster({ nodes = 3, env = {}, persist = false } = {}) {
  const redis = await startRedis({ persist });
  /** @type {Array<Awaited<ReturnType<typeof spawnServer>>>} */
  const all = [];
  let made = 0;

  /**
   * Starts one more node.
   * @param {Record<string, string>} [more]
   */
  async function startNode(more = {}) {
    made += 1;
    const node = await spawnServer({
      REDIS_URL: redis.url,
      NODE_ID: `node${made}`,
      ...env,
      ...more,
    });
    all.push(node);
    return node;
  }

  const started = [];
  for (let k = 0; k < nodes; k += 1) started.push(await startNode());

  return {
    redis,
    /** The nodes started with the cluster, in order. */
    nodes: started,
    startNode,
    /** Every node ever started. */
    all,
    async close() {
      for (const node of all) {
        if (node.child.exitCode === null && node.child.signalCode === null) {
          node.child.kill('SIGKILL');
        }
      }
      await redis.close();
    },
  };
}

/**
 * Waits until `check` answers something truthy, and returns it.
 * @template T
 * @param {string} what
 * @param {() => T | Promise<T>} check
 * @param {number} [timeoutMs]
 * @returns {Promise<T>}
 */
export async function until(what, check, timeoutMs = 10_000) {
  const start = Date.now();
  for (;;) {
    const value = await check();
    if (value) return value;
    if (Date.now() - start > timeoutMs) throw new Error(`not ${what} after ${timeoutMs} ms`);
    await new Promise((resolve) => setTimeout(resolve, 100)); // a check may be a message: under the flood limit
  }
}
