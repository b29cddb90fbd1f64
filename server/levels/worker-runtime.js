/**
 * The worker side of server/levels/worker-pool.js: a worker module calls `serveJobs` with
 * its handlers, and this runtime speaks the pool's protocol over `parentPort`:
 *
 *   worker → pool  { type: 'ready' }                       once, after the module loaded
 *   pool → worker  { id, kind, payload }                    one job at a time
 *   worker → pool  { type: 'progress', id, progress }       any number, while it runs
 *   worker → pool  { type: 'done', id, result }             or
 *                  { type: 'failed', id, error: { name, message, code } }
 *
 * A handler is `(payload, progress) => result | { result, transfer }`: `progress(value)`
 * reports how far it got (the pool names it when the job runs out of time), and `transfer`
 * lists ArrayBuffers to move to the main thread instead of copying them.
 */
import { parentPort } from 'node:worker_threads';

/**
 * @typedef {(payload: any, progress: (value: unknown) => void) =>
 *   { result: unknown, transfer?: ArrayBuffer[] }} Handler
 */

/** @param {Record<string, Handler>} handlers */
export function serveJobs(handlers) {
  const port = parentPort;
  if (!port) throw new Error('serveJobs must run in a worker thread');
  port.on('message', (/** @type {{ id: number, kind: string, payload: unknown }} */ job) => {
    const handler = Object.hasOwn(handlers, job.kind) ? handlers[job.kind] : null;
    try {
      if (!handler) throw new Error(`unknown job kind "${job.kind}"`);
      const { result, transfer = [] } = handler(job.payload, (progress) =>
        port.postMessage({ type: 'progress', id: job.id, progress }),
      );
      try {
        port.postMessage({ type: 'done', id: job.id, result }, transfer);
      } catch {
        // A buffer that cannot move (a pooled Buffer's): copy the result instead.
        port.postMessage({ type: 'done', id: job.id, result });
      }
    } catch (err) {
      const e = /** @type {any} */ (err);
      port.postMessage({
        type: 'failed',
        id: job.id,
        error: {
          name: String(e?.name ?? 'Error'),
          message: String(e?.message ?? e),
          code: e?.code,
        },
      });
    }
  });
  port.postMessage({ type: 'ready' });
}

/**
 * The distinct ArrayBuffers under a value (typed arrays in objects and arrays), so a result
 * such as a physics world moves to the main thread without a copy.
 * @param {unknown} value
 * @returns {ArrayBuffer[]}
 */
export function transferablesOf(value) {
  /** @type {Set<ArrayBuffer>} */
  const buffers = new Set();
  const seen = new Set();
  const visit = (/** @type {unknown} */ v) => {
    if (v === null || typeof v !== 'object' || seen.has(v)) return;
    seen.add(v);
    if (ArrayBuffer.isView(v)) {
      if (v.buffer instanceof ArrayBuffer) buffers.add(v.buffer);
      return;
    }
    for (const item of Array.isArray(v) ? v : Object.values(v)) visit(item);
  };
  visit(value);
  return [...buffers];
}
