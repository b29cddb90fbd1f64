/**
 * "Nothing is allocated per step" (issue 3), checked where it matters: in the engine (and on
 * slopes, issue 13, nearly nothing). A
 * child Node with a 1 MB young generation and --trace-gc runs 1,200,000 steps of a shot that
 * bounces, crosses zones and passes the cup; allocating even one 16-byte number per step
 * would trigger about 18 garbage collections. What is allocated once (the contact list grows
 * by doubling, the result, the optimizing compiler's own objects) accounts for 2 or 3 at any
 * length, so the bound is 4. Optimization is made synchronous (--no-concurrent-recompilation)
 * so that a loaded machine cannot leave the measured shot running unoptimized code.
 */
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const probe = fileURLToPath(new URL('./alloc-probe.js', import.meta.url));
const STEPS = 1200000;

describe('stepping allocates nothing', () => {
  // On slopes a few bytes a step remain on average (measured: 9 collections, so the bound is
  // 12; docs/physics.md "Slopes in the swept solver"); every double of the closed form's
  // evaluation goes through arrays, without which it was about 90 bytes a step.
  test.each([
    ['swept', 4],
    ['discrete', 4],
    ['slopes', 12],
  ])('%s: at most %i garbage collections during 1,200,000 steps', (solver, bound) => {
    const run = spawnSync(
      process.execPath,
      [
        '--max-semi-space-size=1',
        '--no-concurrent-recompilation',
        '--trace-gc',
        probe,
        solver,
        String(STEPS),
      ],
      { encoding: 'utf8', timeout: 60000 },
    );
    expect(run.status).toBe(0);
    const lines = run.stdout.split('\n');
    const begin = lines.indexOf('PROBE-BEGIN');
    const end = lines.indexOf('PROBE-END');
    expect(begin).toBeGreaterThanOrEqual(0);
    expect(end).toBeGreaterThan(begin);
    const summary = JSON.parse(lines[end + 1]);
    expect(summary.steps).toBe(STEPS);
    expect(summary.contacts).toBeGreaterThan(500);
    const collections = lines.slice(begin, end).filter((l) => /Scavenge|Mark-Compact/.test(l));
    expect(collections.length).toBeLessThanOrEqual(bound);
  });
});
