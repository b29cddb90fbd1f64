/**
 * End to end: the ball is drawn at least 6 CSS px across on any screen (issue 15). On a
 * 320 × 568 phone a hole the size of the built-in ones (e2e-wide.svg: 960 × 600, ball r = 7)
 * would draw its ball 4.7 px across: the course is zoomed in and follows the ball, a HUD
 * switch shows the whole hole and back, and a drag aims where it says. On a desktop nothing
 * is zoomed and the switch is not there. Boxes are measured in real Chromium with
 * getBoundingClientRect.
 */
import {
  test,
  expect,
  uploadFixture,
  createRoom,
  pickHoles,
  openPlayer,
  dragShot,
  holeInOne,
  spectate,
  saveScreenshot,
  DESKTOP,
} from './client-fixtures.js';

const SMALL_PHONE = { width: 320, height: 568 };
const HOLE = 'e2e-wide.svg';
/** Straight along the hole, stopping about 80 units short of the cup: past the first view. */
const LONG_SHOT = { dirX: 1, dirY: 0, power: 0.57 };

/**
 * Ada alone on e2e-wide.svg, the game started; a spectator records what the server says.
 * @param {import('@playwright/test').Browser} browser
 * @param {string} baseUrl
 * @param {{ width: number, height: number }} viewport
 */
async function startAlone(browser, baseUrl, viewport) {
  const id = await uploadFixture(baseUrl, HOLE);
  const ada = await openPlayer(browser, viewport);
  const code = await createRoom(ada.page, 'Ada');
  const referee = await spectate(baseUrl, code);
  await pickHoles(ada.page, [id]);
  await ada.page.getByTestId('start-game').click();
  const course = ada.page.getByTestId('course');
  await expect(course).toHaveAttribute('data-can-shoot', 'true');
  return { ...ada, course, referee };
}

/**
 * The boxes on screen, in CSS pixels: the course (its visible box), Ada's ball's body,
 * the cup's ring, and Ada's name label.
 * @param {import('@playwright/test').Page} page
 */
function boxes(page) {
  return page.evaluate(() => {
    const box = (/** @type {Element | null} */ el) => {
      if (!el) throw new Error('not on the page');
      const r = el.getBoundingClientRect();
      return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width };
    };
    const ball = document.querySelector('[data-testid="ball"][data-player="Ada"]');
    return {
      course: box(document.querySelector('[data-testid="course"]')),
      ball: box(ball?.querySelector('circle.body') ?? null),
      cup: box(document.querySelector('[data-testid="course"] .cup-ring')),
      label: box(ball?.querySelector('.label') ?? null),
    };
  });
}

/** @param {{ left: number, top: number, right: number, bottom: number }} inner @param {typeof inner} outer */
const inside = (inner, outer) =>
  inner.left >= outer.left &&
  inner.right <= outer.right &&
  inner.top >= outer.top &&
  inner.bottom <= outer.bottom;

test('on a 320 × 568 phone the ball is drawn 6 px across or more, and the view follows a long shot', async ({
  browser,
  server,
}) => {
  const { page, context, course, errors, referee } = await startAlone(
    browser,
    server.url,
    SMALL_PHONE,
  );
  expect(Number(await course.getAttribute('data-zoom'))).toBeGreaterThan(1);
  await expect(page.getByTestId('zoom-toggle')).toBeVisible();
  const start = await boxes(page);
  expect(start.ball.width).toBeGreaterThanOrEqual(6);
  expect(inside(start.ball, start.course)).toBe(true);
  // Zoomed in, the cup at the far end is out of the view; the name label is still sized in
  // screen pixels (13 px type, about 15 px high), not grown with the zoom.
  expect(inside(start.cup, start.course)).toBe(false);
  const labelHeight = await page
    .locator('[data-testid="ball"][data-player="Ada"] .label')
    .evaluate((el) => el.getBoundingClientRect().height);
  expect(labelHeight).toBeGreaterThan(11);
  expect(labelHeight).toBeLessThan(18);
  // The HUD keeps the hole's number whole even here ("1/1"), only the name is cut; a screen
  // reader still hears "Hole 1/1".
  const count = page.locator('#hud-hole-count');
  await expect(count).toHaveText('1/1');
  // Whole: its box is as wide as its text, and inside what the HUD's hole item shows.
  const shown = await count.evaluate((el) => {
    const box = el.getBoundingClientRect();
    const range = document.createRange();
    range.selectNodeContents(el);
    const text = range.getBoundingClientRect();
    const clip = /** @type {HTMLElement} */ (el.parentElement).getBoundingClientRect();
    return {
      whole: box.width >= text.width - 0.5,
      inside: box.left >= clip.left - 0.5 && box.right <= clip.right + 0.5,
    };
  });
  expect(shown).toEqual({ whole: true, inside: true });
  await expect(page.getByTestId('hole-number')).toHaveText(/^Hole 1\/1 · /);
  const firstView = (await course.getAttribute('viewBox'))?.split(' ').map(Number) ?? [];
  await saveScreenshot(page, 'zoom-phone-320x568');

  // Every frame the ball rolls, its body is inside the course's box.
  await page.evaluate(() => {
    const w = /** @type {any} */ (window);
    w.zoomSamples = [];
    const sample = () => {
      const svg = document.querySelector('[data-testid="course"]');
      const body = document.querySelector('[data-testid="ball"][data-player="Ada"] circle.body');
      if (svg && body && svg.getAttribute('data-moving') === 'true') {
        const c = svg.getBoundingClientRect();
        const b = body.getBoundingClientRect();
        w.zoomSamples.push(
          b.left >= c.left && b.right <= c.right && b.top >= c.top && b.bottom <= c.bottom,
        );
      }
      requestAnimationFrame(sample);
    };
    requestAnimationFrame(sample);
  });
  await dragShot(page, LONG_SHOT);
  await expect(page.getByTestId('stroke-count')).toHaveText('1');
  await expect(course).toHaveAttribute('data-moving', 'false', { timeout: 15_000 });
  const ball = page.locator('[data-testid="ball"][data-player="Ada"]');
  const restX = Number(await ball.getAttribute('data-x'));
  // It came to rest past the right edge of the first view: the view had to move.
  expect(restX).toBeGreaterThan(firstView[0] + firstView[2]);
  const samples = await page.evaluate(() => /** @type {any} */ (window).zoomSamples);
  expect(samples.length).toBeGreaterThan(10);
  expect(samples.filter((shown) => !shown)).toEqual([]);
  const end = await boxes(page);
  expect(inside(end.ball, end.course)).toBe(true);
  expect(end.ball.width).toBeGreaterThanOrEqual(6);
  await saveScreenshot(page, 'zoom-phone-after-shot-320x568');
  expect(errors, errors.join('\n')).toEqual([]);
  referee.close();
  await context.close();
});

test('on a 320 × 568 phone the whole-hole switch, by Tab and Enter, shows the tee and the cup together, and back', async ({
  browser,
  server,
}) => {
  const { page, context, course, errors, referee } = await startAlone(
    browser,
    server.url,
    SMALL_PHONE,
  );
  const toggle = page.getByTestId('zoom-toggle');
  await expect(toggle).toHaveAccessibleName('Whole hole');
  await expect(toggle).toHaveAttribute('aria-pressed', 'false');
  const hudHeight = (await page.locator('.hud').boundingBox())?.height;
  let seen = await boxes(page);
  expect(inside(seen.cup, seen.course)).toBe(false);

  // From the mute switch beside it, Tab reaches the switch; Enter shows the whole hole.
  await page.getByTestId('mute').focus();
  await page.keyboard.press('Tab');
  await expect(toggle).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(toggle).toHaveAttribute('aria-pressed', 'true');
  await expect(course).toHaveAttribute('data-zoom', '1');
  seen = await boxes(page);
  expect(inside(seen.cup, seen.course)).toBe(true);
  expect(inside(seen.ball, seen.course)).toBe(true); // Ada's ball is on the tee
  await saveScreenshot(page, 'zoom-whole-hole-320x568');

  // Enter again: the view follows the ball again, zoomed in, the cup out of it.
  await page.keyboard.press('Enter');
  await expect(toggle).toHaveAttribute('aria-pressed', 'false');
  expect(Number(await course.getAttribute('data-zoom'))).toBeGreaterThan(1);
  seen = await boxes(page);
  expect(inside(seen.cup, seen.course)).toBe(false);
  expect(inside(seen.ball, seen.course)).toBe(true);
  expect(seen.ball.width).toBeGreaterThanOrEqual(6);
  // The switch sits on the HUD's first line, beside Mute: the HUD is no taller for it.
  expect((await page.locator('.hud').boundingBox())?.height).toBe(hudHeight);
  const mute = await page.getByTestId('mute').boundingBox();
  const zoom = await toggle.boundingBox();
  expect(Math.abs((zoom?.y ?? 0) - (mute?.y ?? -99))).toBeLessThanOrEqual(1);
  expect(errors, errors.join('\n')).toEqual([]);
  referee.close();
  await context.close();
});

test('on a 320 × 568 phone a shot aimed while zoomed in goes where the drag said', async ({
  browser,
  server,
}) => {
  const { page, context, course, errors, referee } = await startAlone(
    browser,
    server.url,
    SMALL_PHONE,
  );
  expect(Number(await course.getAttribute('data-zoom'))).toBeGreaterThan(1);
  const shot = holeInOne(HOLE);
  await dragShot(page, shot, {
    beforeRelease: async () => {
      // The aim line starts at the ball on screen and points along the drag's shot.
      const at = await page.evaluate(() => {
        const body = document
          .querySelector('[data-testid="ball"][data-player="Ada"] circle.body')
          ?.getBoundingClientRect();
        const line = document.querySelector('[data-testid="course"] .aim-line');
        const r = line?.getBoundingClientRect();
        return body && r && { ball: body, line: { left: r.left, top: r.top, height: r.height } };
      });
      if (!at) throw new Error('no ball or aim line on screen');
      const ballX = at.ball.left + at.ball.width / 2;
      const ballY = at.ball.top + at.ball.height / 2;
      // Straight right: the line begins just past the ball's halo, level with the ball.
      expect(at.line.left).toBeGreaterThan(ballX);
      expect(at.line.left - ballX).toBeLessThan(20);
      expect(Math.abs(at.line.top + at.line.height / 2 - ballY)).toBeLessThan(1);
      await saveScreenshot(page, 'zoom-aim-320x568');
    },
  });
  const sent = (await referee.waitFor('shot')).shot.vector;
  const power = Math.hypot(sent.x, sent.y);
  expect(power).toBeCloseTo(shot.power, 1);
  expect(Math.atan2(sent.y, sent.x)).toBeCloseTo(Math.atan2(shot.dirY, shot.dirX), 2);
  const result = await referee.waitFor('shotResult');
  expect(result.outcome).toBe('holed');
  expect(errors, errors.join('\n')).toEqual([]);
  referee.close();
  await context.close();
});

test('on a desktop the same hole is not zoomed and has no whole-hole switch', async ({
  browser,
  server,
}) => {
  const { page, context, course, errors, referee } = await startAlone(browser, server.url, DESKTOP);
  await expect(course).toHaveAttribute('data-zoom', '1');
  await expect(page.getByTestId('zoom-toggle')).toBeHidden();
  const seen = await boxes(page);
  expect(seen.ball.width).toBeGreaterThanOrEqual(6);
  expect(inside(seen.cup, seen.course)).toBe(true);
  expect(inside(seen.ball, seen.course)).toBe(true);
  expect(errors, errors.join('\n')).toEqual([]);
  referee.close();
  await context.close();
});
