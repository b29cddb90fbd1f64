/**
 * End to end, in real Chromium: the ball's fate, animated (issue 15). An init script watches
 * the course with a MutationObserver and logs every fate effect (client/course/fate-effects.js)
 * as it is added, shown and taken down, with its kind, its moment's time in the shot
 * (`data-t`) and where it is on screen, and when each ball leaves sight (`sunk`). The shots
 * are simulated in Node with the server's own rules, so the tests know when each moment
 * must come: the ball sinks into the cup with a ripple (and an ace bursts), splashes and
 * sinks in the water and comes back at once, puffs sand, flashes the wall it hits hard.
 * Every player sees the same effects at the same time of the shot; none delays the next
 * shot; with prefers-reduced-motion none is drawn.
 */
import { readFileSync } from 'node:fs';
import {
  test,
  expect,
  uploadFixture,
  holeInOne,
  dragShot,
  createRoom,
  joinByLink,
  pickHoles,
  withoutWebGL,
  collectErrors,
  announcements,
  saveScreenshot,
  fixture,
  DESKTOP,
} from './client-fixtures.js';
import { loadLevel } from '../../shared/level/index.js';
import { parseXml } from '../../shared/level/xml-xmldom.js';
import { holePhysics } from '../../shared/game/index.js';
import { createWorld, simulateShot } from '../../shared/physics/index.js';

const STRAIGHT = 'e2e-straight.svg';
const WATER = 'e2e-water.svg';
const SAND = 'e2e-sand.svg';
const DIAGONAL = 'e2e-diagonal.svg';

/** client/course/fate-effects.js EFFECT_MS, the longest (the burst) with a frame's slack. */
const LONGEST_EFFECT_MS = 1200;

/** Logs fate effects and balls leaving sight, and the release of each drag. */
async function watchFates(context) {
  await context.addInitScript(() => {
    const log = {
      effects: /** @type {any[]} */ ([]),
      sunk: /** @type {any[]} */ ([]),
      releases: /** @type {number[]} */ ([]),
      canShoot: /** @type {number[]} */ ([]),
      animations: /** @type {{ name: string, event: string, text: string }[]} */ ([]),
    };
    Object.defineProperty(window, '__fates', { value: log });
    window.addEventListener('pointerup', () => log.releases.push(performance.now()), true);
    for (const event of ['animationstart', 'animationend']) {
      window.addEventListener(
        event,
        (e) =>
          log.animations.push({
            name: /** @type {AnimationEvent} */ (e).animationName,
            event,
            text: /** @type {Element} */ (e.target).textContent ?? '',
          }),
        true,
      );
    }
    const entries = new Map();
    const centre = (/** @type {Element} */ el) => {
      const r = el.getBoundingClientRect();
      return { x: r.x + r.width / 2, y: r.y + r.height / 2 };
    };
    const seen = (/** @type {Element} */ el) => {
      if (!(el instanceof Element) || el.getAttribute('data-testid') !== 'fate-effect') return;
      const entry = {
        kind: el.getAttribute('data-kind'),
        t: Number(el.getAttribute('data-t')),
        addedAt: performance.now(),
        shownAt: /** @type {number | null} */ (null),
        removedAt: /** @type {number | null} */ (null),
        at: /** @type {{ x: number, y: number } | null} */ (null),
        line: /** @type {number[] | null} */ (null),
      };
      entries.set(el, entry);
      log.effects.push(entry);
    };
    new MutationObserver((records) => {
      for (const record of records) {
        for (const node of record.addedNodes) seen(/** @type {Element} */ (node));
        for (const node of record.removedNodes) {
          const entry = entries.get(node);
          if (entry) entry.removedAt = performance.now();
        }
        const el = /** @type {Element} */ (record.target);
        if (record.type !== 'attributes') continue;
        const entry = entries.get(el);
        if (entry && record.attributeName === 'visibility' && entry.shownAt === null) {
          if (el.getAttribute('visibility') !== 'visible') continue;
          entry.shownAt = performance.now();
          entry.at = centre(el);
          if (entry.kind === 'flash') {
            const line = /** @type {SVGLineElement} */ (el.querySelector('.fate-flash'));
            const m = /** @type {SVGGraphicsElement} */ (line).getScreenCTM();
            const point = (/** @type {number} */ x, /** @type {number} */ y) =>
              m ? [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f] : [x, y];
            const n = (/** @type {string} */ a) => Number(line.getAttribute(a));
            entry.line = [...point(n('x1'), n('y1')), ...point(n('x2'), n('y2'))];
          }
        }
        if (
          record.attributeName === 'data-can-shoot' &&
          el.getAttribute('data-can-shoot') === 'true' &&
          record.oldValue !== 'true'
        ) {
          log.canShoot.push(performance.now());
        }
        if (
          record.attributeName === 'class' &&
          el.getAttribute('data-testid') === 'ball' &&
          el.classList.contains('sunk') &&
          !String(record.oldValue ?? '').includes('sunk')
        ) {
          log.sunk.push({
            player: el.getAttribute('data-player'),
            at: performance.now(),
            x: Number(el.getAttribute('data-x')),
            y: Number(el.getAttribute('data-y')),
          });
        }
      }
    }).observe(document, {
      subtree: true,
      childList: true,
      attributes: true,
      attributeOldValue: true,
      attributeFilter: ['visibility', 'class', 'data-can-shoot'],
    });
  });
}

/** @param {import('@playwright/test').Page} page */
const fates = (page) => page.evaluate(() => structuredClone(window.__fates));

/**
 * A player in a browser of their own whose fates are watched.
 * @param {import('@playwright/test').Browser} browser
 * @param {{ reducedMotion?: 'reduce' | 'no-preference' }} [options]
 */
async function openWatched(browser, { reducedMotion = 'no-preference' } = {}) {
  const context = await withoutWebGL(
    await browser.newContext({ viewport: DESKTOP, reducedMotion }),
  );
  await watchFates(context);
  const page = await context.newPage();
  return { context, page, errors: collectErrors(page) };
}

/** The hole as the server builds it, and a shot on it simulated with the server's physics. */
function hole(name) {
  const level = loadLevel(readFileSync(fixture(name), 'utf8'), { parseXml, fileName: name });
  const physics = holePhysics(level);
  const world = createWorld(physics.world);
  /** @param {{ dirX: number, dirY: number, power: number }} shot */
  const simulate = (shot) => {
    const v = shot.power * physics.maxShotSpeed;
    return simulateShot(
      world,
      { ...physics.tee, vx: shot.dirX * v, vy: shot.dirY * v },
      { dtS: physics.dtS, maxTimeS: physics.maxTimeS, record: true, events: true },
    );
  };
  return { level, physics, simulate };
}

/** Starts a course of the given holes: Ada hosts; Grace, if asked, joins by the link. */
async function startCourse(browser, baseUrl, names, { grace = false, reducedMotion } = {}) {
  const ids = [];
  for (const name of names) ids.push(await uploadFixture(baseUrl, name));
  const ada = await openWatched(browser, { reducedMotion });
  const other = grace ? await openWatched(browser, { reducedMotion }) : null;
  const code = await createRoom(ada.page, 'Ada');
  if (other) await joinByLink(other.page, code, 'Grace');
  await pickHoles(ada.page, ids);
  await ada.page.getByTestId('start-game').click();
  for (const p of [ada, other]) if (p) await expect(p.page.getByTestId('course')).toBeVisible();
  return { ada, grace: other };
}

/** The client position of a scene point on the page's course. */
const toClient = (page, x, y) =>
  page.getByTestId('course').evaluate(
    (svg, [sx, sy]) => {
      const m = /** @type {SVGGraphicsElement} */ (svg.querySelector('.scene')).getScreenCTM();
      if (!m) throw new Error('no screen matrix');
      return { x: m.a * sx + m.c * sy + m.e, y: m.b * sx + m.d * sy + m.f };
    },
    [x, y],
  );

/** Every effect of the log that has come and gone, as [kind, t] pairs in order. */
const kindsAndTimes = (log) => log.effects.map((e) => [e.kind, e.t]);

test('a hole in one: the ball sinks into the cup with a ripple and a burst, and both players see the same, at the same time of the shot', async ({
  browser,
  server,
}) => {
  const { ada, grace } = await startCourse(browser, server.url, [STRAIGHT], { grace: true });
  const ace = holeInOne(STRAIGHT);
  const shot = hole(STRAIGHT).simulate(ace);
  expect(shot.outcome).toBe('holed');
  const restS = /** @type {number} */ (shot.restTime);

  await dragShot(ada.page, ace);
  for (const { page } of [ada, grace]) {
    await expect
      .poll(async () => (await fates(page)).effects.filter((e) => e.removedAt !== null).length, {
        timeout: 15_000,
      })
      .toBe(3);
  }
  const seenByAda = await fates(ada.page);
  const seenByGrace = await fates(/** @type {any} */ (grace).page);
  // The same effects, from the same moment of the same replay, on both screens.
  expect(kindsAndTimes(seenByAda)).toEqual([
    ['sink', expect.any(Number)],
    ['ripple', expect.any(Number)],
    ['burst', expect.any(Number)],
  ]);
  expect(kindsAndTimes(seenByGrace)).toEqual(kindsAndTimes(seenByAda));
  const [sink, ripple, burst] = seenByAda.effects;
  expect(sink.t).toBeCloseTo(restS, 5);
  expect(ripple.t).toBe(sink.t);
  // Shown when the ball on screen gets to the cup: the replay's rest time after the release.
  const release = seenByAda.releases[seenByAda.releases.length - 1];
  const sinkAfterMs = /** @type {number} */ (sink.shownAt) - release;
  expect(sinkAfterMs).toBeGreaterThan(0.85 * restS * 1000);
  expect(sinkAfterMs).toBeLessThan(1.15 * restS * 1000 + 100);
  expect(/** @type {number} */ (burst.shownAt)).toBeGreaterThan(
    /** @type {number} */ (sink.shownAt),
  );
  // Short: each is gone within its time.
  for (const e of [...seenByAda.effects, ...seenByGrace.effects]) {
    expect(e.shownAt).not.toBeNull();
    expect(e.removedAt - e.shownAt).toBeLessThan(LONGEST_EFFECT_MS + 400);
  }
  // At the cup, on each screen; Ada's ball left sight at that moment, on both.
  const { level } = hole(STRAIGHT);
  for (const [page, log] of [
    [ada.page, seenByAda],
    [/** @type {any} */ (grace).page, seenByGrace],
  ]) {
    const cup = await toClient(page, level.cup.x, level.cup.y);
    for (const e of log.effects) {
      expect(Math.abs(e.at.x - cup.x)).toBeLessThan(3);
      expect(Math.abs(e.at.y - cup.y)).toBeLessThan(3);
    }
    expect(log.sunk.map((s) => s.player)).toEqual(['Ada']);
    expect(Math.abs(log.sunk[0].at - log.effects[0].shownAt)).toBeLessThan(50);
  }
  // The ace's announcement: big, with its flourish on both screens, grown in and shone once,
  // each animation over (so nothing is left running on it).
  for (const { page } of [ada, /** @type {any} */ (grace)]) {
    const said = announcements(page, /Ada.*hole in one/i);
    await expect(said).toHaveClass(/\bbig\b/);
    await expect
      .poll(async () => {
        const { animations } = await fates(page);
        return animations
          .filter((a) => /Ada.*hole in one/i.test(a.text))
          .map((a) => `${a.name} ${a.event}`)
          .sort();
      })
      .toEqual([
        'big-in animationend',
        'big-in animationstart',
        'big-shine animationend',
        'big-shine animationstart',
      ]);
    expect(await said.evaluate((el) => el.getAnimations().length)).toBe(0);
  }
  expect(ada.errors).toEqual([]);
  expect(/** @type {any} */ (grace).errors).toEqual([]);
  await ada.context.close();
  await /** @type {any} */ (grace).context.close();
});

test('water: a splash, the ball sinks where it went in, and it is back on the tee at once, ready for the next shot', async ({
  browser,
  server,
}) => {
  const { ada } = await startCourse(browser, server.url, [WATER]);
  const intoThePond = { dirX: 1, dirY: 0, power: 0.5 };
  const shot = hole(WATER).simulate(intoThePond);
  expect(shot.outcome).toBe('water');
  const entry = /** @type {any[]} */ (shot.events).filter((e) => e.kind === 'zone').pop();

  const course = ada.page.getByTestId('course');
  const ball = ada.page.getByTestId('ball').first();
  const tee = { x: await ball.getAttribute('data-x'), y: await ball.getAttribute('data-y') };
  await dragShot(ada.page, intoThePond);
  await expect
    .poll(async () => (await fates(ada.page)).effects.map((e) => e.kind), { timeout: 15_000 })
    .toEqual(['splash', 'sink']);
  await expect
    .poll(async () => (await fates(ada.page)).effects.every((e) => e.shownAt !== null))
    .toBe(true);
  const log = await fates(ada.page);
  for (const e of log.effects) expect(e.t).toBeCloseTo(entry.t, 5);
  // Where the ball went in, inside the pond as drawn.
  const at = await toClient(ada.page, entry.x, entry.y);
  const pond = await toClient(ada.page, 170, 40);
  const pondEnd = await toClient(ada.page, 230, 160);
  for (const e of log.effects) {
    expect(Math.abs(e.at.x - at.x)).toBeLessThan(3);
    expect(Math.abs(e.at.y - at.y)).toBeLessThan(3);
    expect(e.at.x).toBeGreaterThan(pond.x - 3);
    expect(e.at.x).toBeLessThan(pondEnd.x);
  }
  expect(log.sunk.map((s) => s.player)).toEqual(['Ada']);
  await saveScreenshot(ada.page, 'fate-splash');

  // Back on the tee and in sight, and free to shoot while the splash was still drawn:
  // nothing waits for the animation.
  await expect(ball).not.toHaveClass(/\bsunk\b/, { timeout: 10_000 });
  await expect(ball).toHaveAttribute('data-x', String(tee.x));
  await expect(ball).toHaveAttribute('data-y', String(tee.y));
  await expect(course).toHaveAttribute('data-can-shoot', 'true');
  await expect
    .poll(async () => (await fates(ada.page)).effects.every((e) => e.removedAt !== null))
    .toBe(true);
  const after = await fates(ada.page);
  const splash = after.effects[0];
  const free = after.canShoot.filter((t) => t > splash.shownAt);
  expect(free.length).toBeGreaterThan(0);
  expect(free[0]).toBeLessThan(splash.removedAt);
  const strokes = Number(await ada.page.getByTestId('stroke-count').textContent());
  await dragShot(ada.page, { dirX: 0, dirY: -1, power: 0.1 });
  await expect(ada.page.getByTestId('stroke-count')).toHaveText(String(strokes + 1));
  expect(ada.errors).toEqual([]);
  await ada.context.close();
});

test('sand puffs where the ball runs in', async ({ browser, server }) => {
  const { ada } = await startCourse(browser, server.url, [SAND]);
  // Straight through the bunker, short of the cup.
  const throughSand = { dirX: 1, dirY: 0, power: 0.45 };
  const sandShot = hole(SAND).simulate(throughSand);
  expect(sandShot.outcome).toBe('rest');
  const sandIn = /** @type {any[]} */ (sandShot.events).find((e) => e.kind === 'zone');
  await dragShot(ada.page, throughSand);
  await expect
    .poll(async () => (await fates(ada.page)).effects.map((e) => [e.kind, e.shownAt !== null]), {
      timeout: 15_000,
    })
    .toEqual([['puff', true]]);
  const [puff] = (await fates(ada.page)).effects;
  expect(puff.t).toBeCloseTo(sandIn.t, 5);
  const at = await toClient(ada.page, sandIn.x, sandIn.y);
  expect(Math.abs(puff.at.x - at.x)).toBeLessThan(3);
  expect(Math.abs(puff.at.y - at.y)).toBeLessThan(3);
  expect((await fates(ada.page)).sunk).toEqual([]);
  expect(ada.errors).toEqual([]);
  await ada.context.close();
});

test('a hard wall hit flashes along the wall it struck, at the moment of the hit', async ({
  browser,
  server,
}) => {
  const { ada } = await startCourse(browser, server.url, [DIAGONAL]);
  const toCup = holeInOne(DIAGONAL);
  const hard = { dirX: -toCup.dirX, dirY: -toCup.dirY, power: 0.9 };
  const shot = hole(DIAGONAL).simulate(hard);
  expect(shot.contacts.length).toBeGreaterThan(0);
  await dragShot(ada.page, hard);
  await expect
    .poll(async () => (await fates(ada.page)).effects.map((e) => e.kind), { timeout: 15_000 })
    .toEqual(expect.arrayContaining(['flash']));
  await expect
    .poll(async () => (await fates(ada.page)).effects.every((e) => e.removedAt !== null), {
      timeout: 15_000,
    })
    .toBe(true);
  const log = await fates(ada.page);
  expect(log.effects.every((e) => e.kind === 'flash')).toBe(true);
  // The first hit is the hardest: it flashes. Every flash is a hit of the replay, shown when
  // the ball on screen gets there, and lit along a wall as drawn on the page.
  const contactTimes = shot.contacts.map((c) => Math.round(c.t * 1e6) / 1e6);
  expect(log.effects[0].t).toBe(contactTimes[0]);
  const release = log.releases[log.releases.length - 1];
  const walls = await ada.page
    .locator('.course .wall')
    .evaluateAll((paths) => paths.map((p) => p.getBoundingClientRect().toJSON()));
  for (const f of log.effects) {
    expect(contactTimes).toContain(f.t);
    expect(f.shownAt - release).toBeGreaterThan(0.85 * f.t * 1000);
    expect(f.removedAt - f.shownAt).toBeLessThan(220 + 400);
    const [x1, y1, x2, y2] = f.line;
    const onAWall = walls.some(
      (w) =>
        Math.min(x1, x2) >= w.x - 4 &&
        Math.max(x1, x2) <= w.x + w.width + 4 &&
        Math.min(y1, y2) >= w.y - 4 &&
        Math.max(y1, y2) <= w.y + w.height + 4,
    );
    expect(onAWall).toBe(true);
    expect(Math.hypot(x2 - x1, y2 - y1)).toBeGreaterThan(5);
  }
  expect(ada.errors).toEqual([]);
  await ada.context.close();
});

test('with prefers-reduced-motion no effect is drawn: the ball just leaves sight in the cup, and the big news does not move', async ({
  browser,
  server,
}) => {
  const { ada } = await startCourse(browser, server.url, [STRAIGHT], { reducedMotion: 'reduce' });
  await dragShot(ada.page, holeInOne(STRAIGHT));
  const said = announcements(ada.page, /Ada.*hole in one/i);
  await expect(said).toHaveClass(/\bbig\b/, { timeout: 15_000 });
  await expect.poll(async () => (await fates(ada.page)).sunk.length).toBe(1);
  await ada.page.waitForTimeout(LONGEST_EFFECT_MS);
  expect((await fates(ada.page)).effects).toEqual([]);
  expect(await said.evaluate((el) => el.getAnimations().length)).toBe(0);
  expect(ada.errors).toEqual([]);
  await ada.context.close();
});

test('an effect that is over is used again, drawn exactly as a new one of the same moment', async ({
  page,
  server,
}) => {
  await page.goto(server.url);
  const html = await page.evaluate(async () => {
    const { createFateLayer, EFFECT } = await import('/course/fate-effects.js');
    const SVG = 'http://www.w3.org/2000/svg';
    const layer = (/** @type {SVGGElement} */ group) => createFateLayer(group, { r: 4, cupR: 6 });
    const groupA = document.createElementNS(SVG, 'g');
    const groupB = document.createElementNS(SVG, 'g');
    const a = layer(groupA);
    const b = layer(groupB);
    const effects = [
      { kind: EFFECT.FLASH, x: 10, y: 20, line: [1, 2, 3, 4] },
      { kind: EFFECT.SINK, x: 5, y: 6, color: '#abcdef' },
      { kind: EFFECT.SPLASH, x: 7, y: 8 },
    ];
    // a: each kind played once and over, then again with other numbers; b: only the second.
    for (const e of effects) a.add(e, 0, 0.5);
    a.frame(100);
    a.frame(5000);
    const first = groupA.childElementCount;
    const again = [
      { kind: EFFECT.FLASH, x: 30, y: 40, line: [9, 8, 7, 6] },
      { kind: EFFECT.SINK, x: 1, y: 2, color: '#123456' },
      { kind: EFFECT.SPLASH, x: 3, y: 4 },
    ];
    const out = [];
    for (const [layerOf, group] of [
      [a, groupA],
      [b, groupB],
    ]) {
      for (const e of again) layerOf.add(e, 6000, 1.25);
      const hidden = group.innerHTML;
      layerOf.frame(6100);
      out.push({ hidden, drawn: group.innerHTML });
    }
    return { first, a: out[0], b: out[1] };
  });
  expect(html.first).toBe(0);
  expect(html.a.drawn).toBe(html.b.drawn);
  expect(html.a.drawn).toContain('x1="9"');
  expect(html.a.drawn).toContain('fill="#123456"');
});
