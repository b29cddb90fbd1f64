import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

// tools/flag-sim.js --backend gl, under the xvfb-run of the GPU suite, against
// --backend cpu on the same command line.
const cli = fileURLToPath(new URL('../../../tools/flag-sim.js', import.meta.url));

/** @param {string[]} args */
function flagSim(args) {
  const result = spawnSync(process.execPath, [cli, ...args, '--json'], {
    encoding: 'utf8',
    timeout: 60_000,
  });
  if (result.status !== 0) throw new Error(`flag-sim ${args.join(' ')} failed: ${result.stderr}`);
  return JSON.parse(result.stdout);
}

test.each(['auto', 'rk4'])(
  '--backend gl (%s) reports the contract and agrees with --backend cpu',
  (integrator) => {
    const args = [
      '--cols',
      '16',
      '--rows',
      '10',
      '--steps',
      '40',
      '--damping',
      '3',
      '--integrator',
      integrator,
    ];
    if (integrator === 'rk4') args.push('--dt', '0.0005');
    const gl = flagSim(['--backend', 'gl', ...args]);
    const cpu = flagSim(['--backend', 'cpu', ...args]);
    expect(gl).toMatchObject({
      backend: 'gl',
      cols: 16,
      rows: 10,
      steps: 40,
      finite: true,
      substeps: cpu.substeps,
    });
    expect(gl.positions).toHaveLength(160);
    expect(gl.energy).toHaveLength(40);
    expect(gl.msPerStep).toBeGreaterThan(0);
    const restM = 1 / 9;
    let worst = 0;
    gl.positions.forEach((p, k) =>
      p.forEach((x, c) => (worst = Math.max(worst, Math.abs(x - cpu.positions[k][c])))),
    );
    expect(worst / restM).toBeLessThan(1e-4);
    expect(gl.maxStrain).toBeCloseTo(cpu.maxStrain, 4);
    expect(gl.energy[39]).toBeCloseTo(cpu.energy[39], 4);
  },
);
