import { createWorkerPool, JobError } from '../../../server/levels/worker-pool.js';

const TEST_JOBS = new URL('./workers/test-jobs.js', import.meta.url);

/** @param {Partial<Parameters<typeof createWorkerPool>[0]>} [options] */
function pool(options = {}) {
  const settled = [];
  const p = createWorkerPool({
    workerUrl: TEST_JOBS,
    size: 1,
    queueMax: 4,
    jobTimeoutMs: 5000,
    memoryMb: 64,
    onSettled: (result) => settled.push(result),
    ...options,
  });
  pools.push(p);
  return Object.assign(p, { settled });
}
const pools = [];
afterEach(async () => {
  await Promise.all(pools.splice(0).map((p) => p.close()));
});

/** Waits until `check` holds, polling the event loop (which the pool must never block). */
async function until(check, what) {
  for (let i = 0; i < 1000; i += 1) {
    if (check()) return;
    await new Promise((resolve) => setTimeout(resolve, 5));
  }
  throw new Error(`timed out waiting for ${what}`);
}

describe('the worker pool', () => {
  test('runs jobs on a worker and moves typed arrays back', async () => {
    const p = pool();
    expect(await p.run('echo', { hello: [1, 2] })).toEqual({ hello: [1, 2] });
    const { values } = await p.run('squares', { n: 5 });
    // (Jest runs tests in another realm than the pool's messages: compare the tag.)
    expect(Object.prototype.toString.call(values)).toBe('[object Float64Array]');
    expect([...values]).toEqual([0, 1, 4, 9, 16]);
    expect(p.stats()).toEqual({ workers: 1, running: 0, queued: 0 });
    expect(p.settled).toEqual(['ok', 'ok']);
  });

  test('keeps the event loop free while a job runs', async () => {
    const p = pool();
    const job = p.run('spin', { ms: 400 });
    await until(() => p.stats().running === 1, 'the job to start');
    // Timers fire while the worker is busy: this thread is not blocked.
    let ticks = 0;
    await until(() => ++ticks >= 5 && p.stats().running === 1, 'five ticks during the job');
    expect(p.stats().running).toBe(1);
    expect(await job).toBe('spun');
  });

  test('stops a job at its time limit, says how far it got, and runs the next on a fresh worker', async () => {
    const p = pool({ jobTimeoutMs: 150 });
    const err = await p.run('spin', { ms: 60000 }).catch((e) => e);
    expect(err).toBeInstanceOf(JobError);
    expect(err.reason).toBe('timeout');
    expect(err.message).toMatch(/longer than 150 ms/);
    expect(err.progress).toEqual({ step: expect.any(Number) });
    expect(await p.run('echo', 'again')).toBe('again');
    expect(p.settled).toEqual(['timeout', 'ok']);
  });

  test('refuses a job at once when every worker is busy and the queue is full', async () => {
    const p = pool({ size: 1, queueMax: 1, jobTimeoutMs: 3000 });
    const running = p.run('spin', { ms: 300 });
    await until(() => p.stats().running === 1, 'the first job to start');
    const queued = p.run('echo', 'queued');
    const refused = await p.run('echo', 'refused').catch((e) => e);
    expect(refused).toMatchObject({ reason: 'busy', retryAfterMs: 3000 });
    expect(refused.message).toBe('the one worker is busy and 1 job waits');
    expect(p.stats()).toEqual({ workers: 1, running: 1, queued: 1 });
    expect(await running).toBe('spun');
    expect(await queued).toBe('queued');
    expect(await p.run('echo', 'later')).toBe('later');
  });

  test('uses up to `size` workers at once', async () => {
    const p = pool({ size: 2, queueMax: 0 });
    const a = p.run('spin', { ms: 200 });
    const b = p.run('spin', { ms: 200 });
    await until(() => p.stats().running === 2, 'two jobs running');
    expect(await p.run('echo', 'third').catch((e) => e.reason)).toBe('busy');
    expect(await Promise.all([a, b])).toEqual(['spun', 'spun']);
  });

  test('a job that throws fails with its message; the worker keeps serving', async () => {
    const p = pool();
    const err = await p.run('fail').catch((e) => e);
    expect(err).toMatchObject({ reason: 'failed', message: 'no luck' });
    expect(err.cause).toMatchObject({ code: 'TEST_FAIL' });
    expect(await p.run('echo', 1)).toBe(1);
    expect(p.stats().workers).toBe(1);
  });

  test('a job that needs more than the heap limit fails with "memory"; only its worker dies', async () => {
    const p = pool({ memoryMb: 64 });
    const err = await p.run('hog').catch((e) => e);
    expect(err).toMatchObject({ reason: 'memory' });
    expect(err.message).toMatch(/64 MB/);
    expect(await p.run('echo', 'alive')).toBe('alive');
  }, 30000);

  test('a worker that exits fails its job as crashed', async () => {
    const p = pool();
    expect(await p.run('exit').catch((e) => e.reason)).toBe('crashed');
    expect(await p.run('echo', 'next')).toBe('next');
  });

  test('a worker module that cannot load fails each job once instead of restarting forever', async () => {
    const p = pool({ workerUrl: new URL('./workers/broken.js', import.meta.url) });
    const results = await Promise.all(
      [p.run('echo', 1), p.run('echo', 2)].map((j) => j.catch((e) => e.reason)),
    );
    expect(results).toEqual(['crashed', 'crashed']);
    expect(p.stats()).toEqual({ workers: 0, running: 0, queued: 0 });
  });

  test('an idle worker stops after idleMs and a new one starts for the next job', async () => {
    const p = pool({ idleMs: 50 });
    await p.run('echo', 1);
    await until(() => p.stats().workers === 0, 'the idle worker to stop');
    expect(await p.run('echo', 2)).toBe(2);
  });

  test('close fails running and waiting jobs and refuses new ones', async () => {
    const p = pool();
    const running = p.run('spin', { ms: 60000 }).catch((e) => e.reason);
    const waiting = p.run('echo', 1).catch((e) => e.reason);
    await until(() => p.stats().running === 1, 'the job to start');
    await p.close();
    expect(await running).toBe('closed');
    expect(await waiting).toBe('closed');
    expect(await p.run('echo', 2).catch((e) => e.reason)).toBe('closed');
    expect(p.stats()).toEqual({ workers: 0, running: 0, queued: 0 });
  });

  test('checks its options', () => {
    expect(() =>
      createWorkerPool({
        workerUrl: TEST_JOBS,
        size: 0,
        queueMax: 1,
        jobTimeoutMs: 1,
        memoryMb: 64,
      }),
    ).toThrow(RangeError);
  });
});
