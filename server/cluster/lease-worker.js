/**
 * The thread that keeps a cluster node's leases (lease-keeper.js starts it): its own Redis
 * connection and its own event loop, so that the node's lease and its rooms' are renewed
 * every `leaseMs / 4` however long the node's own event loop takes a turn (a reconnect
 * storm after another node died takes 0.2 to 2.4 s a turn, and renewals that waited for
 * those turns let a live node's lease run out: the other nodes took all its rooms).
 *
 * It also watches which nodes are still connected to Redis (presence.js), every
 * PRESENCE_EVERY_MS, whatever the node's event loop is doing: a killed node is fenced
 * GRACE_MS after its connections closed, give or take a watch, and the main thread hears of
 * it at once (on every live node: the one that fenced it and those that then see its lease
 * gone), to adopt its rooms (it used to be watched on the main thread's sweep, every
 * `leaseMs / 4`, late in a busy turn: 1.5 to 2.7 s after a kill instead of 1 to 1.5 s).
 *
 * It renews only while the node's main thread has said within one lease which rooms it
 * holds: a node whose event loop is stuck for longer lets its leases go, and the other
 * nodes adopt its rooms, as they would a dead node's.
 *
 * Messages from the main thread: { type: 'hold', codes } (the rooms it holds, now; the first
 * renews at once, as soon as Redis answers), 'leave' (the node stops: its lease goes now),
 * 'close'. To it: { type: 'status', ready, since }, { type: 'renewed', lost, unheld }
 * (room-directory.js `renew`), { type: 'dead', nodes } (nodes just taken for dead, having no
 * connection left: presence.js), { type: 'left' }, { type: 'log', level, obj, msg }.
 */
import { parentPort, workerData } from 'node:worker_threads';
import { redisKeys } from './keys.js';
import { createPresence, PRESENCE_EVERY_MS } from './presence.js';
import { connectRedis } from './redis.js';
import { createRoomDirectory } from './room-directory.js';

const port = /** @type {import('node:worker_threads').MessagePort} */ (parentPort);
const { url, nodeId, prefix, leaseMs, name } = /** @type {any} */ (workerData);

/** @param {'info' | 'warn'} level */
const logAt = (level) => (/** @type {any} */ obj, /** @type {string} */ msg) =>
  port.postMessage({ type: 'log', level, obj: { ...obj, err: obj?.err && String(obj.err) }, msg });
const log = { info: logAt('info'), warn: logAt('warn') };

const conn = connectRedis(url, { log, pingEveryMs: 0, name });
const leases = createRoomDirectory({ redis: conn.redis, nodeId, prefix, leaseMs });
const presence = createPresence({
  redis: conn.redis,
  directory: leases,
  nodeId,
  nameOf: redisKeys(prefix).node,
  log,
});

const status = () =>
  port.postMessage({ type: 'status', ready: conn.ready(), since: conn.readySince() });
conn.redis.on('ready', status);
conn.redis.on('close', status);

/** @type {string[]} */
let held = [];
/** When the main thread last said what it holds (ms, this thread's clock: one machine). */
let heardAt = Date.now();
let renewing = false;

async function renew() {
  if (renewing || !conn.ready() || Date.now() - heardAt > leaseMs) return;
  renewing = true;
  try {
    const { lost, unheld } = await leases.renew(held);
    port.postMessage({
      type: 'renewed',
      lost,
      // A broken entry's error travels as its key and message (the main thread logs it).
      unheld: unheld.map((u) =>
        u.error ? { code: u.code, error: { key: u.error.key, message: u.error.message } } : u,
      ),
    });
  } catch (err) {
    log.warn({ event: 'cluster_beat_failed', err }, 'cluster heartbeat failed');
  } finally {
    renewing = false;
  }
}

const timer = setInterval(renew, Math.max(50, Math.floor(leaseMs / 4)));

let started = false;
let watching = false;

/**
 * Fences the nodes that have had no connection to Redis for GRACE_MS, and tells the main
 * thread. Only while this node renews (its main thread has said what it holds within a
 * lease), and once this connection has been up for a lease: after an outage every live
 * node must have had the time to come back before any is taken for dead.
 */
async function watch() {
  const now = Date.now();
  if (watching || !started || now - heardAt > leaseMs) return;
  if (!conn.ready() || now - conn.readySince() < leaseMs) return;
  watching = true;
  try {
    const dead = await presence.sweep();
    if (dead.length > 0) port.postMessage({ type: 'dead', nodes: dead });
  } catch (err) {
    log.warn({ event: 'presence_failed', err }, 'could not tell which nodes are connected');
  } finally {
    watching = false;
  }
}

const watcher = setInterval(watch, PRESENCE_EVERY_MS);

port.on('message', async (msg) => {
  if (msg.type === 'hold') {
    held = msg.codes;
    heardAt = Date.now();
    if (!started) {
      started = true;
      await conn.whenReady();
      await renew();
    }
  } else if (msg.type === 'leave') {
    clearInterval(timer);
    clearInterval(watcher);
    await leases.leave().catch(() => {});
    port.postMessage({ type: 'left' });
  } else if (msg.type === 'close') {
    clearInterval(timer);
    clearInterval(watcher);
    await conn.close();
    port.close();
  }
});
