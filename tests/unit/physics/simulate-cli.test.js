/**
 * tools/simulate.js: the exact CLI contract of issue 3, run as a real child process.
 */
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { rectangle } from './helpers.js';

const cli = fileURLToPath(new URL('../../../tools/simulate.js', import.meta.url));

/** @param {string} input */
function run(input) {
  const child = spawnSync(process.execPath, [cli], {
    input,
    encoding: 'utf8',
    timeout: 20000,
    maxBuffer: 256 * 1024 * 1024,
  });
  return { code: child.status, stdout: child.stdout, stderr: child.stderr };
}

const scenario = {
  solver: 'swept',
  dt: 0.008333333333333333,
  radius: 5,
  restitution: 0.8,
  rollDecel: 40,
  captureSpeed: 0,
  cup: { x: 0, y: 0, r: 8 },
  segments: rectangle(-100, -100, 100, 100),
  ball: { x: 50, y: 20, vx: -300, vy: 140 },
  duration: 10,
  record: false,
};

describe('node tools/simulate.js < scenario.json', () => {
  test('takes bumpers, zones and bounds: a kick off a bumper into the water', () => {
    const { code, stdout, stderr } = run(
      JSON.stringify({
        ...scenario,
        cup: undefined,
        captureSpeed: undefined,
        segments: [],
        walls: [{ segment: [100, -100, 100, 100], restitution: 2, kick: 50 }],
        zones: [
          {
            kind: 'water',
            polygon: [
              [-80, -60],
              [-40, -60],
              [-40, 60],
              [-80, 60],
            ],
          },
        ],
        bounds: { minX: -200, minY: -200, maxX: 200, maxY: 200 },
        ball: { x: 50, y: 0, vx: 100, vy: 0 },
      }),
    );
    expect([code, stderr]).toEqual([0, '']);
    const out = JSON.parse(stdout);
    expect(out.outcome).toBe('water');
    expect(out.contacts).toHaveLength(1);
    expect(out.contacts[0].x).toBeCloseTo(95, 9);
  });

  test('takes teleporters: in at one, out at the other', () => {
    const { code, stdout } = run(
      JSON.stringify({
        ...scenario,
        rollDecel: 0,
        cup: undefined,
        captureSpeed: undefined,
        segments: [],
        teleports: [{ entry: { x: 200, y: 0, r: 20 }, exit: { x: 0, y: 100 } }],
        ball: { x: 0, y: 0, vx: 100, vy: 0 },
        duration: 3,
      }),
    );
    expect(code).toBe(0);
    const out = JSON.parse(stdout);
    expect(out.x).toBeCloseTo(120, 9);
    expect(out.y).toBeCloseTo(100, 9);
    expect(out.events).toEqual([{ t: expect.any(Number), kind: 'teleport', x: 0, y: 100 }]);
    expect(out.events[0].t).toBeCloseTo(1.8, 9);
  });

  test('takes slopes: a ball at rest rolls straight down one into the wall, x = (G - a) t^2 / 2', () => {
    const { code, stdout } = run(
      JSON.stringify({
        ...scenario,
        cup: undefined,
        captureSpeed: undefined,
        restitution: 0,
        zones: [
          {
            kind: 'slope',
            polygon: [
              [-100, -100],
              [100, -100],
              [100, 100],
              [-100, 100],
            ],
            g: [0, 100],
          },
        ],
        ball: { x: 0, y: 0, vx: 0, vy: 0 },
        duration: 5,
      }),
    );
    expect(code).toBe(0);
    const out = JSON.parse(stdout);
    expect(out.outcome).toBe('rest');
    expect(out.y).toBeCloseTo(95, 9);
    // Down 95 at G - a = 60 units/s^2, then held against the floor.
    expect(out.contacts[0].t).toBeCloseTo(Math.sqrt((2 * 95) / 60), 12);
    expect(out.events.map((e) => e.kind)).toEqual(['contact']);
  });

  test('a slope without g, or g on sand, exits 2 naming the field', () => {
    const polygon = [
      [0, 0],
      [10, 0],
      [10, 10],
    ];
    const missing = run(JSON.stringify({ ...scenario, zones: [{ kind: 'slope', polygon }] }));
    expect(missing.code).toBe(2);
    expect(missing.stderr).toMatch(/zones\[0\]\.g: /);
    const sand = run(
      JSON.stringify({ ...scenario, zones: [{ kind: 'sand', polygon, g: [0, 1] }] }),
    );
    expect(sand.code).toBe(2);
    expect(sand.stderr).toMatch(/zones\[0\]\.g: only a slope has g/);
  });

  test('zone crossings are events, at the exact time and place (swept)', () => {
    const { code, stdout } = run(
      JSON.stringify({
        ...scenario,
        rollDecel: 10,
        cup: undefined,
        captureSpeed: undefined,
        segments: [],
        zones: [
          {
            kind: 'sand',
            polygon: [
              [100, -50],
              [200, -50],
              [200, 50],
              [100, 50],
            ],
          },
        ],
        ball: { x: 0, y: 0, vx: 300, vy: 0 },
        duration: 3,
      }),
    );
    expect(code).toBe(0);
    const out = JSON.parse(stdout);
    expect(out.events.map((e) => [e.kind, Math.round(e.x)])).toEqual([
      ['zone', 100],
      ['zone', 200],
    ]);
    // s(t) = 300 t - 5 t² reaches 100 at t = 30 - sqrt(880).
    expect(out.events[0].t).toBeCloseTo(30 - Math.sqrt(880), 9);
  });

  test('an exit inside a wall exits 2 naming the teleporter', () => {
    const bad = run(
      JSON.stringify({
        ...scenario,
        teleports: [{ entry: { x: 0, y: 0, r: 5 }, exit: { x: 100, y: 0 } }],
      }),
    );
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(/teleports\[0\]\.exit: .*closer than the ball's radius/);
  });

  test('a bad bumper value exits 2 naming its field', () => {
    const bad = run(
      JSON.stringify({ ...scenario, walls: [{ segment: [0, 0, 10, 0], restitution: 3 }] }),
    );
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(/walls\[0\]\.restitution: must be at most 2/);
  });

  test('prints one JSON object with exactly the contract fields', () => {
    const { code, stdout, stderr } = run(JSON.stringify(scenario));
    expect(code).toBe(0);
    expect(stderr).toBe('');
    expect(stdout.trim().split('\n')).toHaveLength(1);
    const out = JSON.parse(stdout);
    expect(Object.keys(out)).toEqual([
      'outcome',
      'x',
      'y',
      'vx',
      'vy',
      't',
      'steps',
      'atRest',
      'holed',
      'restTime',
      'contacts',
      'events',
    ]);
    expect(out.contacts.length).toBeGreaterThan(0);
    // Every contact is an event too, in order.
    expect(out.events.filter((e) => e.kind === 'contact')).toEqual(
      out.contacts.map((c) => ({ t: c.t, kind: 'contact', x: c.x, y: c.y })),
    );
    for (const c of out.contacts) expect(Object.keys(c)).toEqual(['t', 'x', 'y']);
  });

  test('gives the numbers shared/physics gives, bit for bit', () => {
    const out = JSON.parse(run(JSON.stringify(scenario)).stdout);
    const world = createWorld({
      segments: scenario.segments,
      radius: 5,
      restitution: 0.8,
      rollDecelPerS2: 40,
      captureSpeed: 0,
      cup: scenario.cup,
    });
    const result = simulateShot(world, scenario.ball, {
      dtS: scenario.dt,
      maxTimeS: 10,
      events: true,
    });
    expect(out).toEqual({
      outcome: result.outcome,
      x: result.x,
      y: result.y,
      vx: result.vx,
      vy: result.vy,
      t: result.t,
      steps: result.steps,
      atRest: result.atRest,
      holed: result.holed,
      restTime: result.restTime,
      contacts: result.contacts,
      events: result.events,
    });
    expect(out.atRest).toBe(true);
    expect(out.steps * scenario.dt).toBeCloseTo(out.t, 12);
  });

  test('record: true adds the trajectory, one [t, x, y] row per step: the state after it', () => {
    const out = JSON.parse(run(JSON.stringify({ ...scenario, record: true })).stdout);
    expect(out.steps).toBeGreaterThan(10);
    expect(out.trajectory.length).toBe(out.steps);
    // Row i is the state after step i + 1, at (i + 1) dt; the start is not a row.
    out.trajectory.forEach(([t], i) => expect(t).toBe((i + 1) * scenario.dt));
    expect(out.trajectory[0]).not.toEqual([0, 50, 20]);
    expect(out.trajectory.at(-1)).toEqual([out.t, out.x, out.y]);
    // The same positions as the library's trajectory, less its step-0 row.
    const world = createWorld({
      segments: scenario.segments,
      radius: 5,
      restitution: 0.8,
      rollDecelPerS2: 40,
      cup: scenario.cup,
    });
    const lib = simulateShot(world, scenario.ball, {
      dtS: scenario.dt,
      maxTimeS: 10,
      record: true,
    });
    expect(out.trajectory.flat()).toEqual(Array.from(lib.trajectory.subarray(3)));
  });

  test('solver defaults to swept; discrete is the seed algorithm', () => {
    const noSolver = { ...scenario };
    delete noSolver.solver;
    const swept = JSON.parse(run(JSON.stringify(noSolver)).stdout);
    expect(swept).toEqual(JSON.parse(run(JSON.stringify(scenario)).stdout));
    const discrete = JSON.parse(run(JSON.stringify({ ...scenario, solver: 'discrete' })).stdout);
    expect(discrete.x).not.toBe(swept.x);
  });

  test('holed is reported with the cup and capture speed', () => {
    const out = JSON.parse(
      run(JSON.stringify({ ...scenario, captureSpeed: 50, ball: { x: 50, y: 0, vx: -70, vy: 0 } }))
        .stdout,
    );
    expect(out).toMatchObject({ holed: true, atRest: true, x: 8 });
  });

  test.each([
    [{ ...scenario, radius: -5 }, 'radius'],
    [{ ...scenario, dt: 0 }, 'dt'],
    [{ ...scenario, rollDecel: undefined }, 'rollDecel'],
    [{ ...scenario, duration: undefined }, 'duration'],
    [{ ...scenario, ball: { x: 0, y: 0, vx: 1 } }, 'ball.vy'],
    [{ ...scenario, ball: { ...scenario.ball, vx: 'fast' } }, 'ball.vx'],
    [{ ...scenario, segments: [[0, 0, 1]] }, 'segments[0]'],
    [{ ...scenario, cup: { x: 0, y: 0, r: -1 } }, 'cup.r'],
    [{ ...scenario, solver: 'rk4' }, 'solver'],
    [{ ...scenario, record: 1 }, 'record'],
  ])('a bad scenario exits 2 with one line naming the field (%#: %s)', (bad, field) => {
    const { code, stdout, stderr } = run(JSON.stringify(bad));
    expect(code).toBe(2);
    expect(stdout).toBe('');
    const lines = stderr.trim().split('\n');
    expect(lines).toHaveLength(1);
    expect(lines[0]).toContain(`${field}:`);
  });

  test('a ball that starts overlapping a wall exits 2 at once, naming ball', () => {
    // The audit's repro: it used to run for the whole minute and print 527 MB of contacts.
    const { code, stdout, stderr } = run(
      JSON.stringify({
        ...scenario,
        segments: rectangle(0, 0, 300, 200),
        ball: { x: 0, y: 50, vx: -100, vy: 3 },
        duration: 60,
      }),
    );
    expect(code).toBe(2);
    expect(stdout).toBe('');
    expect(stderr.trim().split('\n')).toHaveLength(1);
    expect(stderr).toMatch(/^simulate: invalid scenario: ball: the ball at \(0, 50\) overlaps/);
  });

  test('a literal NaN is named by its field, not reported as bad JSON', () => {
    const text = JSON.stringify(scenario).replace('"radius":5', '"radius":NaN');
    const { code, stderr } = run(text);
    expect(code).toBe(2);
    expect(stderr.trim()).toBe(
      'simulate: invalid scenario: radius: must be a finite number (got NaN)',
    );
    const nested = run(JSON.stringify(scenario).replace('"vx":-300', '"vx":-Infinity'));
    expect(nested.code).toBe(2);
    expect(nested.stderr).toContain('ball.vx: must be a finite number (got -Infinity)');
  });

  test('invalid JSON and empty input exit 2', () => {
    expect(run('{"dt": 0.01,').code).toBe(2);
    expect(run('').code).toBe(2);
    expect(run('[1, 2]').code).toBe(2);
  });

  test('captureSpeed without a cup is accepted with a warning', () => {
    const { code, stderr } = run(JSON.stringify({ ...scenario, captureSpeed: 3, cup: undefined }));
    expect(code).toBe(0);
    expect(stderr.trim()).toBe('simulate: warning: "captureSpeed" without a "cup" has no effect');
  });

  test('contacts past the listing cap are counted in contactsOmitted, with a warning', () => {
    const box = {
      dt: 0.01,
      radius: 5,
      restitution: 1,
      rollDecel: 0,
      segments: [
        [-10, -10, 10, -10],
        [10, -10, 10, 10],
        [10, 10, -10, 10],
        [-10, 10, -10, -10],
      ],
      ball: { x: 0, y: 0, vx: 10000, vy: 3333 },
      duration: 250,
    };
    const { code, stdout, stderr } = run(JSON.stringify(box));
    expect(code).toBe(0);
    const out = JSON.parse(stdout);
    expect(out.contacts).toHaveLength(262144);
    expect(out.contactsOmitted).toBeGreaterThan(0);
    expect(stderr).toContain(`${out.contactsOmitted} contacts after the first 262144`);
    // Below the cap the field is absent: the contract's names only.
    expect(JSON.parse(run(JSON.stringify({ ...box, duration: 1 })).stdout)).not.toHaveProperty(
      'contactsOmitted',
    );
  });

  test('an unknown field is ignored with a warning', () => {
    const { code, stderr } = run(JSON.stringify({ ...scenario, wind: 3 }));
    expect(code).toBe(0);
    expect(stderr.trim()).toBe('simulate: warning: unknown field "wind" ignored');
  });
});
