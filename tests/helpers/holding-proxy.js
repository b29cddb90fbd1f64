/**
 * A TCP proxy in front of a server (a redis-server, for the cluster's tests) that holds back
 * the traffic a test chooses, for as long as it chooses, as a slow or busy network would:
 * one connection's commands may reach Redis later than another's. Each direction of each
 * connection stays in order (a chunk held back holds back every later one of that direction).
 */
import { createServer, connect } from 'node:net';

/**
 * @typedef {{ id: number, marks: Record<string, any> }} Link  one proxied connection; `marks`
 *   is the test's own notes on it
 * @typedef {(chunk: Buffer, link: Link) => number} Hold  how long to hold a chunk back, ms
 *   (0: at once, or as soon as the chunks before it go)
 */

/**
 * @param {{ port: number, host?: string, up?: Hold, down?: Hold }} options
 *   up: chunks from the client to the server; down: from the server to the client
 */
export async function startHoldingProxy({ port, host = '127.0.0.1', up, down }) {
  /** @type {Set<import('node:net').Socket>} */
  const sockets = new Set();
  let made = 0;

  /**
   * Writes `chunk` to `to` after its hold, never before the chunks held before it: a lane's
   * chunks wait in one queue, drained in order.
   * @param {{ queue: Array<{ at: number, chunk: Buffer }>, timer: any }} lane
   * @param {import('node:net').Socket} to
   * @param {Buffer} chunk
   * @param {number} ms
   */
  function pass(lane, to, chunk, ms) {
    const last = lane.queue.at(-1)?.at ?? 0;
    lane.queue.push({ at: Math.max(Date.now() + ms, last), chunk });
    drain(lane, to);
  }

  /**
   * @param {{ queue: Array<{ at: number, chunk: Buffer }>, timer: any }} lane
   * @param {import('node:net').Socket} to
   */
  function drain(lane, to) {
    if (lane.timer) return;
    while (lane.queue.length > 0 && lane.queue[0].at <= Date.now()) {
      const { chunk } = /** @type {{ chunk: Buffer }} */ (lane.queue.shift());
      if (!to.destroyed) to.write(chunk);
    }
    if (lane.queue.length === 0) return;
    lane.timer = setTimeout(() => {
      lane.timer = null;
      drain(lane, to);
    }, lane.queue[0].at - Date.now());
  }

  /** When the last chunk held in a lane goes (ms from now). */
  const heldFor = (/** @type {{ queue: Array<{ at: number }> }} */ lane) =>
    Math.max(0, (lane.queue.at(-1)?.at ?? 0) - Date.now());

  const server = createServer((client) => {
    /** @type {Link} */
    const link = { id: (made += 1), marks: {} };
    const upstream = connect(port, host);
    const upLane = { queue: [], timer: null };
    const downLane = { queue: [], timer: null };
    for (const s of [client, upstream]) {
      sockets.add(s);
      s.on('close', () => sockets.delete(s));
      s.on('error', () => {});
    }
    client.on('data', (chunk) => pass(upLane, upstream, chunk, up?.(chunk, link) ?? 0));
    upstream.on('data', (chunk) => pass(downLane, client, chunk, down?.(chunk, link) ?? 0));
    // A side that closes closes the other once what was held for it has gone.
    client.on('close', () => setTimeout(() => upstream.destroy(), heldFor(upLane)));
    upstream.on('close', () => setTimeout(() => client.destroy(), heldFor(downLane)));
  });
  await new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => resolve(undefined));
  });
  const address = server.address();
  const proxyPort = typeof address === 'object' && address ? address.port : 0;
  return {
    port: proxyPort,
    url: `redis://127.0.0.1:${proxyPort}`,
    async close() {
      for (const s of sockets) s.destroy();
      await new Promise((resolve) => server.close(() => resolve(undefined)));
    },
  };
}
