/**
 * Fixtures and helpers for the client's end-to-end suite (tests/e2e/client-*.spec.js).
 *
 * `server` here is the real server with an operator's configuration suited to a test run:
 * its own temporary data directory (uploads never touch ./data), a short pause between
 * holes, and room/upload rate limits that a suite creating a dozen rooms stays under. These
 * are ordinary environment variables (docs/hosting.md), not test hooks. A spec file that
 * needs other timings (a short reconnect grace, say) sets more of them with
 * `test.use({ serverEnv: { RECONNECT_GRACE_MS: '4000' } })`: its server is its own.
 */
import { test as base, expect } from '@playwright/test';
import { mkdtempSync, rmSync, readFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import WebSocket from 'ws';
import { spawnServer } from '../helpers/spawn-server.js';
import { loadLevel } from '../../shared/level/index.js';
import { parseXml } from '../../shared/level/xml-xmldom.js';
import { holePhysics } from '../../shared/game/index.js';
import { createWorld, simulateShot } from '../../shared/physics/index.js';
import { DEAD_ZONE_PX, maxDragForViewport } from '../../client/input/aim.js';

export const FIXTURES = fileURLToPath(new URL('../fixtures/client/', import.meta.url));
/**
 * Screenshots of every screen are this suite's artifacts, in test-results/screenshots/.
 * `npm run screenshots` runs the suite with SCREENSHOT_DIR=docs/screenshots to refresh the
 * pictures the README shows, so an ordinary test run leaves the checkout clean.
 */
export const SCREENSHOTS = process.env.SCREENSHOT_DIR
  ? resolve(process.env.SCREENSHOT_DIR)
  : fileURLToPath(new URL('../../test-results/screenshots/', import.meta.url));

export const test = base.extend({
  /** More environment variables for this file's server (docs/hosting.md). */
  serverEnv: [{}, { scope: 'worker', option: true }],
  server: [
    async ({ serverEnv }, use) => {
      const dataDir = mkdtempSync(join(tmpdir(), 'flagstick-e2e-'));
      const server = await spawnServer({
        DATA_DIR: dataDir,
        BETWEEN_HOLES_MS: '1200',
        ROOMS_PER_IP_PER_MIN: '200',
        UPLOADS_PER_IP_PER_HOUR: '500',
        ...serverEnv,
      }).catch(async (err) => {
        rmSync(dataDir, { recursive: true, force: true });
        throw err;
      });
      await use(server);
      await server.stop();
      rmSync(dataDir, { recursive: true, force: true });
    },
    { scope: 'worker' },
  ],
  baseURL: async ({ server }, use) => use(server.url),
  consoleErrors: async ({ page }, use) => {
    await use(collectErrors(page));
  },
});

export { expect };

/**
 * Collects console errors and uncaught errors of a page, and fails on any dialog
 * (alert, confirm, prompt): the client never opens one, so a dialog means script from a
 * level ran.
 * @param {import('@playwright/test').Page} page
 */
export function collectErrors(page) {
  const errors = [];
  page.on('console', (msg) => msg.type() === 'error' && errors.push(msg.text()));
  page.on('pageerror', (err) => errors.push(err.message));
  page.on('dialog', async (dialog) => {
    errors.push(`dialog: ${dialog.type()} ${dialog.message()}`);
    await dialog.dismiss().catch(() => {});
  });
  return errors;
}

/**
 * Makes a browser context behave like a device without WebGL (old phones, locked-down
 * browsers, GPU blocklists): canvas.getContext('webgl'/'webgl2') answers null, so the
 * flag banner must fall back to its static picture. It also spares the shared CI machine
 * a second software-rendered cloth in the two-player tests.
 * @param {import('@playwright/test').BrowserContext} context
 */
export async function withoutWebGL(context) {
  await context.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function getContext(type, ...rest) {
      if (/^(webgl2?|experimental-webgl)$/.test(String(type))) return null;
      return original.call(this, type, ...rest);
    };
  });
  return context;
}

/** @param {string} name */
export function fixture(name) {
  return join(FIXTURES, name);
}

/**
 * Uploads a hole through the levels API, as any client would.
 * @param {string} baseUrl
 * @param {string} name  a file in tests/fixtures/client/
 * @returns {Promise<string>} the level id
 */
export async function uploadFixture(baseUrl, name) {
  const res = await fetch(`${baseUrl}/api/levels`, {
    method: 'POST',
    headers: { 'Content-Type': 'image/svg+xml' },
    body: readFileSync(fixture(name)),
  });
  const body = await res.json();
  if (res.status !== 201 && res.status !== 200) {
    throw new Error(`upload of ${name} answered ${res.status}: ${JSON.stringify(body)}`);
  }
  return body.id ?? body.level?.id;
}

/**
 * A shot that holes out in one from the tee, found with the same level loader, game rules
 * and physics the server uses: the straight line at the cup, at the power in the middle of
 * the widest range of powers that hole out, checked to still hole out half a degree off
 * line either side (so rounding a drag to whole pixels cannot miss).
 * @param {string} name  a file in tests/fixtures/client/
 * @returns {{ dirX: number, dirY: number, power: number, level: any }}
 */
export function holeInOne(name) {
  return holeOutFrom(name, null);
}

/**
 * The same search from wherever a ball rests (its `data-x`, `data-y` on the page), for a
 * second shot that holes out: the straight line from there must be clear of walls.
 * @param {string} name  a file in tests/fixtures/client/
 * @param {{ x: number, y: number } | null} from  null: the tee
 * @returns {{ dirX: number, dirY: number, power: number, level: any }}
 */
export function holeOutFrom(name, from) {
  const level = loadLevel(readFileSync(fixture(name), 'utf8'), { parseXml, fileName: name });
  if (!level.ok) throw new Error(`${name} is not a valid level: ${JSON.stringify(level.errors)}`);
  const hole = holePhysics(level);
  const world = createWorld(hole.world);
  const start = from ?? hole.tee;
  const holes = (dirX, dirY, power) =>
    simulateShot(
      world,
      { ...start, vx: dirX * power * hole.maxShotSpeed, vy: dirY * power * hole.maxShotSpeed },
      { dtS: hole.dtS, maxTimeS: hole.maxTimeS },
    ).outcome === 'holed';
  const dx = level.cup.x - start.x;
  const dy = level.cup.y - start.y;
  const length = Math.hypot(dx, dy);
  const angle = Math.atan2(dy, dx);
  const tolerance = (0.5 * Math.PI) / 180;
  const ok = (power) =>
    [-tolerance, 0, tolerance].every((d) => holes(Math.cos(angle + d), Math.sin(angle + d), power));
  let best = null;
  let runStart = null;
  for (let i = 1; i <= 201; i++) {
    const power = i / 200;
    const good = i <= 200 && ok(power);
    if (good && runStart === null) runStart = power;
    if (!good && runStart !== null) {
      const run = { from: runStart, to: power - 1 / 200 };
      if (!best || run.to - run.from > best.to - best.from) best = run;
      runStart = null;
    }
  }
  if (!best) throw new Error(`no straight shot holes out on ${name} from ${JSON.stringify(start)}`);
  return { dirX: dx / length, dirY: dy / length, power: (best.from + best.to) / 2, level };
}

/**
 * A weak shot that certainly stays on the green without holing: straight at the cup at
 * a low power, checked with the physics.
 * @param {string} name
 */
export function shortPutt(name) {
  const shot = holeInOne(name);
  return { ...shot, power: shot.power * 0.35 };
}

/**
 * Where and how far to drag for a shot, in the page's CSS pixels: drag back, opposite to
 * the shot, from the middle of the course (client/input/aim.js: power rises from 0 at
 * the dead zone to 1 at maxDragPx). A turned course (phone held upright) turns the drag.
 * @param {import('@playwright/test').Page} page
 * @param {{ dirX: number, dirY: number, power: number }} shot  scene direction, power
 */
export async function dragFor(page, shot) {
  const course = page.getByTestId('course');
  const box = await course.boundingBox();
  if (!box) throw new Error('the course is not on screen');
  const rotated = (await course.getAttribute('data-rotated')) === 'true';
  const viewport = page.viewportSize() ?? { width: 1000, height: 700 };
  const maxDragPx = maxDragForViewport(viewport.width, viewport.height);
  // Scene to screen: rotate(90) maps (x, y) to (-y, x).
  const sx = rotated ? -shot.dirY : shot.dirX;
  const sy = rotated ? shot.dirX : shot.dirY;
  const lengthPx = DEAD_ZONE_PX + shot.power * (maxDragPx - DEAD_ZONE_PX);
  const from = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  return { from, to: { x: from.x - sx * lengthPx, y: from.y - sy * lengthPx } };
}

/**
 * Shoots with a real mouse drag once the page lets this player shoot.
 * @param {import('@playwright/test').Page} page
 * @param {{ dirX: number, dirY: number, power: number }} shot
 * @param {{ beforeRelease?: () => Promise<void> }} [options]  runs with the drag held
 */
export async function dragShot(page, shot, { beforeRelease = async () => {} } = {}) {
  const course = page.getByTestId('course');
  await expect(course).toHaveAttribute('data-can-shoot', 'true');
  const { from, to } = await dragFor(page, shot);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  const steps = 8;
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(
      from.x + ((to.x - from.x) * i) / steps,
      from.y + ((to.y - from.y) * i) / steps,
    );
  }
  await beforeRelease();
  await page.mouse.up();
}

/**
 * Where a player's ball rests on a page, in scene units (exact: the page writes the
 * numbers it draws with).
 * @param {import('@playwright/test').Page} page
 * @param {string} name  the player's name
 */
export async function ballPosition(page, name) {
  const ball = page.locator(`[data-testid="ball"][data-player="${name}"]`);
  await expect(page.getByTestId('course')).toHaveAttribute('data-moving', 'false');
  return {
    x: Number(await ball.getAttribute('data-x')),
    y: Number(await ball.getAttribute('data-y')),
  };
}

/**
 * Opens a room's share link and joins it as a new player would: types the name and
 * presses Enter.
 * @param {import('@playwright/test').Page} page
 * @param {string} code
 * @param {string} name
 */
export async function joinByLink(page, code, name) {
  await page.goto(`/join/${code}`);
  const nameField = page.getByTestId('player-name');
  await expect(nameField).toBeFocused();
  await nameField.fill(name);
  await nameField.press('Enter');
  await expect(page.getByTestId('room-code')).toHaveText(code);
}

/**
 * Creates a room from the home page; returns its code.
 * @param {import('@playwright/test').Page} page
 * @param {string} name
 */
export async function createRoom(page, name) {
  await page.goto('/');
  await page.getByTestId('player-name').fill(name);
  await page.getByTestId('create-room').click();
  const code = page.getByTestId('room-code');
  await expect(code).toHaveText(/^[2-9A-HJKMNP-TV-Z]{6}$/);
  return (await code.textContent()) ?? '';
}

/**
 * Picks uploaded holes in the lobby's course picker, in order (host only).
 * @param {import('@playwright/test').Page} page
 * @param {string[]} levelIds
 */
export async function pickHoles(page, levelIds) {
  const picker = page.getByTestId('course-picker');
  for (const [i, id] of levelIds.entries()) {
    const card = picker.locator(`[data-level-id="${id}"]`);
    await expect(card).toBeVisible();
    await card.click();
    await expect(card).toHaveAttribute('aria-pressed', 'true');
    await expect(card.locator('.order')).toHaveText(String(i + 1));
  }
}

/**
 * Reads a scoreboard table as { playerName: [scores per hole] }, plus the par row.
 * @param {import('@playwright/test').Page} page
 */
export async function readScoreboard(page) {
  return page.getByTestId('scoreboard').evaluate((table) => {
    const par = [...table.querySelectorAll('thead .par-row td[data-hole]')].map((td) =>
      td.textContent === '–' ? null : Number(td.textContent),
    );
    const rows = {};
    for (const tr of table.querySelectorAll('tbody tr')) {
      const cells = [...tr.querySelectorAll('td[data-hole]')];
      rows[tr.getAttribute('data-player')] = {
        // The strokes, without the word a cell may add ("out of time", "absent").
        scores: cells.map((td) => {
          const strokes = td.querySelector('.strokes');
          return strokes ? Number(strokes.textContent) : null;
        }),
        notes: cells.map((td) => td.querySelector('.status-note')?.textContent ?? null),
        left: tr.getAttribute('data-left') === 'true',
        total: Number(tr.querySelector('td.total')?.getAttribute('data-total')),
        shownTotal: tr.querySelector('td.total')?.textContent ?? null,
      };
    }
    return { par, rows };
  });
}

/**
 * A spectator on the real protocol: joins by code and records every message, so a test
 * can compare what the pages show with what the server decided.
 * @param {string} baseUrl
 * @param {string} code
 */
export async function spectate(baseUrl, code) {
  const ws = new WebSocket(`${baseUrl.replace(/^http/, 'ws')}/ws`, { origin: baseUrl });
  const messages = [];
  ws.on('message', (data) => messages.push(JSON.parse(String(data))));
  await new Promise((resolve, reject) => {
    ws.once('open', resolve);
    ws.once('error', reject);
  });
  ws.send(JSON.stringify({ v: 1, type: 'join', code, name: 'Referee', spectator: true }));
  const waitFor = async (type, timeoutMs = 30_000) => {
    const started = Date.now();
    while (Date.now() - started < timeoutMs) {
      const found = messages.find((m) => m.type === type);
      if (found) return found;
      await new Promise((r) => setTimeout(r, 50));
    }
    throw new Error(
      `the spectator got no ${type} in ${timeoutMs} ms; got ${messages.map((m) => m.type)}`,
    );
  };
  await waitFor('welcome', 5000);
  return { messages, waitFor, close: () => ws.close() };
}

/**
 * Saves a screenshot for the README (docs/screenshots/NAME.png).
 * @param {import('@playwright/test').Page} page
 * @param {string} name
 * @param {{ fullPage?: boolean }} [options]
 */
export async function saveScreenshot(page, name, { fullPage = false } = {}) {
  mkdirSync(SCREENSHOTS, { recursive: true });
  await page.evaluate(() => window.scrollTo(0, 0));
  // A full-page capture keeps the viewport's height, so a sticky bar (the lobby's start bar)
  // would be drawn over the content above it; grow the viewport to the page for the shot.
  const viewport = page.viewportSize();
  const pageHeight = fullPage
    ? await page.evaluate(() => document.documentElement.scrollHeight)
    : 0;
  if (viewport && pageHeight > viewport.height) {
    await page.setViewportSize({ width: viewport.width, height: pageHeight });
  }
  await page.screenshot({
    path: join(SCREENSHOTS, `${name}.png`),
    animations: 'disabled',
    fullPage,
  });
  if (viewport && pageHeight > viewport.height) await page.setViewportSize(viewport);
}

/** The desktop and phone windows the social-flow tests play in. */
export const DESKTOP = { width: 1000, height: 650 };
export const PHONE = { width: 390, height: 844 };

/**
 * A player in a browser of their own (a context: its own storage, its own seat), without
 * WebGL so that the machine renders no cloth; console errors are collected.
 * @param {import('@playwright/test').Browser} browser
 * @param {{ width: number, height: number }} [viewport]
 */
export async function openPlayer(browser, viewport = DESKTOP) {
  const context = await withoutWebGL(await browser.newContext({ viewport }));
  const page = await context.newPage();
  return { context, page, errors: collectErrors(page) };
}

/**
 * The announcements shown on the game screen (not the lobby's).
 * @param {import('@playwright/test').Page} page
 * @param {string | RegExp} [text]
 */
export function announcements(page, text) {
  const all = page.locator('#announcements [data-testid="announcement"]');
  return text === undefined ? all : all.filter({ hasText: text });
}

/**
 * Records every announcement shown on the game screen from now on, however soon it goes away
 * (each lasts a few seconds): `count(text)` says how many were shown with that text.
 * @param {import('@playwright/test').Page} page
 */
export async function recordAnnouncements(page) {
  await page.evaluate(() => {
    const w = /** @type {any} */ (window);
    w.announced = [];
    const strip = /** @type {HTMLElement} */ (document.getElementById('announcements'));
    new MutationObserver((records) => {
      for (const r of records) {
        for (const node of r.addedNodes) w.announced.push(node.textContent ?? '');
      }
    }).observe(strip, { childList: true });
  });
  return {
    /** @param {string} text */
    count: (text) =>
      page.evaluate(
        (t) =>
          /** @type {string[]} */ (/** @type {any} */ (window).announced).filter((a) =>
            a.includes(t),
          ).length,
        text,
      ),
  };
}

/**
 * Every announcement on the game screen stays off the course: no box overlaps the
 * course's, and the newest is shown whole inside its strip, inside the window.
 * @param {import('@playwright/test').Page} page
 */
export async function expectAnnouncementsOffCourse(page) {
  // Measured once the newest has slid in.
  await expect
    .poll(() =>
      announcements(page)
        .last()
        .evaluate((el) => el.getAnimations().length),
    )
    .toBe(0);
  const course = await page.getByTestId('course').boundingBox();
  const strip = await page.getByTestId('announcements').boundingBox();
  if (!course || !strip) throw new Error('the course or the announcement strip is not on screen');
  const boxes = await announcements(page).evaluateAll((els) =>
    els.map((el) => {
      const r = el.getBoundingClientRect();
      return { x: r.x, y: r.y, width: r.width, height: r.height, text: el.textContent };
    }),
  );
  expect(boxes.length).toBeGreaterThan(0);
  const overlaps = (a, b) =>
    a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
  for (const box of boxes)
    expect({ ...box, overlapsCourse: overlaps(box, course) }).toMatchObject({
      overlapsCourse: false,
    });
  expect(overlaps(strip, course)).toBe(false);
  const newest = boxes[boxes.length - 1];
  const viewport = page.viewportSize() ?? DESKTOP;
  expect(newest.x).toBeGreaterThanOrEqual(strip.x - 0.5);
  expect(newest.y).toBeGreaterThanOrEqual(strip.y - 0.5);
  expect(newest.x + newest.width).toBeLessThanOrEqual(strip.x + strip.width + 0.5);
  expect(newest.y + newest.height).toBeLessThanOrEqual(strip.y + strip.height + 0.5);
  expect(strip.y + strip.height).toBeLessThanOrEqual(viewport.height);
  // The words fit: the sentence is not cut off by the ellipsis.
  const cut = await announcements(page)
    .last()
    .evaluate((el) => el.scrollWidth > el.clientWidth);
  expect(cut).toBe(false);
}

/**
 * Opens the scoreboard panel with the keyboard, as a player without a mouse would.
 * @param {import('@playwright/test').Page} page
 */
export async function openScoreboard(page) {
  const toggle = page.locator('#toggle-scoreboard');
  if ((await toggle.getAttribute('aria-expanded')) !== 'true') {
    await toggle.focus();
    await toggle.press('Enter');
  }
  await expect(page.getByTestId('scoreboard')).toBeVisible();
}

/**
 * Leaves a game through the scoreboard's "Leave room" and its confirmation, with the
 * keyboard: Enter on the button, Tab to "Leave the game", Enter.
 * @param {import('@playwright/test').Page} page
 */
export async function leaveGame(page) {
  await openScoreboard(page);
  await page.getByTestId('leave-game').focus();
  await page.keyboard.press('Enter');
  await expect(page.getByTestId('confirm-leave')).toBeVisible();
  await page.keyboard.press('Tab');
  await expect(page.getByTestId('confirm-leave-confirm')).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(page.locator('#screen-home')).toBeVisible();
}

/**
 * Closes the scoreboard panel with the keyboard if it is open (it covers the course).
 * @param {import('@playwright/test').Page} page
 */
export async function closeScoreboard(page) {
  const toggle = page.locator('#toggle-scoreboard');
  if ((await toggle.getAttribute('aria-expanded')) === 'true') await toggle.press('Enter');
  await expect(page.getByTestId('scoreboard')).toBeHidden();
}
