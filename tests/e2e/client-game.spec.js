/**
 * End to end: two players in two browsers play a 2-hole course to the end against the
 * real server, with every shot a real pointer drag; both see the same scoreboard, and it
 * is the one the server decided (read by a spectator over the real protocol).
 */
import {
  test,
  expect,
  collectErrors,
  uploadFixture,
  holeInOne,
  dragShot,
  createRoom,
  pickHoles,
  readScoreboard,
  spectate,
  saveScreenshot,
  withoutWebGL,
} from './client-fixtures.js';

const HOLES = ['e2e-straight.svg', 'e2e-diagonal.svg'];

test('two players create a room, join by link and play a 2-hole course to the end', async ({
  browser,
  server,
}) => {
  const ids = [];
  for (const name of HOLES) ids.push(await uploadFixture(server.url, name));
  const shots = HOLES.map((name) => holeInOne(name));

  const viewport = { width: 1000, height: 650 };
  const adaContext = await browser.newContext({ viewport });
  // Grace's browser has no WebGL: she gets the static banner (and the CI machine renders
  // one software cloth, not two).
  const graceContext = await withoutWebGL(await browser.newContext({ viewport }));
  const ada = await adaContext.newPage();
  const grace = await graceContext.newPage();
  const adaErrors = collectErrors(ada);
  const graceErrors = collectErrors(grace);

  // Ada creates the room and shares the link; Grace opens it in her own browser.
  await saveScreenshot(await homeShot(ada), 'home');
  const code = await createRoom(ada, 'Ada');
  const shareLink = await ada.getByTestId('share-link').inputValue();
  expect(shareLink).toBe(`${server.url}/join/${code}`);
  const referee = await spectate(server.url, code);

  await grace.goto(shareLink);
  await expect(grace.getByTestId('join-code')).toHaveValue(code);
  await grace.getByTestId('player-name').fill('Grace');
  await grace.getByTestId('join-button').click();
  await expect(grace.getByTestId('room-code')).toHaveText(code);
  for (const page of [ada, grace]) {
    const players = page.getByTestId('player-list');
    await expect(players.locator('li')).toHaveCount(2);
    await expect(players.locator('li[data-player="Ada"] [data-testid="host-badge"]')).toBeVisible();
    await expect(players.locator('li[data-player="Grace"] [data-testid="host-badge"]')).toHaveCount(
      0,
    );
  }
  // Only the host picks and starts.
  await expect(grace.getByTestId('start-game')).toBeDisabled();
  await expect(grace.getByTestId('course-picker')).toBeDisabled();

  await pickHoles(ada, ids);
  await expect(grace.locator('#custom-summary')).toContainText('E2E Straight → E2E Diagonal');
  await saveScreenshot(ada, 'lobby', { fullPage: true });
  await ada.getByTestId('start-game').click();

  for (const [hole, shot] of shots.entries()) {
    if (hole === 0) {
      // The banner loads three.js and compiles its shaders after the course is up: on a
      // busy machine (software GL) that may take a while.
      const slow = { timeout: 20_000 };
      await expect(ada.getByTestId('flag-canvas')).toHaveAttribute('data-mode', /^gpu-/, slow);
      await expect(grace.getByTestId('flag-canvas')).toHaveAttribute('data-mode', 'static', slow);
    }
    for (const page of [ada, grace]) {
      await expect(page.getByTestId('hole-number')).toHaveText(new RegExp(`^Hole ${hole + 1}/2`));
      await expect(page.getByTestId('course')).toBeVisible();
      await expect(page.getByTestId('ball')).toHaveCount(2);
      await expect(page.locator('[data-testid="ball"][data-player="Ada"]')).toHaveCount(1);
      await expect(page.locator('[data-testid="ball"][data-player="Grace"]')).toHaveCount(1);
      await expect(page.getByTestId('stroke-count')).toHaveText('0');
    }
    // Grace watches Ada's ball start rolling on her own screen (the broadcast replay).
    const adaOnGrace = grace.locator('[data-testid="ball"][data-player="Ada"]');
    const before = await adaOnGrace.getAttribute('data-x');
    await dragShot(ada, shot, {
      beforeRelease: async () => {
        // While the drag is held: the aim line and the power meter show the shot.
        await expect(ada.locator('.power')).toHaveClass(/visible/);
        const power = Number(
          await ada.locator('[data-testid="course"] .aim').getAttribute('data-power'),
        );
        expect(power).toBeCloseTo(shot.power, 2);
        if (hole === 0) await saveScreenshot(ada, 'game');
      },
    });
    await expect(ada.getByTestId('stroke-count')).toHaveText('1');
    await expect.poll(() => adaOnGrace.getAttribute('data-x')).not.toBe(before);
    await dragShot(grace, shot);
    await expect(grace.getByTestId('stroke-count')).toHaveText('1');
    if (hole === 0) {
      // Between holes the scoreboard opens (until the next hole starts), and the hole's
      // result arrives as a toast (which stays a few seconds).
      await expect(ada.getByTestId('scoreboard')).toBeVisible({ timeout: 10_000 });
      await expect(ada.getByTestId('toast').filter({ hasText: 'Hole 1 done' })).toBeVisible();
    }
  }

  const courseEnd = await referee.waitFor('courseEnd');
  for (const page of [ada, grace]) {
    await expect(page.getByTestId('final-results')).toBeVisible();
    await expect(page.getByTestId('scoreboard')).toBeVisible();
  }
  await expect(ada.getByTestId('rematch')).toBeVisible();
  await expect(grace.getByTestId('rematch')).toBeHidden();
  await saveScreenshot(ada, 'results');

  const adaBoard = await readScoreboard(ada);
  const graceBoard = await readScoreboard(grace);
  expect(graceBoard).toEqual(adaBoard);
  // The server's scoreboard, as the spectator received it, is what both pages show.
  const server_ = courseEnd.scoreboard;
  expect(adaBoard.par).toEqual(server_.holes.map((h) => h.par));
  expect(Object.keys(adaBoard.rows).sort()).toEqual(server_.rows.map((r) => r.name).sort());
  for (const row of server_.rows) {
    expect(adaBoard.rows[row.name]).toEqual({
      scores: row.scores,
      notes: row.scores.map(() => null),
      left: false,
      total: row.total,
      shownTotal: String(row.total),
    });
  }
  // Every shot was the computed hole in one: the drags aimed where they meant to.
  expect(server_.rows.map((r) => r.scores)).toEqual([
    [1, 1],
    [1, 1],
  ]);

  // Every replay in both browsers matched the server's simulation bit for bit: no page
  // snapped a ball, and the server counted no desync report.
  for (const page of [ada, grace]) {
    expect(await page.evaluate(() => document.body.dataset.desyncs ?? '0')).toBe('0');
  }
  const metrics = await (await fetch(`${server.url}/metrics`)).text();
  expect(metrics).toMatch(/^flagstick_replay_mismatches_total 0$/m);

  // Rematch: the host starts the same course again; both are back on hole 1.
  await ada.getByTestId('rematch').click();
  for (const page of [ada, grace]) {
    await expect(page.getByTestId('hole-number')).toHaveText(/^Hole 1\/2/);
    await expect(page.getByTestId('stroke-count')).toHaveText('0');
    await expect(page.getByTestId('final-results')).toBeHidden();
  }

  referee.close();
  expect(adaErrors).toEqual([]);
  expect(graceErrors).toEqual([]);
  await adaContext.close();
  await graceContext.close();
});

/** Opens the home page and returns it, for its screenshot. */
async function homeShot(page) {
  await page.goto('/');
  await expect(page.getByTestId('server-status')).toHaveText(/Server ok/);
  return page;
}
