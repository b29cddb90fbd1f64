/**
 * End to end: the addresses a player or a level designer types or is sent. A mistyped
 * share link opens the game and says there is no such room; a link to a room that has
 * ended says so too; a path that is no share link at all gets a "not found" page; and the
 * upload screen leads to the level guide and the hole template, both served by the server.
 */
import { test, expect, collectErrors } from './client-fixtures.js';

test('a mistyped share link opens the game and says there is no such room', async ({
  page,
  consoleErrors,
}) => {
  const res = await page.goto('/join/UNKNOWN');
  expect(res?.status()).toBe(200);
  await expect(page.locator('#screen-home')).toBeVisible();
  await expect(page.locator('#home-error')).toHaveText(
    /There is no room “UNKNOWN”: a room code is 6 letters and digits/,
  );
  // The typo is in the code field, to correct it by hand.
  await expect(page.getByTestId('join-code')).toHaveValue('UNKNOWN');
  expect(consoleErrors).toEqual([]);
});

test('a share link to a room that does not exist says so, with the code', async ({
  page,
  consoleErrors,
}) => {
  await page.goto('/join/ZZZZZZ');
  await expect(page.locator('#home-join-hint')).toHaveText(/Joining room ZZZZZZ/);
  await page.getByTestId('player-name').fill('Ada');
  await page.getByTestId('join-button').click();
  await expect(page.locator('#home-error')).toHaveText(/There is no room ZZZZZZ on this server/);
  await expect(page).toHaveURL(/\/$/);

  // With the name remembered from then on, the same link joins at once and is refused.
  await page.goto('/join/zzzzzz');
  await expect(page.locator('#home-error')).toHaveText(/There is no room ZZZZZZ on this server/);
  expect(consoleErrors).toEqual([]);
});

test('a path under /join/ that is no share link gets a "not found" page', async ({ page }) => {
  const errors = collectErrors(page);
  const res = await page.goto('/join/K7M2QX/extra');
  expect(res?.status()).toBe(404);
  await expect(page.locator('h1')).toHaveText('This is not a room link');
  await expect(page.locator('main')).toContainText('/join/K7M2QX/extra');
  await page.getByRole('link', { name: 'open Flagstick' }).click();
  await expect(page.locator('#screen-home')).toBeVisible();
  // Chromium reports the page's own 404; nothing else (a CSP violation, a missing style).
  expect(errors).toEqual([
    'Failed to load resource: the server responded with a status of 404 (Not Found)',
  ]);
});

test('the upload screen links the level guide and the hole template', async ({
  page,
  context,
  consoleErrors,
}) => {
  await page.goto('/#/upload');
  await expect(page.locator('#screen-upload')).toBeVisible();

  const [guide] = await Promise.all([
    context.waitForEvent('page'),
    page.getByTestId('guide-link').click(),
  ]);
  await guide.waitForLoadState();
  expect(new URL(guide.url()).pathname).toBe('/help/levels');
  await expect(guide.locator('h1')).toHaveText('Making holes for Flagstick');
  await expect(guide.locator('#quick-start')).toBeVisible();
  await expect(guide.locator('table').first()).toBeVisible();
  // The guide is styled by the server's stylesheet, and runs no script.
  expect(await guide.locator('script').count()).toBe(0);
  await expect
    .poll(() => guide.evaluate(() => getComputedStyle(document.querySelector('main')).maxWidth))
    .toBe('896px');
  await guide.close();

  const template = page.getByTestId('template-link');
  await expect(template).toHaveAttribute('download', '');
  const [download] = await Promise.all([page.waitForEvent('download'), template.click()]);
  expect(download.suggestedFilename()).toBe('flagstick-template.svg');
  const res = await page.request.get('/levels/template.svg');
  expect(res.headers()['content-disposition']).toBe(
    'attachment; filename="flagstick-template.svg"',
  );
  expect(await res.text()).toContain('inkscape:label="walls"');
  expect(consoleErrors).toEqual([]);
});
