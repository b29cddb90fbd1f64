/**
 * tools/simulate.js with movers (issue 16): `movers` and `startTick` as the issue spells them,
 * a ball given at rest, and exit 2 naming the field of a bad value; a real child process.
 */
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { rectangle } from './helpers.js';

const cli = fileURLToPath(new URL('../../../tools/simulate.js', import.meta.url));

/** @param {object} scenario */
function run(scenario) {
  const child = spawnSync(process.execPath, [cli], {
    input: JSON.stringify(scenario),
    encoding: 'utf8',
    timeout: 20000,
  });
  return { code: child.status, stdout: child.stdout, stderr: child.stderr };
}

const windmill = {
  segments: [
    [200, 200, 300, 200],
    [200, 200, 100, 200],
  ],
  motion: { kind: 'rotate', pivot: [200, 200], periodS: 2 },
  restitution: 0.8,
};
const scenario = {
  dt: 1 / 120,
  radius: 5,
  restitution: 0.8,
  rollDecel: 50,
  segments: rectangle(0, 0, 400, 400),
  movers: [windmill],
  ball: { x: 200, y: 260, vx: 0, vy: 0 },
  duration: 20,
};

describe('node tools/simulate.js with movers', () => {
  test('a ball at rest in the sweep is struck by the blade and the shot goes on until it rests outside', () => {
    const { code, stdout, stderr } = run(scenario);
    expect([code, stderr]).toEqual([0, '']);
    const out = JSON.parse(stdout);
    expect(out.outcome).toBe('rest');
    const theta = Math.PI / 2 - Math.asin(5 / 60);
    expect(out.contacts[0].t).toBeCloseTo(theta / Math.PI, 11);
    expect(out.events[0]).toMatchObject({ kind: 'contact', x: 200, y: 260 });
  });

  test('startTick sets the hole clock: a quarter turn (60 ticks) later the other blade strikes, half a turn later the same picture', () => {
    const early = JSON.parse(run(scenario).stdout);
    const quarter = JSON.parse(run({ ...scenario, startTick: 60 }).stdout);
    const half = JSON.parse(run({ ...scenario, startTick: 120 }).stdout);
    // At hole time 0.5 s the first blade has just passed the ball: the second comes 1 s later.
    expect(quarter.contacts[0].t).toBeCloseTo(early.contacts[0].t + 0.5, 11);
    expect(half.contacts[0].t).toBeCloseTo(early.contacts[0].t, 11);
  });

  test('a slide mover and a phase are taken as spelt', () => {
    const { code, stdout } = run({
      ...scenario,
      movers: [
        {
          segments: [[150, 100, 250, 100]],
          motion: { kind: 'slide', offset: [0, 100], periodS: 2, phase: 0.25 },
        },
      ],
      ball: { x: 200, y: 190, vx: 0, vy: 0 },
    });
    expect(code).toBe(0);
    // From s = 0.5 (y = 150) at 100 units/s down: it meets the ball (r = 5) at y = 185.
    expect(JSON.parse(stdout).contacts[0].t).toBeCloseTo(0.35, 11);
  });

  test.each([
    [{ movers: {} }, 'movers'],
    [{ movers: [{ ...windmill, segments: 'x' }] }, 'movers[0].segments'],
    [{ movers: [{ ...windmill, segments: [[0, 0, 1]] }] }, 'movers[0].segments[0]'],
    [
      { movers: [{ ...windmill, motion: { ...windmill.motion, kind: 'spin' } }] },
      'movers[0].motion.kind',
    ],
    [
      { movers: [{ ...windmill, motion: { kind: 'rotate', periodS: 2 } }] },
      'movers[0].motion.pivot',
    ],
    [
      { movers: [{ ...windmill, motion: { kind: 'slide', pivot: [0, 0], periodS: 2 } }] },
      'movers[0].motion.offset',
    ],
    [
      { movers: [{ ...windmill, motion: { ...windmill.motion, periodS: 0 } }] },
      'movers[0].motion.periodS',
    ],
    [
      { movers: [{ ...windmill, motion: { ...windmill.motion, periodS: '2' } }] },
      'movers[0].motion.periodS',
    ],
    [
      { movers: [{ ...windmill, motion: { ...windmill.motion, phase: 1.5 } }] },
      'movers[0].motion.phase',
    ],
    [{ movers: [{ ...windmill, restitution: -1 }] }, 'movers[0].restitution'],
    [{ startTick: -1 }, 'startTick'],
    [{ startTick: 2.5 }, 'startTick'],
    [{ solver: 'discrete' }, 'movers'],
  ])('exit 2 naming the field (%#)', (extra, field) => {
    const { code, stdout, stderr } = run({ ...scenario, ...extra });
    expect(code).toBe(2);
    expect(stdout).toBe('');
    expect(stderr.startsWith(`simulate: invalid scenario: ${field}: `)).toBe(true);
  });

  test('a non-finite number in a mover is named by its path', () => {
    const text = JSON.stringify(scenario).replace('"periodS":2', '"periodS":NaN');
    const child = spawnSync(process.execPath, [cli], { input: text, encoding: 'utf8' });
    expect(child.status).toBe(2);
    expect(child.stderr).toContain('movers[0].motion.periodS: must be a finite number (got NaN)');
  });
});
