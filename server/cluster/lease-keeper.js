/**
 * A cluster node's leases, kept by a thread of their own (lease-worker.js): the main thread
 * says which rooms it holds at each of its beats, and hears back which of them it has lost
 * and which rooms it owns without holding them (room-directory.js `renew`). The lease is
 * renewed every `leaseMs / 4` by that thread, whatever the main event loop is doing, for as
 * long as the main thread says what it holds at least once a lease. The same thread watches
 * which nodes are still connected to Redis (presence.js), and says which it took for dead.
 */
import { Worker } from 'node:worker_threads';
import { DirectoryError } from './room-directory.js';

/**
 * @param {object} options
 * @param {string} options.url
 * @param {string} options.nodeId
 * @param {string} [options.prefix]
 * @param {number} options.leaseMs
 * @param {string} [options.name]  the connection's name in Redis (presence.js)
 * @param {any} options.log
 * @param {(renewed: { lost: string[], unheld: import('./room-directory.js').Claimed[] }) => void} options.onRenewed
 * @param {(nodes: string[]) => void} [options.onDead]  nodes just taken for dead (their leases
 *   fenced, here or by another node): their rooms are to be adopted
 */
export function startLeaseKeeper({ url, nodeId, prefix, leaseMs, name, log, onRenewed, onDead }) {
  const worker = new Worker(new URL('./lease-worker.js', import.meta.url), {
    workerData: { url, nodeId, prefix, leaseMs, name },
  });
  let ready = false;
  let since = 0;
  let closed = false;
  /** @type {Array<() => void>} */
  const waitingReady = [];
  /** @type {{ resolve: () => void, reject: (err: Error) => void } | null} */
  let firstRenewal = null;
  /** @type {Promise<void>} */
  const started = new Promise((resolve, reject) => {
    firstRenewal = { resolve: () => resolve(), reject };
  });
  started.catch(() => {}); // a thread gone before anyone waits is no unhandled rejection
  /** @type {(() => void) | null} */
  let left = null;
  let exited = false;
  /** The thread is gone: nothing waits for it any longer (its leases lapse). */
  const gone = (/** @type {Error} */ err) => {
    ready = false;
    exited = true;
    firstRenewal?.reject(err);
    firstRenewal = null;
    left?.();
  };

  worker.on('message', (msg) => {
    if (msg.type === 'status') {
      ready = msg.ready;
      since = msg.since;
      if (ready) for (const resolve of waitingReady.splice(0)) resolve();
    } else if (msg.type === 'renewed') {
      firstRenewal?.resolve();
      firstRenewal = null;
      onRenewed({
        lost: msg.lost,
        unheld: msg.unheld.map((/** @type {any} */ u) =>
          u.error ? { code: u.code, error: new DirectoryError(u.error.key, u.error.message) } : u,
        ),
      });
    } else if (msg.type === 'dead') {
      onDead?.(msg.nodes);
    } else if (msg.type === 'left') {
      left?.();
    } else if (msg.type === 'log') {
      log[msg.level]?.(msg.obj, msg.msg);
    }
  });
  worker.on('error', (err) => {
    log.error({ event: 'lease_keeper_failed', err }, 'the lease thread failed: leases lapse');
    gone(err);
  });
  worker.on('exit', () => gone(new Error('the lease thread has stopped')));

  return {
    /** Whether the lease connection answers now. */
    ready: () => ready,
    /** When the lease connection last became ready (epoch ms; 0 before it ever did). */
    readySince: () => since,
    whenReady: () =>
      ready
        ? Promise.resolve()
        : new Promise((resolve) => waitingReady.push(() => resolve(undefined))),
    /**
     * The rooms the node holds now (and that its event loop runs); the first call renews at
     * once, and `started` settles with that renewal.
     * @param {string[]} codes
     */
    hold(codes) {
      if (!closed) worker.postMessage({ type: 'hold', codes });
    },
    started,
    /** The node stops: its lease goes now (or has lapsed already, the thread gone). */
    leave() {
      if (exited) return Promise.resolve();
      return new Promise((resolve) => {
        left = () => resolve(undefined);
        worker.postMessage({ type: 'leave' });
      });
    },
    async close() {
      if (closed) return;
      closed = true;
      const ended = exited ? null : new Promise((resolve) => worker.once('exit', resolve));
      worker.postMessage({ type: 'close' });
      await Promise.race([ended, new Promise((resolve) => setTimeout(resolve, 2000).unref())]);
      await worker.terminate();
    },
  };
}
