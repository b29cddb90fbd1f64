/**
 * End to end: uploading holes through the client. A custom Inkscape hole is checked in
 * the browser, accepted by the server, appears in the course picker with its thumbnail,
 * and is played. A hostile hole (a script, event handlers, a javascript: link, an
 * external image) runs nothing anywhere it is shown, and every removal is reported next
 * to the element it names.
 */
import { readFileSync } from 'node:fs';
import {
  test,
  expect,
  collectErrors,
  fixture,
  holeInOne,
  dragShot,
  createRoom,
  saveScreenshot,
} from './client-fixtures.js';

test('a custom Inkscape hole is uploaded, appears in the picker and is played', async ({
  page,
  consoleErrors,
}) => {
  await page.setViewportSize({ width: 1000, height: 650 });
  await createRoom(page, 'Ada');
  await page.locator('#lobby-upload-link').click();
  await expect(page.locator('#screen-upload')).toBeVisible();
  await page.getByTestId('upload-input').setInputFiles(fixture('custom-inkscape.svg'));
  await expect(page.locator('#upload-status')).toHaveText(/Uploaded “Banana Bend” \(par 3\)/);
  // The preview shows the artwork and says there is nothing to fix.
  await expect(page.getByTestId('upload-preview').locator('svg')).toBeVisible();
  await expect(page.getByTestId('upload-errors').locator('li')).toHaveText(['No problems found.']);

  await page.locator('#upload-to-lobby').click();
  const card = page.getByTestId('course-picker').locator('[data-level-name="Banana Bend"]');
  await expect(card).toBeVisible();
  // The thumbnail is the server's sanitized artwork, and it loaded.
  const thumb = card.locator('img');
  await expect.poll(() => thumb.evaluate((img) => img.complete && img.naturalWidth > 0)).toBe(true);
  await card.click();
  await expect(card).toHaveAttribute('aria-pressed', 'true');
  await page.getByTestId('start-game').click();

  await expect(page.getByTestId('course')).toBeVisible();
  await expect(page.getByTestId('hole-number')).toHaveText(/^Hole 1\/1 · Banana Bend/);
  // The walls drawn are the physics geometry: the outer box, the curve and the arc.
  const wallPath = await page.locator('[data-testid="course"] .wall').getAttribute('d');
  expect((wallPath ?? '').split('M').length - 1).toBeGreaterThan(8);
  await dragShot(page, holeInOne('custom-inkscape.svg'));
  await expect(page.getByTestId('final-results')).toBeVisible();
  await expect(page.getByTestId('final-results')).toContainText('Ada wins with 1');
  // "New course" takes the host back to the lobby to pick another one.
  await page.getByTestId('back-to-lobby').click();
  await expect(page.getByTestId('course-picker')).toBeVisible();
  await expect(page.getByTestId('start-game')).toHaveText('Start the course');
  expect(consoleErrors).toEqual([]);
});

test('a hostile hole runs no script anywhere, and each removal is shown by its element', async ({
  page,
}) => {
  const errors = collectErrors(page); // also fails on any alert/confirm/prompt
  await page.setViewportSize({ width: 1000, height: 650 });
  await page.goto('/#/upload');
  await expect(page.locator('#screen-upload')).toBeVisible();
  await page.getByTestId('upload-input').setInputFiles(fixture('hostile.svg'));

  const problems = page.getByTestId('upload-errors').locator('li');
  await expect(problems.filter({ hasText: 'A <script> element was removed' })).toHaveCount(1);
  await expect(problems.filter({ hasText: 'onload' })).toHaveCount(1);
  await expect(problems.filter({ hasText: 'javascript:' })).toHaveCount(1);
  await expect(page.locator('#upload-problems li[data-code="SCRIPT_REMOVED"]')).toHaveAttribute(
    'data-element',
    'evil-script',
  );
  // Problems whose element is still drawn are marked next to it in the preview.
  const preview = page.getByTestId('upload-preview');
  await expect(preview.locator('.preview-marker[data-element="evil-link"]')).toHaveCount(1);
  await expect(preview.locator('.preview-marker[data-element="border"]')).toHaveCount(1);
  await expect(preview.locator('.preview-marker[data-element="tee"]')).toHaveCount(1);
  // The preview holds nothing that could run or fetch.
  const dangerous = await preview.evaluate((root) => {
    const found = [];
    for (const el of root.querySelectorAll('*')) {
      if (['script', 'foreignObject', 'iframe', 'object', 'embed'].includes(el.localName)) {
        found.push(el.localName);
      }
      for (const attr of el.attributes) {
        if (/^on/i.test(attr.name)) found.push(`${el.localName}@${attr.name}`);
        if (/^\s*javascript:/i.test(attr.value)) found.push(`${el.localName}@${attr.name}=js`);
        if (/^\s*https?:/i.test(attr.value) && /href$/i.test(attr.name)) found.push('external');
      }
    }
    return found;
  });
  expect(dangerous).toEqual([]);

  // The stripped hole is playable; hovering and clicking where the handlers were does nothing.
  await expect(page.locator('#upload-status')).toHaveText(/Uploaded “Hostile”/);
  // The link's bait sits in the middle of the hole: clicking it (and hovering where the
  // tee's handler was) does nothing.
  await preview.locator('.preview-box').click();
  await preview.locator('.preview-box').hover({ position: { x: 10, y: 10 } });
  await page.goto('/');
  await page.getByTestId('player-name').fill('Mallory');
  await page.getByTestId('create-room').click();
  const card = page.getByTestId('course-picker').locator('[data-level-name="Hostile"]');
  await card.click();
  await page.getByTestId('start-game').click();
  await expect(page.getByTestId('course')).toBeVisible();
  await expect(page.getByTestId('course').locator('image.artwork')).toHaveAttribute(
    'href',
    /\/svg$/,
  );
  await page.getByTestId('course').hover();
  await page.waitForTimeout(300);
  expect(errors).toEqual([]);
});

test('a hole with mistakes, dropped on the page, shows each error by its element and is not uploaded', async ({
  page,
  server,
  consoleErrors,
}) => {
  await page.setViewportSize({ width: 1000, height: 650 });
  await page.goto('/#/upload');
  const text = readFileSync(fixture('broken.svg'), 'utf8');
  const dataTransfer = await page.evaluateHandle((svg) => {
    const transfer = new DataTransfer();
    transfer.items.add(new File([svg], 'broken.svg', { type: 'image/svg+xml' }));
    return transfer;
  }, text);
  await page.dispatchEvent('#drop-zone', 'dragenter', { dataTransfer });
  await expect(page.locator('#drop-zone')).toHaveClass(/dragging/);
  await page.dispatchEvent('#drop-zone', 'dragover', { dataTransfer });
  await page.dispatchEvent('#drop-zone', 'drop', { dataTransfer });
  await expect(page.locator('#drop-zone')).not.toHaveClass(/dragging/);

  await expect(page.locator('#upload-status')).toHaveText(/2 problems to fix in broken\.svg/);
  const problems = page.getByTestId('upload-errors').locator('li.error');
  await expect(problems).toHaveCount(2);
  await expect(problems.nth(0)).toHaveAttribute('data-code', 'TEXT_IN_GAMEPLAY');
  await expect(problems.nth(0)).toContainText('Path > Object to Path');
  await expect(problems.nth(1)).toHaveAttribute('data-code', 'LAYER_MISSING');
  // Each marker is drawn next to its element: the text's marker at the text, the missing
  // layer's (which names the document) around the whole hole.
  const preview = page.getByTestId('upload-preview');
  const textMarker = preview.locator('.preview-marker[data-element="label"]');
  await expect(textMarker).toHaveAttribute('data-number', '1');
  const outline = await preview.locator('.preview-highlight[data-element="label"]').boundingBox();
  const overlay = await preview.locator('.preview-overlay').boundingBox();
  if (!outline || !overlay) throw new Error('no marker outline drawn');
  // The text sits at x 200..260, y 140..165 of a 300 x 200 hole.
  expect((outline.x - overlay.x) / overlay.width).toBeGreaterThan(0.6);
  expect((outline.y - overlay.y) / overlay.height).toBeGreaterThan(0.6);
  await expect(preview.locator('.preview-marker[data-element="svg1"]')).toHaveCount(1);
  await expect(page.locator('#upload-done')).toBeHidden();
  await saveScreenshot(page, 'upload');

  const listed = await (await fetch(`${server.url}/api/levels`)).json();
  expect(listed.levels.map((level) => level.name)).not.toContain('Oops');
  expect(consoleErrors).toEqual([]);
});

test('a PNG, a PDF or a note chosen by mistake is named in plain words, with no console error and no CSP violation', async ({
  page,
  server,
  consoleErrors,
}) => {
  // Every violation of the page's Content-Security-Policy, reported or not on the console.
  await page.addInitScript(() => {
    const seen = [];
    Object.defineProperty(window, 'cspViolations', { value: seen });
    document.addEventListener('securitypolicyviolation', (e) =>
      seen.push(`${e.violatedDirective} ${e.blockedURI} ${e.sample}`),
    );
  });
  await page.setViewportSize({ width: 1000, height: 650 });
  const uploads = async () =>
    (await (await fetch(`${server.url}/api/levels`)).json()).levels.filter((l) => !l.builtin);
  const before = await uploads();
  await page.goto('/#/upload');
  await expect(page.locator('#screen-upload')).toBeVisible();
  const problems = page.getByTestId('upload-errors').locator('li');
  for (const [name, what] of [
    ['hole.png', 'a PNG image'],
    ['hole.pdf', 'a PDF document'],
    ['hole.txt', 'plain text'],
  ]) {
    await page.getByTestId('upload-input').setInputFiles(fixture(`../not-svg/${name}`));
    await expect(page.locator('#upload-status')).toHaveText(
      new RegExp(`^1 problem to fix in ${name.replace('.', '\\.')}\\.`),
    );
    await expect(problems).toHaveCount(1);
    await expect(problems.first()).toHaveAttribute('data-code', 'FILE_NOT_SVG');
    await expect(problems.first().locator('.problem-message')).toHaveText(
      `Error 1: This is ${what}, not an SVG drawing. Fix: Save your hole from Inkscape as SVG.`,
    );
    // Nothing of the file is put on the page: no picture, no drawing.
    await expect(page.getByTestId('upload-preview').locator('*')).toHaveCount(0);
  }
  await page.waitForTimeout(300); // a late violation (an image failing to load) would show by now
  expect(await page.evaluate(() => /** @type {any} */ (window).cspViolations)).toEqual([]);
  expect(consoleErrors).toEqual([]);
  expect(await uploads()).toEqual(before); // none was sent
});
