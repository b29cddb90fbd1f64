/**
 * The game banner (client/flag/banner.js) on its demo page: the GPU cloth by default,
 * the static banner when WebGL 2 is missing or asked for, update() and dispose().
 */
import { test, expect } from './fixtures.js';
import { pixelStats } from './pixels.js';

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
