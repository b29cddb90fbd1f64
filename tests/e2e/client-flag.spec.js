/**
 * End to end: the flag banner at the top of the game screen renders the GPU cloth (this
 * Chromium has WebGL 2 with float render targets): its pixels are not blank, and they
 * change from one frame to the next as the cloth blows in the level's wind.
 */
import { test, expect, uploadFixture, createRoom, pickHoles } from './client-fixtures.js';
import { pixelStats } from './pixels.js';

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
  const stats = await pixelStats(page, [first, second], { colourBits: 5 });
  // Not blank: sky, pole, cloth, lettering and shading give many colours.
  expect(stats.colours).toBeGreaterThan(40);
  // Animated: a visible part of the picture changed.
  expect(stats.changedShare).toBeGreaterThan(0.005);
  expect(consoleErrors).toEqual([]);
});
