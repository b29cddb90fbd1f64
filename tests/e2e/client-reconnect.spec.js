/**
 * End to end: a reload in the middle of a hole, and a dropped network connection, both
 * bring the player back into the same seat with the same strokes and ball; a quick reload
 * during your own turn keeps the turn and its deadline.
 *
 * A reload is back well within TURN_RESUME_GRACE_MS (10 s by default); on a busy test
 * machine a page may take a few seconds to load, so this file's server waits 15 s.
 */
import {
  test,
  expect,
  collectErrors,
  uploadFixture,
  shortPutt,
  dragShot,
  createRoom,
  pickHoles,
  withoutWebGL,
  openPlayer,
  joinByLink,
  recordAnnouncements,
  spectate,
} from './client-fixtures.js';

test.use({ serverEnv: { TURN_RESUME_GRACE_MS: '15000' } });

test('a reload mid-hole, in turn-based mode, returns the same seat, strokes, ball and turn', async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-straight.svg');
  const putt = shortPutt('e2e-straight.svg');
  const viewport = { width: 1000, height: 650 };
  const adaContext = await withoutWebGL(await browser.newContext({ viewport }));
  const graceContext = await withoutWebGL(await browser.newContext({ viewport }));
  const ada = await adaContext.newPage();
  const grace = await graceContext.newPage();
  const adaErrors = collectErrors(ada);
  const graceErrors = collectErrors(grace);

  const code = await createRoom(ada, 'Ada');
  await grace.goto(`/join/${code}`);
  await grace.getByTestId('player-name').fill('Grace');
  await grace.getByTestId('join-button').click();
  await expect(ada.getByTestId('player-list').locator('li')).toHaveCount(2);
  await ada.getByTestId('option-mode').selectOption('turns');
  await expect(grace.getByTestId('option-mode')).toHaveValue('turns');
  await pickHoles(ada, [id]);
  await ada.getByTestId('start-game').click();

  // Seat order: Ada first. Grace cannot shoot and is told whose turn it is.
  await expect(ada.getByTestId('turn')).toHaveText(/Your turn/);
  await expect(grace.getByTestId('turn')).toHaveText('Ada’s turn');
  await expect(grace.getByTestId('course')).toHaveAttribute('data-can-shoot', 'false');
  await dragShot(ada, putt);
  await expect(ada.getByTestId('stroke-count')).toHaveText('1');

  // Grace's turn: she putts short, one stroke, her ball rests on the green.
  await expect(grace.getByTestId('turn')).toHaveText(/Your turn/);
  await dragShot(grace, putt);
  await expect(grace.getByTestId('stroke-count')).toHaveText('1');
  await expect(ada.getByTestId('turn')).toHaveText(/Your turn/);
  const graceBall = grace.locator('[data-testid="ball"][data-player="Grace"]');
  await expect(grace.getByTestId('course')).toHaveAttribute('data-moving', 'false');
  const seat = await graceBall.getAttribute('data-player-id');
  const x = Number(await graceBall.getAttribute('data-x'));
  const y = Number(await graceBall.getAttribute('data-y'));
  expect(x).toBeGreaterThan(putt.level.ball.x);

  await grace.reload();
  await expect(grace.getByTestId('course')).toBeVisible();
  await expect(grace).toHaveURL(new RegExp(`/join/${code}$`));
  await expect(grace.getByTestId('stroke-count')).toHaveText('1');
  await expect(grace.getByTestId('turn')).toHaveText('Ada’s turn');
  await expect(graceBall).toHaveAttribute('data-player-id', seat ?? '');
  expect(Number(await graceBall.getAttribute('data-x'))).toBe(x);
  expect(Number(await graceBall.getAttribute('data-y'))).toBe(y);
  // Still two seats: the reload took the old one back rather than joining again.
  await expect(grace.getByTestId('ball')).toHaveCount(2);
  await expect(ada.getByTestId('ball')).toHaveCount(2);
  await expect(ada.locator('[data-testid="ball"][data-player="Grace"]')).not.toHaveClass(/offline/);

  // And the game goes on from there, turn by turn.
  await dragShot(ada, putt);
  await expect(ada.getByTestId('stroke-count')).toHaveText('2');
  await dragShot(grace, putt);
  await expect(grace.getByTestId('stroke-count')).toHaveText('2');

  expect(adaErrors).toEqual([]);
  expect(graceErrors).toEqual([]);
  await adaContext.close();
  await graceContext.close();
});

test('a dropped connection reconnects by itself into the same seat', async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-straight.svg');
  const putt = shortPutt('e2e-straight.svg');
  const context = await withoutWebGL(
    await browser.newContext({ viewport: { width: 1000, height: 650 } }),
  );
  const page = await context.newPage();
  const errors = collectErrors(page);
  // Every socket goes through this route, so the test can cut the line like a failing Wi-Fi.
  const sockets = [];
  await page.routeWebSocket(/\/ws$/, (ws) => {
    const upstream = ws.connectToServer();
    sockets.push({ ws, upstream });
  });

  await createRoom(page, 'Ada');
  await pickHoles(page, [id]);
  await page.getByTestId('start-game').click();
  await dragShot(page, putt);
  await expect(page.getByTestId('stroke-count')).toHaveText('1');
  await expect(page.getByTestId('course')).toHaveAttribute('data-can-shoot', 'true');
  const ball = page.locator('[data-testid="ball"][data-player="Ada"]');
  const x = await ball.getAttribute('data-x');

  await page.evaluate(() => {
    const banner = document.getElementById('connection-banner');
    new MutationObserver(() => {
      if (banner && !banner.hidden && /Reconnecting/.test(banner.textContent ?? '')) {
        window.__bannerSeen = true;
      }
    }).observe(banner, { attributes: true, childList: true, characterData: true, subtree: true });
  });
  const [{ ws, upstream }] = sockets.splice(0);
  // A browser sees a real drop as 1006, which a script cannot send; 4000 is as unexpected.
  await ws.close({ code: 4000, reason: 'network drop' });
  await upstream.close();
  // The banner says so while the client reconnects (recorded as it happens: it may
  // show for only a quarter of a second).
  await expect.poll(() => page.evaluate(() => window.__bannerSeen)).toBe(true);
  await expect(page.locator('#connection-banner')).toBeHidden();
  expect(sockets.length).toBeGreaterThan(0);
  await expect(page.getByTestId('stroke-count')).toHaveText('1');
  await expect(ball).toHaveAttribute('data-x', x ?? '');
  await dragShot(page, putt);
  await expect(page.getByTestId('stroke-count')).toHaveText('2');
  expect(errors).toEqual([]);
  await context.close();
});

test('a quick reload during your own turn keeps the turn, and its deadline does not move', async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-straight.svg');
  const putt = shortPutt('e2e-straight.svg');
  const ada = await openPlayer(browser);
  const grace = await openPlayer(browser);
  const code = await createRoom(ada.page, 'Ada');
  await joinByLink(grace.page, code, 'Grace');
  const referee = await spectate(server.url, code);
  await ada.page.getByTestId('option-mode').selectOption('turns');
  await expect(grace.page.getByTestId('option-mode')).toHaveValue('turns');
  await pickHoles(ada.page, [id]);
  await ada.page.getByTestId('start-game').click();

  // Ada's turn, with a minute to take it: the HUD counts it down to the server's deadline.
  const timer = ada.page.getByTestId('hole-timer');
  await expect(ada.page.getByTestId('turn')).toHaveText(/Your turn/);
  await expect(timer).toHaveText(/^Turn [01]:\d\d$/);
  const deadline = await timer.getAttribute('data-turn-deadline');
  expect(Number(deadline)).toBeGreaterThan(0);
  const secondsLeft = async (page) => {
    const [, m, s] =
      /Turn (\d+):(\d\d)/.exec((await page.getByTestId('hole-timer').textContent()) ?? '') ?? [];
    return Number(m) * 60 + Number(s);
  };
  const before = await secondsLeft(ada.page);
  const told = await recordAnnouncements(grace.page);

  await ada.page.reload();
  await expect(ada.page.getByTestId('course')).toBeVisible();
  // Still her turn, with the same deadline: the countdown went on, it did not start again.
  await expect(ada.page.getByTestId('turn')).toHaveText(/Your turn/);
  await expect(ada.page.getByTestId('course')).toHaveAttribute('data-can-shoot', 'true');
  await expect(timer).toHaveAttribute('data-turn-deadline', deadline ?? '');
  expect(await secondsLeft(ada.page)).toBeLessThanOrEqual(before);
  // Grace was told, once each (an announcement goes after 6 s: on a loaded machine the reload
  // may take longer), and never had the turn meanwhile.
  await expect.poll(() => told.count('Ada disconnected')).toBe(1);
  await expect.poll(() => told.count('Ada is back')).toBe(1);
  expect(await told.count('Ada disconnected')).toBe(1);
  await expect(grace.page.getByTestId('turn')).toHaveText('Ada’s turn');
  await expect(grace.page.getByTestId('hole-timer')).toHaveAttribute(
    'data-turn-deadline',
    deadline ?? '',
  );
  expect(referee.messages.filter((m) => m.type === 'turn')).toHaveLength(1);

  // She takes it; then the turn passes to Grace, with a new deadline.
  await dragShot(ada.page, putt);
  await expect(ada.page.getByTestId('stroke-count')).toHaveText('1');
  await expect(grace.page.getByTestId('turn')).toHaveText(/Your turn/);
  await expect(grace.page.getByTestId('hole-timer')).not.toHaveAttribute(
    'data-turn-deadline',
    deadline ?? '',
  );

  referee.close();
  for (const p of [ada, grace]) {
    expect(p.errors).toEqual([]);
    await p.context.close();
  }
});
