/**
 * End to end on a phone: aiming by touch (real touch events through the DevTools
 * protocol, which Chromium turns into pointer events), with the course turned a quarter
 * for a phone held upright; a tap is no shot; a drag from a HUD control is none either, and
 * one that ends off the screen shoots; the landscape layout fits too.
 */
import {
  test,
  expect,
  collectErrors,
  uploadFixture,
  holeInOne,
  dragFor,
  createRoom,
  pickHoles,
  saveScreenshot,
} from './client-fixtures.js';

test('aiming by touch on a phone shoots where the finger pulled back from', async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-straight.svg');
  const shot = holeInOne('e2e-straight.svg');
  const context = await browser.newContext({
    viewport: { width: 390, height: 844 },
    hasTouch: true,
    isMobile: true,
  });
  const page = await context.newPage();
  const errors = collectErrors(page);
  const cdp = await context.newCDPSession(page);
  const touch = (type, points) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points });

  await createRoom(page, 'Ada');
  await pickHoles(page, [id]);
  await page.getByTestId('start-game').tap();
  const course = page.getByTestId('course');
  await expect(course).toBeVisible();
  // A wide hole on an upright phone is turned so that it fills the screen.
  await expect(course).toHaveAttribute('data-rotated', 'true');
  await expect(course).toHaveAttribute('data-can-shoot', 'true');

  // A tap, or a wobble inside the dead zone, is no shot.
  const { from, to } = await dragFor(page, shot);
  await touch('touchStart', [{ x: from.x, y: from.y }]);
  await touch('touchMove', [{ x: from.x + 4, y: from.y + 3 }]);
  await touch('touchEnd', []);
  await page.waitForTimeout(200);
  await expect(page.getByTestId('stroke-count')).toHaveText('0');

  // A real pull: the aim line and the power meter follow the finger.
  await touch('touchStart', [{ x: from.x, y: from.y }]);
  for (let i = 1; i <= 10; i++) {
    await touch('touchMove', [
      { x: from.x + ((to.x - from.x) * i) / 10, y: from.y + ((to.y - from.y) * i) / 10 },
    ]);
  }
  await expect(page.locator('.power')).toHaveClass(/visible/);
  await expect(course.locator('.aim')).toHaveAttribute('visibility', 'visible');
  // Chromium hands a page its touch moves at the next animation frame (rAF-aligned input), so
  // the last move may still be on its way when the first is drawn: the meter reaches the
  // finger's power once it has come.
  await expect
    .poll(async () => Number(await course.locator('.aim').getAttribute('data-power')))
    .toBeCloseTo(shot.power, 2);
  await saveScreenshot(page, 'mobile-aim');
  await touch('touchEnd', []);

  await expect(page.getByTestId('stroke-count')).toHaveText('1');
  // The computed hole in one went in: the turned course aims true.
  await expect(page.getByTestId('final-results')).toContainText('Ada wins with 1');
  await saveScreenshot(page, 'mobile-results');

  // Landscape: the same hole is drawn upright and fits between the banner and the bottom.
  await page.getByTestId('rematch').tap();
  await expect(page.getByTestId('final-results')).toBeHidden();
  await expect(page.getByTestId('stroke-count')).toHaveText('0');
  await expect(course).toHaveAttribute('data-can-shoot', 'true');
  // The new round starts clean: only its own hole toast, no toast or announcement left from
  // the last round (its hole in one).
  await expect(page.getByTestId('toast')).toHaveCount(1);
  await expect(page.getByTestId('toast')).toContainText('Hole 1');
  await expect(page.getByTestId('announcement')).toHaveCount(0);
  await page.setViewportSize({ width: 844, height: 390 });
  await expect(course).toHaveAttribute('data-rotated', 'false');
  const box = await course.boundingBox();
  expect(box && box.y + box.height).toBeLessThanOrEqual(390);
  await expect(page.getByTestId('ball')).toBeInViewport();
  await saveScreenshot(page, 'mobile-landscape');
  expect(errors).toEqual([]);
  await context.close();
});

test('by touch, a drag that starts on a HUD control never shoots, and one that leaves the screen still does', async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-straight.svg');
  const context = await browser.newContext({
    viewport: { width: 390, height: 844 },
    hasTouch: true,
    isMobile: true,
  });
  const page = await context.newPage();
  const errors = collectErrors(page);
  const cdp = await context.newCDPSession(page);
  const touch = (type, points) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points });

  await createRoom(page, 'Ada');
  await pickHoles(page, [id]);
  await page.getByTestId('start-game').tap();
  const course = page.getByTestId('course');
  await expect(course).toHaveAttribute('data-can-shoot', 'true');
  const box = await course.boundingBox();
  if (!box) throw new Error('no course on screen');
  const middle = { x: box.x + box.width / 2, y: box.y + box.height / 2 };

  // From the Scores button and from the mute switch, down across the course: no aim, no shot.
  for (const control of [page.getByRole('button', { name: 'Scores' }), page.getByTestId('mute')]) {
    const at = await control.boundingBox();
    if (!at) throw new Error('a HUD control is not on screen');
    const from = { x: at.x + at.width / 2, y: at.y + at.height / 2 };
    await touch('touchStart', [from]);
    for (let i = 1; i <= 10; i++) await touch('touchMove', [{ x: from.x, y: from.y + 40 * i }]);
    await expect(course.locator('.aim')).toHaveAttribute('visibility', 'hidden');
    await touch('touchEnd', []);
  }
  await page.waitForTimeout(300);
  await expect(page.getByTestId('stroke-count')).toHaveText('0');
  await expect(page.locator('#scoreboard-panel')).toBeHidden();
  await expect(course).toHaveAttribute('data-moving', 'false');

  // From the middle of the course to below the bottom of the screen: a shot at full power.
  await touch('touchStart', [middle]);
  for (const y of [middle.y + 100, 700, 840, 900, 1100])
    await touch('touchMove', [{ x: middle.x, y }]);
  // Off the screen the finger still aims (not cancelled), at full power.
  await expect(course.locator('.aim')).toHaveAttribute('visibility', 'visible');
  await expect
    .poll(async () => Number(await course.locator('.aim').getAttribute('data-power')))
    .toBe(1);
  await saveScreenshot(page, 'mobile-aim-off-screen');
  await touch('touchEnd', []);
  await expect(page.getByTestId('stroke-count')).toHaveText('1');
  expect(errors).toEqual([]);
  await context.close();
});
