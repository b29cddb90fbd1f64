import { readFileSync } from 'node:fs';
import { createLevelWorkers, inlineLevelJobs } from '../../../server/levels/level-jobs.js';
import { engines } from '../../../server/levels/engines.js';
import { checkLevel, sanitizeLevel } from '../../../server/levels/prepare.js';
import { holeSvg, zigzag } from '../../integration/helpers/svg.js';

const LEVEL = new URL('../../../levels/classic/09-grand-finale.svg', import.meta.url);

const workers = [];
/** @param {Partial<Parameters<typeof createLevelWorkers>[0]>} [options] */
function levelWorkers(options = {}) {
  const jobs = createLevelWorkers({
    workers: 1,
    queueMax: 4,
    jobTimeoutMs: 10000,
    memoryMb: 256,
    ...options,
  });
  workers.push(jobs);
  return jobs;
}
afterAll(() => Promise.all(workers.map((w) => w.close())));

describe('the level workers', () => {
  test('build the same world as the main thread: every shot replays to the same hash', async () => {
    const bytes = readFileSync(LEVEL);
    const here = checkLevel(engines, bytes, 'finale.svg');
    const there = await levelWorkers().prepare(bytes, 'finale.svg');
    expect(here.ok && there.ok).toBe(true);
    if (!here.ok || !there.ok) return;
    // Everything but the compiled world (compared by its shots below) is the same.
    const parts = (/** @type {any} */ c) => ({ ...c, world: typeof c.world });
    expect(parts(there)).toEqual(parts(here));
    expect(JSON.parse(there.worldText).segments.length).toBeGreaterThan(10);
    const { tee, dtS, maxTimeS, maxShotSpeed } = here.physics;
    for (let i = 0; i < 24; i += 1) {
      const angle = (i / 24) * 2 * Math.PI;
      const speed = maxShotSpeed * (0.2 + (0.8 * ((i * 7) % 24)) / 24);
      const shot = { x: tee.x, y: tee.y, vx: speed * Math.cos(angle), vy: speed * Math.sin(angle) };
      const options = { dtS, maxTimeS, record: false };
      const a = engines.simulateShot(here.world, shot, options);
      const b = engines.simulateShot(there.world, shot, options);
      expect([i, b.hash, b.outcome]).toEqual([i, a.hash, a.outcome]);
    }
  });

  test('sanitize the artwork exactly as the main thread does', async () => {
    const bytes = readFileSync(LEVEL);
    expect(await levelWorkers().sanitize(bytes)).toBe(sanitizeLevel(engines, bytes));
  });

  test('report a level the loader refuses with its errors', async () => {
    const result = await levelWorkers().prepare(
      Buffer.from(holeSvg().replace(/<g [^>]*inkscape:label="tee"[\s\S]*?<\/g>/, '')),
      'no-tee.svg',
    );
    expect(result).toMatchObject({ ok: false, stage: 'level' });
    expect(result.ok || result.errors[0].code).toMatch(/^[A-Z_]+$/);
  });

  test('stop a level that takes longer than the limit, saying what it was doing', async () => {
    const heavy = Buffer.from(holeSvg({ extraWalls: zigzag(19000) }));
    const err = await levelWorkers({ jobTimeoutMs: 50 })
      .prepare(heavy, 'heavy.svg')
      .catch((e) => e);
    expect(err).toMatchObject({ name: 'JobError', reason: 'timeout' });
    expect(['level', 'world']).toContain(err.progress.stage);
  });

  test('in place, the same jobs give the same answers', async () => {
    const bytes = readFileSync(LEVEL);
    const jobs = inlineLevelJobs(engines);
    const result = await jobs.prepare(bytes, 'finale.svg');
    expect(result.ok).toBe(true);
    expect(await jobs.sanitize(bytes)).toBe(sanitizeLevel(engines, bytes));
    const broken = inlineLevelJobs({
      ...engines,
      loadLevel: () => {
        throw new Error('loader bug');
      },
    });
    await expect(broken.prepare(bytes, 'x.svg')).rejects.toMatchObject({ reason: 'failed' });
  });
});
