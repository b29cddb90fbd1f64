/**
 * End to end, who is in the room (issue 11, the social flow), in two or three browsers
 * against the real server: everyone is told by name who disconnected, came back and left,
 * in announcements that stay off the course on a desktop and on a phone; nobody waits for
 * a player who stays away (their turns are skipped, and they score the cap, "absent"); and
 * players who left, or whose seat expired, keep their rows and scores, marked left, to the
 * final results.
 *
 * The server runs with short graces, as an operator may set them (docs/hosting.md): a
 * player away longer than 1.5 s is no longer waited for, and a seat is kept 4 s.
 */
import {
  test,
  expect,
  uploadFixture,
  holeInOne,
  holeOutFrom,
  shortPutt,
  dragShot,
  createRoom,
  pickHoles,
  joinByLink,
  ballPosition,
  openPlayer,
  announcements,
  expectAnnouncementsOffCourse,
  openScoreboard,
  closeScoreboard,
  leaveGame,
  readScoreboard,
  spectate,
  saveScreenshot,
  PHONE,
} from './client-fixtures.js';

test.use({ serverEnv: { TURN_RESUME_GRACE_MS: '1500', RECONNECT_GRACE_MS: '4000' } });

test('everyone is told by name who disconnected, came back and left, off the course on a desktop and a phone', async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-straight.svg');
  const ada = await openPlayer(browser);
  const grace = await openPlayer(browser);
  const lin = await openPlayer(browser, PHONE);
  const code = await createRoom(ada.page, 'Ada');
  await joinByLink(grace.page, code, 'Grace');
  await joinByLink(lin.page, code, 'Lin');
  await pickHoles(ada.page, [id]);
  await ada.page.getByTestId('start-game').click();
  for (const { page } of [ada, grace, lin]) await expect(page.getByTestId('course')).toBeVisible();

  // Grace reloads: her connection drops and comes back. The others are told both, by name,
  // one announcement each.
  await grace.page.reload();
  await expect(grace.page.getByTestId('course')).toBeVisible();
  for (const { page } of [ada, lin]) {
    await expect(announcements(page, 'Grace disconnected')).toHaveCount(1);
    await expect(announcements(page, 'Grace is back')).toHaveCount(1);
    await expect(announcements(page).last()).toHaveText('Grace is back');
    await expectAnnouncementsOffCourse(page);
  }
  await saveScreenshot(lin.page, 'announcement-back-phone');
  // Her own coming and going is not news to her.
  await expect(announcements(grace.page, /Grace (disconnected|is back)/)).toHaveCount(0);

  // Grace leaves for good.
  await leaveGame(grace.page);
  for (const { page } of [ada, lin]) {
    await expect(announcements(page, 'Grace left')).toHaveCount(1);
    await expect(announcements(page).last()).toHaveText('Grace left');
    await expectAnnouncementsOffCourse(page);
  }

  for (const p of [ada, grace, lin]) {
    expect(p.errors).toEqual([]);
    await p.context.close();
  }
});

test('nobody waits for a player who is away: their turns are skipped, and they score the cap, "absent"', async ({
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
  const maxStrokes = ada.page.getByTestId('option-max-strokes');
  await maxStrokes.fill('6');
  await maxStrokes.press('Tab');
  await expect(grace.page.getByTestId('option-max-strokes')).toHaveValue('6');
  await pickHoles(ada.page, [id]);
  await ada.page.getByTestId('start-game').click();
  await expect(ada.page.getByTestId('turn')).toHaveText(/Your turn/);
  await expect(grace.page.getByTestId('turn')).toHaveText('Ada’s turn');

  // Grace closes her tab during Ada's turn.
  await grace.page.close();
  await expect(announcements(ada.page, 'Grace disconnected')).toHaveCount(1);
  await expect(ada.page.locator('[data-testid="ball"][data-player="Grace"]')).toHaveClass(
    /offline/,
  );

  // Ada putts: the turn would be Grace's, but she is away, so it is Ada's again.
  await dragShot(ada.page, putt);
  await expect(ada.page.getByTestId('stroke-count')).toHaveText('1');
  await expect(ada.page.getByTestId('turn')).toHaveText(/Your turn/);
  const rest = await ballPosition(ada.page, 'Ada');
  // Ada holes out: every connected player is done, so the hole ends without Grace.
  await dragShot(ada.page, holeOutFrom('e2e-straight.svg', rest));
  await expect(ada.page.getByTestId('stroke-count')).toHaveText('2');

  const end = await referee.waitFor('courseEnd');
  const players = referee.messages.find((m) => m.type === 'holeStart').players;
  const idOf = (name) => players.find((p) => p.name === name).id;
  // The server never gave Grace a turn while she was away.
  const turns = referee.messages.filter((m) => m.type === 'turn').map((m) => m.playerId);
  expect(turns.length).toBeGreaterThanOrEqual(2);
  expect(turns.every((playerId) => playerId === idOf('Ada') || playerId === null)).toBe(true);
  const graceRow = end.scoreboard.rows.find((r) => r.name === 'Grace');
  expect(graceRow).toMatchObject({ scores: [6], statuses: ['absent'], left: false });

  // The scoreboard says so in Grace's row, in words.
  await expect(ada.page.getByTestId('final-results')).toBeVisible();
  const board = await readScoreboard(ada.page);
  expect(board.rows.Grace).toMatchObject({ scores: [6], notes: ['absent'], left: false });
  expect(board.rows.Ada).toMatchObject({ scores: [2], notes: [null] });
  await expect(
    ada.page.locator('[data-testid="scoreboard"] tr[data-player="Grace"] .status-note'),
  ).toBeVisible();

  referee.close();
  expect(ada.errors).toEqual([]);
  expect(grace.errors).toEqual([]);
  await ada.context.close();
  await grace.context.close();
});

test('players who left or whose seat expired keep their rows and scores, marked left, to the final results', async ({
  browser,
  server,
}) => {
  const ids = [
    await uploadFixture(server.url, 'e2e-straight.svg'),
    await uploadFixture(server.url, 'e2e-diagonal.svg'),
  ];
  const aces = [holeInOne('e2e-straight.svg'), holeInOne('e2e-diagonal.svg')];
  const ada = await openPlayer(browser);
  const grace = await openPlayer(browser);
  const lin = await openPlayer(browser);
  const code = await createRoom(ada.page, 'Ada');
  await joinByLink(grace.page, code, 'Grace');
  await joinByLink(lin.page, code, 'Lin');
  const referee = await spectate(server.url, code);
  await pickHoles(ada.page, ids);
  await ada.page.getByTestId('start-game').click();

  // Hole 1: Grace putts once and leaves. No hole has ended yet, and still her row stays.
  await dragShot(grace.page, shortPutt('e2e-straight.svg'));
  await expect(grace.page.getByTestId('stroke-count')).toHaveText('1');
  await leaveGame(grace.page);
  await expect(announcements(ada.page, 'Grace left')).toHaveCount(1);
  await openScoreboard(ada.page);
  const graceRow = ada.page.locator('[data-testid="scoreboard"] tr[data-player="Grace"]');
  await expect(graceRow.getByTestId('left-mark')).toHaveText('left');
  await expect(graceRow).toHaveAttribute('data-left', 'true');
  await closeScoreboard(ada.page);

  // Lin closes her tab and does not come back; Ada holes in one, and the hole ends
  // without Lin (absent), whose seat then expires.
  await lin.page.close();
  await expect(announcements(ada.page, 'Lin disconnected')).toHaveCount(1);
  await dragShot(ada.page, aces[0]);
  await expect(ada.page.getByTestId('scoreboard')).toBeVisible();
  await expect(announcements(ada.page, 'Lin left (did not come back)')).toHaveCount(1, {
    timeout: 10_000,
  });
  await openScoreboard(ada.page);
  const linRow = ada.page.locator('[data-testid="scoreboard"] tr[data-player="Lin"]');
  await expect(linRow.getByTestId('left-mark')).toBeVisible();
  await expect(linRow.locator('td[data-hole="0"]')).toHaveAttribute('data-score', '10');

  // Hole 2, to the end of the course: both rows are still there, marked, with their scores.
  await expect(ada.page.getByTestId('hole-number')).toHaveText(/^Hole 2\/2/);
  await closeScoreboard(ada.page);
  await dragShot(ada.page, aces[1]);
  await expect(ada.page.getByTestId('final-results')).toBeVisible();
  const board = await readScoreboard(ada.page);
  expect(board.rows).toEqual({
    Ada: { scores: [1, 1], notes: [null, null], left: false, total: 2, shownTotal: '2' },
    // Grace finished no hole: no total to show, rather than a 0 that reads as even par.
    Grace: { scores: [null, null], notes: [null, null], left: true, total: 0, shownTotal: '–' },
    Lin: { scores: [10, null], notes: ['absent', null], left: true, total: 10, shownTotal: '10' },
  });
  // Ranked after everyone who stayed, whatever their totals: Grace's 0 is no win.
  const order = await ada.page
    .locator('[data-testid="scoreboard"] tbody tr')
    .evaluateAll((rows) => rows.map((tr) => tr.getAttribute('data-player')));
  expect(order[0]).toBe('Ada');
  await expect(ada.page.getByTestId('final-results')).toContainText('Ada wins with 2');
  const finalLeft = ada.page.locator('[data-testid="final-results"] li[data-left="true"]');
  await expect(finalLeft).toHaveCount(2);
  await expect(finalLeft.filter({ hasText: 'Grace' })).toContainText('left');
  await expect(finalLeft.filter({ hasText: 'Grace' })).toContainText('Grace: no hole finished');
  await saveScreenshot(ada.page, 'results-with-left');

  // What the server decided, as the spectator read it.
  const end = await referee.waitFor('courseEnd');
  const rows = Object.fromEntries(end.scoreboard.rows.map((r) => [r.name, r]));
  expect(rows.Grace).toMatchObject({ left: true, scores: [null, null] });
  expect(rows.Lin).toMatchObject({ left: true, scores: [10, null] });
  expect(rows.Ada).toMatchObject({ left: false, rank: 1 });

  referee.close();
  for (const p of [ada, grace, lin]) {
    expect(p.errors).toEqual([]);
    await p.context.close();
  }
});
