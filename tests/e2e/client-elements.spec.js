/**
 * End to end: the course elements of issue 13 as a player meets them. A hole with a bumper
 * (docs/levels.md "Bumpers"), on desktop and on a phone, and one with a teleporter. The course draws the bumper apart from the other walls; a putt hit back at it comes
 * back faster than it went, past the tee and (this putt) into the cup, exactly where the
 * server says (no desync); the same shot on the plain hole stops just past the tee.
 */
import {
  test,
  expect,
  uploadFixture,
  holeInOne,
  createRoom,
  pickHoles,
  dragShot,
  ballPosition,
  openPlayer,
  saveScreenshot,
  DESKTOP,
  PHONE,
} from './client-fixtures.js';

/** Straight back at the wall behind the tee, a third of full power. */
const BACK = { dirX: -1, dirY: 0, power: 0.3 };

/**
 * A player alone on a hole, in a browser of their own: the room made, the hole picked and
 * started, the ball ready to shoot.
 * @param {import('@playwright/test').Browser} browser
 * @param {string} levelId
 * @param {{ width: number, height: number }} viewport
 */
async function aloneOn(browser, levelId, viewport) {
  const player = await openPlayer(browser, viewport);
  const { page } = player;
  await createRoom(page, 'Ada');
  await pickHoles(page, [levelId]);
  await page.getByTestId('start-game').click();
  const course = page.getByTestId('course');
  await expect(course).toHaveAttribute('data-can-shoot', 'true');
  return { ...player, course };
}

/**
 * After the last shot: no replay of it disagreed with the server, no error; the browser closed.
 * @param {Awaited<ReturnType<typeof aloneOn>>} player
 */
async function finish({ page, errors, context }) {
  expect(await page.evaluate(() => document.body.dataset.desyncs ?? '0')).toBe('0');
  expect(errors).toEqual([]);
  await context.close();
}

/**
 * Holes out in one with the straight shot at the cup (client-fixtures.js holeInOne).
 * @param {Awaited<ReturnType<typeof aloneOn>>} player
 * @param {string} fixtureName
 */
async function aceIt(player, fixtureName) {
  const { page } = player;
  await dragShot(page, holeInOne(fixtureName));
  await expect(page.getByTestId('final-results')).toBeVisible({ timeout: 10_000 });
  await expect(page.getByTestId('stroke-count')).toHaveText('1');
  await finish(player);
}

/**
 * Plays the shot back at the wall behind the tee, alone on a hole; where the ball rests.
 * @param {import('@playwright/test').Browser} browser
 * @param {string} levelId
 * @param {{ width: number, height: number }} viewport
 * @param {string} [shot]  a screenshot's name
 */
async function putt(browser, levelId, viewport, shot) {
  const player = await aloneOn(browser, levelId, viewport);
  const { page, course } = player;
  const drawn = await course.locator('[data-wall="bumpers"]').count();
  if (shot) await saveScreenshot(page, shot);
  await dragShot(page, BACK);
  await expect(page.getByTestId('stroke-count')).toHaveText('1');
  const rest = await ballPosition(page, 'Ada');
  await finish(player);
  return { rest, drawn };
}

test('a bumper is drawn apart and sends the ball back faster, where the server says', async ({
  browser,
  server,
}) => {
  const bumper = await uploadFixture(server.url, 'e2e-bumper.svg');
  const plain = await uploadFixture(server.url, 'e2e-straight.svg');
  const withBumper = await putt(browser, bumper, DESKTOP, 'bumper');
  const without = await putt(browser, plain, DESKTOP);
  expect(withBumper.drawn).toBe(1);
  expect(without.drawn).toBe(0);
  // Both came back off the wall behind the tee; the bumper (k 1.6 and a kick) sent the ball
  // much further: to the cup (x = 340), the plain wall's ball just past the tee (x = 60).
  expect(withBumper.rest.x).toBeGreaterThan(300);
  expect(without.rest.x).toBeLessThan(150);
  // The same on a phone held upright (the course turned): the same physics, the same rest.
  const phone = await putt(browser, bumper, PHONE, 'bumper-phone');
  expect(phone.drawn).toBe(1);
  expect(phone.rest.x).toBeGreaterThan(60);
});

test('a teleporter is ringed on the course and carries a putt past the wall into the cup', async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-teleport.svg');
  const player = await aloneOn(browser, id, DESKTOP);
  const { page, course } = player;
  // The entry ringed and the exit marked, in the pair's one colour.
  const entry = course.locator('.teleport-entry[data-teleport="0"]');
  const exit = course.locator('.teleport-exit[data-teleport="0"]');
  await expect(entry).toHaveCount(1);
  await expect(exit).toHaveCount(1);
  expect(await entry.getAttribute('stroke')).toBe(await exit.getAttribute('stroke'));
  await saveScreenshot(page, 'teleport');
  // Straight at the cup: into the portal at x = 125, out at (260, 100), on into the cup.
  await aceIt(player, 'e2e-teleport.svg');
});

test('a one-way gate shows its way through and lets a putt through it into the cup', async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-one-way.svg');
  const player = await aloneOn(browser, id, DESKTOP);
  const { page, course } = player;
  await expect(course.locator('[data-wall="one-way"]')).toHaveCount(1);
  // The arrow points the way through: towards the cup (+x), the gate drawn bottom to top.
  const arrow = course.getByTestId('one-way-arrow');
  await expect(arrow).toHaveCount(1);
  const d = (await arrow.getAttribute('d')) ?? '';
  const [from, to] = [...d.matchAll(/[ML]([-\d.e]+) ([-\d.e]+)/g)].slice(0, 2);
  expect(Number(to[1])).toBeGreaterThan(Number(from[1]));
  await saveScreenshot(page, 'one-way');
  await aceIt(player, 'e2e-one-way.svg');
});

test('a slope is shaded with arrows down it, and bends a straight putt, where the server says', async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-slope.svg');
  for (const [viewport, shot] of [
    [DESKTOP, 'slope'],
    [PHONE, 'slope-phone'],
  ]) {
    const player = await aloneOn(browser, id, viewport);
    const { page, course } = player;
    await expect(course.locator('.slope')).toHaveCount(1);
    // The arrows point down the page (data-slope="0 30"): every one ends below where it starts.
    const d = (await course.getByTestId('slope-arrow').getAttribute('d')) ?? '';
    const shafts = [...d.matchAll(/M([-\d.e]+) ([-\d.e]+)L([-\d.e]+) ([-\d.e]+)M/g)];
    expect(shafts.length).toBeGreaterThan(3);
    for (const [, x1, y1, x2, y2] of shafts) {
      expect(Number(x2)).toBeCloseTo(Number(x1), 6);
      expect(Number(y2)).toBeGreaterThan(Number(y1));
    }
    await saveScreenshot(page, shot);
    // Straight along the middle line at a third of full power: the slope pulls it down.
    await dragShot(page, { dirX: 1, dirY: 0, power: 0.35 });
    await expect(page.getByTestId('stroke-count')).toHaveText('1');
    const rest = await ballPosition(page, 'Ada');
    expect(rest.y).toBeGreaterThan(100 + 5);
    await finish(player);
  }
});
