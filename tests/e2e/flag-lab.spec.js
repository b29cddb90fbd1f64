/**
 * The flag lab (/flag/) in Debian's Chromium, whose SwiftShader offers WebGL 2 with
 * float render targets: the capability status it reports, GPU steps read back against
 * the in-page CPU oracle, an animated canvas, the controls and the instability warning.
 */
import { test, expect } from './fixtures.js';
import { pixelStats } from './pixels.js';

// SwiftShader draws on the CPU: a modest viewport keeps every frame cheap.
test.use({ viewport: { width: 960, height: 600 } });

/** Waits until the lab has drawn `frames` more frames. */
async function framesPass(page, frames) {
  const status = page.getByTestId('flag-status');
  const start = Number(await status.getAttribute('data-frames'));
  await expect
    .poll(async () => Number(await status.getAttribute('data-frames')), { timeout: 20_000 })
    .toBeGreaterThanOrEqual(start + frames);
}

test('reports WebGL 2 and float render targets, and runs the cloth on them', async ({
  page,
  consoleErrors,
}) => {
  await page.goto('/flag/');
  const status = page.getByTestId('flag-status');
  await expect(status).toHaveAttribute('data-mode', 'gpu-float');
  const probe = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    return {
      webgl2: String(!!gl),
      floatTargets: String(!!gl?.getExtension('EXT_color_buffer_float')),
      timerQuery: String(!!gl?.getExtension('EXT_disjoint_timer_query_webgl2')),
    };
  });
  await expect(status).toHaveAttribute('data-webgl2', probe.webgl2);
  await expect(status).toHaveAttribute('data-float-targets', probe.floatTargets);
  await expect(status).toHaveAttribute('data-timer-query', probe.timerQuery);
  await expect(status).toContainText('WebGL 2: yes');
  await expect(status).toContainText('float targets: yes');
  await framesPass(page, 3);
  // GPU time per frame: a number where the timer query exists, else said to be unavailable.
  await expect(page.getByTestId('flag-gpu-time')).toHaveText(
    probe.timerQuery === 'true' ? /ms|measuring/ : /unavailable/,
  );
  await expect(page.getByTestId('flag-fps')).toHaveText(/^\d+ fps$/);
  await expect(page.getByTestId('flag-substeps')).toHaveText(/^\d+ × nsv$/);
  await expect(page.getByTestId('flag-warning')).toBeHidden();
  expect(consoleErrors).toEqual([]);
});

test('K steps on the GPU, read back, match the in-page CPU oracle for every integrator', async ({
  page,
}) => {
  await page.goto('/flag/');
  await expect(page.getByTestId('flag-status')).toHaveAttribute('data-mode', 'gpu-float');
  await page.getByRole('button', { name: 'Pause' }).click(); // the lab's own flag waits
  const errors = await page.evaluate(async () => {
    const { WebGLRenderer } = await import('three');
    const { createThreeBackend } = await import('/flag/three-backend.js');
    const { fetchFlagShaders } = await import('/flag/flag-runtime.js');
    const { createCpuBackend } = await import('@shared/flag/cpu-backend.js');
    const { FlagSimulation } = await import('@shared/flag/simulation.js');
    const { resolveParams } = await import('@shared/flag/params.js');
    const { planFrame } = await import('@shared/flag/stability.js');
    const { restLengths } = await import('@shared/flag/grid.js');
    const sources = await fetchFlagShaders();
    const renderer = new WebGLRenderer({ canvas: document.createElement('canvas') });
    // A damped scene (dampers at three times the default) in gusty wind.
    const p = resolveParams({
      cols: 24,
      rows: 16,
      gust: 0.5,
      springs: {
        structural: { dampingNsPerM: 0.12 },
        shear: { dampingNsPerM: 0.024 },
        bend: { dampingNsPerM: 0.006 },
      },
    });
    const restM = Math.min(...restLengths(p).slice(0, 2));
    const result = {};
    for (const integrator of ['euler', 'nsv', 'rk4']) {
      const gpu = new FlagSimulation(createThreeBackend(renderer, sources), p, { integrator });
      const cpu = new FlagSimulation(createCpuBackend(), p, { integrator });
      const { stepS } = planFrame(integrator, p, 1 / 60);
      const worst = [];
      for (const k of [1, 99]) {
        for (let s = 0; s < k; s += 1) {
          gpu.step(stepS);
          cpu.step(stepS);
        }
        const a = gpu.readPositions();
        const b = cpu.readPositions();
        let d = 0;
        for (let i = 0; i < a.length; i += 1) d = Math.max(d, Math.abs(a[i] - b[i]));
        worst.push(d / restM);
      }
      let moved = 0;
      const now = cpu.readPositions();
      const start = new FlagSimulation(createCpuBackend(), p, { integrator }).readPositions();
      for (let i = 0; i < now.length; i += 1) moved = Math.max(moved, Math.abs(now[i] - start[i]));
      result[integrator] = { after1: worst[0], after100: worst[1], moved: moved / restM };
      gpu.dispose();
    }
    renderer.dispose();
    return result;
  });
  for (const integrator of ['euler', 'nsv', 'rk4']) {
    expect(errors[integrator].after1).toBeLessThanOrEqual(1e-4);
    expect(errors[integrator].after100).toBeLessThanOrEqual(1e-4);
    expect(errors[integrator].moved).toBeGreaterThan(1e-3);
  }
});

test('steps in a batch (begin, end) read back bit for bit as lone steps, and the renderer is put back', async ({
  page,
}) => {
  await page.goto('/flag/');
  await expect(page.getByTestId('flag-status')).toHaveAttribute('data-mode', 'gpu-float');
  await page.getByRole('button', { name: 'Pause' }).click();
  const result = await page.evaluate(async () => {
    const { WebGLRenderer, WebGLRenderTarget } = await import('three');
    const { createThreeBackend } = await import('/flag/three-backend.js');
    const { fetchFlagShaders } = await import('/flag/flag-runtime.js');
    const { FlagSimulation } = await import('@shared/flag/simulation.js');
    const { resolveParams } = await import('@shared/flag/params.js');
    const { planFrame } = await import('@shared/flag/stability.js');
    const sources = await fetchFlagShaders();
    const renderer = new WebGLRenderer({ canvas: document.createElement('canvas') });
    const p = resolveParams({ cols: 24, rows: 16, gust: 0.5 });
    const { stepS } = planFrame('nsv', p, 1 / 60);
    const lone = new FlagSimulation(createThreeBackend(renderer, sources), p);
    const backend = createThreeBackend(renderer, sources);
    const batched = new FlagSimulation(backend, p);
    const elsewhere = new WebGLRenderTarget(4, 4);
    renderer.setRenderTarget(elsewhere);
    renderer.autoClear = true;
    for (let frame = 0; frame < 5; frame += 1) {
      for (let s = 0; s < 30; s += 1) lone.step(stepS);
      backend.begin();
      for (let s = 0; s < 30; s += 1) batched.step(stepS);
      backend.end();
    }
    const put = renderer.getRenderTarget() === elsewhere && renderer.autoClear === true;
    const a = lone.readState();
    const b = batched.readState();
    let same = true;
    for (const key of ['position', 'velocity'])
      for (let i = 0; i < a[key].length; i += 1) same &&= Object.is(a[key][i], b[key][i]);
    lone.dispose();
    batched.dispose();
    elsewhere.dispose();
    renderer.dispose();
    return { same, put };
  });
  expect(result).toEqual({ same: true, put: true });
});

test('the half-float fallback runs the same passes, within its precision of the oracle', async ({
  page,
}) => {
  await page.goto('/flag/?backend=gpu-half');
  await expect(page.getByTestId('flag-status')).toHaveAttribute('data-mode', 'gpu-half');
  await expect(page.getByTestId('flag-notice')).toContainText('Half-float');
  await page.getByRole('button', { name: 'Pause' }).click();
  const error = await page.evaluate(async () => {
    const { WebGLRenderer } = await import('three');
    const { createThreeBackend } = await import('/flag/three-backend.js');
    const { fetchFlagShaders } = await import('/flag/flag-runtime.js');
    const { createCpuBackend } = await import('@shared/flag/cpu-backend.js');
    const { FlagSimulation } = await import('@shared/flag/simulation.js');
    const { resolveParams } = await import('@shared/flag/params.js');
    const { planFrame } = await import('@shared/flag/stability.js');
    const sources = await fetchFlagShaders();
    const renderer = new WebGLRenderer({ canvas: document.createElement('canvas') });
    const p = resolveParams({ cols: 24, rows: 16 });
    const gpu = new FlagSimulation(createThreeBackend(renderer, sources, { halfFloat: true }), p);
    const cpu = new FlagSimulation(createCpuBackend(), p);
    const { stepS } = planFrame('nsv', p, 1 / 60);
    for (let s = 0; s < 100; s += 1) {
      gpu.step(stepS);
      cpu.step(stepS);
    }
    const a = gpu.readPositions();
    const b = cpu.readPositions();
    let d = 0;
    for (let i = 0; i < a.length; i += 1) d = Math.max(d, Math.abs(a[i] - b[i]));
    return { error: d, finite: a.every(Number.isFinite) };
  });
  // Half floats keep 11 bits: about 1 mm at 1.5 m. After 100 steps the flag is within a
  // few millimetres of the float32 oracle.
  expect(error.finite).toBe(true);
  expect(error.error).toBeLessThan(0.01);
});

test('the canvas is drawn and animated, on the GPU and on the CPU fallback', async ({
  page,
  consoleErrors,
}) => {
  for (const backend of ['gpu-float', 'cpu']) {
    await page.goto(`/flag/?backend=${backend}&gust=0.8&cols=20&rows=12`);
    await expect(page.getByTestId('flag-status')).toHaveAttribute('data-mode', backend);
    const canvas = page.getByTestId('flag-canvas');
    await framesPass(page, 5);
    const first = await canvas.screenshot();
    await framesPass(page, 8);
    const second = await canvas.screenshot();
    const stats = await pixelStats(page, [first, second], { stride: 7 });
    expect(stats.colours).toBeGreaterThan(50); // cloth, text, pole, background: not blank
    expect(stats.changedShare).toBeGreaterThan(0.003); // it moves
  }
  expect(consoleErrors).toEqual([]);
});

test('the controls drive the simulation: integrator, grid, and the energy plot', async ({
  page,
}) => {
  await page.goto('/flag/?cols=20&rows=12');
  await expect(page.getByTestId('flag-status')).toHaveAttribute('data-mode', 'gpu-float');
  await page.getByLabel('Method').selectOption('rk4');
  await expect(page.getByTestId('flag-substeps')).toHaveText(/^\d+ × rk4$/);
  await expect(page).toHaveURL(/integrator=rk4/);
  await page.getByLabel('Columns').fill('16');
  await page.getByLabel('Columns').press('Tab');
  await expect(page).toHaveURL(/cols=16/);
  await framesPass(page, 6);
  const plot = await pixelStats(page, [await page.getByTestId('flag-energy-plot').screenshot()], {
    stride: 7,
  });
  expect(plot.colours).toBeGreaterThan(5);
  // Out-of-range input is refused, not applied.
  await page.getByLabel('Rows').fill('1000');
  await page.getByLabel('Rows').press('Tab');
  await expect(page).not.toHaveURL(/rows=1000/);
});

test('a visible warning when the configuration is unstable', async ({ page }) => {
  // A fixed 3 ms step: past the critical step of NSV for the default springs.
  await page.goto('/flag/?step=fixed&dtMs=3&cols=20&rows=12');
  const warning = page.getByTestId('flag-warning');
  await expect(warning).toBeVisible();
  await expect(warning).toContainText(
    /Unstable: a fixed step of 3\.000 ms exceeds the critical step/,
  );
  await expect(warning).toHaveAttribute('data-unstable', 'true');
  // Back to auto: the warning goes.
  await page.getByLabel('auto substeps').check();
  await expect(warning).toBeHidden();
  // Explicit Euler without damping cannot be stable at any step: auto says it runs NSV.
  await page.goto('/flag/?integrator=euler&bend.c=0&shear.c=0&structural.c=0&cols=12&rows=8');
  await expect(warning).toContainText(
    /Unstable configuration: explicit Euler (is unstable without damping|would need \d+ substeps)/,
  );
  await expect(page.getByTestId('flag-substeps')).toHaveText(/× nsv$/);
});
