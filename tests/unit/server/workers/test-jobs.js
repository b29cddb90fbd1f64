/**
 * A worker module for the pool's tests (server/levels/worker-pool.js): jobs that answer,
 * run for a while, throw, exhaust their heap or end the thread.
 */
import { serveJobs } from '../../../../server/levels/worker-runtime.js';

const sleeper = new Int32Array(new SharedArrayBuffer(4));

serveJobs({
  echo: (payload) => ({ result: payload }),
  /** A result with a typed array, moved rather than copied. */
  squares: ({ n }) => {
    const values = new Float64Array(n).map((_, i) => i * i);
    return { result: { values }, transfer: [values.buffer] };
  },
  /** Busy for `ms`, reporting each step: the event loop of this thread is blocked. */
  spin: ({ ms }, progress) => {
    const end = Date.now() + ms;
    for (let step = 0; Date.now() < end; step += 1) {
      progress({ step });
      Atomics.wait(sleeper, 0, 0, 5);
    }
    return { result: 'spun' };
  },
  fail: () => {
    throw Object.assign(new Error('no luck'), { code: 'TEST_FAIL' });
  },
  /** Keeps allocating until V8 gives up: only this worker dies. */
  hog: () => {
    const keep = [];
    for (;;) keep.push(new Array(1e5).fill({ x: keep.length }));
  },
  exit: () => process.exit(3),
});
