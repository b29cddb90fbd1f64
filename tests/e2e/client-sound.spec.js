/**
 * End to end, in real Chromium: the game's sound (client/audio/). Every AudioContext the page
 * makes is counted and every source node started is counted, by an init script that wraps
 * the browser's own classes; the sounds scheduled are read from the page's `flagstick-sound`
 * events. No AudioContext exists before the first gesture; a shot sounds with the ball (the
 * putt, a wall hit, the cup drop, the fanfare of an ace); the mute button, reached with the
 * keyboard, silences everything and is remembered across a reload; it leaves the HUD's height
 * alone on a desktop and a phone.
 */
import { readFileSync } from 'node:fs';
import {
  test,
  expect,
  uploadFixture,
  holeInOne,
  dragShot,
  createRoom,
  pickHoles,
  openPlayer,
  saveScreenshot,
  fixture,
  DESKTOP,
  PHONE,
} from './client-fixtures.js';
import { loadLevel } from '../../shared/level/index.js';
import { parseXml } from '../../shared/level/xml-xmldom.js';
import { holePhysics } from '../../shared/game/index.js';
import { createWorld, simulateShot } from '../../shared/physics/index.js';

/** Counts contexts and started sources, and records the sounds the page schedules. */
async function instrumentAudio(context) {
  await context.addInitScript(() => {
    const log = { contexts: 0, starts: 0, sounds: /** @type {any[]} */ ([]) };
    Object.defineProperty(window, '__audioLog', { value: log });
    const Original = window.AudioContext;
    window.AudioContext = class extends Original {
      constructor(...args) {
        super(...args);
        log.contexts++;
      }
    };
    const start = AudioScheduledSourceNode.prototype.start;
    AudioScheduledSourceNode.prototype.start = function counted(...args) {
      log.starts++;
      return start.apply(this, args);
    };
    window.addEventListener('flagstick-sound', (event) =>
      log.sounds.push(/** @type {CustomEvent} */ (event).detail),
    );
  });
}

/** @param {import('@playwright/test').Page} page */
const audioLog = (page) => page.evaluate(() => structuredClone(window.__audioLog));
/** @param {import('@playwright/test').Page} page */
const soundNames = async (page) => (await audioLog(page)).sounds.map((s) => s.sound);

/** The nominal shot simulated in Node with the server's own rules: what the replay will do. */
function simulate(name, shot) {
  const level = loadLevel(readFileSync(fixture(name), 'utf8'), { parseXml, fileName: name });
  const hole = holePhysics(level);
  const v = shot.power * hole.maxShotSpeed;
  return simulateShot(
    createWorld(hole.world),
    { ...hole.tee, vx: shot.dirX * v, vy: shot.dirY * v },
    { dtS: hole.dtS, maxTimeS: hole.maxTimeS },
  );
}

/**
 * The HUD's height as it is, and with the mute button taken out: the same when the button
 * fits where the HUD had room.
 * @param {import('@playwright/test').Page} page
 */
async function hudHeights(page) {
  return page.locator('.hud').evaluate((hud) => {
    const mute = /** @type {HTMLElement} */ (hud.querySelector('[data-testid="mute"]'));
    const withMute = hud.getBoundingClientRect().height;
    mute.style.setProperty('display', 'none');
    const without = hud.getBoundingClientRect().height;
    mute.style.removeProperty('display');
    return { withMute, without };
  });
}

/** Starts a course of uploaded holes for one player, by real clicks. */
async function startCourse(page, ids, name) {
  await createRoom(page, name);
  await pickHoles(page, ids);
  await page.getByTestId('start-game').click();
  await expect(page.getByTestId('course')).toBeVisible();
}

const STRAIGHT = 'e2e-straight.svg';
const DIAGONAL = 'e2e-diagonal.svg';

test('no sound before the first gesture; a shot sounds with the ball: putt, wall, cup, ace fanfare', async ({
  browser,
  server,
}) => {
  const ids = [
    await uploadFixture(server.url, STRAIGHT),
    await uploadFixture(server.url, DIAGONAL),
  ];
  const ace = holeInOne(STRAIGHT);
  // On the second hole, away from the cup: into the walls behind the tee.
  const toCup = holeInOne(DIAGONAL);
  const bank = { dirX: -toCup.dirX, dirY: -toCup.dirY, power: 0.8 };
  expect(simulate(DIAGONAL, bank).contacts.length).toBeGreaterThan(0);

  const { context, page, errors } = await openPlayer(browser, DESKTOP);
  await instrumentAudio(context);
  await page.goto('/');
  await expect(page.getByTestId('server-status')).toHaveText(/^Server ok/);
  await page.getByTestId('player-name').fill('Ada'); // typed in, no key pressed
  expect((await audioLog(page)).contexts).toBe(0);

  await startCourse(page, ids, 'Ada'); // page.goto again, then the first click
  await expect.poll(async () => (await audioLog(page)).contexts).toBe(1);
  await expect(page.getByTestId('mute')).toHaveAttribute('aria-pressed', 'false');
  await expect(page.getByTestId('mute')).toHaveAccessibleName('Mute');

  const heights = await hudHeights(page);
  expect(heights.withMute).toBe(heights.without);
  await saveScreenshot(page, 'hud-mute-desktop');

  // Hole 1, a hole in one: the putt, the cup drop when the ball reaches it, then the fanfare.
  await dragShot(page, ace);
  await expect
    .poll(() => soundNames(page), { timeout: 15_000 })
    .toEqual(['putt', 'cup', 'fanfare']);
  const [putt, cup, fanfare] = (await audioLog(page)).sounds;
  expect(putt.gain).toBeGreaterThan(0);
  const restMs = 1000 * /** @type {number} */ (simulate(STRAIGHT, ace).restTime);
  expect(cup.atMs - putt.atMs).toBeGreaterThan(0.85 * restMs);
  expect(cup.atMs - putt.atMs).toBeLessThan(1.15 * restMs);
  expect(fanfare.atMs).toBeGreaterThan(cup.atMs);
  expect((await audioLog(page)).starts).toBeGreaterThan(0);

  // Hole 2: banked off the walls; each hit sounds after the putt.
  await expect(page.getByTestId('hole-number')).toHaveText(/^Hole 2\/2/, { timeout: 15_000 });
  await dragShot(page, bank);
  await expect
    .poll(async () => (await soundNames(page)).slice(3), { timeout: 15_000 })
    .toEqual(expect.arrayContaining(['putt', 'wall']));
  const second = (await audioLog(page)).sounds.slice(3);
  expect(second[0].sound).toBe('putt');
  expect(second[0].gain).toBeGreaterThan(putt.gain * 0.9); // 0.8 power against the ace's
  expect(second.filter((s) => s.sound === 'wall').every((s) => s.atMs > second[0].atMs)).toBe(true);
  expect((await audioLog(page)).contexts).toBe(1);
  expect(errors).toEqual([]);
  await context.close();
});

test('the mute button, reached by keyboard, silences every sound and is remembered after a reload', async ({
  browser,
  server,
}) => {
  const ids = [
    await uploadFixture(server.url, STRAIGHT),
    await uploadFixture(server.url, DIAGONAL),
  ];
  const ace = holeInOne(STRAIGHT);
  const { context, page, errors } = await openPlayer(browser, PHONE);
  await instrumentAudio(context);
  await startCourse(page, ids, 'Grace');
  const mute = page.getByTestId('mute');

  const heights = await hudHeights(page);
  expect(heights.withMute).toBe(heights.without);
  await saveScreenshot(page, 'hud-mute-phone');

  // From the course (focused at the hole's start), back through the HUD with the keyboard.
  await expect(page.getByTestId('course')).toBeFocused();
  let reached = false;
  for (let i = 0; i < 4 && !reached; i++) {
    await page.keyboard.press('Shift+Tab');
    reached = await mute.evaluate((el) => el === document.activeElement);
  }
  expect(reached).toBe(true);
  await page.keyboard.press('Enter');
  await expect(mute).toHaveAttribute('aria-pressed', 'true');
  await saveScreenshot(page, 'hud-muted-phone');

  // Muted: a hole in one schedules nothing at all, not even a source node.
  const before = await audioLog(page);
  await dragShot(page, ace);
  await expect(page.getByTestId('stroke-count')).toHaveText('1');
  await expect(page.getByTestId('hole-number')).toHaveText(/^Hole 2\/2/, { timeout: 15_000 });
  const after = await audioLog(page);
  expect(after.sounds).toEqual([]);
  expect(after.starts).toBe(before.starts);

  // A reload keeps it muted, and gestures while muted make no AudioContext.
  await page.reload();
  await expect(page.getByTestId('course')).toBeVisible();
  await expect(mute).toHaveAttribute('aria-pressed', 'true');
  await page.getByTestId('course').click(); // a tap: no shot
  await page.keyboard.press('Shift');
  expect((await audioLog(page)).contexts).toBe(0);

  // Enter unmutes (that keypress is the gesture that makes the context), and a shot sounds.
  await mute.focus();
  await page.keyboard.press('Enter');
  await expect(mute).toHaveAttribute('aria-pressed', 'false');
  await expect.poll(async () => (await audioLog(page)).contexts).toBe(1);
  await dragShot(page, { ...holeInOne(DIAGONAL), power: 0.3 });
  await expect.poll(() => soundNames(page)).toContain('putt');
  await page.reload();
  await expect(mute).toHaveAttribute('aria-pressed', 'false');
  expect(errors).toEqual([]);
  await context.close();
});
