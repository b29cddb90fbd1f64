/**
 * End to end (issue 14, "The designer's loop"): on the upload screen a designer checks a
 * hole without publishing it (nothing appears in the list), publishes it, replaces it with a
 * new version (the lobby's card shows v2, the new name and the new artwork) and deletes it,
 * by keyboard. A second browser, without the edit token this one kept, is shown no edit
 * controls, and the server refuses its replace with 403.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  test,
  expect,
  fixture,
  createRoom,
  openPlayer,
  saveScreenshot,
  DESKTOP,
  SCREENSHOTS,
} from './client-fixtures.js';

const FIRST = readFileSync(fixture('custom-inkscape.svg'), 'utf8');
/** Its second version: renamed, on a blue green. */
const SECOND = FIRST.replace('>Banana Bend</title>', '>Banana Split</title>').replace(
  'fill:#3b9150',
  'fill:#2f5fa0',
);

/**
 * Presses Enter on a button that opens the file picker, and chooses a file in it.
 * @param {import('@playwright/test').Page} page
 * @param {import('@playwright/test').Locator} button
 * @param {{ name: string, text: string }} file
 */
async function chooseWith(page, button, { name, text }) {
  const chooser = page.waitForEvent('filechooser');
  await button.focus();
  await page.keyboard.press('Enter');
  await (await chooser).setFiles({ name, mimeType: 'image/svg+xml', buffer: Buffer.from(text) });
}

/** Uploads the server listed before this file's test: other spec files share the server. */
let before = new Set();

/**
 * The uploads the server lists now that it did not list before the test began.
 * @param {string} baseUrl
 */
async function uploadsListed(baseUrl) {
  const { levels } = await (await fetch(`${baseUrl}/api/levels`)).json();
  return levels.filter((/** @type {any} */ l) => !l.builtin && !before.has(l.id));
}

/** "v2 · 22 Dec 2026" for today, as the page shows it. */
function label(version) {
  const months = 'Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec'.split(' ');
  const now = new Date();
  return `v${version} · ${now.getDate()} ${months[now.getMonth()]} ${now.getFullYear()}`;
}

test('check only, upload, replace and delete a hole; another browser cannot edit it', async ({
  page,
  browser,
  server,
  consoleErrors,
}) => {
  before = new Set((await uploadsListed(server.url)).map((/** @type {any} */ l) => l.id));
  await page.setViewportSize(DESKTOP);
  await createRoom(page, 'Ada');
  await page.locator('#lobby-upload-link').focus();
  await page.keyboard.press('Enter');
  await expect(page.locator('#screen-upload')).toBeVisible();
  const status = page.locator('#upload-status');
  // Nothing uploaded from this browser yet: no edit controls.
  await expect(page.locator('#my-holes')).toBeHidden();

  // Check only: the server checks it, and nothing is stored.
  await chooseWith(page, page.getByTestId('upload-check-only'), {
    name: 'banana.svg',
    text: FIRST,
  });
  await expect(status).toHaveText(
    '“Banana Bend” (par 3) passes every check on the server. Nothing was published.',
  );
  await expect(page.getByTestId('upload-errors').locator('li')).toHaveText(['No problems found.']);
  await expect(page.getByTestId('upload-publish')).toBeVisible();
  expect(await uploadsListed(server.url)).toEqual([]);
  await saveScreenshot(page, 'upload-check-only');

  // Publish what was checked.
  await page.getByTestId('upload-publish').focus();
  await page.keyboard.press('Enter');
  await expect(status).toHaveText(/^Uploaded “Banana Bend” \(par 3\)\. It is in the course picker/);
  const [level] = await uploadsListed(server.url);
  expect(level).toMatchObject({ name: 'Banana Bend', version: 1, versionId: level.id });
  // The edit token is kept in this browser, under the level's id, and never shown.
  const token = await page.evaluate((id) => localStorage.getItem(`flagstick.edit.${id}`), level.id);
  expect(token).toMatch(/^[A-Za-z0-9_-]{43}$/);
  await expect(page.locator('body')).not.toContainText(/** @type {string} */ (token));
  const mine = page.getByTestId('my-holes').locator(`li[data-level-id="${level.id}"]`);
  await expect(mine.locator('.hole-name')).toHaveText('Banana Bend');
  await expect(mine.getByTestId('hole-version')).toHaveText(label(1));

  // Replace: a new version under the same id.
  await chooseWith(page, mine.getByRole('button', { name: 'Replace Banana Bend' }), {
    name: 'banana-2.svg',
    text: SECOND,
  });
  await expect(status).toHaveText(
    /^Replaced “Banana Bend” with “Banana Split” \(par 3\): it is version 2 now\./,
  );
  const replaced = page.getByTestId('my-holes').locator(`li[data-level-id="${level.id}"]`);
  await expect(replaced.getByTestId('hole-version')).toHaveText(label(2));
  await expect(replaced.locator('.hole-name')).toHaveText('Banana Split');
  await saveScreenshot(page, 'upload-your-holes', { fullPage: true });

  // The lobby's card is the same level at version 2: new name, date, version and artwork.
  await page.locator('#upload-to-lobby').focus();
  await page.keyboard.press('Enter');
  const card = page.getByTestId('course-picker').locator(`[data-level-id="${level.id}"]`);
  await expect(card).toHaveCount(1);
  await expect(card.locator('.hole-name')).toHaveText('Banana Split');
  await expect(card.getByTestId('hole-version')).toHaveText(label(2));
  await expect(card.locator('img')).toHaveAttribute('src', `/api/levels/${level.id}-v2/svg`);
  const thumb = card.locator('img');
  await expect.poll(() => thumb.evaluate((img) => img.complete && img.naturalWidth > 0)).toBe(true);
  // Each version's artwork is its own: the card shows the new one, the old address the old.
  const artwork = async (address) =>
    (await fetch(`${server.url}/api/levels/${address}/svg`)).text();
  expect(await artwork(`${level.id}-v2`)).toContain('#2f5fa0');
  expect(await artwork(level.id)).toContain('#3b9150');
  // The lobby draws its cards afresh each time it renders (the room changes, the list of holes
  // comes back): a card replaced in between is scrolled to once it is drawn again.
  await expect(async () => card.scrollIntoViewIfNeeded({ timeout: 1000 })).toPass();
  await page.screenshot({
    path: join(SCREENSHOTS, 'lobby-hole-version.png'),
    animations: 'disabled',
  });

  // Another browser, without the token: the card shows v2, and there are no edit controls.
  const other = await openPlayer(browser);
  try {
    await other.page.goto('/#/upload');
    await expect(other.page.locator('#screen-upload')).toBeVisible();
    await other.page.waitForLoadState('networkidle');
    await expect(other.page.locator('#my-holes')).toBeHidden();
    await expect(other.page.getByRole('button', { name: /^Replace / })).toHaveCount(0);
    await expect(other.page.getByRole('button', { name: /^Delete / })).toHaveCount(0);
    // Its replace and delete straight to the API, without the token or with a wrong one: 403.
    const refused = await other.page.evaluate(
      async ({ id, svg }) => {
        const put = (headers) =>
          fetch(`/api/levels/${id}`, {
            method: 'PUT',
            headers: { 'Content-Type': 'image/svg+xml', ...headers },
            body: svg,
          }).then(async (res) => [res.status, (await res.json()).error.code]);
        return [
          await put({}),
          await put({ Authorization: `Bearer ${'x'.repeat(43)}` }),
          await fetch(`/api/levels/${id}`, { method: 'DELETE' }).then(async (res) => [
            res.status,
            (await res.json()).error.code,
          ]),
        ];
      },
      { id: level.id, svg: FIRST },
    );
    expect(refused).toEqual([
      [403, 'EDIT_TOKEN_MISSING'],
      [403, 'EDIT_TOKEN_WRONG'],
      [403, 'EDIT_TOKEN_MISSING'],
    ]);
    expect(other.errors.filter((e) => !/status of 403/.test(e))).toEqual([]);
  } finally {
    await other.context.close();
  }
  expect((await uploadsListed(server.url)).map((l) => [l.name, l.version])).toEqual([
    ['Banana Split', 2],
  ]);

  // Delete: asked first (the safe button has the focus), then gone.
  await page.locator('#lobby-upload-link').focus();
  await page.keyboard.press('Enter');
  const row = page.getByTestId('my-holes').locator(`li[data-level-id="${level.id}"]`);
  await row.getByRole('button', { name: 'Delete Banana Split' }).focus();
  await page.keyboard.press('Enter');
  const dialog = page.getByTestId('delete-confirm');
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText('Delete “Banana Split” for good?');
  await expect(page.locator('#delete-confirm-no')).toBeFocused();
  await saveScreenshot(page, 'upload-delete-confirm', { fullPage: true });
  await page.keyboard.press('Tab');
  await expect(page.locator('#delete-confirm-yes')).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(status).toHaveText('Deleted “Banana Split”. It is gone from the course picker.');
  await expect(page.locator('#my-holes')).toBeHidden();
  expect(
    await page.evaluate((id) => localStorage.getItem(`flagstick.edit.${id}`), level.id),
  ).toBeNull();
  expect(await uploadsListed(server.url)).toEqual([]);
  await page.locator('#upload-back').focus();
  await page.keyboard.press('Enter');
  await expect(page.getByTestId('course-picker')).toBeVisible();
  await expect(
    page.getByTestId('course-picker').locator(`[data-level-id="${level.id}"]`),
  ).toHaveCount(0);
  // No upload is left but those other spec files made (none when this file runs alone).
  await expect(page.locator('#uploads-empty')).toBeVisible({ visible: before.size === 0 });
  expect(consoleErrors).toEqual([]);
});
