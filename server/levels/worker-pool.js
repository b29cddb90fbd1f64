/**
 * A small pool of worker threads for CPU-heavy jobs that must never block the event loop,
 * where every game message and HTTP request is handled (checking an uploaded level and
 * building its physics world can take seconds).
 *
 * Bounded in every direction:
 *  - at most `size` workers, started on demand and stopped after `idleMs` without work;
 *  - at most `queueMax` jobs waiting for a worker: one more is refused at once with reason
 *    'busy' (back-pressure: the caller answers 503 rather than queueing without end);
 *  - each job may run `jobTimeoutMs`, counted from the moment its worker starts it: then the
 *    worker is terminated (replaced on demand) and the job fails with reason 'timeout';
 *  - each worker's heap is capped at `memoryMb`: a job that needs more fails with reason
 *    'memory' and only that worker dies, never the server.
 *
 * The worker module speaks server/levels/worker-runtime.js's protocol.
 */
import { Worker } from 'node:worker_threads';
import { plural } from '../../shared/plural.js';

/**
 * Why a job did not produce a result.
 *   busy     the queue was full; retry after `retryAfterMs`
 *   timeout  it ran longer than jobTimeoutMs (`progress`: how far it got)
 *   memory   it needed more than memoryMb of heap
 *   failed   the job itself threw (`cause`: { name, message, code })
 *   crashed  the worker died for another reason, or could not start
 *   closed   the pool was closed
 */
export class JobError extends Error {
  /**
   * @param {'busy' | 'timeout' | 'memory' | 'failed' | 'crashed' | 'closed'} reason
   * @param {string} message
   * @param {{ progress?: unknown, retryAfterMs?: number, cause?: unknown }} [details]
   */
  constructor(reason, message, details = {}) {
    super(message);
    this.name = 'JobError';
    this.reason = reason;
    this.progress = details.progress ?? null;
    this.retryAfterMs = details.retryAfterMs ?? 0;
    this.cause = details.cause;
  }
}

/**
 * @typedef {object} PoolOptions
 * @property {URL} workerUrl       the worker module (it calls serveJobs)
 * @property {number} size         workers at most (at least 1)
 * @property {number} queueMax     jobs waiting for a worker at most (0: only running ones)
 * @property {number} jobTimeoutMs longest one job may run
 * @property {number} memoryMb     heap limit of each worker (V8 old generation)
 * @property {number} [idleMs]     an idle worker stops after this long (default 60 s)
 * @property {(reason: string) => void} [onSettled]  'ok' or a JobError reason, per job
 * @property {{ warn: Function, error: Function }} [log]
 */

/**
 * @typedef {object} Job
 * @property {number} id
 * @property {string} kind
 * @property {unknown} payload
 * @property {ArrayBuffer[]} transfer
 * @property {(value: any) => void} resolve
 * @property {(err: JobError) => void} reject
 * @property {unknown} progress
 * @property {ReturnType<typeof setTimeout> | null} timer
 */

/**
 * @typedef {object} Slot
 * @property {Worker} worker
 * @property {boolean} ready       the module has loaded
 * @property {Job | null} job      the job it runs
 * @property {ReturnType<typeof setTimeout> | null} idleTimer
 */

/**
 * @param {PoolOptions} options
 */
export function createWorkerPool(options) {
  const { workerUrl, size, queueMax, jobTimeoutMs, memoryMb, onSettled, log } = options;
  const idleMs = options.idleMs ?? 60_000;
  if (!(size >= 1) || !(queueMax >= 0) || !(jobTimeoutMs > 0) || !(memoryMb > 0)) {
    throw new RangeError('worker pool: size >= 1, queueMax >= 0, jobTimeoutMs and memoryMb > 0');
  }
  /** @type {Set<Slot>} */
  const slots = new Set();
  /** @type {Job[]} */
  const queue = [];
  let nextId = 1;
  let closed = false;

  /**
   * @param {Job} job
   * @param {any} result
   */
  function settle(job, result) {
    if (job.timer) clearTimeout(job.timer);
    job.timer = null;
    if (result instanceof JobError) {
      onSettled?.(result.reason);
      job.reject(result);
    } else {
      onSettled?.('ok');
      job.resolve(result);
    }
  }

  function spawn() {
    const worker = new Worker(workerUrl, {
      resourceLimits: { maxOldGenerationSizeMb: memoryMb },
      stdout: false,
      stderr: false,
    });
    worker.unref(); // a pool never keeps the process alive on its own
    /** @type {Slot} */
    const slot = { worker, ready: false, job: null, idleTimer: null };
    slots.add(slot);
    worker.on('message', (msg) => onMessage(slot, msg));
    worker.on('error', (err) => {
      const e = /** @type {any} */ (err);
      const memory = e?.code === 'ERR_WORKER_OUT_OF_MEMORY';
      if (!memory) log?.error({ event: 'worker_error', err }, 'level worker failed');
      drop(
        slot,
        memory
          ? new JobError('memory', `the job needed more than ${memoryMb} MB of memory`)
          : new JobError('crashed', `the worker failed: ${e?.message ?? e}`, { cause: e }),
      );
    });
    worker.on('exit', (code) => {
      drop(slot, new JobError('crashed', `the worker exited with code ${code}`));
    });
    return slot;
  }

  /**
   * A worker is gone (terminated, crashed, out of memory): its job fails with `error`, and
   * the next queued job gets a fresh worker.
   * @param {Slot} slot
   * @param {JobError} error
   */
  function drop(slot, error) {
    if (!slots.delete(slot)) return;
    if (slot.idleTimer) clearTimeout(slot.idleTimer);
    const job = slot.job;
    slot.job = null;
    if (job) settle(job, error);
    // A worker that dies before it is ready (its module does not load) takes a waiting job
    // down with it, so a broken install fails each job once instead of respawning forever.
    else if (!slot.ready && queue.length > 0) settle(/** @type {Job} */ (queue.shift()), error);
    slot.worker.terminate().catch(() => {});
    dispatch();
  }

  /**
   * @param {Slot} slot
   * @param {any} msg
   */
  function onMessage(slot, msg) {
    if (msg?.type === 'ready') {
      slot.ready = true;
      dispatch();
      return;
    }
    const job = slot.job;
    if (!job || msg?.id !== job.id) return;
    if (msg.type === 'progress') {
      job.progress = msg.progress;
      return;
    }
    slot.job = null;
    if (msg.type === 'done') settle(job, msg.result);
    else {
      const cause = msg.error ?? {};
      settle(job, new JobError('failed', String(cause.message ?? 'the job failed'), { cause }));
    }
    dispatch();
  }

  /** Hands queued jobs to ready idle workers, starting workers up to `size`. */
  function dispatch() {
    if (closed) return;
    for (const slot of slots) {
      if (queue.length === 0) break;
      if (!slot.ready || slot.job) continue;
      start(slot, /** @type {Job} */ (queue.shift()));
    }
    // Workers still loading will take the next jobs; start more only for the rest.
    const loading = [...slots].filter((s) => !s.ready).length;
    for (let i = loading; i < queue.length && slots.size < size; i += 1) spawn();
    for (const slot of slots) {
      if (slot.ready && !slot.job && !slot.idleTimer) {
        slot.idleTimer = setTimeout(() => {
          slot.idleTimer = null;
          if (!slot.job && slots.delete(slot)) slot.worker.terminate().catch(() => {});
        }, idleMs);
        slot.idleTimer.unref();
      }
    }
  }

  /**
   * @param {Slot} slot
   * @param {Job} job
   */
  function start(slot, job) {
    if (slot.idleTimer) clearTimeout(slot.idleTimer);
    slot.idleTimer = null;
    slot.job = job;
    job.timer = setTimeout(() => {
      job.timer = null;
      drop(
        slot,
        new JobError('timeout', `the job ran longer than ${jobTimeoutMs} ms`, {
          progress: job.progress,
        }),
      );
    }, jobTimeoutMs);
    try {
      slot.worker.postMessage({ id: job.id, kind: job.kind, payload: job.payload }, job.transfer);
    } catch (err) {
      slot.job = null;
      settle(job, new JobError('failed', `the job could not be sent: ${err}`, { cause: err }));
    }
  }

  return {
    /**
     * Runs one job on a worker.
     * @param {string} kind     the handler's name in the worker module
     * @param {unknown} payload structured-cloned to the worker
     * @param {ArrayBuffer[]} [transfer]  buffers of payload to move rather than copy
     * @returns {Promise<any>}  the handler's result; rejects with a JobError
     */
    run(kind, payload, transfer = []) {
      if (closed) return Promise.reject(new JobError('closed', 'the worker pool is closed'));
      // Jobs in the queue beyond the workers free to take them (running or startable) wait.
      let busy = 0;
      for (const slot of slots) if (slot.job) busy += 1;
      if (queue.length >= queueMax + (size - busy)) {
        onSettled?.('busy');
        return Promise.reject(
          new JobError(
            'busy',
            `${size === 1 ? 'the one worker is' : `all ${size} workers are`} busy and ${plural(queueMax, 'job')} ${queueMax === 1 ? 'waits' : 'wait'}`,
            {
              retryAfterMs: jobTimeoutMs, // a running job ends, or is stopped, within its limit
            },
          ),
        );
      }
      return new Promise((resolve, reject) => {
        queue.push({
          id: nextId++,
          kind,
          payload,
          transfer,
          resolve,
          reject,
          progress: null,
          timer: null,
        });
        dispatch();
      });
    },

    /** For /metrics: workers alive, jobs running, jobs waiting. */
    stats() {
      let running = 0;
      for (const slot of slots) if (slot.job) running += 1;
      return { workers: slots.size, running, queued: queue.length };
    },

    /** Refuses new jobs, fails the waiting and running ones with 'closed', stops every worker. */
    async close() {
      if (closed) return;
      closed = true;
      const error = new JobError('closed', 'the worker pool is closed');
      for (const job of queue.splice(0)) settle(job, error);
      const stopping = [];
      for (const slot of [...slots]) {
        slots.delete(slot);
        if (slot.idleTimer) clearTimeout(slot.idleTimer);
        if (slot.job) settle(slot.job, error);
        slot.job = null;
        stopping.push(slot.worker.terminate().catch(() => {}));
      }
      await Promise.all(stopping);
    },
  };
}
