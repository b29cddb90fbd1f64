/**
 * End to end, the social flow as new players meet it (issue 11), in two or three browsers
 * against the real server: a share link joins with Enter and never makes a new room; a
 * hole-out is named for everyone with its score, the big ones bigger; leaving a course
 * being played asks first, by keyboard, while the lobby and the results leave at once; a
 * player scored by the hole time limit reads "out of time" in the scoreboard row itself.
 * Who disconnected, came back or left, and absent players: client-presence.spec.js.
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
  readScoreboard,
  spectate,
  saveScreenshot,
  PHONE,
} from './client-fixtures.js';

/**
 * Rooms the server has created, from /metrics: a count that only grows, so that rooms of
 * other tests closing meanwhile do not change it (the open-rooms gauge would).
 */
async function roomsCreated(baseUrl) {
  const text = await (await fetch(`${baseUrl}/metrics`)).text();
  const match = /^flagstick_rooms_created_total (\d+)$/m.exec(text);
  if (!match) throw new Error('no flagstick_rooms_created_total in /metrics');
  return Number(match[1]);
}

test('a share link joins its room with Enter, as does a code typed on the home screen; no new room is made', async ({
  browser,
  server,
}) => {
  const ada = await openPlayer(browser);
  const grace = await openPlayer(browser);
  const lin = await openPlayer(browser);
  const code = await createRoom(ada.page, 'Ada');
  const rooms = await roomsCreated(server.url);

  // Grace opens the link: the code is filled in, the name field has the focus; she types
  // her name and presses Enter (the form's first button is "Create room").
  await grace.page.goto(`/join/${code}`);
  await expect(grace.page.getByTestId('join-code')).toHaveValue(code);
  await expect(grace.page.locator('#home-join-hint')).toHaveText(/press Enter/);
  await expect(grace.page.getByTestId('player-name')).toBeFocused();
  await grace.page.keyboard.type('Grace');
  await grace.page.keyboard.press('Enter');
  await expect(grace.page.getByTestId('room-code')).toHaveText(code);
  await expect(grace.page).toHaveURL(new RegExp(`/join/${code}$`));

  // Lin was told the code: on the home screen she types it, then her name, and presses
  // Enter in the name field; it joins the room typed in, whichever field has the focus.
  await lin.page.goto('/');
  await lin.page.getByTestId('join-code').fill(code.toLowerCase());
  await lin.page.getByTestId('player-name').fill('Lin');
  await lin.page.getByTestId('player-name').press('Enter');
  await expect(lin.page.getByTestId('room-code')).toHaveText(code);

  for (const { page } of [ada, grace, lin]) {
    await expect(page.getByTestId('player-list').locator('li')).toHaveCount(3);
  }
  expect(await roomsCreated(server.url)).toBe(rooms);

  // With no code typed, Enter in the name field still creates a room of one's own.
  const solo = await openPlayer(browser);
  await solo.page.goto('/');
  await solo.page.getByTestId('player-name').fill('Solo');
  await solo.page.getByTestId('player-name').press('Enter');
  await expect(solo.page.getByTestId('room-code')).not.toHaveText(code);
  await expect(solo.page.getByTestId('room-code')).toHaveText(/^[2-9A-HJKMNP-TV-Z]{6}$/);
  expect(await roomsCreated(server.url)).toBe(rooms + 1);

  for (const p of [ada, grace, lin, solo]) {
    expect(p.errors).toEqual([]);
    await p.context.close();
  }
});

test('holing out is announced to everyone by name with the score; a hole in one is big, a birdie is not', async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-diagonal.svg');
  const ace = holeInOne('e2e-diagonal.svg');
  const putt = shortPutt('e2e-diagonal.svg');
  const ada = await openPlayer(browser);
  const grace = await openPlayer(browser, PHONE);
  const code = await createRoom(ada.page, 'Ada');
  await joinByLink(grace.page, code, 'Grace');
  await pickHoles(ada.page, [id]);
  await ada.page.getByTestId('start-game').click();

  // Ada: a hole in one on a par 3. Both read it, named, and bigger than the rest.
  await dragShot(ada.page, ace);
  for (const { page } of [ada, grace]) {
    const said = announcements(page, 'Ada: hole in one!');
    await expect(said).toHaveCount(1);
    await expect(said).toHaveClass(/\bbig\b/);
    await expect(said).toHaveAttribute('data-kind', 'holed');
    await expectAnnouncementsOffCourse(page);
  }
  await saveScreenshot(ada.page, 'announcement-ace-desktop');
  await saveScreenshot(grace.page, 'announcement-ace-phone');
  // The hole clock's toast names her too: nobody reads "Someone".
  await expect(grace.page.getByTestId('toast').filter({ hasText: /s left to finish/ })).toHaveText(
    /^Ada holed out: \d+ s left to finish\.$/,
  );

  // Grace: short, then in from where her ball rests: 2 on a par 3, a birdie.
  await dragShot(grace.page, putt);
  await expect(grace.page.getByTestId('stroke-count')).toHaveText('1');
  const rest = await ballPosition(grace.page, 'Grace');
  await dragShot(grace.page, holeOutFrom('e2e-diagonal.svg', rest));
  for (const { page } of [ada, grace]) {
    const said = announcements(page, 'Grace: birdie');
    await expect(said).toHaveCount(1);
    await expect(said).not.toHaveClass(/\bbig\b/);
    await expectAnnouncementsOffCourse(page);
  }
  // The two weigh differently on screen, not only in their class.
  const size = (page, text) =>
    announcements(page, text).evaluate((el) => parseFloat(getComputedStyle(el).fontSize));
  expect(await size(ada.page, 'Ada: hole in one!')).toBeGreaterThan(
    await size(ada.page, 'Grace: birdie'),
  );
  await expect(ada.page.getByTestId('final-results')).toBeVisible();

  for (const p of [ada, grace]) {
    expect(p.errors).toEqual([]);
    await p.context.close();
  }
});

test('leaving a course being played asks first, by keyboard; the lobby and the results leave at once', async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-straight.svg');
  const ace = holeInOne('e2e-straight.svg');
  const ada = await openPlayer(browser);
  const grace = await openPlayer(browser);
  const code = await createRoom(ada.page, 'Ada');
  await joinByLink(grace.page, code, 'Grace');

  // In the lobby "Leave" leaves at once: nothing is lost there.
  await expect(ada.page.getByTestId('player-list').locator('li')).toHaveCount(2);
  await grace.page.locator('#leave-room').focus();
  await grace.page.keyboard.press('Enter');
  await expect(grace.page.locator('#screen-home')).toBeVisible();
  await expect(ada.page.getByTestId('player-list').locator('li')).toHaveCount(1);
  await expect(
    ada.page.locator('#lobby-announcements [data-testid="announcement"]', {
      hasText: 'Grace left',
    }),
  ).toBeVisible();

  // Her browser knows her name now: the link joins at once.
  await grace.page.goto(`/join/${code}`);
  await expect(grace.page.getByTestId('room-code')).toHaveText(code);
  await pickHoles(ada.page, [id]);
  await ada.page.getByTestId('start-game').click();
  await expect(grace.page.getByTestId('course')).toBeVisible();

  // During the hole: Enter on "Leave room" asks; the focus moves into the question, on
  // "Keep playing"; Escape takes the question back, and nothing happened.
  await openScoreboard(grace.page);
  const leave = grace.page.getByTestId('leave-game');
  const confirm = grace.page.getByTestId('confirm-leave');
  await leave.focus();
  await grace.page.keyboard.press('Enter');
  await expect(confirm).toBeVisible();
  await expect(confirm).toHaveAttribute('role', 'alertdialog');
  await expect(grace.page.getByTestId('confirm-leave-cancel')).toBeFocused();
  await expect(confirm).toContainText('Leave the game?');
  await saveScreenshot(grace.page, 'confirm-leave-desktop');
  await grace.page.setViewportSize(PHONE);
  await expect(confirm).toBeInViewport();
  await expect(grace.page.getByTestId('confirm-leave-confirm')).toBeInViewport();
  await saveScreenshot(grace.page, 'confirm-leave-phone');
  await grace.page.keyboard.press('Escape');
  await expect(confirm).toBeHidden();
  await expect(leave).toBeFocused();
  // Only the question went away: the scoreboard stays open, and Grace is still playing.
  await expect(grace.page.getByTestId('scoreboard')).toBeVisible();
  await expect(grace.page.locator('#screen-game')).toBeVisible();
  await expect(announcements(ada.page, 'Grace')).toHaveCount(0);

  // "Keep playing" by keyboard also takes it back; Tab stays between the two buttons.
  await grace.page.keyboard.press('Enter');
  await expect(grace.page.getByTestId('confirm-leave-cancel')).toBeFocused();
  await grace.page.keyboard.press('Tab');
  await expect(grace.page.getByTestId('confirm-leave-confirm')).toBeFocused();
  await grace.page.keyboard.press('Tab');
  await expect(grace.page.getByTestId('confirm-leave-cancel')).toBeFocused();
  await grace.page.keyboard.press('Enter');
  await expect(confirm).toBeHidden();
  await expect(grace.page.locator('#screen-game')).toBeVisible();

  // Enter on "Leave the game" leaves: Grace is home, Ada is told.
  await leave.focus();
  await grace.page.keyboard.press('Enter');
  await grace.page.keyboard.press('Tab');
  await expect(grace.page.getByTestId('confirm-leave-confirm')).toBeFocused();
  await grace.page.keyboard.press('Enter');
  await expect(grace.page.locator('#screen-home')).toBeVisible();
  await expect(grace.page).toHaveURL(/\/$/);
  await expect(announcements(ada.page, 'Grace left')).toHaveCount(1);

  // On the final results there is nothing left to lose: Leave leaves at once.
  await dragShot(ada.page, ace);
  await expect(ada.page.getByTestId('final-results')).toBeVisible();
  await ada.page.getByTestId('leave-game').focus();
  await ada.page.keyboard.press('Enter');
  await expect(ada.page.locator('#screen-home')).toBeVisible();

  for (const p of [ada, grace]) {
    expect(p.errors).toEqual([]);
    await p.context.close();
  }
});

test('a player the hole time limit scored reads "out of time" in the scoreboard row itself', async ({
  browser,
  server,
}) => {
  const id = await uploadFixture(server.url, 'e2e-straight.svg');
  const ace = holeInOne('e2e-straight.svg');
  const ada = await openPlayer(browser);
  const grace = await openPlayer(browser);
  const code = await createRoom(ada.page, 'Ada');
  await joinByLink(grace.page, code, 'Grace');
  const referee = await spectate(server.url, code);

  // The host gives the others 2 s once someone holes out, and 6 strokes at most.
  for (const [testId, value] of [
    ['option-time-limit', '2'],
    ['option-max-strokes', '6'],
  ]) {
    const field = ada.page.getByTestId(testId);
    await field.fill(value);
    await field.press('Tab');
    await expect(grace.page.getByTestId(testId)).toHaveValue(value);
  }
  await pickHoles(ada.page, [id]);
  await ada.page.getByTestId('start-game').click();

  await dragShot(ada.page, ace);
  // Grace never shoots; the clock runs out and the hole ends without her.
  const end = await referee.waitFor('holeEnd');
  expect(end.results).toEqual(
    expect.arrayContaining([expect.objectContaining({ strokes: 6, status: 'timeout' })]),
  );
  for (const { page } of [ada, grace]) {
    await expect(page.getByTestId('scoreboard')).toBeVisible();
    const row = page.locator('[data-testid="scoreboard"] tr[data-player="Grace"]');
    // In the row, in words, not only in a tooltip.
    await expect(row.locator('td[data-hole="0"] .status-note')).toHaveText('out of time');
    await expect(row.locator('td[data-hole="0"] .status-note')).toBeVisible();
    const board = await readScoreboard(page);
    expect(board.rows.Grace).toMatchObject({ scores: [6], notes: ['out of time'], total: 6 });
    expect(board.rows.Ada).toMatchObject({ scores: [1], notes: [null], total: 1 });
  }
  await saveScreenshot(grace.page, 'scoreboard-out-of-time');

  referee.close();
  for (const p of [ada, grace]) {
    expect(p.errors).toEqual([]);
    await p.context.close();
  }
});
