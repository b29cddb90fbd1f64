/**
 * The game banner (client/flag/banner.js) on its demo page: the GPU cloth by default,
 * the static banner when WebGL 2 is missing or asked for, update() and dispose().
 */
import { test, expect } from './fixtures.js';
import { edgeNotSky, pixelStats } from './pixels.js';

test.use({ viewport: { width: 960, height: 600 } });

test('the banner is a GPU cloth with the hole and the course on it, drawn and animated', async ({
  page,
  consoleErrors,
}) => {
  await page.goto('/flag/banner.html?hole=7&course=Seaside&wind=9&gust=0.8');
  const canvas = page.getByTestId('flag-canvas');
  await expect(canvas).toHaveAttribute('data-mode', 'gpu-float');
  await expect(page.getByTestId('banner-mode')).toHaveText('Banner mode: gpu-float');
  await expect(canvas).toHaveAttribute('aria-label', 'Hole 7, Seaside');
  await page.waitForTimeout(300);
  const first = await canvas.screenshot();
  await page.waitForTimeout(700);
  const second = await canvas.screenshot();
  const stats = await pixelStats(page, [first, second], { stride: 5 });
  expect(stats.colours).toBeGreaterThan(30);
  expect(stats.changedShare).toBeGreaterThan(0.002);
  expect(consoleErrors).toEqual([]);
});

test('?mode=static draws the static banner: not blank, and still', async ({ page }) => {
  await page.goto('/flag/banner.html?hole=3&mode=static');
  const canvas = page.getByTestId('flag-canvas');
  await expect(canvas).toHaveAttribute('data-mode', 'static');
  const first = await canvas.screenshot();
  await page.waitForTimeout(400);
  const stats = await pixelStats(page, [first, await canvas.screenshot()], {
    stride: 5,
  });
  expect(stats.colours).toBeGreaterThan(10);
  expect(stats.changedShare).toBe(0);
});

test('without WebGL 2 the banner falls back to the static one, with no error', async ({
  page,
  consoleErrors,
}) => {
  await page.addInitScript(() => {
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
      return type === 'webgl2' ? null : getContext.call(this, type, ...rest);
    };
  });
  await page.goto('/flag/banner.html?hole=5');
  const canvas = page.getByTestId('flag-canvas');
  await expect(canvas).toHaveAttribute('data-mode', 'static');
  const stats = await pixelStats(page, [await canvas.screenshot()], { stride: 5 });
  expect(stats.colours).toBeGreaterThan(10);
  expect(consoleErrors).toEqual([]);
});

test('WebGL 2 without float render targets: the static banner, never the CPU cloth', async ({
  page,
  consoleErrors,
}) => {
  await page.addInitScript(() => {
    const getExtension = WebGL2RenderingContext.prototype.getExtension;
    WebGL2RenderingContext.prototype.getExtension = function (name) {
      return /^EXT_color_buffer_(half_)?float$/.test(name) ? null : getExtension.call(this, name);
    };
  });
  await page.goto('/flag/banner.html?hole=4');
  const canvas = page.getByTestId('flag-canvas');
  await expect(canvas).toHaveAttribute('data-mode', 'static');
  await expect(page.getByTestId('banner-mode')).toHaveText('Banner mode: static');
  const stats = await pixelStats(page, [await canvas.screenshot()], { stride: 5 });
  expect(stats.colours).toBeGreaterThan(10);
  expect(consoleErrors).toEqual([]);
});

test('update() redraws the hole and turns the flag with the wind; dispose() removes it', async ({
  page,
}) => {
  await page.goto('/flag/banner.html?mode=static');
  await expect(page.getByTestId('flag-canvas')).toHaveAttribute('data-mode', 'static');
  const result = await page.evaluate(async () => {
    const { mountFlagBanner } = await import('/flag/banner.js');
    const host = document.createElement('div');
    host.style.width = '480px';
    host.style.height = '160px';
    document.body.append(host);
    const banner = mountFlagBanner(host, { holeNumber: 1, courseName: 'Classic', wind: 5 });
    const mode = await banner.ready;
    const canvas = banner.canvas;
    const seen = { mode, testid: canvas.dataset.testid, label: canvas.getAttribute('aria-label') };
    banner.update({ holeNumber: 2, wind: { speedMps: 6, directionDeg: 180 } });
    seen.afterUpdate = banner.canvas.getAttribute('aria-label');
    seen.mirrored = (await import('/flag/banner.js')).bannerWind({
      speedMps: 6,
      directionDeg: 180,
    }).mirrored;
    banner.dispose();
    seen.left = host.querySelectorAll('canvas').length;
    return seen;
  });
  expect(result).toEqual({
    mode: 'gpu-float',
    testid: 'flag-canvas',
    label: 'Hole 1, Classic',
    afterUpdate: 'Hole 2, Classic',
    mirrored: true,
    left: 0,
  });
});

test('the banner reads the right way round from the back: a left/right print stays left/right', async ({
  page,
  consoleErrors,
}) => {
  await page.goto('/flag/banner.html?mode=static');
  const seen = await page.evaluate(async () => {
    const three = await import('three');
    const { FlagView } = await import('/flag/flag-view.js');
    const { fetchFlagShaders } = await import('/flag/flag-runtime.js');
    const { resolveParams } = await import('/shared/flag/params.js');
    const { restState } = await import('/shared/flag/grid.js');
    const sources = await fetchFlagShaders();
    const params = resolveParams({ cols: 12, rows: 8 });
    // A print red on its left half (u < 0.5, the pole's side) and blue on its right.
    const art = document.createElement('canvas');
    art.width = 64;
    art.height = 32;
    const ctx = /** @type {CanvasRenderingContext2D} */ (art.getContext('2d'));
    ctx.fillStyle = '#ff0000';
    ctx.fillRect(0, 0, 32, 32);
    ctx.fillStyle = '#0000ff';
    ctx.fillRect(32, 0, 32, 32);
    // The flat cloth at rest, its normals +z.
    const { position } = restState(params);
    const normal = new Float32Array(position.length);
    for (let o = 0; o < normal.length; o += 4) normal[o + 2] = 1;
    const texture = (/** @type {Float32Array} */ data) => {
      const t = new three.DataTexture(
        data,
        params.cols,
        params.rows,
        three.RGBAFormat,
        three.FloatType,
      );
      t.minFilter = three.NearestFilter;
      t.magFilter = three.NearestFilter;
      t.needsUpdate = true;
      return t;
    };
    const canvas = document.createElement('canvas');
    canvas.width = 240;
    canvas.height = 160;
    document.body.append(canvas);
    const renderer = new three.WebGLRenderer({ canvas, preserveDrawingBuffer: true });
    renderer.setSize(240, 160, false);
    const read = document.createElement('canvas');
    read.width = 240;
    read.height = 160;
    const readCtx = /** @type {CanvasRenderingContext2D} */ (read.getContext('2d'));
    /** The colour (red or blue) at the screen's left and right quarters, at mid height. */
    const sides = (/** @type {any} */ view) => {
      view.render(renderer);
      readCtx.clearRect(0, 0, 240, 160);
      readCtx.drawImage(canvas, 0, 0);
      const colour = (/** @type {number} */ x) => {
        const [r, , b] = readCtx.getImageData(x, 80, 1, 1).data;
        return r > b + 40 ? 'red' : b > r + 40 ? 'blue' : 'neither';
      };
      return [colour(84), colour(156)];
    };
    /** @type {Record<string, string[]>} */
    const out = {};
    for (const back of ['readable', 'through']) {
      for (const mirrored of [false, true]) {
        const view = new FlagView(sources, params, {
          canvas: art,
          background: 0x000000,
          mirrored,
          back,
        });
        view.setState(texture(position), texture(normal));
        view.frame({ aspect: 1.5, spanM: 3 });
        out[`${back} ${mirrored ? 'mirrored' : 'pole left'} front`] = sides(view);
        // Walk round to the back: the camera at the same distance behind the cloth.
        const c = view.camera.position;
        c.z = -c.z;
        view.camera.lookAt(c.x, c.y, 0);
        out[`${back} ${mirrored ? 'mirrored' : 'pole left'} back`] = sides(view);
        view.dispose();
      }
    }
    renderer.dispose();
    return out;
  });
  // The banner's print (back: 'readable', the default): from behind, what was on the left
  // is still on the left, so text reads the right way round.
  expect(seen['readable pole left front']).toEqual(['red', 'blue']);
  expect(seen['readable pole left back']).toEqual(['red', 'blue']);
  expect(seen['readable mirrored front']).toEqual(['blue', 'red']);
  expect(seen['readable mirrored back']).toEqual(['blue', 'red']);
  // The lab's choice (back: 'through'): the print seen from behind, mirrored.
  expect(seen['through pole left front']).toEqual(['red', 'blue']);
  expect(seen['through pole left back']).toEqual(['blue', 'red']);
  expect(consoleErrors).toEqual([]);
});

for (const [size, viewport] of [
  ['a desktop strip', { width: 1000, height: 600 }],
  ['a phone upright', { width: 390, height: 844 }],
  ['a phone on its side', { width: 260, height: 400 }],
]) {
  test(`in the strongest gusty wind the cloth never touches the canvas's edges, on ${size}`, async ({
    page,
    consoleErrors,
  }) => {
    await page.setViewportSize(viewport);
    // Toward the viewer (90°) is where perspective enlarges the cloth most; 160° blows to
    // the left; the speed is held to what the cloth carries with gusts of 1 (9.9 m/s).
    for (const dir of [90, 160, 20]) {
      await page.goto(`/flag/banner.html?hole=8&course=Gale&wind=30&dir=${dir}&gust=1`);
      const canvas = page.getByTestId('flag-canvas');
      await expect(canvas).toHaveAttribute('data-mode', 'gpu-float');
      let worst = 0;
      for (let k = 0; k < 10; k += 1) {
        const edge = await edgeNotSky(page, await canvas.screenshot());
        worst = Math.max(worst, edge.notSky);
        await page.waitForTimeout(200);
      }
      expect({ dir, worst }).toEqual({ dir, worst: 0 });
    }
    expect(consoleErrors).toEqual([]);
  });
}
