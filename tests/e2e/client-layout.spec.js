/**
 * End to end: a layout that holds still (issue 15). Nothing the game says covers the course
 * (the toasts, the announcements, the flag banner); the HUD keeps one height when the turn
 * starts; on a phone on its side everything above the course takes at most a quarter of the
 * height. Every box is measured in real Chromium with boundingBox().
 */
import {
  test,
  expect,
  uploadFixture,
  createRoom,
  joinByLink,
  pickHoles,
  openPlayer,
  dragShot,
  saveScreenshot,
  DESKTOP,
  PHONE,
} from './client-fixtures.js';

const LANDSCAPE = { width: 844, height: 390 };
const SMALL_LANDSCAPE = { width: 740, height: 360 };

/** Straight at the cup, hard enough to reach the pond across e2e-water.svg's middle. */
const INTO_THE_POND = { dirX: 1, dirY: 0, power: 0.5 };

/** @param {{ x: number, y: number, width: number, height: number }} a @param {typeof a} b */
const overlaps = (a, b) =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

/**
 * Two players in a room on e2e-water.svg (a pond between the tee and the cup), the game
 * started: Ada hosts, Grace joined by the link.
 * @param {import('@playwright/test').Browser} browser
 * @param {string} baseUrl
 * @param {{ width: number, height: number }} viewport
 * @param {{ mode?: string }} [options]
 */
async function startPond(browser, baseUrl, viewport, { mode = 'simultaneous' } = {}) {
  const id = await uploadFixture(baseUrl, 'e2e-water.svg');
  const ada = await openPlayer(browser, viewport);
  const grace = await openPlayer(browser, viewport);
  const code = await createRoom(ada.page, 'Ada');
  await joinByLink(grace.page, code, 'Grace');
  await pickHoles(ada.page, [id]);
  if (mode !== 'simultaneous') await ada.page.getByTestId('option-mode').selectOption(mode);
  await ada.page.getByTestId('start-game').click();
  for (const { page } of [ada, grace]) await expect(page.getByTestId('course')).toBeVisible();
  return { ada, grace };
}

/**
 * Every toast, game-screen announcement and the flag banner on screen now: none of their
 * boxes meets the course's. Returns what was measured, for the caller to check it saw
 * what it came for.
 * @param {import('@playwright/test').Page} page
 */
async function expectNothingOnCourse(page) {
  const course = await page.getByTestId('course').boundingBox();
  if (!course) throw new Error('the course is not on screen');
  const shown = page.locator(
    '#flag-banner, #toasts [data-testid="toast"], #announcements [data-testid="announcement"]',
  );
  // Measured once the newest line has slid into its lane (game.css news-in).
  await expect
    .poll(() => shown.evaluateAll((els) => els.flatMap((el) => el.getAnimations()).length))
    .toBe(0);
  const boxes = [];
  for (const el of await shown.all()) {
    if (!(await el.isVisible())) continue;
    const box = await el.boundingBox();
    if (!box) continue;
    // What is painted: an older line has moved up out of its lane, which clips it.
    const lane = await el.evaluate((node) => {
      const r = (node.parentElement ?? node).getBoundingClientRect();
      return { top: r.top, bottom: r.bottom };
    });
    const top = Math.max(box.y, lane.top);
    const bottom = Math.min(box.y + box.height, lane.bottom);
    if (bottom <= top) continue;
    const what = (await el.getAttribute('data-testid')) ?? 'banner';
    boxes.push({
      what,
      text: (await el.textContent())?.trim(),
      ...box,
      y: top,
      height: bottom - top,
    });
  }
  for (const box of boxes)
    expect(overlaps(box, course), JSON.stringify({ box, course })).toBe(false);
  return boxes;
}

for (const [name, viewport] of [
  ['a desktop', DESKTOP],
  ['a phone held upright', PHONE],
  ['a phone on its side', LANDSCAPE],
]) {
  test(`on ${name}, the hole's banner, its toasts and the announcements never cover the course`, async ({
    browser,
    server,
  }) => {
    const { ada, grace } = await startPond(browser, server.url, viewport);
    const page = ada.page;
    const tag = `${viewport.width}x${viewport.height}`;

    // The hole starts: the flag banner and the hole's toast.
    await expect(page.getByTestId('toast')).toContainText('Hole 1');
    let seen = await expectNothingOnCourse(page);
    expect(seen.map((b) => b.what)).toEqual(expect.arrayContaining(['banner', 'toast']));
    await saveScreenshot(page, `layout-hole-start-${tag}`);

    // A splash: "Splash!" in the toasts, not on the pond it names.
    await dragShot(page, INTO_THE_POND);
    const splash = page.locator('[data-testid="toast"].water');
    await expect(splash).toBeVisible();
    seen = await expectNothingOnCourse(page);
    expect(seen.some((b) => b.what === 'toast' && /Splash|water/i.test(b.text ?? ''))).toBe(true);
    await saveScreenshot(page, `layout-splash-${tag}`);

    // An announcement: Grace leaves.
    await grace.context.close();
    await expect(page.locator('#announcements [data-testid="announcement"]')).toBeVisible();
    seen = await expectNothingOnCourse(page);
    expect(seen.map((b) => b.what)).toContain('announcement');
    expect(ada.errors, ada.errors.join('\n')).toEqual([]);
    await ada.context.close();
  });
}

/**
 * The HUD's height and the course's top, sampled every frame from now on (so a jump that
 * comes and goes between two measurements is caught too).
 * @param {import('@playwright/test').Page} page
 */
async function sampleLayout(page) {
  await page.evaluate(() => {
    const w = /** @type {any} */ (window);
    w.layoutSamples = [];
    const sample = () => {
      const hud = document.querySelector('.hud')?.getBoundingClientRect();
      const course = document.querySelector('[data-testid="course"]')?.getBoundingClientRect();
      if (hud && course) w.layoutSamples.push({ hud: hud.height, courseTop: course.top });
      requestAnimationFrame(sample);
    };
    requestAnimationFrame(sample);
  });
  return async () => {
    const samples = await page.evaluate(() => /** @type {any} */ (window).layoutSamples);
    const range = (key) => {
      const values = samples.map((s) => s[key]);
      return { min: Math.min(...values), max: Math.max(...values) };
    };
    return { count: samples.length, hud: range('hud'), courseTop: range('courseTop') };
  };
}

for (const [name, viewport] of [
  ['a phone held upright', PHONE],
  ['a phone on its side', LANDSCAPE],
  ['a small phone on its side', SMALL_LANDSCAPE],
]) {
  test(`on ${name}, the HUD keeps one height and the course stays put when the turn passes`, async ({
    browser,
    server,
  }) => {
    const { ada, grace } = await startPond(browser, server.url, viewport, { mode: 'turns' });
    const page = grace.page;
    const samples = await sampleLayout(page);
    await expect(page.getByTestId('turn')).toHaveText(/Ada/);
    const before = {
      hud: (await page.locator('.hud').boundingBox())?.height,
      courseTop: (await page.getByTestId('course').boundingBox())?.y,
    };
    await saveScreenshot(page, `layout-turn-before-${viewport.width}x${viewport.height}`);
    // The hole as painted: its words keep their spaces ("Hole1/1· E…" was a flex box's
    // trimming), and a phone held upright leaves the name, which had a few pixels at most,
    // to the news row.
    const hole = await page.getByTestId('hole-number').evaluate((el) => ({
      text: /** @type {HTMLElement} */ (el).innerText.replace(/\n/g, ''),
      nameWidth: el.querySelector('#hud-hole-name')?.getBoundingClientRect().width ?? -1,
    }));
    expect(hole.text).toMatch(/^Hole 1\/1/);
    if (viewport.width < 480) expect(hole.nameWidth).toBeLessThanOrEqual(1);
    else {
      expect(hole.text).toBe('Hole 1/1 · E2E Pond');
      expect(hole.nameWidth).toBeGreaterThan(40);
    }

    // Ada splashes; the turn passes to Grace: "Your turn: drag back to shoot" and its timer.
    await dragShot(ada.page, INTO_THE_POND);
    await expect(page.getByTestId('turn')).toHaveText(/Your turn/, { timeout: 15_000 });
    await expect(page.getByTestId('hole-timer')).toBeVisible();
    const after = {
      hud: (await page.locator('.hud').boundingBox())?.height,
      courseTop: (await page.getByTestId('course').boundingBox())?.y,
    };
    await saveScreenshot(page, `layout-turn-after-${viewport.width}x${viewport.height}`);

    expect(Math.abs((after.hud ?? 0) - (before.hud ?? -99))).toBeLessThanOrEqual(1);
    expect(Math.abs((after.courseTop ?? 0) - (before.courseTop ?? -99))).toBeLessThanOrEqual(1);
    const seen = await samples();
    expect(seen.count).toBeGreaterThan(10);
    expect(seen.hud.max - seen.hud.min).toBeLessThanOrEqual(1);
    expect(seen.courseTop.max - seen.courseTop.min).toBeLessThanOrEqual(1);
    await ada.context.close();
    await grace.context.close();
  });
}

for (const viewport of [LANDSCAPE, SMALL_LANDSCAPE]) {
  test(`on a phone on its side (${viewport.width}x${viewport.height}), the banner, the HUD and the news take at most a quarter of the height`, async ({
    browser,
    server,
  }) => {
    const { ada, grace } = await startPond(browser, server.url, viewport, { mode: 'turns' });
    // Measured on both pages: Ada's turn (her hint and the turn timer), Grace waiting.
    for (const { page } of [ada, grace]) {
      await expect(page.getByTestId('turn')).not.toHaveText('');
      const quarter = viewport.height / 4;
      for (const selector of ['#flag-banner', '.hud', '.news']) {
        const box = await page.locator(selector).boundingBox();
        expect({ selector, bottom: box && box.y + box.height }).toEqual({
          selector,
          bottom: expect.any(Number),
        });
        expect(box && box.y + box.height).toBeLessThanOrEqual(quarter);
      }
      const course = await page.getByTestId('course').boundingBox();
      expect(course?.y).toBeLessThanOrEqual(quarter);
      expect(course && course.y + course.height).toBeLessThanOrEqual(viewport.height + 0.5);
    }
    await ada.context.close();
    await grace.context.close();
  });
}

for (const [name, viewport] of [
  ['a desktop', DESKTOP],
  ['a phone held upright', PHONE],
  ['a phone on its side', LANDSCAPE],
]) {
  test(`on ${name}, the name labels of two balls on the tee do not print over each other`, async ({
    browser,
    server,
  }) => {
    const { ada, grace } = await startPond(browser, server.url, viewport);
    for (const { page } of [ada, grace]) {
      const labels = page.locator('[data-testid="course"] .ball .label');
      await expect(labels).toHaveCount(2);
      const [a, b] = await labels.evaluateAll((els) =>
        els.map((el) => {
          const r = el.getBoundingClientRect();
          return { x: r.x, y: r.y, width: r.width, height: r.height };
        }),
      );
      expect(overlaps(a, b), JSON.stringify({ a, b })).toBe(false);
      // Apart by more than a text outline's width (3 px, half of it outside the glyphs).
      const gap = Math.max(b.y - (a.y + a.height), a.y - (b.y + b.height));
      expect(gap).toBeGreaterThanOrEqual(2);
    }
    await saveScreenshot(ada.page, `layout-labels-${viewport.width}x${viewport.height}`);
    await ada.context.close();
    await grace.context.close();
  });
}

/**
 * The lines a button's label is laid out on: its text's line boxes, by their tops.
 * @param {import('@playwright/test').Locator} buttons
 */
function labelLines(buttons) {
  return buttons.evaluateAll((els) =>
    els
      .filter((el) => el.getClientRects().length > 0)
      .map((el) => {
        const range = document.createRange();
        range.selectNodeContents(el);
        const tops = new Set(
          [...range.getClientRects()].filter((r) => r.width > 0).map((r) => Math.round(r.top)),
        );
        return { label: (el.textContent ?? '').trim(), lines: tops.size };
      }),
  );
}

test('on a phone, buttons keep their label on one line, and the lobby says its hole strips scroll', async ({
  page,
}) => {
  await page.setViewportSize(PHONE);
  // A share link makes the join button "Join XXXXXX", the label that used to wrap.
  await page.goto('/join/8GCKG4');
  await expect(page.getByTestId('join-button')).toHaveText('Join 8GCKG4');
  const home = await labelLines(page.locator('#screen-home button:visible'));
  expect(home.length).toBeGreaterThan(1);
  expect(home.filter((b) => b.lines !== 1)).toEqual([]);

  await createRoom(page, 'Ada');
  const lobby = await labelLines(page.locator('#screen-lobby button:not(.hole-card):visible'));
  expect(lobby.length).toBeGreaterThan(1);
  expect(lobby.filter((b) => b.lines !== 1)).toEqual([]);
  // Nine pictures do not fit a phone's strip: it scrolls, and its far edge fades to say so.
  const strip = page
    .locator('[data-course-id="classic"]')
    .locator('xpath=..')
    .locator('.course-strip');
  await expect(strip).toHaveAttribute('data-overflows', 'end');
  const fits = await strip.evaluate((el) => ({
    more: el.scrollWidth - el.clientWidth,
    mask: getComputedStyle(el).maskImage || getComputedStyle(el).webkitMaskImage,
  }));
  expect(fits.more).toBeGreaterThan(0);
  expect(fits.mask).toMatch(/linear-gradient/);
  await strip.evaluate((el) => el.scrollTo({ left: el.scrollWidth }));
  await expect(strip).toHaveAttribute('data-overflows', 'start');
  await saveScreenshot(page, 'layout-lobby-strip-phone');
  // On a desktop the strip holds all nine: nothing to say.
  await page.setViewportSize(DESKTOP);
  await expect(strip).toHaveAttribute('data-overflows', 'none');
});

for (const viewport of [PHONE, { width: 320, height: 640 }]) {
  test(`on a phone held upright (${viewport.width} px), the longest hints beside the longest timers are whole, and the HUD keeps its height`, async ({
    browser,
    server,
  }) => {
    const { ada, grace } = await startPond(browser, server.url, viewport, { mode: 'turns' });
    const page = ada.page;
    await expect(page.getByTestId('turn')).toHaveText(/Your turn/);
    // The game's own longest texts (client/screens/game.js turnText and its countdowns),
    // each set and measured in one task, before the HUD's next refresh writes its own.
    const cases = [
      ['In the cup! Waiting for the others', ['Time left 0:45']],
      ['Done with this hole. Waiting for the others', ['Time left 0:45']],
      ['Your shot: drag back to shoot', ['Time left 0:45']],
      ['Your turn: drag back to shoot', ['Time left 0:45', 'Turn 0:20']],
      ['Your turn: arrows to aim · hold Space', ['Turn 0:20']],
      ['Release Space to shoot · Esc to cancel', ['Turn 0:20']],
      ['Rolling…', []],
    ];
    const seen = await page.evaluate((list) => {
      const turn = /** @type {HTMLElement} */ (document.getElementById('hud-turn'));
      const timer = /** @type {HTMLElement} */ (document.getElementById('hud-timer'));
      const hud = /** @type {HTMLElement} */ (document.querySelector('.hud'));
      return list.map(([text, countdowns]) => {
        turn.textContent = /** @type {string} */ (text);
        timer.replaceChildren();
        /** @type {string[]} */ (countdowns).forEach((c, i) => {
          if (i > 0) timer.append(' · ');
          const part = document.createElement('span');
          part.className = 'hud-countdown';
          part.textContent = c;
          timer.append(part);
        });
        timer.hidden = countdowns.length === 0;
        const box = timer.getBoundingClientRect();
        return {
          text,
          cut: turn.scrollWidth > turn.clientWidth + 1 || turn.scrollHeight > turn.clientHeight + 1,
          timerCut: timer.scrollWidth > timer.clientWidth + 1,
          timerInside: box.right <= window.innerWidth + 0.5,
          hud: Math.round(hud.getBoundingClientRect().height),
        };
      });
    }, cases);
    for (const s of seen) {
      expect(s).toEqual({
        text: s.text,
        cut: false,
        timerCut: false,
        timerInside: true,
        hud: seen[0].hud,
      });
    }
    await ada.context.close();
    await grace.context.close();
  });
}
