/**
 * End to end: accessibility. axe-core scans every screen a player reaches (home, lobby,
 * upload, game, final results), on a desktop and a phone window, reached the way a player
 * reaches them (create a room, upload a hole, pick it, play it to the end with a real drag),
 * and finds no serious or critical violation. Nothing is excluded from a scan: the course
 * SVG, the flag's WebGL canvas (desktop) and its static picture (phone) are scanned with the
 * rest. The announcements are in a live region, so a screen reader hears "Ada: hole in one!".
 */
import AxeBuilder from '@axe-core/playwright';
import {
  test,
  expect,
  collectErrors,
  createRoom,
  dragShot,
  fixture,
  holeInOne,
  DESKTOP,
  PHONE,
  withoutWebGL,
} from './client-fixtures.js';

/** The impacts this suite refuses; 'moderate' and 'minor' are reported, not failed. */
const REFUSED = ['serious', 'critical'];
const HOLE = 'e2e-straight.svg';

/**
 * Scans the page as it is now and returns the refused violations, each with its id,
 * impact, help and the nodes it names, so that a failure says what to fix and where.
 * @param {import('@playwright/test').Page} page
 * @param {string} where  the screen and window, for the message
 */
async function refusedViolations(page, where) {
  await flattenPageBackground(page);
  const results = await new AxeBuilder({ page }).analyze();
  if (process.env.A11Y_DEBUG) {
    for (const v of results.incomplete)
      console.log(
        `[a11y incomplete] ${where}: ${v.id} (${v.impact})\n${v.nodes.map((n) => `    ${n.target.join(' ')}: ${n.any[0]?.message ?? ''}`).join('\n')}`,
      );
  }
  const lines = [];
  // A text whose contrast axe could not measure over a gradient is a contrast nobody
  // checked: flattenPageBackground must be taught the new gradient.
  for (const v of results.incomplete.filter((r) => r.id === 'color-contrast')) {
    const unmeasured = v.nodes.filter((n) => /gradient/.test(n.any[0]?.message ?? ''));
    if (unmeasured.length > 0)
      lines.push(
        `${where}: color-contrast not measured over a background gradient\n` +
          unmeasured.map((n) => `    ${n.target.join(' ')}`).join('\n'),
      );
  }
  for (const v of results.violations) {
    const nodes = v.nodes.map((n) => `    ${n.target.join(' ')}: ${n.failureSummary ?? ''}`);
    const line = `${where}: ${v.id} (${v.impact}) ${v.help}\n${nodes.join('\n')}`;
    if (REFUSED.includes(v.impact ?? '')) lines.push(line);
    else console.log(`[a11y, not refused] ${line}`);
  }
  return lines;
}

/**
 * The page's background is a gradient (base.css `body`), and over a gradient axe cannot
 * measure contrast: it reports every text "incomplete" and fails none. So before a scan the
 * body's background is set (through the CSSOM, as the page's CSP allows) to the gradient's
 * worst case for the page's light text: its lightest stop with every translucent highlight
 * laid over it at full strength. Any text that passes over that passes anywhere on the
 * gradient. Nothing is hidden: only the background axe measures against is made solid.
 * @param {import('@playwright/test').Page} page
 */
async function flattenPageBackground(page) {
  await page.evaluate(() => {
    const image = getComputedStyle(document.body).backgroundImage;
    const stops = [...image.matchAll(/rgba?\(([^)]+)\)/g)].map((m) =>
      m[1]
        .split(/[,\s/]+/)
        .filter(Boolean)
        .map(Number),
    );
    const opaque = stops.filter((c) => (c[3] ?? 1) === 1);
    const overlays = stops.filter((c) => (c[3] ?? 1) > 0 && (c[3] ?? 1) < 1);
    if (opaque.length === 0) return;
    const sum = (/** @type {number[]} */ c) => c[0] + c[1] + c[2];
    let [r, g, b] = opaque.reduce((a, c) => (sum(c) > sum(a) ? c : a));
    for (const [or, og, ob, alpha] of overlays) {
      r += (or - r) * alpha;
      g += (og - g) * alpha;
      b += (ob - b) * alpha;
    }
    document.body.style.background = `rgb(${r} ${g} ${b})`;
  });
}

/**
 * @param {import('@playwright/test').Page} page
 * @param {string} where
 */
async function expectNoRefusedViolations(page, where) {
  const refused = await refusedViolations(page, where);
  // Soft: the test goes on to the next screens, so one run lists everything to fix.
  expect.soft(refused, refused.join('\n')).toEqual([]);
}

for (const [label, viewport, webgl] of /** @type {const} */ ([
  ['desktop', DESKTOP, true],
  ['phone', PHONE, false],
])) {
  test(`every screen on a ${label} has no serious or critical axe violation`, async ({
    browser,
  }) => {
    test.setTimeout(120_000);
    // The desktop has WebGL (the flag is a cloth on a canvas), the phone has not (the
    // flag's static picture): both banners are scanned.
    const context = await browser.newContext({ viewport });
    if (!webgl) await withoutWebGL(context);
    const page = await context.newPage();
    const errors = collectErrors(page);

    await page.goto('/');
    await expect(page.getByTestId('server-status')).toHaveText(/Server ok/);
    await expectNoRefusedViolations(page, `home, ${label}`);

    await createRoom(page, 'Ada');
    await expect(page.locator('#screen-lobby')).toBeVisible();
    await expectNoRefusedViolations(page, `lobby, ${label}`);

    // The upload screen, with a file checked and uploaded: the preview, its problem list
    // and the hole analysis are on screen.
    await page.locator('#lobby-upload-link').click();
    await expect(page.locator('#screen-upload')).toBeVisible();
    await expectNoRefusedViolations(page, `upload (empty), ${label}`);
    await page.getByTestId('upload-input').setInputFiles(fixture(HOLE));
    await expect(page.locator('#upload-status')).toHaveText(/Uploaded “E2E Straight”/);
    await expect(page.getByTestId('analysis-suggested-par')).toHaveText(/^\d+$/, {
      timeout: 60_000,
    });
    await expectNoRefusedViolations(page, `upload (checked), ${label}`);

    // Back in the lobby the uploaded hole is picked: a one-hole course.
    await page.locator('#upload-to-lobby').click();
    const card = page.getByTestId('course-picker').locator('[data-level-name="E2E Straight"]');
    await card.click();
    await expect(card).toHaveAttribute('aria-pressed', 'true');
    await expectNoRefusedViolations(page, `lobby (a hole picked), ${label}`);

    await page.getByTestId('start-game').click();
    await expect(page.getByTestId('course')).toBeVisible();
    await expect(page.getByTestId('course')).toHaveAttribute('data-can-shoot', 'true');
    const flagMode = webgl ? /^gpu-/ : 'static';
    await expect(page.getByTestId('flag-canvas')).toHaveAttribute('data-mode', flagMode, {
      timeout: 20_000,
    });
    await expectNoRefusedViolations(page, `game, ${label}`);

    await dragShot(page, holeInOne(HOLE));
    // The announcement reaches a screen reader: the game's announcements lane is a polite
    // live log, and it holds the sentence once.
    const log = page.getByRole('log', { name: 'Announcements' });
    await expect(log).toHaveAttribute('aria-live', 'polite');
    await expect(log).toContainText('Ada: hole in one!');
    // Once in all: no other live region of the screen says it again.
    const heard = await page.locator('#screen-game').evaluate((screen) => {
      const live =
        '[aria-live]:not([aria-live="off"]), [role="log"], [role="status"], [role="alert"]';
      const regions = [...screen.querySelectorAll(live)].filter(
        (el) => !el.parentElement?.closest(live),
      );
      return regions.flatMap((el) => (el.textContent ?? '').split('Ada: hole in one!').slice(1))
        .length;
    });
    expect(heard).toBe(1);

    await expect(page.getByTestId('final-results')).toBeVisible();
    await expect(page.getByTestId('final-results')).toContainText('Ada wins with 1');
    // The ace's flourish (a shine sweeping across the pill, 1.15 s) is a moving gradient that
    // axe cannot measure; the scan is of the pill as it stays, once the flourish is over.
    await expect
      .poll(() =>
        page
          .locator('.announcement')
          .evaluateAll((els) => els.reduce((n, el) => n + el.getAnimations().length, 0)),
      )
      .toBe(0);
    await expectNoRefusedViolations(page, `results, ${label}`);

    expect(errors).toEqual([]);
    await context.close();
  });
}
