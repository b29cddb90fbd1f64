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
  saveScreenshot,
  openPlayer,
  joinByLink,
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

/** SVG keeps coordinates in single precision: a 150 px line may measure 150 - 2e-4 px. */
const FLOAT32_PX = 0.01;

/**
 * The aim line as drawn, in CSS pixels on the page: its endpoints through the course's
 * screen transform, its angle (clockwise from +x) and length.
 */
async function aimOnScreen(course) {
  return course.locator('.aim-line').evaluate((line) => {
    const l = /** @type {SVGLineElement} */ (line);
    const m = l.getScreenCTM();
    if (!m) throw new Error('the aim line is not drawn');
    const at = (x, y) => new DOMPoint(x, y).matrixTransform(m);
    const a = at(l.x1.baseVal.value, l.y1.baseVal.value);
    const b = at(l.x2.baseVal.value, l.y2.baseVal.value);
    return {
      angleDeg: (Math.atan2(b.y - a.y, b.x - a.x) * 180) / Math.PI,
      lengthPx: Math.hypot(b.x - a.x, b.y - a.y),
    };
  });
}

test('the keyboard aim line is long enough that 21° shows, and the meter fills while space charges', async ({
  game,
}) => {
  const { page, course, errors } = game;
  const meter = page.getByTestId('power-meter');
  await expect(page.getByTestId('turn')).toHaveText('Your shot: drag back to shoot');
  await course.focus();
  await page.keyboard.press('ArrowRight');
  // Before charging: the line, outlined, and the meter at 0.
  const before = await aimOnScreen(course);
  expect(before.lengthPx).toBeGreaterThanOrEqual(150 - FLOAT32_PX);
  await expect(course.locator('.aim-outline')).toHaveCount(1);
  await expect(meter).toHaveClass(/visible/);
  await expect(meter).toHaveAttribute('aria-valuenow', '0');
  // Aimed with the keys, the hint speaks of the keys (it said "drag back" to keyboards too).
  await expect(page.getByTestId('turn')).toHaveText('Your shot: arrows to aim · hold Space');
  for (let i = 0; i < 7; i++) await page.keyboard.press('ArrowLeft');
  const turned = await aimOnScreen(course);
  expect(turned.angleDeg - before.angleDeg).toBeCloseTo(-21, 4);
  expect(turned.lengthPx).toBeGreaterThanOrEqual(150 - FLOAT32_PX);
  // The tip moved by about 150 px × 21° in radians: a turn anyone sees.
  await saveScreenshot(page, 'aim-keyboard');

  // While space is held the meter's value climbs and the HUD says what space and Esc do.
  await page.keyboard.down(' ');
  await expect(page.getByTestId('turn')).toHaveText('Release Space to shoot · Esc to cancel');
  await expect
    .poll(async () => Number(await meter.getAttribute('aria-valuenow')))
    .toBeGreaterThan(20);
  const low = Number(await meter.getAttribute('aria-valuenow'));
  await expect
    .poll(async () => Number(await meter.getAttribute('aria-valuenow')))
    .toBeGreaterThan(low);
  const charging = await aimOnScreen(course);
  expect(charging.angleDeg).toBeCloseTo(turned.angleDeg, 4);
  await saveScreenshot(page, 'aim-charging');
  await page.keyboard.press('Escape');
  await page.keyboard.up(' ');
  await expect(page.getByTestId('turn')).toHaveText('Your shot: arrows to aim · hold Space');
  // A press on the course (too short to be a shot) and the hint speaks of dragging again.
  await course.hover();
  await page.mouse.down();
  await page.mouse.up();
  await expect(page.getByTestId('turn')).toHaveText('Your shot: drag back to shoot');
  await expect(page.getByTestId('stroke-count')).toHaveText('0');
  expect(errors).toEqual([]);
});

test("a drag on someone else's turn says it is not your turn, under your ball", async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-straight.svg');
  const ada = await openPlayer(browser);
  const grace = await openPlayer(browser);
  const code = await createRoom(ada.page, 'Ada');
  await joinByLink(grace.page, code, 'Grace');
  await ada.page.getByTestId('option-mode').selectOption('turns');
  await expect(grace.page.getByTestId('option-mode')).toHaveValue('turns');
  await pickHoles(ada.page, [id]);
  await ada.page.getByTestId('start-game').click();
  await expect(grace.page.getByTestId('turn')).toHaveText('Ada’s turn');

  const { page } = grace;
  const course = page.getByTestId('course');
  await expect(course).toHaveAttribute('data-can-shoot', 'false');
  const note = page.getByTestId('aim-refusal');
  await expect(note).toHaveAttribute('visibility', 'hidden');
  const box = await course.boundingBox();
  if (!box) throw new Error('no course on screen');
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width / 2, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 - 150, y);
  await page.mouse.up();
  await expect(note).toHaveAttribute('visibility', 'visible');
  await expect(note).toHaveText('It is not your turn');
  // Under Grace's own ball, on screen.
  const ball = await page.locator('[data-testid="ball"][data-player="Grace"] .body').boundingBox();
  const noteBox = await note.boundingBox();
  if (!ball || !noteBox) throw new Error('the ball or the note is not drawn');
  expect(noteBox.y).toBeGreaterThan(ball.y + ball.height);
  expect(noteBox.y).toBeLessThan(ball.y + ball.height + 60);
  expect(Math.abs(noteBox.x + noteBox.width / 2 - (ball.x + ball.width / 2))).toBeLessThan(2);
  await saveScreenshot(page, 'aim-not-your-turn');
  await expect(page.getByTestId('stroke-count')).toHaveText('0');
  // The note goes after a moment.
  await expect(note).toHaveAttribute('visibility', 'hidden', { timeout: 4000 });
  expect(ada.errors).toEqual([]);
  expect(grace.errors).toEqual([]);
  await ada.context.close();
  await grace.context.close();
});

test('where everyone shoots at once, a drag held while a friend shoots still shoots when let go', async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-straight.svg');
  const ada = await openPlayer(browser);
  const grace = await openPlayer(browser);
  const code = await createRoom(ada.page, 'Ada');
  await joinByLink(grace.page, code, 'Grace');
  await pickHoles(ada.page, [id]);
  await ada.page.getByTestId('start-game').click();
  for (const { page } of [ada, grace]) {
    await expect(page.getByTestId('course')).toHaveAttribute('data-can-shoot', 'true');
  }
  // Ada holds a drag; Grace shoots; Ada sees Grace's ball roll, then lets go.
  const box = await ada.page.getByTestId('course').boundingBox();
  if (!box) throw new Error('no course on screen');
  const y = box.y + box.height / 2;
  await ada.page.mouse.move(box.x + box.width / 2, y);
  await ada.page.mouse.down();
  await ada.page.mouse.move(box.x + box.width / 2 - 120, y, { steps: 4 });
  const gBox = await grace.page.getByTestId('course').boundingBox();
  if (!gBox) throw new Error('no course on screen');
  const gy = gBox.y + gBox.height / 2;
  await grace.page.mouse.move(gBox.x + gBox.width / 2, gy);
  await grace.page.mouse.down();
  await grace.page.mouse.move(gBox.x + gBox.width / 2 - 60, gy, { steps: 4 });
  await grace.page.mouse.up();
  await expect(grace.page.getByTestId('stroke-count')).toHaveText('1');
  await expect(ada.page.getByTestId('course')).toHaveAttribute('data-moving', 'true');
  await ada.page.mouse.move(box.x + box.width / 2 - 130, y);
  await ada.page.mouse.up();
  await expect(ada.page.getByTestId('stroke-count')).toHaveText('1');
  expect(ada.errors).toEqual([]);
  expect(grace.errors).toEqual([]);
  await ada.context.close();
  await grace.context.close();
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
  await expect
    .poll(async () => Number(await course.locator('.aim').getAttribute('data-power')))
    .toBe(1);
  await page.mouse.up();
  await expect(page.getByTestId('stroke-count')).toHaveText('1');

  // While the ball rolls, another drag is no shot.
  await expect(course).toHaveAttribute('data-can-shoot', 'false');
  await page.mouse.move(500, y);
  await page.mouse.down();
  await page.mouse.move(300, y);
  await expect(course.locator('.aim')).toHaveAttribute('visibility', 'hidden');
  // Why nothing happens, in the words of shared/game/shootability.js.
  const note = page.getByTestId('aim-refusal');
  await expect(note).toHaveAttribute('visibility', 'visible');
  await expect(note).toHaveText('Your ball is still moving');
  await page.mouse.up();
  await expect(course).toHaveAttribute('data-moving', 'false');
  await expect(page.getByTestId('stroke-count')).toHaveText('1');
  await expect(course).toHaveAttribute('data-can-shoot', 'true');
  expect(errors).toEqual([]);
});
