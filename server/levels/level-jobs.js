/**
 * Where the catalog has levels checked: the small interface it needs, on a pool of worker
 * threads (the server's default, so a heavy upload never blocks the event loop) or in place
 * (for tests with stand-in engines).
 *
 *   prepare(bytes, fileName, { analyse }?): Promise<CheckedLevel | RejectedLevel>
 *     (server/levels/prepare.js; `analyse`: also the hole analysis, for uploads and checks)
 *   sanitize(bytes): Promise<string>
 *   stats(): { workers, running, queued }
 *   close(): Promise<void>
 *
 * Both reject with a JobError (server/levels/worker-pool.js): 'busy' when the queue is full,
 * 'timeout' or 'memory' for a level too heavy to check, 'failed' when the loader threw.
 */
import { createWorkerPool, JobError } from './worker-pool.js';
import { checkLevel, sanitizeLevel } from './prepare.js';

/**
 * @typedef {object} LevelJobs
 * @property {(bytes: Uint8Array, fileName: string, options?: { analyse?: boolean }) =>
 *   Promise<import('./prepare.js').CheckedLevel | import('./prepare.js').RejectedLevel>} prepare
 * @property {(bytes: Uint8Array) => Promise<string>} sanitize
 * @property {() => { workers: number, running: number, queued: number }} stats
 * @property {() => Promise<void>} close
 * @property {{ timeoutMs: number, memoryMb: number }} limits  for error messages
 */

const WORKER_URL = new URL('./level-worker.js', import.meta.url);

/**
 * The level workers of a server.
 * @param {{ workers: number, queueMax: number, jobTimeoutMs: number, memoryMb: number,
 *   workerUrl?: URL, onSettled?: (reason: string) => void, log?: any }} options
 *   workerUrl: another worker module with the same jobs (tests)
 * @returns {LevelJobs}
 */
export function createLevelWorkers({
  workers,
  queueMax,
  jobTimeoutMs,
  memoryMb,
  workerUrl = WORKER_URL,
  onSettled,
  log,
}) {
  const pool = createWorkerPool({
    workerUrl,
    size: workers,
    queueMax,
    jobTimeoutMs,
    memoryMb,
    onSettled,
    log,
  });
  /** A private copy, moved to the worker (a request's Buffer may share a larger one). */
  const own = (/** @type {Uint8Array} */ bytes) => new Uint8Array(bytes);
  return {
    prepare(bytes, fileName, options = {}) {
      const copy = own(bytes);
      // The analysis may use at most half of a job's time: the rest is the loader's and the
      // physics' (it stops there with what it has, and says "unknown" if that is nothing).
      const analysis =
        options.analyse === true ? { analyse: true, analysisTimeLimitMs: jobTimeoutMs / 2 } : {};
      return pool.run('prepare', { bytes: copy, fileName, ...analysis }, [copy.buffer]);
    },
    sanitize(bytes) {
      const copy = own(bytes);
      return pool.run('sanitize', { bytes: copy }, [copy.buffer]);
    },
    stats: () => pool.stats(),
    close: () => pool.close(),
    limits: { timeoutMs: jobTimeoutMs, memoryMb },
  };
}

/**
 * The same jobs run in place, on the calling thread: for stand-in engines in tests, whose
 * levels are tiny. A loader that throws is reported as the workers report it.
 * @param {import('./catalog.js').Engines} engines
 * @returns {LevelJobs}
 */
export function inlineLevelJobs(engines) {
  /** @param {() => any} work */
  const run = async (work) => {
    try {
      return work();
    } catch (err) {
      throw new JobError('failed', String(/** @type {any} */ (err)?.message ?? err), {
        cause: err,
      });
    }
  };
  return {
    prepare: (bytes, fileName, options = {}) =>
      run(() => checkLevel(engines, bytes, fileName, undefined, options)),
    sanitize: (bytes) => run(() => sanitizeLevel(engines, bytes)),
    stats: () => ({ workers: 0, running: 0, queued: 0 }),
    close: async () => {},
    limits: { timeoutMs: Infinity, memoryMb: Infinity },
  };
}
