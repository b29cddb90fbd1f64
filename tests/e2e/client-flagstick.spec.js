/**
 * End to end: the flagstick at the cup (client/course/flagstick.js), the flag's own cloth
 * model on the CPU drawn in the course's SVG. Its pole's foot is on the cup's centre, it
 * stands up on screen on a turned course too, its cloth moves from frame to frame with
 * finite points, flies to the side the hole's wind blows to, stands still under
 * prefers-reduced-motion: reduce, and stops while the page is hidden.
 */
import {
  test,
  expect,
  uploadFixture,
  createRoom,
  pickHoles,
  DESKTOP,
  PHONE,
  saveScreenshot,
} from './client-fixtures.js';

/**
 * Starts a one-hole game of `name` and waits for the flagstick.
 * @param {import('@playwright/test').Page} page
 * @param {{ url: string }} server
 * @param {string} name
 * @param {{ width: number, height: number }} viewport
 */
async function playHole(page, server, name, viewport) {
  const id = await uploadFixture(server.url, name);
  await page.setViewportSize(viewport);
  await createRoom(page, 'Ada');
  await pickHoles(page, [id]);
  await page.getByTestId('start-game').click();
  const stick = page.getByTestId('flagstick');
  await expect(stick).toHaveAttribute('visibility', 'visible', { timeout: 20_000 });
  return stick;
}

/**
 * Where the flagstick is on screen, in client pixels, and its cloth's path data.
 * @param {import('@playwright/test').Page} page
 */
function stickGeometry(page) {
  return page.evaluate(() => {
    const stick = /** @type {SVGGElement} */ (document.querySelector('[data-testid="flagstick"]'));
    const pole = /** @type {SVGLineElement} */ (
      stick.querySelector('[data-testid="flagstick-pole"]')
    );
    const at = (/** @type {number} */ x, /** @type {number} */ y) => {
      const m = /** @type {DOMMatrix} */ (pole.getScreenCTM());
      return { x: m.a * x + m.c * y + m.e, y: m.b * x + m.d * y + m.f };
    };
    const foot = at(pole.x1.baseVal.value, pole.y1.baseVal.value);
    const top = at(pole.x2.baseVal.value, pole.y2.baseVal.value);
    const ring = /** @type {Element} */ (
      document.querySelector('.cup-ring')
    ).getBoundingClientRect();
    const cloth = /** @type {Element} */ (
      stick.querySelector('[data-testid="flagstick-cloth"]')
    ).getBoundingClientRect();
    const paths = [...stick.querySelectorAll('.flagstick-face')].map(
      (p) => p.getAttribute('d') ?? '',
    );
    return {
      foot,
      top,
      cup: { x: ring.x + ring.width / 2, y: ring.y + ring.height / 2 },
      cloth: { left: cloth.left, right: cloth.right, width: cloth.width, height: cloth.height },
      paths,
      steps: Number(stick.dataset.steps),
      pointerEvents: getComputedStyle(stick).pointerEvents,
      ariaHidden: stick.getAttribute('aria-hidden'),
    };
  });
}

/** Every number in the cloth's path data. @param {string[]} paths */
const numbersOf = (paths) =>
  paths
    .join(' ')
    .match(/[-+]?[^\sMLZ]+/g)
    ?.map(Number) ?? [];

for (const [label, viewport] of [
  ['a desktop', DESKTOP],
  ['a phone, the course turned', PHONE],
]) {
  test(`on ${label} the flagstick stands up on screen with its foot on the cup's centre`, async ({
    page,
    server,
    consoleErrors,
  }) => {
    const stick = await playHole(page, server, 'e2e-straight.svg', viewport);
    const rotated = await page.getByTestId('course').getAttribute('data-rotated');
    expect(rotated).toBe(label.includes('phone') ? 'true' : 'false');
    const g = await stickGeometry(page);
    expect(Math.abs(g.foot.x - g.cup.x)).toBeLessThan(1);
    expect(Math.abs(g.foot.y - g.cup.y)).toBeLessThan(1);
    // Upright on screen whichever way the course is turned, sized in screen pixels.
    expect(Math.abs(g.top.x - g.foot.x)).toBeLessThan(0.5);
    expect(g.foot.y - g.top.y).toBeGreaterThan(28);
    expect(g.foot.y - g.top.y).toBeLessThan(40);
    // The hole's wind blows to the page's right (data-wind="6 0"). On the desktop that is
    // screen right: the cloth's 1.5 m reach 21 px across. On the turned course it blows down
    // the screen, toward the viewer: the cloth is drawn foreshortened across and reaches down
    // past its own 14 px height (the oblique projection, course/flagstick.js).
    if (rotated === 'true') {
      expect(g.cloth.width).toBeGreaterThan(3);
      expect(g.cloth.width).toBeLessThan(12);
      expect(g.cloth.height).toBeGreaterThan(17);
    } else {
      expect(g.cloth.width).toBeGreaterThan(17);
      expect(g.cloth.height).toBeGreaterThan(10);
      expect(g.cloth.height).toBeLessThan(20);
    }
    expect(g.pointerEvents).toBe('none');
    expect(g.ariaHidden).toBe('true');
    await expect(stick).toHaveAttribute('data-testid', 'flagstick');
    // The picture with the banner overhead too (it mounts after the hole, then loads).
    await page.locator('#flag-banner [data-testid="flag-canvas"]').waitFor();
    await page.waitForTimeout(1500);
    await saveScreenshot(page, `flagstick-${rotated === 'true' ? 'phone' : 'desktop'}`);
    expect(consoleErrors).toEqual([]);
  });
}

test('the flagstick cloth moves between frames, its points finite, flying with the wind to the right', async ({
  page,
  server,
  consoleErrors,
}) => {
  await playHole(page, server, 'e2e-straight.svg', DESKTOP); // data-wind="6 0": to the right
  await expect(page.getByTestId('flagstick')).toHaveAttribute('data-side', 'right');
  const first = await stickGeometry(page);
  await page.waitForTimeout(400);
  const second = await stickGeometry(page);
  expect(second.steps).toBeGreaterThan(first.steps);
  expect(second.paths).not.toEqual(first.paths);
  for (const g of [first, second]) {
    const numbers = numbersOf(g.paths);
    expect(numbers.length).toBe(24 * 8); // 6 x 4 faces, 4 points of 2 numbers
    expect(numbers.every(Number.isFinite)).toBe(true);
    // The cloth flies to the right of the pole: its middle well right of the foot.
    expect((g.cloth.left + g.cloth.right) / 2 - g.foot.x).toBeGreaterThan(5);
    expect(g.cloth.left).toBeGreaterThan(g.foot.x - 3);
  }
  expect(consoleErrors).toEqual([]);
});

test('in a wind blowing to screen left the flagstick flies to the left, as the banner does', async ({
  page,
  server,
  consoleErrors,
}) => {
  await playHole(page, server, 'e2e-wind-left.svg', DESKTOP); // data-wind="30 160"
  await expect(page.getByTestId('flagstick')).toHaveAttribute('data-side', 'left');
  for (let k = 0; k < 3; k += 1) {
    const g = await stickGeometry(page);
    expect(numbersOf(g.paths).every(Number.isFinite)).toBe(true);
    expect(g.foot.x - (g.cloth.left + g.cloth.right) / 2).toBeGreaterThan(5);
    expect(g.cloth.right).toBeLessThan(g.foot.x + 3);
    await page.waitForTimeout(250);
  }
  // The banner's rule (bannerWind, the one both flags use) mirrors this wind too: its
  // pole stands on the right and its cloth flies to the left.
  const mirrored = await page.evaluate(
    async () =>
      (await import('/flag/banner-wind.js')).bannerWind({ speedMps: 30, directionDeg: 160 })
        .mirrored,
  );
  expect(mirrored).toBe(true);
  expect(consoleErrors).toEqual([]);
});

test('under prefers-reduced-motion: reduce the flagstick stands still, in the wind', async ({
  page,
  server,
  consoleErrors,
}) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await playHole(page, server, 'e2e-straight.svg', DESKTOP);
  const first = await stickGeometry(page);
  await page.waitForTimeout(600);
  const second = await stickGeometry(page);
  expect(second.paths).toEqual(first.paths);
  expect(second.steps).toBe(first.steps);
  expect(numbersOf(first.paths).every(Number.isFinite)).toBe(true);
  // A steady pose blown out from the pole, not a cloth hanging limp.
  expect((first.cloth.left + first.cloth.right) / 2 - first.foot.x).toBeGreaterThan(5);
  expect(consoleErrors).toEqual([]);
});

test('while the page is hidden the flagstick is not stepped', async ({
  page,
  server,
  consoleErrors,
}) => {
  await playHole(page, server, 'e2e-straight.svg', DESKTOP);
  await page.evaluate(() =>
    Object.defineProperty(document, 'hidden', { configurable: true, get: () => true }),
  );
  await page.waitForTimeout(100);
  const hidden = await stickGeometry(page);
  await page.waitForTimeout(400);
  expect((await stickGeometry(page)).steps).toBe(hidden.steps);
  await page.evaluate(() =>
    Object.defineProperty(document, 'hidden', { configurable: true, get: () => false }),
  );
  await page.waitForTimeout(300);
  expect((await stickGeometry(page)).steps).toBeGreaterThan(hidden.steps);
  expect(consoleErrors).toEqual([]);
});
