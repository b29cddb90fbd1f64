/**
 * End to end: records, shared replays and the ghost (issue 17), in Chromium as people use
 * them. Two players finish a hole; the winner's toast names the new hole record; the
 * scoreboard's "Share replay" (pressed with Enter) copies the link; a third browser opens it
 * and the replay ends with every ball where the game ended it (the page checks each shot's
 * state hash); the lobby's records show the best of the two. Then "Race the record": a
 * player alone sees the record holder's ghost wait on the tee and roll once they shoot, and
 * a rematch in one stroke is their new personal best (their device's identity token).
 */
import {
  test,
  expect,
  collectErrors,
  fixture,
  holeInOne,
  holeOutFrom,
  shortPutt,
  dragShot,
  ballPosition,
  createRoom,
  joinByLink,
  pickHoles,
  openPlayer,
  saveScreenshot,
  withoutWebGL,
  DESKTOP,
  PHONE,
} from './client-fixtures.js';
import { readFileSync } from 'node:fs';
import { connect, ask } from '../integration/helpers/ws-client.js';

const HOLE = 'e2e-straight.svg';

/** The level id of the hole, uploaded once for the file's server. */
let levelId = '';

test.beforeAll(async ({ server }) => {
  // A copy of the hole of its own (a comment more: another id, the same physics), so that the
  // records of other specs on this worker's server are not this file's.
  const bytes = readFileSync(fixture(HOLE), 'utf8').replace('</svg>', '<!-- records --></svg>');
  const res = await fetch(`${server.url}/api/levels`, {
    method: 'POST',
    headers: { 'Content-Type': 'image/svg+xml' },
    body: bytes,
  });
  expect(res.status).toBe(201);
  levelId = (await res.json()).id;
});

/**
 * Where a player's ball ended, on their page, once nothing moves (holed balls fade but
 * keep their last position).
 */
const endOf = (page, name) => ballPosition(page, name);

test('two players finish a hole; its shared replay ends where the game did; the records show the best', async ({
  browser,
  server,
}) => {
  const permissions = ['clipboard-read', 'clipboard-write'];
  const adaContext = await withoutWebGL(
    await browser.newContext({ viewport: DESKTOP, permissions }),
  );
  const ada = await adaContext.newPage();
  const adaErrors = collectErrors(ada);
  const bob = await openPlayer(browser);

  const code = await createRoom(ada, 'Ada');
  await joinByLink(bob.page, code, 'Bob');
  await pickHoles(ada, [levelId]);
  // The lobby says the hole has no record yet.
  await expect(
    ada.locator(`[data-testid="course-records"] li[data-level-id="${levelId}"]`),
  ).toContainText('no record yet');
  await ada.getByTestId('start-game').focus();
  await ada.keyboard.press('Enter');

  // Ada aces it; Bob putts short, then holes out from where he rests.
  await dragShot(ada, holeInOne(HOLE));
  await dragShot(bob.page, shortPutt(HOLE));
  await expect(bob.page.getByTestId('stroke-count')).toHaveText('1');
  const rest = await ballPosition(bob.page, 'Bob');
  await dragShot(bob.page, holeOutFrom(HOLE, rest));

  // The hole's end: Ada's line in the toast names her record; the results list the replay.
  const toast = ada.getByTestId('toast').filter({ hasText: 'Hole 1 done' });
  await expect(toast.locator('[data-player="Ada"] [data-testid="record-badge"]')).toHaveText(
    'New hole record',
  );
  await expect(toast.locator('[data-player="Bob"] [data-testid="record-badge"]')).toHaveCount(0);
  await expect(ada.getByTestId('final-results')).toBeVisible({ timeout: 10_000 });
  const replays = ada.getByTestId('hole-replays');
  await expect(replays.locator('li.hole-replay')).toHaveCount(1);
  await expect(replays.getByTestId('record-news')).toHaveText('Ada: New hole record');
  const game = { Ada: await endOf(ada, 'Ada'), Bob: await endOf(ada, 'Bob') };
  await saveScreenshot(ada, 'records-results');

  // "Share replay", pressed with Enter, copies the link.
  const share = replays.getByTestId('share-replay');
  await share.focus();
  await ada.keyboard.press('Enter');
  await expect(share).toHaveText('Copied!');
  const link = await ada.evaluate(() => navigator.clipboard.readText());
  const replayId = await share.getAttribute('data-replay-id');
  expect(link).toBe(`${server.url}/replay/${replayId}`);

  // A third browser, on a phone, opens the link and plays it at 4x with the keyboard.
  const viewer = await openPlayer(browser, PHONE);
  await viewer.page.goto(link);
  const main = viewer.page.getByTestId('replay');
  await expect(main).toHaveAttribute('data-state', 'ready');
  await expect(viewer.page.getByTestId('course')).toBeVisible();
  await expect(viewer.page.getByTestId('replay-status')).toHaveAttribute('data-verified', 'true');
  await viewer.page.getByTestId('replay-speed').selectOption('4');
  await viewer.page.getByTestId('replay-play').focus();
  await viewer.page.keyboard.press('Enter');
  await expect(main).toHaveAttribute('data-state', 'playing');
  await expect(main).toHaveAttribute('data-state', 'ended', { timeout: 15_000 });
  for (const name of ['Ada', 'Bob']) {
    expect(await endOf(viewer.page, name)).toEqual(game[name]);
  }
  // The page shows the hole's records: the best of the two first, this replay marked.
  const allTime = viewer.page.locator('[data-testid="replay-records"] [data-period="allTime"] li');
  await expect(allTime).toHaveCount(2);
  await expect(allTime.first()).toHaveAttribute('data-player', 'Ada');
  await expect(allTime.first()).toHaveAttribute('data-strokes', '1');
  await expect(allTime.first()).toHaveClass(/current/);
  const strokes = viewer.page.getByTestId('replay-strokes');
  await expect(strokes.locator('li[data-player="Ada"]')).toHaveAttribute('data-strokes', '1');
  await expect(strokes.locator('li[data-player="Bob"]')).toHaveAttribute('data-strokes', '2');

  // The records: the best of the two, in the API and in the lobby (the host's "New course").
  const records = await (await fetch(`${server.url}/api/levels/${levelId}/records`)).json();
  expect(records.allTime.map((e) => [e.name, e.strokes, e.replayId])).toEqual([
    ['Ada', 1, replayId],
    ['Bob', 2, replayId],
  ]);
  await ada.getByTestId('back-to-lobby').focus();
  await ada.keyboard.press('Enter');
  const row = ada.locator(`[data-testid="course-records"] li[data-level-id="${levelId}"]`);
  await expect(row).toHaveAttribute('data-record', '1');
  await expect(row).toContainText('Ada, 1 stroke');
  await expect(row.getByRole('link', { name: 'watch' })).toHaveAttribute(
    'href',
    `/replay/${replayId}`,
  );
  await saveScreenshot(ada, 'records-lobby', { fullPage: true });

  expect(adaErrors).toEqual([]);
  expect(bob.errors).toEqual([]);
  expect(viewer.errors).toEqual([]);
  await Promise.all([adaContext.close(), bob.context.close(), viewer.context.close()]);
});

/**
 * A hole in one over the protocol, so that the hole has a record whatever ran before.
 * @param {string} url
 */
async function aceOverProtocol(url) {
  const ace = await connect(url, { origin: url });
  try {
    await ask(ace, { type: 'create', name: 'Ace' }, 'welcome');
    await ask(ace, { type: 'configure', course: { holes: [levelId] } }, 'options');
    await ask(ace, { type: 'start' }, 'holeStart');
    const { dirX, dirY, power } = holeInOne(HOLE);
    ace.send({ type: 'shot', vx: dirX * power, vy: dirY * power });
    const end = await ace.next('holeEnd', () => true, 15_000);
    expect(end.results).toEqual([{ playerId: 'p1', strokes: 1, status: 'holed' }]);
  } finally {
    ace.close();
  }
}

test("race the record: the holder's ghost waits on the tee, rolls once you shoot; a better rematch is a personal best", async ({
  browser,
  server,
}) => {
  await aceOverProtocol(server.url);
  const cy = await openPlayer(browser);
  const page = cy.page;
  await createRoom(page, 'Cy');
  await pickHoles(page, [levelId]);
  const race = page.getByTestId('option-race-record');
  await race.focus();
  await page.keyboard.press('Space');
  await expect(race).toBeChecked();
  await page.getByTestId('start-game').click();

  // The ghost is the record holder's ball (an ace: Ace's, or Ada's of the test before, the
  // earlier keeping the record), on the tee until Cy shoots.
  const ghost = page.getByTestId('ghost-ball');
  await expect(ghost).toHaveCount(1, { timeout: 10_000 });
  await expect(ghost).toHaveAttribute('aria-label', /'s record \(1\)$/);
  await expect(page.getByTestId('ball')).toHaveCount(1); // the ghost is not a player's ball
  const tee = { x: await ghost.getAttribute('data-x'), y: await ghost.getAttribute('data-y') };
  await page.waitForTimeout(600);
  expect(await ghost.getAttribute('data-x')).toBe(tee.x); // still waiting
  await dragShot(page, shortPutt(HOLE));
  await expect.poll(() => ghost.getAttribute('data-x')).not.toBe(tee.x);
  await saveScreenshot(page, 'records-ghost'); // the ghost rolling
  await expect(ghost).toHaveClass(/holed/, { timeout: 10_000 });
  const rest = await ballPosition(page, 'Cy');
  await dragShot(page, holeOutFrom(HOLE, rest));
  await expect(page.getByTestId('final-results')).toBeVisible({ timeout: 10_000 });
  // Two strokes: no record, and a first finish is no personal best.
  await expect(page.getByTestId('record-news')).toHaveCount(0);

  // The rematch in one: Cy's device knows its best was two.
  await page.getByTestId('rematch').click();
  await expect(page.getByTestId('stroke-count')).toHaveText('0');
  await dragShot(page, holeInOne(HOLE));
  await expect(page.getByTestId('final-results')).toBeVisible({ timeout: 10_000 });
  await expect(page.getByTestId('record-news')).toHaveText('Cy: New personal best');
  const toast = page.getByTestId('toast').filter({ hasText: 'Hole 1 done' });
  await expect(toast.getByTestId('record-badge')).toHaveText('New personal best');
  expect(cy.errors).toEqual([]);
  await cy.context.close();
});
