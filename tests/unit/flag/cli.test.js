import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const cli = fileURLToPath(new URL('../../../tools/flag-sim.js', import.meta.url));

/** @param {string[]} args @param {Record<string, string>} [env] */
function flagSim(args, env = {}) {
  const result = spawnSync(process.execPath, [cli, ...args], {
    encoding: 'utf8',
    env: { ...process.env, ...env },
    timeout: 60_000,
  });
  return { code: result.status, stdout: result.stdout, stderr: result.stderr };
}

/** @param {string[]} args */
function json(args) {
  const run = flagSim([...args, '--json']);
  expect(run.stderr).toBe('');
  expect(run.code).toBe(0);
  return JSON.parse(run.stdout);
}

describe('tools/flag-sim.js', () => {
  test('--json prints one object with exactly the contract fields (and method)', () => {
    const out = json([
      '--cols',
      '8',
      '--rows',
      '6',
      '--steps',
      '5',
      '--integrator',
      'rk4',
      '--dt',
      '0.0005',
    ]);
    expect(Object.keys(out).sort()).toEqual(
      [
        'backend',
        'cols',
        'rows',
        'integrator',
        'dt',
        'steps',
        'substeps',
        'positions',
        'energy',
        'maxStrain',
        'finite',
        'msPerStep',
        'method',
      ].sort(),
    );
    expect(out).toMatchObject({
      backend: 'cpu',
      cols: 8,
      rows: 6,
      integrator: 'rk4',
      method: 'rk4',
      dt: 0.0005,
      steps: 5,
      substeps: 1,
      finite: true,
    });
    expect(out.positions).toHaveLength(48);
    for (const p of out.positions)
      expect(p).toEqual([expect.any(Number), expect.any(Number), expect.any(Number)]);
    expect(out.energy).toHaveLength(5);
    expect(out.maxStrain).toBeGreaterThanOrEqual(0);
    expect(out.maxStrain).toBeLessThan(0.05);
    expect(out.msPerStep).toBeGreaterThan(0);
  });

  test('every option defaults to the project default: cpu, 32 x 20, auto (NSV with substeps), 0.002 s, 1000 steps', () => {
    const out = json([]);
    expect(out).toMatchObject({
      backend: 'cpu',
      cols: 32,
      rows: 20,
      integrator: 'auto',
      method: 'nsv',
      dt: 0.002,
      steps: 1000,
      finite: true,
    });
    expect(out.substeps).toBeGreaterThan(1);
    expect(out.energy).toHaveLength(1000);
    expect(out.energy.every(Number.isFinite)).toBe(true);
  });

  test('positions are row-major from the top row, the pole edge pinned', () => {
    const out = json(['--cols', '6', '--rows', '4', '--steps', '10']);
    const [x, y, z] = out.positions[0];
    expect([x, y, z]).toEqual([0, 1, 0]); // (0, 0): top of the pole
    expect(out.positions[6][0]).toBe(0); // (0, 1): on the pole
    expect(out.positions[6][1]).toBeCloseTo(2 / 3, 6);
    expect(out.positions[5][0]).toBeGreaterThan(1); // (5, 0): the fly end
  });

  test('--stiffness scales every spring: four times stiffer needs about twice the substeps in auto', () => {
    const soft = json(['--cols', '8', '--rows', '6', '--steps', '1', '--dt', '0.016']);
    const stiff = json([
      '--cols',
      '8',
      '--rows',
      '6',
      '--steps',
      '1',
      '--dt',
      '0.016',
      '--stiffness',
      '4',
    ]);
    expect(stiff.substeps / soft.substeps).toBeGreaterThan(1.6);
    expect(stiff.substeps / soft.substeps).toBeLessThan(2.4);
  });

  test('an explicit integrator takes --dt as its step: NSV past its critical step blows up, and says so', () => {
    const out = json([
      '--cols',
      '8',
      '--rows',
      '6',
      '--steps',
      '300',
      '--integrator',
      'nsv',
      '--dt',
      '0.004',
    ]);
    expect(out.substeps).toBe(1);
    expect(out.finite === false || out.maxStrain > 1).toBe(true);
  });

  test('a blow-up to NaN still prints valid JSON: non-finite numbers are null and finite is false', () => {
    const run = flagSim(
      [
        '--cols',
        '8',
        '--rows',
        '6',
        '--steps',
        '3000',
        '--integrator',
        'nsv',
        '--dt',
        '0.004',
      ].concat('--json'),
    );
    expect(run.code).toBe(0);
    expect(run.stdout).not.toMatch(/NaN|Infinity/);
    const out = JSON.parse(run.stdout);
    expect(out.finite).toBe(false);
    expect(out.maxStrain).toBeNull();
    expect(out.energy).toHaveLength(3000);
    expect(out.energy[0]).toEqual(expect.any(Number));
    expect(out.energy[2999]).toBeNull();
    expect(out.positions[5]).toEqual([null, null, null]);
  });

  test('--damping scales every damper: explicit Euler is stable with them and blows up without', () => {
    const args = [
      '--cols',
      '8',
      '--rows',
      '6',
      '--steps',
      '2000',
      '--integrator',
      'euler',
      '--dt',
      '0.0002',
      '--wind',
      '0,0,0',
    ];
    const damped = json([...args, '--damping', '3']); // c/k = 3e-4 s > h
    const undamped = json([...args, '--damping', '0']);
    expect(damped.finite).toBe(true);
    expect(damped.maxStrain).toBeLessThan(0.05);
    expect(damped.energy[1999]).toBeLessThanOrEqual(damped.energy[0]);
    expect(undamped.finite === false || undamped.maxStrain > 1).toBe(true);
  });

  test('--wind and --gust reach the model', () => {
    const args = ['--cols', '8', '--rows', '6', '--steps', '50'];
    const calm = json([...args, '--wind', '0,0,0']);
    const breeze = json([...args, '--wind', '0,0,8']);
    const gusty = json([...args, '--wind', '0,0,8', '--gust', '1']);
    expect(breeze.positions[47][2]).toBeGreaterThan(calm.positions[47][2] + 0.01);
    expect(gusty.positions[47]).not.toEqual(breeze.positions[47]);
  });

  test('without --json it prints a short summary', () => {
    const run = flagSim(['--cols', '8', '--rows', '6', '--steps', '3']);
    expect(run.code).toBe(0);
    expect(run.stdout).toMatch(/flag 8 x 6 on cpu, auto \(nsv\)/);
    expect(run.stdout).toMatch(/3 steps of 0\.002 s, \d+ substeps each/);
    expect(run.stdout).toMatch(/finite/);
  });

  test.each([
    [['--cols', '1'], /--cols must be in \[2, 1024\], got 1/],
    [['--rows', 'ten'], /--rows must be a number, got "ten"/],
    [['--integrator', 'verlet'], /--integrator must be euler, nsv, rk4 or auto/],
    [['--backend', 'vulkan'], /--backend must be cpu or gl/],
    [['--dt', '0'], /--dt must be > 0/],
    [['--wind', '1,2'], /--wind must be x,y,z/],
    [['--wind', '1,x,2'], /--wind \(component y\) must be a number/],
    [['--gust', '3'], /--gust must be in \[0, 1\]/],
    [['--stiffness', '-1'], /--stiffness must be >= 0, got -1/],
    [['--damping', '-0.5'], /--damping must be >= 0, got -0.5/],
    [['--steps'], /--steps needs a value/],
    [['--fast'], /unknown option "--fast"/],
  ])('%j is a usage error (exit 2) that names the option', (args, message) => {
    const run = flagSim(args);
    expect(run.code).toBe(2);
    expect(run.stderr).toMatch(message);
    expect(run.stderr).toMatch(/usage: node tools\/flag-sim\.js/);
    expect(run.stdout).toBe('');
  });

  test('the gl backend without an X server fails with exit 1 and says to use xvfb-run', () => {
    const run = flagSim(['--backend', 'gl', '--steps', '1'], { DISPLAY: '' });
    expect(run.code).toBe(1);
    expect(run.stderr).toMatch(/no WebGL context|"gl"/);
    expect(run.stderr).toMatch(/xvfb-run -a|npm install/);
  });
});
