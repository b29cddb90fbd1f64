/**
 * End to end: the flag banner at the top of the game screen renders the GPU cloth (this
 * Chromium has WebGL 2 with float render targets): its pixels are not blank, and they
 * change from one frame to the next as the cloth blows in the level's wind.
 */
import { test, expect, uploadFixture, createRoom, pickHoles } from './client-fixtures.js';

/**
 * Pixel statistics of a PNG, decoded by the browser (createImageBitmap on a Blob needs no
 * URL, so the page's CSP is not involved).
 * @param {import('@playwright/test').Page} page
 * @param {Buffer[]} pngs
 */
async function pixels(page, pngs) {
  return page.evaluate(
    async (encoded) => {
      const frames = [];
      for (const b64 of encoded) {
        const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
        const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
        const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
        const ctx = canvas.getContext('2d');
        ctx.drawImage(bitmap, 0, 0);
        frames.push(ctx.getImageData(0, 0, bitmap.width, bitmap.height).data);
      }
      const [a, b] = frames;
      const colours = new Set();
      let changed = 0;
      for (let i = 0; i < a.length; i += 4) {
        colours.add(((a[i] >> 3) << 10) | ((a[i + 1] >> 3) << 5) | (a[i + 2] >> 3));
        const d =
          Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]);
        if (d > 24) changed++;
      }
      return { colours: colours.size, changedFraction: changed / (a.length / 4) };
    },
    pngs.map((png) => png.toString('base64')),
  );
}

test('the flag banner shows a cloth that moves between frames', async ({
  page,
  server,
  consoleErrors,
}) => {
  const id = await uploadFixture(server.url, 'e2e-straight.svg');
  await page.setViewportSize({ width: 1000, height: 650 });
  await createRoom(page, 'Ada');
  await pickHoles(page, [id]);
  await page.getByTestId('start-game').click();

  const flag = page.getByTestId('flag-canvas');
  // three.js and the shaders load after the course is up: give a busy machine time.
  await expect(flag).toBeVisible({ timeout: 20_000 });
  await expect(flag).toHaveAttribute('data-mode', /^gpu-/);
  await expect(flag).toHaveAttribute('aria-label', /Hole 1/);
  const box = await flag.boundingBox();
  expect(box?.width).toBeGreaterThan(300);
  expect(box?.height).toBeGreaterThan(40);

  // Let the cloth settle into the wind, then take two frames a moment apart.
  await page.waitForTimeout(600);
  const first = await flag.screenshot();
  await page.waitForTimeout(400);
  const second = await flag.screenshot();
  const stats = await pixels(page, [first, second]);
  // Not blank: sky, pole, cloth, lettering and shading give many colours.
  expect(stats.colours).toBeGreaterThan(40);
  // Animated: a visible part of the picture changed.
  expect(stats.changedFraction).toBeGreaterThan(0.005);
  expect(consoleErrors).toEqual([]);
});
