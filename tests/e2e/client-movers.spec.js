/**
 * End to end: moving obstacles (issue 16) as players meet them. A windmill hole
 * (tests/fixtures/levels/movers/windmill.svg) with two players, one on a desktop and one on a
 * phone, and a spectator on the bare protocol:
 *   - the blades turn on both screens on the hole clock: each page's drawn pose is the
 *     physics' own rotation about the pivot, at the hole time of the moment it is read;
 *   - both players shoot through the turning blades at different moments (one of them having
 *     reloaded the page while the other's ball rolled); the server plays
 *     each shot from its hole tick (the spectator's `shotResult` hashes are those of Node's
 *     simulation from that tick, and the same shots from other ticks end elsewhere), and both
 *     pages replay them exactly (no desync);
 *   - the hole's replay, opened in a third browser, checks every shot's hash from its tick
 *     and shows the blades turning while it plays.
 */
import { readFileSync } from 'node:fs';
import {
  test,
  expect,
  createRoom,
  joinByLink,
  pickHoles,
  dragShot,
  ballPosition,
  openPlayer,
  spectate,
  saveScreenshot,
  uploadFixture,
  fixture,
  DESKTOP,
  PHONE,
} from './client-fixtures.js';
import { loadLevel } from '../../shared/level/index.js';
import { parseXml } from '../../shared/level/xml-xmldom.js';
import { holePhysics } from '../../shared/game/index.js';
import { createWorld, simulateShot } from '../../shared/physics/index.js';

const HOLE = '../levels/movers/windmill.svg';
const level = loadLevel(readFileSync(fixture(HOLE), 'utf8'), { parseXml, fileName: 'windmill' });
const physics = holePhysics(level);
const world = createWorld(physics.world);
const [mill] = physics.world.movers;
const [px, py] = mill.motion.pivot;
/** Straight at the blades, half power. */
const THROUGH = { dirX: 1, dirY: 0, power: 0.45 };

/**
 * The windmill's pose as drawn on a page: the angle of its group's matrix, and how far the
 * matrix moves the pivot (0 for a rotation about it).
 * @param {import('@playwright/test').Page} page
 */
async function drawnPose(page) {
  const m = await page.getByTestId('mover').evaluate((g) => {
    const matrix = /** @type {SVGGElement} */ (g).transform.baseVal.consolidate()?.matrix;
    return (
      matrix && { a: matrix.a, b: matrix.b, c: matrix.c, d: matrix.d, e: matrix.e, f: matrix.f }
    );
  });
  if (!m) throw new Error('the mover has no transform: it was never posed');
  return {
    angle: Math.atan2(m.b, m.a),
    scale: Math.hypot(m.a, m.b),
    pivotMoved: Math.hypot(m.a * px + m.c * py + m.e - px, m.b * px + m.d * py + m.f - py),
  };
}

/** The angle (radians, in (-pi, pi]) the model gives at hole time tS. */
function modelAngle(tS) {
  const u = tS / mill.motion.periodS + (mill.motion.phase ?? 0);
  const a = 2 * Math.PI * (u - Math.floor(u));
  return a > Math.PI ? a - 2 * Math.PI : a;
}

/** The smallest turn between two angles, radians. */
const turnBetween = (a, b) => Math.abs(Math.atan2(Math.sin(a - b), Math.cos(a - b)));

/**
 * Checks that the page draws the blades at the hole time now: the angle read lies within the
 * angles of the hole times from a little before the read (a frame drawn earlier, a busy
 * machine) to just after it. The server runs on this machine, so its clock is Date.now().
 * @param {import('@playwright/test').Page} page
 * @param {number} startedAt  the hole's start, server ms
 */
async function expectBladesOnTheHoleClock(page, startedAt) {
  const before = (Date.now() - startedAt) / 1000;
  const pose = await drawnPose(page);
  const after = (Date.now() - startedAt) / 1000;
  // SVG keeps a transform's numbers in single precision (about 1e-7 relative).
  expect(Math.abs(pose.scale - 1)).toBeLessThan(1e-6);
  expect(pose.pivotMoved).toBeLessThan(1e-3);
  // The angle of the latest frame drawn: between 0.3 s before the read and its end.
  let best = Infinity;
  for (let t = before - 0.3; t <= after + 0.001; t += 0.001) {
    best = Math.min(best, turnBetween(pose.angle, modelAngle(t)));
  }
  expect(best).toBeLessThan(0.002);
  return pose.angle;
}

/**
 * The server played every shot from its tick: its hashes are Node's simulation from that tick,
 * and the movers decided (the same shots from some later tick, an eighth of a second to a
 * second on, end elsewhere: from one offset alone, a shot that found a gate open both times
 * made this fail now and then).
 * @param {any} world  compiled, of the hole
 * @param {{ dtS: number, maxTimeS: number }} hole
 * @param {any[]} shots  `shot` messages' shots
 * @param {any[]} results  `shotResult` messages
 */
function expectPlayedFromTheirTicks(world, hole, shots, results) {
  let fromOtherTicks = 0;
  for (const shot of shots) {
    const simulate = (tick) =>
      simulateShot(
        world,
        { ...shot.start, vx: shot.velocity.vx, vy: shot.velocity.vy },
        { dtS: hole.dtS, maxTimeS: hole.maxTimeS, startTick: tick },
      );
    const result = results.find((r) => r.shotId === shot.shotId);
    expect(result.hash).toBe(simulate(shot.tick).hash);
    const later = [15, 30, 60, 90, 120];
    if (later.some((ticks) => simulate(shot.tick + ticks).hash !== result.hash)) fromOtherTicks++;
  }
  expect(fromOtherTicks).toBeGreaterThan(0);
}

/**
 * Two players and a spectator in a room with `strokes` strokes a hole, on the given holes,
 * started by the host with Enter.
 * @param {import('@playwright/test').Browser} browser
 * @param {string} url
 * @param {string[]} levelIds
 * @param {number} [strokes]  the room's maxStrokes
 */
async function twoPlayers(browser, url, levelIds, strokes = 1) {
  const ada = await openPlayer(browser, DESKTOP);
  const bob = await openPlayer(browser, PHONE);
  const code = await createRoom(ada.page, 'Ada');
  await joinByLink(bob.page, code, 'Bob');
  const referee = await spectate(url, code);
  // Few strokes a hole, so a hole ends soon (and its replay is kept).
  const maxStrokes = ada.page.locator('#opt-max-strokes');
  await maxStrokes.fill(String(strokes));
  await maxStrokes.press('Tab');
  await expect
    .poll(() => referee.messages.filter((m) => m.type === 'options').at(-1)?.options.maxStrokes)
    .toBe(strokes);
  await pickHoles(ada.page, levelIds);
  await ada.page.getByTestId('start-game').focus();
  await ada.page.keyboard.press('Enter');
  return { ada, bob, referee };
}

test('a windmill turns on the hole clock on two screens, and every shot through it plays as the server computed it', async ({
  browser,
  server,
}) => {
  test.setTimeout(120_000);
  const levelId = await uploadFixture(server.url, HOLE);
  const { ada, bob, referee } = await twoPlayers(browser, server.url, [levelId]);
  const { hole } = await referee.waitFor('holeStart');

  // The blades turn, on the hole clock, on both screens; the artwork has no still copy of them.
  for (const { page } of [ada, bob]) {
    await expect(page.getByTestId('mover')).toHaveCount(1);
    const first = await expectBladesOnTheHoleClock(page, hole.startedAt);
    await page.waitForTimeout(400);
    const second = await expectBladesOnTheHoleClock(page, hole.startedAt);
    expect(turnBetween(first, second)).toBeGreaterThan(0.3); // 90 degrees a second
  }
  const artwork = await (await fetch(`${server.url}/api/levels/${levelId}/svg`)).text();
  expect(artwork).not.toContain('blade-east');
  await saveScreenshot(ada.page, 'movers-windmill');

  // Ada shoots through the blades. Bob reloads his page while her ball rolls: he is back in
  // his seat from a snapshot, with her shot replayed from its tick and the blades on the clock.
  await dragShot(ada.page, THROUGH);
  await bob.page.reload();
  await expect(bob.page.getByTestId('course')).toHaveAttribute('data-can-shoot', 'true');
  await expectBladesOnTheHoleClock(bob.page, hole.startedAt);
  // Bob the same shot from his phone, a moment later.
  await ada.page.waitForTimeout(300);
  await dragShot(bob.page, THROUGH);
  await expect.poll(() => referee.messages.filter((m) => m.type === 'shotResult').length).toBe(2);
  const shots = referee.messages.filter((m) => m.type === 'shot').map((m) => m.shot);
  const results = referee.messages.filter((m) => m.type === 'shotResult');
  expect(shots.map((s) => s.tick)).toEqual([...shots.map((s) => s.tick)].sort((a, b) => a - b));
  expect(shots[1].tick - shots[0].tick).toBeGreaterThan(60); // at least half a second apart
  expectPlayedFromTheirTicks(world, hole, shots, results);

  // Both screens replayed both shots exactly, and rest the balls where the server says.
  for (const { page, errors } of [ada, bob]) {
    await expect(page.getByTestId('final-results')).toBeVisible({ timeout: 15_000 });
    expect(await page.evaluate(() => document.body.dataset.desyncs ?? '0')).toBe('0');
    for (const [i, name] of ['Ada', 'Bob'].entries()) {
      const result = results.find((r) => r.shotId === shots[i].shotId);
      expect(await ballPosition(page, name)).toEqual(result.ball);
    }
    expect(errors).toEqual([]);
  }

  // The hole's replay, in a third browser: every shot's hash checked from its tick, and the
  // blades turning as it plays.
  const link = await ada.page.getByTestId('hole-replays').locator('a').first().getAttribute('href');
  expect(link).toMatch(/^\/replay\//);
  const viewer = await openPlayer(browser, DESKTOP);
  await viewer.page.goto(`${server.url}${link}`);
  await expect(viewer.page.getByTestId('replay')).toHaveAttribute('data-state', 'ready');
  await expect(viewer.page.getByTestId('replay-status')).toHaveAttribute('data-verified', 'true');
  const still = (await drawnPose(viewer.page)).angle;
  await viewer.page.getByTestId('replay-play').focus();
  await viewer.page.keyboard.press('Enter');
  await expect(viewer.page.getByTestId('replay')).toHaveAttribute('data-state', 'playing');
  await viewer.page.waitForTimeout(300);
  expect(turnBetween(still, (await drawnPose(viewer.page)).angle)).toBeGreaterThan(0.1);
  await expect(viewer.page.getByTestId('replay')).toHaveAttribute('data-state', 'ended', {
    timeout: 20_000,
  });
  for (const [i, name] of ['Ada', 'Bob'].entries()) {
    const result = results.find((r) => r.shotId === shots[i].shotId);
    expect(await ballPosition(viewer.page, name)).toEqual(result.ball);
  }
  expect(viewer.errors).toEqual([]);
  referee.close();
  for (const { context } of [ada, bob, viewer]) await context.close();
});

test('the Funfair windmill and sliding gates play in the browser exactly as the server computes them', async ({
  browser,
  server,
}) => {
  test.setTimeout(120_000);
  // The course's own files, uploaded as a designer would (the lobby picks uploaded holes one
  // by one; a built-in course only whole).
  const files = ['10-windmill.svg', '11-sliding-gates.svg'];
  const ids = [];
  for (const file of files)
    ids.push(await uploadFixture(server.url, `../../../levels/funfair/${file}`));
  // Two strokes: the balls are checked after the first shots, before the hole ends.
  const { ada, bob, referee } = await twoPlayers(browser, server.url, ids, 2);
  for (const [index, levelId] of ids.entries()) {
    await expect
      .poll(() => referee.messages.filter((m) => m.type === 'holeStart').length)
      .toBe(index + 1);
    const { hole } = referee.messages.filter((m) => m.type === 'holeStart')[index];
    expect(hole.levelId).toBe(levelId);
    const world = createWorld(hole.world);
    for (const { page } of [ada, bob]) {
      await expect(page.getByTestId('mover')).toHaveCount(hole.world.movers.length);
    }
    await saveScreenshot(bob.page, `movers-${files[index].replace('.svg', '')}-phone`);
    // Straight at the cup, at the power of the recorded ace (tests/fixtures/levels/funfair-plays.json).
    const shot = { dirX: 1, dirY: 0, power: 0.7 };
    const resultsBefore = referee.messages.filter((m) => m.type === 'shotResult').length;
    await dragShot(ada.page, shot);
    await ada.page.waitForTimeout(500);
    await dragShot(bob.page, shot);
    await expect
      .poll(() => referee.messages.filter((m) => m.type === 'shotResult').length)
      .toBe(resultsBefore + 2);
    const shots = referee.messages.filter((m) => m.type === 'shot' && m.shot.hole === index);
    const ended = new Set(shots.map((m) => m.shot.shotId));
    const results = referee.messages.filter((m) => m.type === 'shotResult' && ended.has(m.shotId));
    expectPlayedFromTheirTicks(
      world,
      hole,
      shots.map((m) => m.shot),
      results,
    );
    for (const { page } of [ada, bob]) {
      for (const result of results) {
        const name = result.playerId === shots[0].shot.playerId ? 'Ada' : 'Bob';
        expect(await ballPosition(page, name)).toEqual(result.ball);
      }
    }
    // A second putt each (unless holed), and the hole is over.
    for (const [i, player] of [ada, bob].entries()) {
      const result = results.find((r) => r.playerId === shots[i].shot.playerId);
      if (result.holeStatus !== 'holed') await dragShot(player.page, { ...shot, power: 0.2 });
    }
  }
  for (const { page, errors } of [ada, bob]) {
    await expect(page.getByTestId('final-results')).toBeVisible({ timeout: 15_000 });
    expect(await page.evaluate(() => document.body.dataset.desyncs ?? '0')).toBe('0');
    expect(errors).toEqual([]);
  }
  referee.close();
  for (const { context } of [ada, bob]) await context.close();
});
