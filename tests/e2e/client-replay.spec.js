/**
 * End to end: the replay page (/replay/ID, issue 17). Two players play an uploaded hole over
 * the real protocol (Ada in two strokes, Bob in one, their first shots rolling at once);
 * `holeEnd` names the hole's replay, and the page, opened in Chromium, draws the course,
 * verifies every shot against the server's state hashes, and plays all balls back, with the
 * keyboard alone: at the end every ball is exactly where the server's `shotResult` put it,
 * and the strokes are the hole's results. Also on a phone, at 4x, scrubbed; a replay whose
 * level changed or whose shot was altered is said so; unknown ids are 404 pages.
 */
import {
  test,
  expect,
  collectErrors,
  uploadFixture,
  holeInOne,
  holeOutFrom,
  shortPutt,
  saveScreenshot,
  DESKTOP,
  PHONE,
} from './client-fixtures.js';
import { connect, ask } from '../integration/helpers/ws-client.js';

const HOLE = 'e2e-straight.svg';

/** @type {{ replayId: string, results: any[], balls: Map<string, { x: number, y: number }>,
 *   tee: any, replay: any }} */
let played;

/**
 * The shotResult of a shot, whenever it came (the results of shots rolling at once may come
 * in either order).
 */
async function resultOf(client, shotId, timeoutMs = 15_000) {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const found = client.all('shotResult').find((m) => m.shotId === shotId);
    if (found) return found;
    if (Date.now() > deadline) throw new Error(`no shotResult for shot ${shotId}`);
    await new Promise((resolve) => setTimeout(resolve, 20));
  }
}

/**
 * Shoots, and answers the `shot` message of this player's shot: everyone hears every shot,
 * so the next `shot` a client gets may be another player's.
 */
async function shoot(client, playerId, shotVector) {
  client.send({ type: 'shot', ...shotVector });
  return client.next('shot', (m) => m.shot.playerId === playerId, 10_000);
}

/** A shot message's vector for a scene direction and power (docs/protocol.md `shot`). */
const vector = ({ dirX, dirY, power }) => ({ vx: dirX * power, vy: dirY * power });

test.beforeAll(async ({ server }) => {
  const levelId = await uploadFixture(server.url, HOLE);
  const ada = await connect(server.url, { origin: server.url });
  const bob = await connect(server.url, { origin: server.url });
  try {
    const code = (await ask(ada, { type: 'create', name: 'Ada' }, 'welcome')).room.code;
    await ask(bob, { type: 'join', code, name: 'Bob' }, 'welcome');
    const options = await ask(ada, { type: 'configure', course: { holes: [levelId] } }, 'options');
    expect(options.type).toBe('options');
    const start = await ask(ada, { type: 'start' }, 'holeStart');
    const ids = { Ada: 'p1', Bob: 'p2' };
    // Ada putts short while Bob's ace rolls; then Ada holes out from where she rests.
    const adaShot = await shoot(ada, ids.Ada, vector(shortPutt(HOLE)));
    const bobShot = await shoot(bob, ids.Bob, vector(holeInOne(HOLE)));
    const adaRest = await resultOf(ada, adaShot.shot.shotId);
    await resultOf(ada, bobShot.shot.shotId);
    expect(adaRest.outcome).toBe('rest');
    const second = await shoot(ada, ids.Ada, vector(holeOutFrom(HOLE, adaRest.ball)));
    await resultOf(ada, second.shot.shotId);
    const end = await ada.next('holeEnd', () => true, 30_000);
    expect(end.replayId).toMatch(/^r-[0-9a-f]{16}$/);
    // Where each ball rests: the last shotResult of each player.
    const balls = new Map();
    for (const m of ada.all('shotResult')) balls.set(m.playerId, m.ball);
    expect([...balls.keys()].sort()).toEqual([ids.Ada, ids.Bob]);
    expect(end.results).toEqual([
      { playerId: ids.Ada, strokes: 2, status: 'holed' },
      { playerId: ids.Bob, strokes: 1, status: 'holed' },
    ]);
    const replay = await (await fetch(`${server.url}/api/replays/${end.replayId}`)).json();
    played = { replayId: end.replayId, results: end.results, balls, tee: start.hole.tee, replay };
  } finally {
    ada.close();
    bob.close();
  }
});

/** A player's strokes at the hole's start: 1 if the hole's first tick was their shot's. */
const strokesAtStart = (id) =>
  String(played.replay.shots.filter((s) => s.playerId === id && s.tick === 0).length);

/** A player's ball on the page, in scene units, exactly as drawn. */
async function ballAt(page, name) {
  const ball = page.locator(`[data-testid="ball"][data-player="${name}"]`);
  return {
    x: Number(await ball.getAttribute('data-x')),
    y: Number(await ball.getAttribute('data-y')),
  };
}

/** Every ball is where the server left it, to the last bit, and the strokes are the results. */
async function expectFinal(page) {
  await expect(page.getByTestId('replay')).toHaveAttribute('data-state', 'ended');
  await expect(page.getByTestId('course')).toHaveAttribute('data-moving', 'false');
  for (const [name, id] of [
    ['Ada', 'p1'],
    ['Bob', 'p2'],
  ]) {
    expect(await ballAt(page, name)).toEqual(played.balls.get(id));
    const result = played.results.find((r) => r.playerId === id);
    const row = page.locator(`[data-testid="replay-strokes"] li[data-player="${name}"]`);
    await expect(row).toHaveAttribute('data-strokes', String(result.strokes));
    await expect(row).toHaveAttribute('data-status', result.status);
  }
}

test('the replay of a hole plays back every ball to where the server put it, by keyboard', async ({
  page,
}) => {
  const errors = collectErrors(page);
  await page.setViewportSize(DESKTOP);
  const response = await page.goto(`/replay/${played.replayId}`);
  expect(response?.status()).toBe(200);
  const main = page.getByTestId('replay');
  await expect(main).toHaveAttribute('data-state', 'ready');
  await expect(page.getByTestId('course')).toBeVisible();
  await expect(page.getByTestId('replay-title')).toHaveText('E2E Straight');
  await expect(page.getByTestId('replay-meta')).toContainText('Par 2');
  await expect(page.getByRole('link', { name: /back to the game/i }).first()).toHaveAttribute(
    'href',
    '/',
  );
  const status = page.getByTestId('replay-status');
  await expect(status).toHaveAttribute('data-verified', 'true');
  await expect(status).toContainText('Verified: every shot ends where the server ended it');
  await expect(page.locator('[data-testid="replay-shots"] li[data-ok="true"]')).toHaveCount(3);

  // At 0: both balls on the tee, no strokes yet, the button says Play.
  for (const name of ['Ada', 'Bob']) expect(await ballAt(page, name)).toEqual(played.tee);
  const strokes = page.getByTestId('replay-strokes');
  await expect(strokes.locator('li')).toHaveCount(2);
  await expect(strokes.locator('li[data-player="Ada"]')).toHaveAttribute(
    'data-strokes',
    strokesAtStart('p1'),
  );
  await expect(strokes.locator('li[data-player="Bob"]')).toHaveAttribute(
    'data-strokes',
    strokesAtStart('p2'),
  );
  const play = page.getByTestId('replay-play');
  await expect(play).toHaveText('Play');
  await expect(page.getByTestId('replay-speed')).toHaveValue('1');
  const time = page.getByTestId('replay-time');
  await expect(time).toHaveText(/^0:00\.0 \/ 0:0\d\.\d$/);

  // Tab to Play (past the link home), Space plays: the balls roll.
  await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  await expect(play).toBeFocused();
  await page.keyboard.press('Space');
  await expect(main).toHaveAttribute('data-state', 'playing');
  await expect(play).toHaveText('Pause');
  await expect.poll(async () => (await ballAt(page, 'Bob')).x).toBeGreaterThan(played.tee.x);
  await expect(time).not.toHaveText(/^0:00\.0 /);

  // Enter pauses; the balls stay where they are.
  await page.keyboard.press('Enter');
  await expect(main).toHaveAttribute('data-state', 'paused');
  await expect(play).toHaveText('Play');
  const paused = await ballAt(page, 'Bob');
  await page.waitForTimeout(300);
  expect(await ballAt(page, 'Bob')).toEqual(paused);

  // Play on to the end.
  await page.keyboard.press('Enter');
  await expectFinal(page);
  await expect(play).toHaveText('Play');
  const [elapsed, total] = (await time.textContent()).split(' / ');
  expect(elapsed).toBe(total);

  // The scrubber, by keyboard: Home is the start, arrows step a tenth, End the end.
  const scrubber = page.getByTestId('replay-scrubber');
  await scrubber.focus();
  await page.keyboard.press('Home');
  await expect(main).toHaveAttribute('data-state', 'paused');
  await expect(time).toHaveText(/^0:00\.0 \//);
  for (const name of ['Ada', 'Bob']) expect(await ballAt(page, name)).toEqual(played.tee);
  await expect(strokes.locator('li[data-player="Bob"]')).toHaveAttribute(
    'data-strokes',
    strokesAtStart('p2'),
  );
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
  await expect(time).toHaveText(/^0:00\.5 \//);
  await expect(scrubber).toHaveAttribute('aria-valuetext', /^0:00\.5 of /);
  const moved = await ballAt(page, 'Bob');
  expect(moved.x).toBeGreaterThan(played.tee.x);
  await page.locator('[data-testid="replay-shots"] summary').click();
  await saveScreenshot(page, 'replay');
  await scrubber.focus();
  await page.keyboard.press('End');
  await expectFinal(page);

  // At 4x a replay from the start takes a quarter of the time, timed in the page.
  await page.getByTestId('replay-speed').selectOption('4');
  await page.evaluate(() => {
    const main = /** @type {HTMLElement} */ (document.getElementById('replay'));
    window.stateTimes = [];
    new MutationObserver(() =>
      window.stateTimes.push([main.dataset.state, performance.now()]),
    ).observe(main, { attributes: true, attributeFilter: ['data-state'] });
  });
  await play.focus();
  await page.keyboard.press('Space'); // from the end: plays again from the start
  await expectFinal(page);
  const times = Object.fromEntries(await page.evaluate(() => window.stateTimes));
  const durationS = Number(await main.getAttribute('data-time-s'));
  const wallS = (times.ended - times.playing) / 1000;
  expect(wallS).toBeGreaterThan(durationS / 4 - 0.05);
  expect(wallS).toBeLessThan(durationS / 2);
  expect(errors).toEqual([]);
});

test('the replay page works on a phone held upright', async ({ browser }) => {
  const context = await browser.newContext({
    viewport: PHONE,
    hasTouch: true,
    isMobile: true,
    reducedMotion: 'reduce',
  });
  const page = await context.newPage();
  const errors = collectErrors(page);
  await page.goto(`/replay/${played.replayId}`);
  // Reduced motion or not, nothing moves until asked.
  await expect(page.getByTestId('replay')).toHaveAttribute('data-state', 'ready');
  await expect(page.getByTestId('replay-status')).toHaveAttribute('data-verified', 'true');
  const course = await page.getByTestId('course').boundingBox();
  expect(course?.width).toBeGreaterThan(300);
  expect(course?.x).toBeGreaterThanOrEqual(0);
  // No sideways scrolling, and the controls are in reach.
  expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(
    PHONE.width,
  );
  for (const id of ['replay-play', 'replay-scrubber', 'replay-speed']) {
    await expect(page.getByTestId(id)).toBeInViewport();
  }
  await page.getByTestId('replay-speed').selectOption('2');
  await page.getByTestId('replay-play').tap();
  await expect(page.getByTestId('replay')).toHaveAttribute('data-state', 'playing');
  await expectFinal(page);
  // Half a second in, for the picture: both balls rolling.
  await page.getByTestId('replay-scrubber').fill('5');
  await expect(page.getByTestId('replay-time')).toHaveText(/^0:00\.5 \//);
  await saveScreenshot(page, 'replay-phone', { fullPage: true });
  expect(errors).toEqual([]);
  await context.close();
});

test('a replay whose level changed, or whose shot was altered, says so', async ({ page }) => {
  const errors = collectErrors(page);
  const real = await (await page.request.get(`/api/replays/${played.replayId}`)).json();
  const serve = (body) => (route) =>
    route.fulfill({ status: 200, contentType: 'application/json', body: JSON.stringify(body) });

  await page.route(
    `**/api/replays/${played.replayId}`,
    serve({ ...real, levelHash: 'f'.repeat(64) }),
  );
  await page.goto(`/replay/${played.replayId}`);
  await expect(page.getByTestId('replay')).toHaveAttribute('data-state', 'error');
  await expect(page.getByTestId('replay-error')).toHaveAttribute('data-code', 'LEVEL_CHANGED');
  await expect(page.getByTestId('replay-error')).toContainText('has changed since this replay');
  await expect(page.getByTestId('replay-title')).toHaveText('E2E Straight');

  await page.unrouteAll();
  const altered = structuredClone(real);
  altered.shots[2].vx *= 0.5; // Ada's second shot, played softer
  await page.route(`**/api/replays/${played.replayId}`, serve(altered));
  await page.goto(`/replay/${played.replayId}`);
  await expect(page.getByTestId('replay')).toHaveAttribute('data-state', 'ready');
  const status = page.getByTestId('replay-status');
  await expect(status).toHaveAttribute('data-verified', 'false');
  await expect(status).toHaveAttribute('data-first-mismatch', '2');
  await expect(status).toContainText('Not verified: shot 3');
  await expect(status).toContainText('Ada’s 2nd');

  await page.unrouteAll();
  await page.route(`**/api/levels/${real.levelId}`, (route) =>
    route.fulfill({
      status: 404,
      contentType: 'application/json',
      body: JSON.stringify({ error: { code: 'LEVEL_NOT_FOUND', message: 'no level' } }),
    }),
  );
  await page.goto(`/replay/${played.replayId}`);
  await expect(page.getByTestId('replay-error')).toHaveAttribute('data-code', 'LEVEL_NOT_FOUND');
  await expect(page.getByTestId('replay-error')).toContainText('is not on this server any more');
  expect(errors.filter((e) => !/404/.test(e))).toEqual([]);
});

test('an unknown replay, or an address that is no replay, is a 404 page saying so', async ({
  page,
}) => {
  for (const path of ['/replay/r-0000000000000000', '/replay/garbage']) {
    const response = await page.goto(path);
    expect(response?.status()).toBe(404);
    await expect(page.getByTestId('replay-error')).toHaveAttribute('data-code', 'REPLAY_NOT_FOUND');
    await expect(page.locator('main')).toContainText('REPLAY_NOT_FOUND');
    await expect(page.locator('h1')).toHaveText('No such replay');
    await expect(page.getByRole('link', { name: 'Play Flagstick' })).toHaveAttribute('href', '/');
  }
  // Programs get the API's JSON error; the page's own modules are files as usual.
  const json = await page.request.get('/replay/r-0000000000000000', {
    headers: { Accept: 'application/json' },
  });
  expect(json.status()).toBe(404);
  expect((await json.json()).error.code).toBe('REPLAY_NOT_FOUND');
  const module = await page.request.get('/replay/timeline.js');
  expect(module.status()).toBe(200);
});
