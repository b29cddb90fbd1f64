#!/usr/bin/env node
/**
 * The client's frame budget in Chromium (issue 15): `npm run bench:client`.
 *
 * The real server (bench/server-process.js) and one page of the real client in Debian's
 * Chromium with the flags of playwright.config.js (WebGL on, so the flag banner waves), at
 * 1000 × 650, joined by its share link to a room of 8 players on tests/fixtures/client/
 * e2e-straight.svg (a walled box). The 7 other players are protocol clients (WebSocket, like
 * bench/load-bots.js): every page draws every ball, so the one page shows 8 balls rolling
 * when the 8 players shoot at once, without 7 more renderers competing for the cores.
 *
 * The room plays simultaneously (everyone shoots when their own ball rests), with a course
 * of the same hole repeated and a hole clock of 1 s: a ball that drops in the cup (a bounce
 * off the walls may) ends the hole a second later, and the next round starts on the next
 * hole, everyone back on the tee. A round that cannot run (the page's ball cannot be shot,
 * fewer than 8 shots go off, the course runs out of holes) fails the bench.
 *
 * Measured in the page, from an init script:
 *   - requestAnimationFrame is wrapped, only to note each callback's id, its frame (one rAF
 *     timestamp) and whose it is: the game's frame (client/screens/game.js `tick`: motion,
 *     ball transforms, labels), the flag banner's (client/flag/banner.js) or another;
 *   - the main thread's time per frame (wall clock): from the first rAF callback of the
 *     frame to a MessageChannel message posted in it, which runs once the frame's rendering
 *     update (style, layout, paint recording, commit) has finished; rasterizing, in software
 *     on this machine, happens off the main thread and is not in it;
 *   - after that update (in the message's task, outside every rAF callback), how many balls'
 *     drawn transforms changed in the frame, and whether the page's own ball moved;
 *   - the frame interval: the difference between consecutive rAF timestamps;
 *   - Long Animation Frames and long tasks (PerformanceObserver), counted per phase;
 *   - release to first move: a capturing pointerup listener notes the release (event
 *     timeStamp, and when it was handled) and where the page's own ball is drawn.
 * Measured by Chrome (CDP, bench/frame-trace.js): the tracing's FireAnimationFrame event of
 * every callback, by its id, with its wall-clock time (`dur`) and the main thread's CPU time
 * (`tdur`); and, in extra rounds after the measured ones, the V8 sampling profiler, to split
 * the callbacks' time between the game's motion, its DOM writes, the flag's cloth step and
 * three.js's render call.
 * Frames are grouped by how many balls moved in them: exactly 8 (8 balls), exactly 1
 * (baseline: the same page, its own ball alone) and 0 while nobody shoots (idle: the flag).
 *   node bench/client.js [--quick]   (--quick: 1 round, to a temp dir)
 */
/* global document, window */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus, loadavg, platform, release, tmpdir, totalmem } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright';
import WebSocket from 'ws';
import config from '../playwright.config.js';
import { DEAD_ZONE_PX, maxDragForViewport } from '../client/input/aim.js';
import { LIMITS } from '../shared/protocol.js';
import { startServerProcess } from './server-process.js';
import { summary } from './percentiles.js';
import {
  animationFrameCallbacks,
  classifiedSamples,
  renderingWork,
  samplesWithin,
} from './frame-trace.js';

const QUICK = process.argv.includes('--quick');
/**
 * Rounds: at least MIN_ROUNDS, then more until MIN_EIGHT_FRAMES frames had all 8 balls
 * moving (a p99 of 300 frames is their 4th largest), at most MAX_ROUNDS.
 */
const MIN_ROUNDS = QUICK ? 1 : 9;
const MAX_ROUNDS = QUICK ? 1 : 20;
const MIN_EIGHT_FRAMES = 300;
/** Rounds of 8 balls after the measured ones, under the sampling profiler. */
const PROFILED_ROUNDS = QUICK ? 1 : 3;
const PROFILE_INTERVAL_US = 100;
/** The main thread's rendering update in the trace (devtools.timeline). */
const RENDERING_EVENTS = new Set([
  'UpdateLayoutTree',
  'Layout',
  'PrePaint',
  'Paint',
  'Layerize',
  'UpdateLayer',
  'Commit',
]);
const KEPT_EVENTS = new Set(['FireAnimationFrame', ...RENDERING_EVENTS]);
const PLAYERS = 8;
const IDLE_MS = 3000;
const VIEWPORT = { width: 1000, height: 650 };
const JS_TARGET_MS = 4;
/** Each shot may end a hole (a ball in the cup): one hole per shot, and one to start on. */
const HOLES = Math.min(LIMITS.maxHoles, 2 * MAX_ROUNDS + PROFILED_ROUNDS + 1);
const ROOT = fileURLToPath(new URL('../', import.meta.url));
const OUT = QUICK
  ? join(tmpdir(), 'flagstick-bench', 'client.md')
  : join(ROOT, 'docs/bench/client.md');
const FIXTURE = join(ROOT, 'tests/fixtures/client/e2e-straight.svg');

/** The cup of e2e-straight.svg, in scene units. */
const CUP = { x: 340, y: 100 };

const sleep = (/** @type {number} */ ms) => new Promise((r) => setTimeout(r, ms));

/** A player on the protocol, shooting only when told; the host also follows the room. */
class Bot {
  /** @param {string} url */
  constructor(url) {
    this.ws = new WebSocket(`${url.replace('http', 'ws')}/ws`, { origin: url });
    this.me = null;
    this.hole = null;
    this.ball = null;
    this.done = false;
    /** The room as the host follows it: the hole's index, who is done with it, shots seen. */
    this.holeIndex = -1;
    this.phase = 'lobby';
    /** @type {Set<string>} */
    this.doneIds = new Set();
    this.shotsSeen = 0;
    /** @type {string[]} who shot, in order */
    this.shooters = [];
    /** @type {Array<() => void>} */
    this.waiters = [];
    this.ws.on('message', (data) => this.onMessage(JSON.parse(String(data))));
    this.opened = new Promise((resolve, reject) => {
      this.ws.once('open', resolve);
      this.ws.once('error', reject);
    });
    this.welcome = new Promise((resolve) => (this.resolveWelcome = resolve));
  }

  /** @param {any} msg */
  send(msg) {
    this.ws.send(JSON.stringify({ v: 1, ...msg }));
  }

  /** @param {any} msg */
  onMessage(msg) {
    if (msg.type === 'welcome') {
      this.me = msg.you;
      this.resolveWelcome(msg);
    } else if (msg.type === 'holeStart') {
      this.hole = msg.hole;
      this.ball = msg.hole.tee;
      this.done = false;
      this.holeIndex = msg.hole.index;
      this.phase = 'playing';
      this.doneIds.clear();
    } else if (msg.type === 'shot') {
      this.shotsSeen += 1;
      this.shooters.push(msg.shot.playerId);
    } else if (msg.type === 'shotResult') {
      if (msg.holeStatus !== null) this.doneIds.add(msg.playerId);
      if (msg.playerId === this.me?.id) {
        this.ball = msg.ball;
        this.done = msg.holeStatus !== null;
      }
    } else if (msg.type === 'holeEnd') {
      this.phase = 'between';
    } else if (msg.type === 'courseEnd') {
      this.phase = 'finished';
    } else if (msg.type === 'error') {
      console.warn(`bot ${this.me?.name}: ${msg.code} ${msg.message}`);
    }
    for (const wake of this.waiters.splice(0)) wake();
  }

  /**
   * Resolves once `test` holds (checked after every message), or fails after `timeoutMs`.
   * @param {() => boolean} test
   * @param {string} what
   * @param {number} timeoutMs
   */
  async until(test, what, timeoutMs) {
    const end = Date.now() + timeoutMs;
    while (!test()) {
      if (Date.now() > end) throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}`);
      await new Promise((wake) => {
        this.waiters.push(wake);
        setTimeout(wake, 200);
      });
    }
  }

  /**
   * Full power, away from the cup, spread: the ball runs into the walls, not the cup.
   * @returns {boolean}  whether a shot was sent
   */
  shoot() {
    if (!this.hole || this.done) return false;
    const cup = this.hole.world.cup;
    const angle =
      Math.atan2(cup.y - this.ball.y, cup.x - this.ball.x) + Math.PI + (Math.random() - 0.5) * 2;
    this.send({ type: 'shot', vx: Math.cos(angle) * 0.95, vy: Math.sin(angle) * 0.95 });
    return true;
  }
}

/** The page's instruments (an init script: it runs before the client's modules). */
function instrument() {
  const w = /** @type {any} */ (window);
  const b = (w.__bench = {
    phase: 'setup',
    frames: /** @type {any[]} */ ([]),
    /** The kind of each rAF callback, by the id requestAnimationFrame returned. */
    kinds: /** @type {Record<number, string>} */ ({}),
    releases: /** @type {any[]} */ ([]),
    loaf: /** @type {any[]} */ ([]),
    longtasks: /** @type {any[]} */ ([]),
  });
  const raf = window.requestAnimationFrame.bind(window);
  const kindCache = new WeakMap();
  const kindOf = (/** @type {Function} */ cb) => {
    let k = kindCache.get(cb);
    if (!k) {
      const src = Function.prototype.toString.call(cb);
      k = src.includes('motion.frame') ? 'game' : src.includes('runtime.frame') ? 'flag' : 'other';
      kindCache.set(cb, k);
    }
    return k;
  };
  const mine = () => document.querySelector('[data-testid="ball"].mine');
  /** @type {Map<Element, string>} */
  let lastTransforms = new Map();
  /** @type {any} */
  let cur = null;
  const channel = new MessageChannel();
  // After the frame's rendering update, in a task of its own: the frame's main-thread time,
  // then (outside every timed callback) which balls the frame moved.
  channel.port1.onmessage = (e) => {
    const f = b.frames[e.data];
    if (f !== cur) return; // a later frame began first: this one stays unattributed
    f.mainMs = performance.now() - f.startMs;
    const now = new Map();
    let moved = 0;
    for (const el of document.querySelectorAll('[data-testid="ball"]')) {
      const t = el.getAttribute('transform') ?? '';
      now.set(el, t);
      if (lastTransforms.has(el) && lastTransforms.get(el) !== t) moved += 1;
    }
    lastTransforms = now;
    f.moved = moved;
  };
  window.requestAnimationFrame = (cb) => {
    const kind = kindOf(cb);
    const id = raf((ts) => {
      if (!cur || cur.ts !== ts) {
        cur = { ts, phase: b.phase, startMs: performance.now(), mainMs: NaN, moved: -1, ids: [] };
        b.frames.push(cur);
        channel.port2.postMessage(b.frames.length - 1);
      }
      cur.ids.push(id);
      cb(ts);
      // Right after the game's frame, while a release waits for its ball to move (a few
      // frames per shot): the first frame that draws it moved.
      const pending = kind === 'game' ? b.releases.at(-1) : null;
      if (pending && pending.frames === undefined && cur.startMs > pending.handledMs) {
        if (mine()?.getAttribute('transform') !== pending.transform) {
          pending.firstMoveMs = performance.now();
          pending.frames = b.frames.filter((g) => g.startMs > pending.handledMs).length;
        }
      }
    });
    b.kinds[id] = kind;
    return id;
  };
  window.addEventListener(
    'pointerup',
    (e) => {
      b.releases.push({
        phase: b.phase,
        atMs: e.timeStamp,
        handledMs: performance.now(),
        transform: mine()?.getAttribute('transform') ?? '',
      });
    },
    { capture: true },
  );
  const observe = (/** @type {string} */ type, /** @type {any[]} */ into) => {
    if (!PerformanceObserver.supportedEntryTypes?.includes(type)) return;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) into.push({ phase: b.phase, duration: e.duration });
    }).observe({ type, buffered: true });
  };
  b.observed = ['long-animation-frame', 'longtask'].filter((t) =>
    PerformanceObserver.supportedEntryTypes?.includes(t),
  );
  observe('long-animation-frame', b.loaf);
  observe('longtask', b.longtasks);
}

/**
 * What the page shows of the game, for a round that fails.
 * @param {import('playwright').Page} page
 */
const pageState = (page) =>
  page.evaluate(() => {
    const text = (/** @type {string} */ id) =>
      document.querySelector(`#${id}`)?.textContent?.trim() ?? '(none)';
    const course = document.querySelector('[data-testid="course"]');
    const toasts = [...document.querySelectorAll('[data-testid="toast"]')]
      .map((t) => t.textContent?.trim())
      .slice(-3);
    return `HUD "${text('hud-hole')}", turn "${text('hud-turn')}", strokes ${text('stroke-count')}, can-shoot ${course?.getAttribute('data-can-shoot')}, moving ${course?.getAttribute('data-moving')}, last toasts ${JSON.stringify(toasts)}`;
  });

/**
 * Shoots from the page with a real mouse drag from the middle of the course, away from the
 * cup, spread, at 95 % power; `atRelease` runs just before the button goes up.
 * @param {import('playwright').Page} page
 * @param {() => void} [atRelease]
 */
async function pageShot(page, atRelease = () => {}) {
  const course = page.getByTestId('course');
  try {
    await page.waitForFunction(
      () =>
        document.querySelector('[data-testid="course"]')?.getAttribute('data-can-shoot') === 'true',
      null,
      { timeout: 15_000 },
    );
  } catch {
    throw new Error(`the page cannot shoot after 15 s: ${await pageState(page)}`);
  }
  const box = await course.boundingBox();
  if (!box) throw new Error('the course is not on screen');
  const ball = await page.evaluate(() => {
    const el = document.querySelector('[data-testid="ball"].mine');
    return { x: Number(el?.getAttribute('data-x')), y: Number(el?.getAttribute('data-y')) };
  });
  // The scene direction of the shot: away from the cup, spread.
  const angle = Math.atan2(CUP.y - ball.y, CUP.x - ball.x) + Math.PI + (Math.random() - 0.5) * 1.6;
  const length =
    DEAD_ZONE_PX + 0.95 * (maxDragForViewport(VIEWPORT.width, VIEWPORT.height) - DEAD_ZONE_PX);
  const from = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  const to = { x: from.x - Math.cos(angle) * length, y: from.y - Math.sin(angle) * length };
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) {
    await page.mouse.move(from.x + ((to.x - from.x) * i) / 8, from.y + ((to.y - from.y) * i) / 8);
  }
  atRelease();
  await page.mouse.up();
}

/** Waits until the page's balls are all at rest again. */
async function settle(/** @type {import('playwright').Page} */ page) {
  const moving = (/** @type {string} */ value) =>
    page.waitForFunction(
      (v) => document.querySelector('[data-testid="course"]')?.getAttribute('data-moving') === v,
      value,
      { timeout: value === 'true' ? 5000 : 30_000 },
    );
  try {
    await moving('true');
    await moving('false');
  } catch {
    throw new Error(`the balls did not roll and come to rest: ${await pageState(page)}`);
  }
  await sleep(300);
}

/**
 * The room after a shot: when a player is done with the hole (a ball in the cup), the hole
 * clock ends it and the next hole starts; this waits for it, so every round starts with all
 * 8 players able to shoot.
 * @param {import('playwright').Page} page
 * @param {Bot} host
 * @param {(phase: string) => Promise<void>} setPhase
 * @returns {Promise<boolean>}  whether a new hole was needed
 */
async function readyHole(page, host, setPhase) {
  if (host.phase === 'playing' && host.doneIds.size === 0) return false;
  const from = host.holeIndex;
  await setPhase('between');
  await host.until(
    () => host.phase === 'finished' || (host.phase === 'playing' && host.holeIndex > from),
    `the hole after hole ${from + 1} (phase ${host.phase})`,
    30_000,
  );
  if (host.phase === 'finished') throw new Error(`the course's ${HOLES} holes ran out`);
  // The HUD shows the new hole at once; the course view is rebuilt once its physics loads.
  try {
    await page.waitForFunction(
      (n) =>
        document
          .querySelector('[data-testid="course"]')
          ?.getAttribute('aria-label')
          ?.startsWith(`Hole ${n} of`) &&
        document.querySelectorAll('[data-testid="ball"]').length === 8,
      host.holeIndex + 1,
      { timeout: 15_000 },
    );
  } catch {
    throw new Error(`hole ${host.holeIndex + 1} is not on screen: ${await pageState(page)}`);
  }
  await sleep(500);
  return true;
}

const f1 = (/** @type {number} */ v) => (Number.isFinite(v) ? v.toFixed(2) : '—');
const ratio = (/** @type {number} */ a, /** @type {number} */ b) =>
  b > 0 && Number.isFinite(a) ? `${(a / b).toFixed(1)}×` : '—';

/**
 * Which part of the client a profile sample's stack is in (its outermost match wins).
 * @param {Array<{ functionName: string, url: string }>} stack  root first
 */
function component(stack) {
  for (const [i, { functionName: fn, url }] of stack.entries()) {
    // game.js followShots: a shot's sounds and its fate effects, as their moments come due.
    if (fn === 'followShots') {
      const inner = stack.slice(i + 1);
      if (inner.some((f) => f.functionName === 'shotCues')) return 'sound cues';
      if (inner.some((f) => /\/audio\/(audio|synth)\.js$/.test(f.url))) return 'sound synthesis';
      if (inner.some((f) => f.functionName === 'playFate' || f.url.endsWith('/fate-effects.js')))
        return 'fate effects';
      return 'sounds';
    }
    if (url.endsWith('/game/ball-motion.js')) return 'motion';
    if (url.endsWith('/course/flagstick.js')) return 'flagstick';
    if (url.endsWith('/course/fate-effects.js')) return 'fate effects';
    if (url.endsWith('/course/camera.js')) return 'camera';
    if (fn === 'setBallPosition') return 'ball transforms';
    if (fn === 'layoutLabels') return 'labels';
    if (url.endsWith('/flag/flag-runtime.js') && fn === 'frame')
      return stack.slice(i + 1).some((f) => /\/three\/three\.(module|core)\.js$/.test(f.url))
        ? 'cloth step in three.js'
        : 'cloth step';
    if (url.endsWith('/flag/flag-view.js') && fn === 'render') return 'three render';
  }
  const leaf = stack.at(-1)?.functionName ?? '';
  return leaf.startsWith('(') ? leaf : 'rest';
}

/** The components the report names, with where they are. */
const COMPONENTS = {
  game: [
    ['motion', '`motion.frame` (client/game/ball-motion.js: the replays sampled)'],
    ['ball transforms', '`view.setBallPosition` (client/course/course-view.js: SVG attributes)'],
    ['labels', '`view.layoutLabels` (client/course/course-view.js)'],
    [
      'flagstick',
      "`flagstick.frame` (client/course/flagstick.js: the cup's cloth stepped on the CPU and drawn in the SVG)",
    ],
    [
      'fate effects',
      '`view.playFate`, `fateLayer.frame` (client/course/fate-effects.js: the sinks, splashes, flashes, made from `followShots` and drawn)',
    ],
    [
      'camera',
      '`camera.step`, `camera.follow` (client/course/camera.js: the zoomed view following a ball)',
    ],
    [
      'sound cues',
      "`shotCues` (client/audio/sounds.js: a shot's sounds, once per shot, from `followShots`)",
    ],
    [
      'sound synthesis',
      '`audio.play` (client/audio/audio.js, synth.js: Web Audio nodes per sound, from `followShots`)',
    ],
    ['sounds', 'the rest of `followShots` (client/screens/game.js: the moments due)'],
  ],
  flag: [
    [
      'cloth step in three.js',
      '`runtime.frame` (client/flag/flag-runtime.js `FlagRuntime.frame`), inside three.js: the GPU passes of each substep (`WebGLRenderer.render`, `setRenderTarget`)',
    ],
    [
      'cloth step',
      "`runtime.frame`, the rest: the substeps' own code (shared/flag/simulation.js `step`), the normals",
    ],
    [
      'three render',
      '`view.render` (client/flag/flag-view.js `FlagView.render`: the one three.js `WebGLRenderer.render` that draws the banner)',
    ],
  ],
};

async function main() {
  const started = new Date();
  const load0 = loadavg();
  const logFile = join(tmpdir(), `flagstick-bench-client-${process.pid}.log`);
  const server = await startServerProcess({
    root: ROOT,
    env: {
      LOG_LEVEL: 'warn',
      ROOMS_PER_IP_PER_MIN: '200',
      UPLOADS_PER_IP_PER_HOUR: '500',
      BETWEEN_HOLES_MS: '1000',
    },
    logFile,
  });
  const browser = await chromium.launch(/** @type {any} */ (config).use.launchOptions);
  /** @type {Bot[]} */
  const bots = [];
  try {
    const res = await fetch(`${server.url}/api/levels`, {
      method: 'POST',
      headers: { 'Content-Type': 'image/svg+xml' },
      body: readFileSync(FIXTURE),
    });
    const uploaded = await res.json();
    const levelId = uploaded.id ?? uploaded.level?.id;
    if (!levelId) throw new Error(`upload answered ${res.status}: ${JSON.stringify(uploaded)}`);

    // A protocol player hosts; 6 more join by code; the page joins by the share link.
    const host = new Bot(server.url);
    bots.push(host);
    await host.opened;
    host.send({ type: 'create', name: 'Bot 1' });
    const { room } = await host.welcome;
    host.send({
      type: 'configure',
      course: { holes: Array(HOLES).fill(levelId) },
      mode: 'simultaneous',
      maxStrokes: LIMITS.maxStrokesMax,
      holeTimeLimitS: 1,
    });
    for (let i = 2; i < PLAYERS; i++) {
      const bot = new Bot(server.url);
      bots.push(bot);
      await bot.opened;
      bot.send({ type: 'join', code: room.code, name: `Bot ${i}` });
      await bot.welcome;
    }
    const context = await browser.newContext({ viewport: VIEWPORT });
    await context.addInitScript(instrument);
    const page = await context.newPage();
    // What the page did with its drags and which shots it sent: named when a round stalls.
    /** @type {string[]} */
    const pageLog = [];
    const note = (/** @type {string} */ line) => pageLog.push(line) > 40 && pageLog.shift();
    page.on('websocket', (ws) =>
      ws.on('framesent', (f) => {
        const text = String(f.payload);
        if (text.includes('"type":"shot"')) note(`sent ${text.slice(0, 120)}`);
      }),
    );
    page.on('console', (m) => {
      if (m.text().startsWith('bench-input ')) note(m.text());
    });
    await page.addInitScript(() => {
      for (const type of ['pointerdown', 'pointerup']) {
        window.addEventListener(
          type,
          (e) => {
            const c = document.querySelector('[data-testid="course"]');
            const n = document.querySelector('[data-testid="aim-refusal"]');
            console.debug(
              `bench-input ${type} at ${Math.round(e.clientX)},${Math.round(e.clientY)}: can-shoot ${c?.getAttribute('data-can-shoot')}, ${c?.getAttribute('aria-label')?.slice(0, 14)}, note ${n?.getAttribute('visibility')} ${n?.textContent ?? ''}`,
            );
          },
          true,
        );
      }
    });
    /** @type {string[]} */
    const errors = [];
    page.on('pageerror', (err) => errors.push(err.message));
    page.on('console', (msg) => msg.type() === 'error' && errors.push(msg.text()));
    await page.goto(`${server.url}/join/${room.code}`);
    await page.getByTestId('player-name').fill('Page');
    await page.getByTestId('player-name').press('Enter');
    await page.getByTestId('room-code').waitFor();
    await page.waitForFunction(
      (n) => document.querySelectorAll('[data-testid="player-list"] li').length === n,
      PLAYERS,
    );
    await sleep(300);
    host.send({ type: 'start' });
    await page.waitForFunction(
      () => document.querySelectorAll('[data-testid="ball"]').length === 8,
    );
    // The banner mounts after the hole (client/game/flag-slot.js imports client/flag/banner.js,
    // which shows a static banner until the shaders load, then the GPU cloth).
    let flagMode = '';
    try {
      await page.waitForFunction(
        () =>
          document
            .querySelector('#flag-banner [data-testid="flag-canvas"]')
            ?.getAttribute('data-mode')
            ?.startsWith('gpu'),
        null,
        { timeout: 30_000 },
      );
    } finally {
      flagMode = await page.evaluate(
        () =>
          document
            .querySelector('#flag-banner [data-testid="flag-canvas"]')
            ?.getAttribute('data-mode') ??
          (document.querySelector('[data-testid="flag-fallback"]') ? 'text fallback' : 'none'),
      );
    }
    if (!flagMode.startsWith('gpu'))
      throw new Error(`the flag banner is not waving after 30 s (mode: ${flagMode})`);
    const setPhase = async (/** @type {string} */ p) => {
      await page.evaluate((phase) => /** @type {any} */ (window.__bench.phase = phase), p);
    };
    await sleep(1500); // the flag's first frames, the artwork painted

    const cdp = await context.newCDPSession(page);
    /** @type {any[]} */
    const traceEvents = [];
    cdp.on('Tracing.dataCollected', ({ value }) => {
      for (const e of value) if (KEPT_EVENTS.has(e.name)) traceEvents.push(e);
    });
    const traced = new Promise((resolve) => cdp.once('Tracing.tracingComplete', resolve));
    await cdp.send('Tracing.start', {
      categories: 'devtools.timeline',
      transferMode: 'ReportEvents',
    });
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: PROFILE_INTERVAL_US });

    await setPhase('idle');
    await sleep(IDLE_MS);
    let holesPlayed = 1;
    /** @type {any[]} */
    const profiles = [];
    /** One round: the page alone (`one`, unless null), then all 8 at once (`eight`). */
    const round = async (/** @type {string | null} */ one, /** @type {string} */ eight) => {
      if (one) {
        if (await readyHole(page, host, setPhase)) holesPlayed += 1;
        await setPhase(one);
        await pageShot(page);
        await settle(page);
      }
      if (await readyHole(page, host, setPhase)) holesPlayed += 1;
      await setPhase(eight);
      const before = host.shotsSeen;
      const profiling = eight === 'profiled';
      if (profiling) await cdp.send('Profiler.start');
      /** @type {Bot[]} */
      const idle = [];
      await pageShot(page, () => {
        for (const bot of bots) if (!bot.shoot()) idle.push(bot);
      });
      if (idle.length) throw new Error(`${idle.length} bots were done with the hole`);
      try {
        await host.until(() => host.shotsSeen - before >= PLAYERS, `${PLAYERS} shots`, 10_000);
      } catch (err) {
        const seen = host.shooters.slice(before);
        const botIds = bots.map((b) => b.me?.id);
        const missing = bots.filter((b) => !seen.includes(b.me?.id)).map((b) => b.me?.name);
        if (!seen.some((id) => !botIds.includes(id))) missing.push('the page');
        throw new Error(
          `${err instanceof Error ? err.message : err}: ${seen.length} seen, none from ${missing.join(', ')}; hole ${host.holeIndex + 1}, phase ${host.phase}, ${host.doneIds.size} done; page: ${await pageState(page)}; the page's last input and shots: ${pageLog.slice(-6).join(' | ')}`,
          { cause: err },
        );
      }
      await settle(page);
      if (profiling) profiles.push((await cdp.send('Profiler.stop')).profile);
    };
    const eightFrames = () =>
      page.evaluate(
        (n) =>
          /** @type {any} */ (window).__bench.frames.filter(
            (/** @type {any} */ f) => f.phase === 'eight' && f.moved === n,
          ).length,
        PLAYERS,
      );
    let rounds = 0;
    while (
      rounds < MIN_ROUNDS ||
      (rounds < MAX_ROUNDS && (await eightFrames()) < MIN_EIGHT_FRAMES)
    ) {
      try {
        await round('one', 'eight');
      } catch (err) {
        throw new Error(`round ${rounds + 1} could not run: ${err}`, { cause: err });
      }
      rounds += 1;
      console.log(`round ${rounds} done`);
    }
    for (let r = 0; r < PROFILED_ROUNDS; r++) {
      try {
        await round(null, 'profiled');
      } catch (err) {
        throw new Error(`profiled round ${r + 1} of ${PROFILED_ROUNDS} could not run: ${err}`, {
          cause: err,
        });
      }
      console.log(`profiled round ${r + 1}/${PROFILED_ROUNDS} done`);
    }
    await setPhase('done');
    await cdp.send('Tracing.end');
    await traced;
    const data = await page.evaluate(() => /** @type {any} */ (window).__bench);
    const version = browser.version();
    await context.close();
    const load1 = loadavg();

    // Each frame's callbacks, from the trace: wall clock (dur) and thread time (tdur).
    const calls = animationFrameCallbacks(traceEvents);
    const frames = /** @type {any[]} */ (data.frames);
    // The rendering update after a frame's callbacks, up to the next frame's first callback.
    const fire = traceEvents.find((e) => e.name === 'FireAnimationFrame');
    const rendering = fire ? renderingWork(traceEvents, RENDERING_EVENTS, fire) : [];
    let r = 0;
    for (let i = 0; i < frames.length; i++) {
      const f = frames[i];
      f.intervalMs = i > 0 ? f.ts - frames[i - 1].ts : NaN;
      f.traced = f.ids.length > 0 && f.ids.every((/** @type {number} */ id) => calls.has(id));
      for (const kind of ['game', 'flag', 'other', 'js', 'render']) f[kind] = { wall: 0, cpu: 0 };
      if (!f.traced) continue;
      const fromUs = /** @type {any} */ (calls.get(f.ids[0])).tsUs;
      const next = frames[i + 1]?.ids?.[0];
      const toUs = calls.get(next)?.tsUs ?? Infinity;
      while (r < rendering.length && rendering[r].tsUs < fromUs) r += 1;
      for (; r < rendering.length && rendering[r].tsUs < toUs; r += 1) {
        f.render.wall += rendering[r].wallMs;
        f.render.cpu += rendering[r].cpuMs;
      }
      for (const id of f.ids) {
        const c = /** @type {import('./frame-trace.js').CallbackTiming} */ (calls.get(id));
        for (const kind of [data.kinds[id] ?? 'other', 'js']) {
          f[kind].wall += c.wallMs;
          f[kind].cpu += c.cpuMs;
        }
      }
    }
    const want = { idle: 0, one: 1, eight: PLAYERS };
    const inPhase = (/** @type {string} */ phase, /** @type {number} */ moved) =>
      frames.filter((f, i) => i > 0 && f.phase === phase && f.moved === moved && f.traced);
    const stats = Object.fromEntries(
      Object.entries(want).map(([phase, moved]) => {
        const set = inPhase(phase, moved);
        const of = (/** @type {(f: any) => number} */ get) =>
          summary(
            set
              .map(get)
              .filter(Number.isFinite)
              .sort((a, b) => a - b),
          );
        return [
          phase,
          {
            n: set.length,
            unattributed: frames.filter((f) => f.phase === phase && f.moved === -1).length,
            gameCpu: of((f) => f.game.cpu),
            gameWall: of((f) => f.game.wall),
            flagCpu: of((f) => f.flag.cpu),
            flagWall: of((f) => f.flag.wall),
            jsCpu: of((f) => f.js.cpu),
            jsWall: of((f) => f.js.wall),
            main: of((f) => f.mainMs),
            renderCpu: of((f) => f.render.cpu),
            frameCpu: of((f) => f.js.cpu + f.render.cpu),
            interval: of((f) => f.intervalMs),
            loaf: data.loaf.filter((/** @type {any} */ e) => e.phase === phase).length,
            longtasks: data.longtasks.filter((/** @type {any} */ e) => e.phase === phase).length,
          },
        ];
      }),
    );

    // The profiled rounds' 8-ball frames: the samples inside the game's and the flag's
    // callbacks, by component, scaled to those callbacks' mean thread time per frame.
    const profiled = inPhase('profiled', PLAYERS);
    const samples = profiles.flatMap((p) => classifiedSamples(p, component));
    const split = Object.fromEntries(
      /** @type {const} */ (['game', 'flag']).map((kind) => {
        const spans = profiled.flatMap((f) =>
          f.ids
            .filter((/** @type {number} */ id) => data.kinds[id] === kind)
            .map((/** @type {number} */ id) => calls.get(id)),
        );
        const counts = samplesWithin(samples, spans);
        const total = [...counts.values()].reduce((s, c) => s + c, 0);
        const meanCpuMs = profiled.reduce((s, f) => s + f[kind].cpu, 0) / (profiled.length || 1);
        const meanWallMs = profiled.reduce((s, f) => s + f[kind].wall, 0) / (profiled.length || 1);
        return [kind, { counts, total, meanCpuMs, meanWallMs }];
      }),
    );

    const releases = /** @type {any[]} */ (data.releases).filter(
      (r) => r.phase === 'one' || r.phase === 'eight',
    );
    const moveFrames = releases.map((r) => r.frames ?? NaN);
    const moveMs = releases.map((r) => (r.firstMoveMs ?? NaN) - r.atMs);
    const handlingMs = releases.map((r) => r.handledMs - r.atMs);
    const worstFrames = Math.max(...moveFrames);
    const s8 = stats.eight;
    const s1 = stats.one;
    const s0 = stats.idle;
    const met = (/** @type {number} */ v) => (s8.n > 0 && v <= JS_TARGET_MS ? 'met' : 'NOT met');
    const moveMet = releases.length > 0 && worstFrames <= 1;
    const p99Rank = (/** @type {number} */ n) =>
      n === 0
        ? 'no frames'
        : n < 100
          ? `the largest of ${n}: too few for a p99`
          : `the ${n - Math.floor(0.99 * n)}th largest of ${n}`;
    const cpu = cpus();
    const sorted = (/** @type {number[]} */ v) =>
      [...v].filter(Number.isFinite).sort((a, b) => a - b);
    const row = (/** @type {string} */ name, /** @type {any} */ s, /** @type {any} */ base) =>
      `| ${name} | ${f1(s.p50)} | ${f1(s.p99)} | ${f1(s.max)} | ${ratio(s.p50, base.p50)} | ${ratio(s.p99, base.p99)} |`;
    const splitRows = (/** @type {'game' | 'flag'} */ kind) => {
      const { counts, total, meanCpuMs, meanWallMs } = split[kind];
      const named = COMPONENTS[kind].map(([key, where]) => [key, where, counts.get(key) ?? 0]);
      const rest = total - named.reduce((s, [, , c]) => s + Number(c), 0);
      return [
        ...named,
        ['rest', 'the rest of the callback (its own code, GC, the engine)', rest],
      ].map(
        ([, where, c]) =>
          `| ${kind === 'game' ? "game's frame" : 'flag banner'} | ${where} | ${c} | ${total ? ((100 * Number(c)) / total).toFixed(0) : '—'} % | ${f1(total ? (meanCpuMs * Number(c)) / total : NaN)} | ${f1(total ? (meanWallMs * Number(c)) / total : NaN)} |`,
      );
    };
    const top = (/** @type {'game' | 'flag'} */ kind) => {
      const { counts, total, meanCpuMs } = split[kind];
      const [key, c] = [...counts.entries()].sort((a, b) => b[1] - a[1])[0] ?? ['—', 0];
      return `${key} ${total ? ((100 * c) / total).toFixed(0) : '—'} % (${f1(total ? (meanCpuMs * c) / total : NaN)} ms of ${f1(meanCpuMs)})`;
    };
    const mean = (/** @type {any[]} */ set, /** @type {(f: any) => number} */ get) =>
      set.reduce((s, f) => s + get(f), 0) / (set.length || 1);
    const lines = [
      '# Client frame benchmark',
      '',
      'Generated by `npm run bench:client` (`bench/client.js`); do not edit by hand.',
      '',
      `- **Date:** ${started.toISOString()}`,
      `- **Command:** \`node bench/client.js${QUICK ? ' --quick' : ''}\``,
      `- **Machine:** ${cpu[0]?.model ?? 'unknown CPU'}, ${cpu.length} cores, ${Math.round(totalmem() / 2 ** 30)} GiB, ${platform()} ${release()}, Node.js ${process.version}; Chromium ${version} (Debian's, headless, the flags of playwright.config.js: WebGL 2 through SwiftShader, every pixel drawn in software); load average ${load0[0].toFixed(1)} at the start, ${load1[0].toFixed(1)} at the end (a shared machine: other engineers run Chromium on it at the same time).`,
      `- **Set-up:** the real server in its own process; one page of the client at ${VIEWPORT.width} × ${VIEWPORT.height}, joined by its share link to a room of ${PLAYERS} players, simultaneous mode, on a course of tests/fixtures/client/e2e-straight.svg (a walled 380 × 180 box) ${HOLES} times over with a hole clock of 1 s, so that a ball in the cup ends the hole and the next round starts on the next (${holesPlayed} holes played); the flag banner waving (mode ${flagMode}); the ${PLAYERS - 1} other players are WebSocket clients (every page draws every ball, so one renderer shows all 8). ${rounds} rounds (at least ${MIN_ROUNDS}, more until ${MIN_EIGHT_FRAMES} frames had 8 balls moving, at most ${MAX_ROUNDS}), every one run, of: the page shoots alone (1 ball), then the page and the ${PLAYERS - 1} others shoot at once (8 balls, the others' shots sent as the page's mouse button goes up), all at 95 % power away from the cup, off the walls; then ${PROFILED_ROUNDS} rounds of 8 balls under the sampling profiler, kept out of the timings. Idle: ${IDLE_MS / 1000} s before the first shot, nothing rolling, the flag waving.`,
      '',
      '## Verdict',
      '',
      `CPU is the main thread's thread time (Chrome's tracing, \`tdur\`): the work itself. Wall is the same callbacks' wall-clock time (\`dur\`): the work plus any time the thread waited for one of the ${cpu.length} cores, which the load average of ${load0[0].toFixed(1)} to ${load1[0].toFixed(1)} makes common here.`,
      '',
      `- **JavaScript per frame with 8 balls, target ≤ ${JS_TARGET_MS} ms at p99: ${met(s8.jsCpu.p99)} on CPU, ${met(s8.jsWall.p99)} on wall clock.** All the page's animation-frame callbacks (the game's frame and the flag's) took ${f1(s8.jsCpu.p50)} / ${f1(s8.jsCpu.p99)} ms of CPU at p50 / p99 over ${s8.n} frames with all 8 balls moving (the p99 is ${p99Rank(s8.n)}), ${f1(s8.jsWall.p50)} / ${f1(s8.jsWall.p99)} ms wall; with the page's ball alone ${f1(s1.jsCpu.p50)} / ${f1(s1.jsCpu.p99)} ms CPU (${ratio(s8.jsCpu.p99, s1.jsCpu.p99)} at p99), idle ${f1(s0.jsCpu.p50)} / ${f1(s0.jsCpu.p99)} ms CPU.`,
      `- **The game's frame alone** (\`tick\` of client/screens/game.js): ${f1(s8.gameCpu.p50)} / ${f1(s8.gameCpu.p99)} ms CPU at p50 / p99 with 8 balls (${met(s8.gameCpu.p99)} on its own), ${f1(s8.gameWall.p50)} / ${f1(s8.gameWall.p99)} ms wall, against ${f1(s1.gameCpu.p50)} / ${f1(s1.gameCpu.p99)} ms CPU with 1 ball (${ratio(s8.gameCpu.p50, s1.gameCpu.p50)} at p50). **The flag banner's:** ${f1(s8.flagCpu.p50)} / ${f1(s8.flagCpu.p99)} ms CPU, ${f1(s8.flagWall.p50)} / ${f1(s8.flagWall.p99)} ms wall, ${f1(s0.flagCpu.p50)} / ${f1(s0.flagCpu.p99)} ms CPU idle: the flag costs the same whatever rolls.`,
      `- **What dominates** (sampling profiler, ${split.game.total + split.flag.total} samples in the callbacks of ${profiled.length} frames with 8 balls moving): in the game's frame ${top('game')}; in the flag's ${top('flag')}. The table below has every part.`,
      `- **Release to first move, target within one frame: ${moveMet ? 'met' : 'NOT met'}.** Over ${releases.length} shots the page's ball was drawn moved in frame ${[...new Set(moveFrames)].sort((a, b) => a - b).join(' or ')} after the release was handled (1: the first frame that starts after the pointerup's handler), ${f1(Math.min(...moveMs))} to ${f1(Math.max(...moveMs))} ms after the pointerup's timeStamp to the end of that frame's game callback (median ${f1(summary(sorted(moveMs)).p50)} ms; of it, the event reached its handler ${f1(summary(sorted(handlingMs)).p50)} ms after its timeStamp, median): the client predicts its own shot (\`motion.predict\` in \`shoot()\`), it does not wait for the server.`,
      `- **The frame, apart from the JavaScript:** the main thread's rendering update after the callbacks (style, layout, paint recording, layerizing, commit: the trace's ${[...RENDERING_EVENTS].map((n) => `\`${n}\``).join(', ')}) took ${f1(s8.renderCpu.p50)} / ${f1(s8.renderCpu.p99)} ms of CPU at p50 / p99 with 8 balls (${f1(s1.renderCpu.p50)} / ${f1(s1.renderCpu.p99)} with 1, ${f1(s0.renderCpu.p50)} / ${f1(s0.renderCpu.p99)} idle), so the main thread's CPU per frame, callbacks and update, was ${f1(s8.frameCpu.p50)} / ${f1(s8.frameCpu.p99)} ms. On the wall clock the whole main-thread frame took ${f1(s8.main.p50)} / ${f1(s8.main.p99)} ms (${f1(s1.main.p50)} / ${f1(s1.main.p99)} with 1 ball, ${f1(s0.main.p50)} / ${f1(s0.main.p99)} idle); the frame interval, which includes waiting for the software rasterizer and the GPU process, was ${f1(s8.interval.p50)} / ${f1(s8.interval.p99)} ms (${f1(s1.interval.p50)} / ${f1(s1.interval.p99)} with 1 ball, ${f1(s0.interval.p50)} / ${f1(s0.interval.p99)} idle).`,
      '',
      '## Per frame, ms',
      '',
      "Ratios are to the same figure with the page's ball rolling alone (the baseline, same page, same run).",
      '',
      `| 8 balls rolling (${s8.n} frames) | p50 | p99 | max | × 1 ball (p50) | × 1 ball (p99) |`,
      '| --------------- | --: | --: | --: | -------------: | -------------: |',
      row('all rAF JS, CPU', s8.jsCpu, s1.jsCpu),
      row('all rAF JS, wall', s8.jsWall, s1.jsWall),
      row("game's frame (`tick`), CPU", s8.gameCpu, s1.gameCpu),
      row("game's frame (`tick`), wall", s8.gameWall, s1.gameWall),
      row('flag banner, CPU', s8.flagCpu, s1.flagCpu),
      row('flag banner, wall', s8.flagWall, s1.flagWall),
      row('rendering update, CPU', s8.renderCpu, s1.renderCpu),
      row('main thread, callbacks and update, CPU', s8.frameCpu, s1.frameCpu),
      row('main thread, whole frame, wall', s8.main, s1.main),
      row('frame interval', s8.interval, s1.interval),
      '',
      '| phase | frames | game CPU p50 / p99 | game wall p50 / p99 | all rAF JS CPU p50 / p99 | all rAF JS wall p50 / p99 | main thread CPU p50 / p99 | main thread wall p50 / p99 | interval p50 / p99 | long animation frames | long tasks |',
      '| ----- | -----: | -----------------: | ------------------: | -----------------------: | ------------------------: | ------------------------: | --------------------: | -----------------: | --------------------: | ---------: |',
      ...Object.entries(stats).map(
        ([phase, s]) =>
          `| ${phase === 'idle' ? 'idle (0 balls, the flag)' : phase === 'one' ? '1 ball (baseline)' : '8 balls'} | ${s.n} | ${f1(s.gameCpu.p50)} / ${f1(s.gameCpu.p99)} | ${f1(s.gameWall.p50)} / ${f1(s.gameWall.p99)} | ${f1(s.jsCpu.p50)} / ${f1(s.jsCpu.p99)} | ${f1(s.jsWall.p50)} / ${f1(s.jsWall.p99)} | ${f1(s.frameCpu.p50)} / ${f1(s.frameCpu.p99)} | ${f1(s.main.p50)} / ${f1(s.main.p99)} | ${f1(s.interval.p50)} / ${f1(s.interval.p99)} | ${data.observed.includes('long-animation-frame') ? s.loaf : 'n/a'} | ${data.observed.includes('longtask') ? s.longtasks : 'n/a'} |`,
      ),
      '',
      '## Where the callbacks spend it, 8 balls',
      '',
      `The V8 sampling profiler (every ${PROFILE_INTERVAL_US} µs asked) over ${PROFILED_ROUNDS} extra rounds; the samples that fall inside the game's and the flag's callbacks of the ${profiled.length} frames with all 8 balls moving, by the outermost function of their stack named here. The sampler runs on a wall-clock timer and also samples a thread blocked in a call (waiting for the GPU process's answer, say), so the shares are of the callback's time on the thread, running or blocked; the ms are the share times the callback's mean CPU time, and its mean wall time, in those frames (game ${f1(split.game.meanCpuMs)} ms CPU and ${f1(split.game.meanWallMs)} ms wall, flag ${f1(split.flag.meanCpuMs)} and ${f1(split.flag.meanWallMs)} ms, under the profiler; ${f1(mean(inPhase('eight', PLAYERS), (f) => f.game.cpu))} and ${f1(mean(inPhase('eight', PLAYERS), (f) => f.flag.cpu))} ms CPU in the measured rounds without it): estimates, rough for a part of few samples.`,
      '',
      '| callback | part | samples | share | ≈ ms per frame, CPU | ≈ ms per frame, wall |',
      '| -------- | ---- | ------: | ----: | ------------------: | -------------------: |',
      ...splitRows('game'),
      ...splitRows('flag'),
      '',
      '## How it is measured',
      '',
      "- **JavaScript per frame:** an init script wraps `requestAnimationFrame` to note each callback's id, its frame (one rAF timestamp) and whose it is: the game's if its source calls `motion.frame` (`tick` in client/screens/game.js: the replayed motion of every ball, their SVG transforms, the name labels' layout), the flag's if it is the banner's cloth loop (client/flag/banner.js: the cloth step and three.js's render, whose WebGL calls only queue commands for the GPU process). Chrome's tracing (CDP `Tracing.start`, category `devtools.timeline`) records a `FireAnimationFrame` event for each callback, with that id: its `dur` (wall clock, µs) and `tdur` (the main thread's CPU time in it). A frame's JavaScript is the sum over its callbacks (the wrapper's own bookkeeping, a few µs, is inside).",
      '- **CPU and wall:** on a shared machine a callback preempted midway counts, on the wall clock, the time it waited for a core; thread time does not. The target is judged on both; the CPU figure says what the code costs, the wall figure what this machine delivered.',
      "- **Main thread per frame, CPU:** the callbacks' thread time plus that of the trace's rendering events (outermost only) between the frame's first callback and the next frame's.",
      "- **Main thread per frame, wall clock:** the first callback of a frame posts a MessageChannel message; it is handled once the frame's rendering update (style, layout, paint recording, commit) is over, so the time from the first callback to it is the main thread's frame. Rasterizing (software, SwiftShader and Skia on other threads and the GPU process) is not in it: it shows only in the frame interval, the difference between consecutive rAF timestamps.",
      `- **Which frames count:** in that message's task, after the frame and outside every timed callback, the bench looks at every ball's \`transform\`: a frame counts for "8 balls" when all 8 balls moved in it, for "1 ball" when exactly one did (the page's own shot, the others at rest), for "idle" when none did before the first shot. Balls stop at different times, so the 8-ball frames are the first second or so of each simultaneous shot. A frame whose message came only after the next frame had begun is left out (${s8.unattributed + s1.unattributed + s0.unattributed} frames in these phases). The frames between holes (the balls put back on the tee) are in none.`,
      `- **p99:** the nearest-rank value: with ${s8.n} frames of 8 balls it is ${p99Rank(s8.n)}.`,
      `- **Long frames:** PerformanceObserver for ${data.observed.length ? data.observed.map((/** @type {string} */ t) => `\`${t}\``).join(' and ') : 'no entry type (none supported)'}, counted per phase (a long animation frame is one over 50 ms).`,
      "- **Release to first move:** a capturing `pointerup` listener on the window records the release (`event.timeStamp`, and `performance.now()` when it runs, before the game's own handler shoots) and the page's ball's `transform`; after each frame the bench compares the ball's transform with it. \"Frames\" counts the animation frames from the handled release to the first with the ball moved (1: the first frame that began after the handler); ms is from the event's timeStamp to the end of that frame's game callback (the ball's transform is then checked, only while a release waits for it), when the moved ball is in the DOM of the frame being drawn.",
      "- **Where the time goes:** the profiler's samples carry their time on the clock the trace uses, so a sample counts for a callback when it falls inside that callback's `FireAnimationFrame` event. A stack is put under the first function named in the table, from the callback down; what matches none (the callback's own code, the garbage collector, the engine) is the rest.",
      '',
    ];
    if (errors.length) lines.push(`Page errors: ${errors.map((e) => `\`${e}\``).join(', ')}`, '');
    mkdirSync(join(OUT, '..'), { recursive: true });
    writeFileSync(OUT, lines.join('\n'));
    console.log(lines.slice(11, 19).join('\n'));
    console.log(`wrote ${OUT}`);
  } finally {
    for (const bot of bots) bot.ws.terminate();
    await browser.close();
    await server.stop();
  }
}

main().catch((err) => {
  console.error(err);
  process.exitCode = 1;
});
