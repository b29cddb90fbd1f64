/**
 * End to end: aiming without a touch screen. The keyboard (arrows turn the aim, space held
 * charges, released shoots) and a mouse drag that starts at the edge of the screen and
 * ends outside the window.
 */
import {
  test as base,
  expect,
  collectErrors,
  uploadFixture,
  createRoom,
  pickHoles,
  withoutWebGL,
} from './client-fixtures.js';

const test = base.extend({
  // One player alone on the straight hole, the course focused.
  game: async ({ browser, server }, use) => {
    const id = await uploadFixture(server.url, 'e2e-straight.svg');
    const context = await withoutWebGL(
      await browser.newContext({ viewport: { width: 1000, height: 650 } }),
    );
    const page = await context.newPage();
    const errors = collectErrors(page);
    await createRoom(page, 'Ada');
    await pickHoles(page, [id]);
    await page.getByTestId('start-game').click();
    const course = page.getByTestId('course');
    await expect(course).toHaveAttribute('data-can-shoot', 'true');
    await use({ page, course, errors });
    await context.close();
  },
});

/** The aim line's direction in degrees (screen convention: clockwise from +x). */
async function aimAngleDeg(course) {
  const line = course.locator('.aim-line');
  const [x1, y1, x2, y2] = await Promise.all(
    ['x1', 'y1', 'x2', 'y2'].map(async (a) => Number(await line.getAttribute(a))),
  );
  return (Math.atan2(y2 - y1, x2 - x1) * 180) / Math.PI;
}

test('arrows turn the aim, space charges and shoots, Escape cancels', async ({ game }) => {
  const { page, course, errors } = game;
  await course.focus();
  // The first arrow shows the aim where the cup is (straight right), then turns it.
  await page.keyboard.press('ArrowRight');
  await expect(course.locator('.aim')).toHaveAttribute('visibility', 'visible');
  expect(await aimAngleDeg(course)).toBeCloseTo(0, 6);
  await page.keyboard.press('ArrowRight');
  expect(await aimAngleDeg(course)).toBeCloseTo(3, 6);
  await page.keyboard.press('ArrowUp');
  expect(await aimAngleDeg(course)).toBeCloseTo(2.5, 6);
  await page.keyboard.press('Shift+ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  expect(await aimAngleDeg(course)).toBeCloseTo(-1, 6);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowRight');
  await page.keyboard.press('Shift+ArrowRight');
  expect(await aimAngleDeg(course)).toBeCloseTo(3, 6);

  // Escape cancels a charge: no stroke.
  await page.keyboard.down(' ');
  await expect(page.locator('.power')).toHaveClass(/visible/);
  await page.keyboard.press('Escape');
  await page.keyboard.up(' ');
  await expect(page.locator('.power')).not.toHaveClass(/visible/);
  await expect(page.getByTestId('stroke-count')).toHaveText('0');

  // Hold space: the meter climbs; releasing shoots.
  await page.keyboard.down(' ');
  await expect(page.locator('.power')).toHaveClass(/visible/);
  await expect
    .poll(async () => Number(await course.locator('.aim').getAttribute('data-power')))
    .toBeGreaterThan(0.2);
  await page.keyboard.up(' ');
  await expect(page.getByTestId('stroke-count')).toHaveText('1');
  await expect(page.locator('.power')).not.toHaveClass(/visible/);
  // The ball rolls right and a little down the screen (3° clockwise).
  const ball = page.locator('[data-testid="ball"][data-player="Ada"]');
  await expect.poll(async () => Number(await ball.getAttribute('data-x'))).toBeGreaterThan(80);
  expect(Number(await ball.getAttribute('data-y'))).toBeGreaterThan(100);
  expect(errors).toEqual([]);
});

test('a drag from the screen edge that ends outside the window shoots at full power', async ({
  game,
}) => {
  const { page, course, errors } = game;
  const box = await course.boundingBox();
  if (!box) throw new Error('no course on screen');
  // Start 4 px inside the right edge and pull far past the left edge of the window: the
  // pointer is captured, so the drag goes on off screen, and the shot goes right.
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width - 4, y);
  await page.mouse.down();
  for (const x of [800, 400, 0, -200, -600]) await page.mouse.move(x, y);
  expect(Number(await course.locator('.aim').getAttribute('data-power'))).toBe(1);
  await page.mouse.up();
  await expect(page.getByTestId('stroke-count')).toHaveText('1');

  // While the ball rolls, another drag is no shot.
  await expect(course).toHaveAttribute('data-can-shoot', 'false');
  await page.mouse.move(500, y);
  await page.mouse.down();
  await page.mouse.move(300, y);
  await expect(course.locator('.aim')).toHaveAttribute('visibility', 'hidden');
  await page.mouse.up();
  await expect(course).toHaveAttribute('data-moving', 'false');
  await expect(page.getByTestId('stroke-count')).toHaveText('1');
  await expect(course).toHaveAttribute('data-can-shoot', 'true');
  expect(errors).toEqual([]);
});
