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
 * Measured in the page, from an init script:
 *   - each requestAnimationFrame callback is wrapped and timed with performance.now(): the
 *     game's frame (client/screens/game.js `tick`: motion, ball transforms, labels), the flag
 *     banner's (client/flag/banner.js) and any other, summed per frame (one rAF timestamp);
 *   - the main thread's time per frame: from the first rAF callback of the frame to a
 *     MessageChannel message posted in it, which runs once the frame's rendering update (style,
 *     layout, paint recording, commit) has finished on the main thread; rasterizing, in
 *     software on this machine, happens off the main thread and is not in it;
 *   - the frame interval: the difference between consecutive rAF timestamps (what a player
 *     sees, the rasterizer included when it is the bottleneck);
 *   - Long Animation Frames and long tasks (PerformanceObserver), counted per phase;
 *   - release to first move: a capturing pointerup listener notes the release (event
 *     timeStamp) and where the page's own ball is drawn; the first frame whose game callback
 *     leaves the ball's transform changed is the first move, counted in frames after the
 *     release and in ms.
 * Each frame also records how many balls' drawn transforms changed in it, so the statistics
 * are taken over the frames with exactly 8 balls moving (8 balls), exactly 1 (baseline: the
 * same page, the page's own ball alone) and 0 while nobody shoots (idle: the flag only).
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
import { startServerProcess } from './server-process.js';
import { summary } from './percentiles.js';

const QUICK = process.argv.includes('--quick');
const ROUNDS = QUICK ? 1 : 9;
const PLAYERS = 8;
const IDLE_MS = 3000;
const VIEWPORT = { width: 1000, height: 650 };
const JS_TARGET_MS = 4;
const ROOT = fileURLToPath(new URL('../', import.meta.url));
const OUT = QUICK
  ? join(tmpdir(), 'flagstick-bench', 'client.md')
  : join(ROOT, 'docs/bench/client.md');
const FIXTURE = join(ROOT, 'tests/fixtures/client/e2e-straight.svg');

/** The cup of e2e-straight.svg, in scene units. */
const CUP = { x: 340, y: 100 };

const sleep = (/** @type {number} */ ms) => new Promise((r) => setTimeout(r, ms));

/** A player on the protocol, shooting only when told. */
class Bot {
  /** @param {string} url */
  constructor(url) {
    this.ws = new WebSocket(`${url.replace('http', 'ws')}/ws`, { origin: url });
    /** @type {any[]} */
    this.messages = [];
    this.me = null;
    this.hole = null;
    this.ball = null;
    this.done = false;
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
    } else if (msg.type === 'shotResult' && msg.playerId === this.me?.id) {
      this.ball = msg.ball;
      this.done = msg.holeStatus !== null;
    } else if (msg.type === 'error') {
      console.warn(`bot ${this.me?.name}: ${msg.code} ${msg.message}`);
    }
  }

  /** Full power, away from the cup, spread: the ball runs into the walls, not the cup. */
  shoot() {
    if (!this.hole || this.done) return;
    const cup = this.hole.world.cup;
    const angle =
      Math.atan2(cup.y - this.ball.y, cup.x - this.ball.x) + Math.PI + (Math.random() - 0.5) * 2;
    this.send({ type: 'shot', vx: Math.cos(angle) * 0.95, vy: Math.sin(angle) * 0.95 });
  }
}

/** The page's instruments (an init script: it runs before the client's modules). */
function instrument() {
  const w = /** @type {any} */ (window);
  const b = (w.__bench = {
    phase: 'setup',
    frames: /** @type {any[]} */ ([]),
    releases: /** @type {any[]} */ ([]),
    loaf: /** @type {any[]} */ ([]),
    longtasks: /** @type {any[]} */ ([]),
  });
  const raf = window.requestAnimationFrame.bind(window);
  const kinds = new WeakMap();
  const kindOf = (/** @type {Function} */ cb) => {
    let k = kinds.get(cb);
    if (!k) {
      const src = Function.prototype.toString.call(cb);
      k = src.includes('motion.frame') ? 'game' : src.includes('runtime.frame') ? 'flag' : 'other';
      kinds.set(cb, k);
    }
    return k;
  };
  /** @type {Map<Element, string>} */
  let lastTransforms = new Map();
  /** @type {any} */
  let cur = null;
  const channel = new MessageChannel();
  channel.port1.onmessage = (e) => {
    const f = e.data === cur?.ts ? cur : null;
    if (f) f.mainMs = performance.now() - f.startMs;
  };
  const mine = () => document.querySelector('[data-testid="ball"].mine');
  window.requestAnimationFrame = (cb) =>
    raf((ts) => {
      if (!cur || cur.ts !== ts) {
        cur = {
          ts,
          phase: b.phase,
          startMs: performance.now(),
          gameMs: 0,
          flagMs: 0,
          otherMs: 0,
          mainMs: NaN,
          moved: -1,
          mineMoved: false,
        };
        b.frames.push(cur);
        channel.port2.postMessage(ts);
      }
      const kind = kindOf(cb);
      const t0 = performance.now();
      try {
        cb(ts);
      } finally {
        cur[`${kind}Ms`] += performance.now() - t0;
        if (kind === 'game') {
          // Which balls the game's frame moved (outside the timed span).
          const now = new Map();
          let moved = 0;
          for (const el of document.querySelectorAll('[data-testid="ball"]')) {
            const t = el.getAttribute('transform') ?? '';
            now.set(el, t);
            if (lastTransforms.has(el) && lastTransforms.get(el) !== t) moved += 1;
          }
          lastTransforms = now;
          cur.moved = moved;
          const pending = b.releases.find((r) => r.firstMoveMs === undefined);
          const el = mine();
          if (pending && el && el.getAttribute('transform') !== pending.transform) {
            pending.firstMoveMs = performance.now();
            pending.frames = b.frames.filter((f) => f.startMs > pending.atMs).length;
          }
        }
      }
    });
  window.addEventListener(
    'pointerup',
    (e) => {
      b.releases.push({
        phase: b.phase,
        atMs: e.timeStamp,
        transform: mine()?.getAttribute('transform') ?? '',
      });
    },
    { capture: true },
  );
  const observe = (/** @type {string} */ type, /** @type {any[]} */ into) => {
    if (!PerformanceObserver.supportedEntryTypes?.includes(type)) return;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) {
        const loaf = /** @type {any} */ (e);
        into.push({
          phase: b.phase,
          duration: e.duration,
          blockingDuration: loaf.blockingDuration,
          scriptsMs: (loaf.scripts ?? []).reduce(
            (/** @type {number} */ s, /** @type {any} */ x) => s + x.duration,
            0,
          ),
        });
      }
    }).observe({ type, buffered: true });
  };
  b.observed = ['long-animation-frame', 'longtask'].filter((t) =>
    PerformanceObserver.supportedEntryTypes?.includes(t),
  );
  observe('long-animation-frame', b.loaf);
  observe('longtask', b.longtasks);
}

/**
 * Shoots from the page with a real mouse drag from the middle of the course, away from the
 * cup, spread, at 95 % power; `atRelease` runs just before the button goes up.
 * @param {import('playwright').Page} page
 * @param {() => void} [atRelease]
 */
async function pageShot(page, atRelease = () => {}) {
  const course = page.getByTestId('course');
  await page.waitForFunction(
    () =>
      document.querySelector('[data-testid="course"]')?.getAttribute('data-can-shoot') === 'true',
  );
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
  await page.waitForFunction(
    () => document.querySelector('[data-testid="course"]')?.getAttribute('data-moving') === 'true',
    null,
    { timeout: 5000 },
  );
  await page.waitForFunction(
    () => document.querySelector('[data-testid="course"]')?.getAttribute('data-moving') === 'false',
    null,
    { timeout: 30_000 },
  );
  await sleep(300);
}

const f1 = (/** @type {number} */ v) => (Number.isFinite(v) ? v.toFixed(2) : '—');
const ratio = (/** @type {number} */ a, /** @type {number} */ b) =>
  b > 0 && Number.isFinite(a) ? `${(a / b).toFixed(1)}×` : '—';

async function main() {
  const started = new Date();
  const load0 = loadavg();
  const logFile = join(tmpdir(), `flagstick-bench-client-${process.pid}.log`);
  const server = await startServerProcess({
    root: ROOT,
    env: { LOG_LEVEL: 'warn', ROOMS_PER_IP_PER_MIN: '200', UPLOADS_PER_IP_PER_HOUR: '500' },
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
      course: { holes: [levelId] },
      maxStrokes: 20,
      holeTimeLimitS: 0,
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
    const setPhase = (/** @type {string} */ p) =>
      page.evaluate((phase) => /** @type {any} */ (window.__bench.phase = phase), p);
    const flagOn = await page.evaluate(() => !!document.querySelector('#flag-banner canvas'));
    await sleep(1500); // the flag's first frames, the artwork painted

    await setPhase('idle');
    await sleep(IDLE_MS);
    let roundsDone = 0;
    try {
      for (let r = 0; r < ROUNDS; r++) {
        await setPhase('one');
        await pageShot(page);
        await settle(page);
        await setPhase('eight');
        await pageShot(page, () => {
          for (const bot of bots) bot.shoot();
        });
        await settle(page);
        roundsDone += 1;
        console.log(`round ${r + 1}/${ROUNDS} done`);
      }
    } catch (err) {
      // The page's ball in the cup (or a stuck page): report the rounds played.
      console.warn(`stopped after ${roundsDone} rounds: ${err}`);
      if (roundsDone === 0) throw err;
    }
    await setPhase('done');
    const data = await page.evaluate(() => /** @type {any} */ (window).__bench);
    const version = browser.version();
    await context.close();

    const load1 = loadavg();
    const frames = /** @type {any[]} */ (data.frames);
    // The interval before each frame, when the frame before it was in the same phase.
    for (let i = 1; i < frames.length; i++) frames[i].intervalMs = frames[i].ts - frames[i - 1].ts;
    const want = { idle: 0, one: 1, eight: PLAYERS };
    const stats = Object.fromEntries(
      Object.entries(want).map(([phase, moved]) => {
        const set = frames.filter((f, i) => i > 0 && f.phase === phase && f.moved === moved);
        const sorted = (/** @type {(f: any) => number} */ get) =>
          set
            .map(get)
            .filter(Number.isFinite)
            .sort((a, b) => a - b);
        return [
          phase,
          {
            n: set.length,
            game: summary(sorted((f) => f.gameMs)),
            js: summary(sorted((f) => f.gameMs + f.flagMs + f.otherMs)),
            flag: summary(sorted((f) => f.flagMs)),
            main: summary(sorted((f) => f.mainMs)),
            interval: summary(sorted((f) => f.intervalMs)),
            loaf: data.loaf.filter((/** @type {any} */ e) => e.phase === phase).length,
            longtasks: data.longtasks.filter((/** @type {any} */ e) => e.phase === phase).length,
          },
        ];
      }),
    );
    const releases = /** @type {any[]} */ (data.releases).filter(
      (r) => r.phase === 'one' || r.phase === 'eight',
    );
    const moveFrames = releases.map((r) => r.frames ?? NaN);
    const moveMs = releases.map((r) => (r.firstMoveMs ?? NaN) - r.atMs);
    const worstFrames = Math.max(...moveFrames);
    const s8 = stats.eight;
    const s1 = stats.one;
    const s0 = stats.idle;
    const jsMet = s8.n > 0 && s8.game.p99 <= JS_TARGET_MS;
    const allJsMet = s8.n > 0 && s8.js.p99 <= JS_TARGET_MS;
    const moveMet = releases.length > 0 && worstFrames <= 1;
    const cpu = cpus();
    const row = (/** @type {string} */ name, /** @type {any} */ s, /** @type {any} */ base) =>
      `| ${name} | ${f1(s.p50)} | ${f1(s.p99)} | ${f1(s.max)} | ${ratio(s.p50, base.p50)} | ${ratio(s.p99, base.p99)} |`;
    const lines = [
      '# Client frame benchmark',
      '',
      'Generated by `npm run bench:client` (`bench/client.js`); do not edit by hand.',
      '',
      `- **Date:** ${started.toISOString()}`,
      `- **Command:** \`node bench/client.js${QUICK ? ' --quick' : ''}\``,
      `- **Machine:** ${cpu[0]?.model ?? 'unknown CPU'}, ${cpu.length} cores, ${Math.round(totalmem() / 2 ** 30)} GiB, ${platform()} ${release()}, Node.js ${process.version}; Chromium ${version} (Debian's, headless, the flags of playwright.config.js: WebGL 2 through SwiftShader, every pixel drawn in software); load average ${load0[0].toFixed(1)} at the start, ${load1[0].toFixed(1)} at the end (a shared machine).`,
      `- **Set-up:** the real server in its own process; one page of the client at ${VIEWPORT.width} × ${VIEWPORT.height}, joined by its share link to a room of ${PLAYERS} players on tests/fixtures/client/e2e-straight.svg (a walled 380 × 180 box), the flag banner ${flagOn ? 'waving (WebGL)' : 'NOT shown (no WebGL canvas found)'}; the ${PLAYERS - 1} other players are WebSocket clients (every page draws every ball, so one renderer shows all 8). ${roundsDone}${roundsDone < ROUNDS ? ` of ${ROUNDS}` : ''} rounds of: the page shoots alone (1 ball), then the page and the ${PLAYERS - 1} others shoot at once (8 balls, the others' shots sent as the page's mouse button goes up), all at 95 % power away from the cup, off the walls. Idle: ${IDLE_MS / 1000} s before the first shot, nothing rolling, the flag waving.`,
      '',
      '## Verdict',
      '',
      `- **JavaScript per frame with 8 balls, target ≤ ${JS_TARGET_MS} ms at p99: ${jsMet ? 'met' : 'NOT met'}.** The game's frame (\`tick\` of client/screens/game.js) took ${f1(s8.game.p50)} ms at p50 and ${f1(s8.game.p99)} ms at p99 over ${s8.n} frames with 8 balls moving, against ${f1(s1.game.p50)} / ${f1(s1.game.p99)} ms with the page's ball alone (${ratio(s8.game.p99, s1.game.p99)} at p99) and ${f1(s0.game.p50)} / ${f1(s0.game.p99)} ms idle. All the page's animation-frame JavaScript, the flag's cloth step included: ${f1(s8.js.p50)} / ${f1(s8.js.p99)} ms (${allJsMet ? 'also within' : 'over'} ${JS_TARGET_MS} ms at p99), ${f1(s1.js.p50)} / ${f1(s1.js.p99)} ms with 1 ball, ${f1(s0.js.p50)} / ${f1(s0.js.p99)} ms idle.`,
      `- **Release to first move, target within one frame: ${moveMet ? 'met' : 'NOT met'}.** Over ${releases.length} shots the page's ball was drawn moved in frame ${[...new Set(moveFrames)].sort((a, b) => a - b).join(' or ')} after the release (the first frame after the pointerup is 1), ${f1(Math.min(...moveMs))} to ${f1(Math.max(...moveMs))} ms after it (median ${f1(summary([...moveMs].sort((a, b) => a - b)).p50)} ms): the client predicts its own shot (\`motion.predict\` in \`shoot()\`), it does not wait for the server.`,
      `- **The frame, apart from the JavaScript:** the main thread's whole frame (JavaScript, style, layout, paint recording) took ${f1(s8.main.p50)} / ${f1(s8.main.p99)} ms at p50 / p99 with 8 balls (${f1(s1.main.p50)} / ${f1(s1.main.p99)} with 1, ${f1(s0.main.p50)} / ${f1(s0.main.p99)} idle); the frame interval, which includes waiting for the software rasterizer and the GPU process, was ${f1(s8.interval.p50)} / ${f1(s8.interval.p99)} ms (${f1(s1.interval.p50)} / ${f1(s1.interval.p99)} with 1 ball, ${f1(s0.interval.p50)} / ${f1(s0.interval.p99)} idle).`,
      '',
      '## Per frame, ms',
      '',
      "Ratios are to the same figure with the page's ball rolling alone (the baseline, same page, same run).",
      '',
      '| 8 balls rolling | p50 | p99 | max | × 1 ball (p50) | × 1 ball (p99) |',
      '| --------------- | --: | --: | --: | -------------: | -------------: |',
      row("game's frame JS (`tick`)", s8.game, s1.game),
      row('flag banner JS', s8.flag, s1.flag),
      row('all rAF JS', s8.js, s1.js),
      row('main thread, whole frame', s8.main, s1.main),
      row('frame interval', s8.interval, s1.interval),
      '',
      '| phase | frames | game JS p50 / p99 | all rAF JS p50 / p99 | main thread p50 / p99 | interval p50 / p99 | long animation frames | long tasks |',
      '| ----- | -----: | ----------------: | -------------------: | --------------------: | -----------------: | --------------------: | ---------: |',
      ...Object.entries(stats).map(
        ([phase, s]) =>
          `| ${phase === 'idle' ? 'idle (0 balls, the flag)' : phase === 'one' ? '1 ball (baseline)' : '8 balls'} | ${s.n} | ${f1(s.game.p50)} / ${f1(s.game.p99)} | ${f1(s.js.p50)} / ${f1(s.js.p99)} | ${f1(s.main.p50)} / ${f1(s.main.p99)} | ${f1(s.interval.p50)} / ${f1(s.interval.p99)} | ${data.observed.includes('long-animation-frame') ? s.loaf : 'n/a'} | ${data.observed.includes('longtask') ? s.longtasks : 'n/a'} |`,
      ),
      '',
      '## How it is measured',
      '',
      "- **JavaScript per frame:** an init script wraps `requestAnimationFrame`, so every callback is timed with `performance.now()` around it and summed per frame (one rAF timestamp). A callback is the game's if its source calls `motion.frame` (`tick` in client/screens/game.js: the replayed motion of every ball, their SVG transforms, the name labels' layout), the flag's if it is the banner's cloth loop (client/flag/banner.js: the cloth step and its WebGL calls, which only queue commands for the GPU process).",
      "- **Main thread per frame:** the first callback of a frame posts a MessageChannel message; it is handled once the frame's rendering update (style, layout, paint recording, commit) is over, so the time from the first callback to it is the main thread's frame. Rasterizing (software, SwiftShader and Skia on other threads and the GPU process) is not in it: it shows only in the frame interval, the difference between consecutive rAF timestamps.",
      `- **Noise:** the times are wall-clock \`performance.now()\` spans (0.1 ms resolution: the page is not cross-origin isolated). On a shared machine (${cpu.length} cores, load average ${load0[0].toFixed(1)} to ${load1[0].toFixed(1)} here) a callback preempted midway counts the time it waited for a core, and its p99 is then mostly that: the game's callback with nothing moving (idle), which only reads positions, had a p99 of ${f1(s0.game.p99)} ms. With few frames the p99 is the largest of them.`,
      '- **Which frames count:** the game\'s callback is followed by a look at every ball\'s `transform` (outside the timed span): a frame counts for "8 balls" when all 8 balls moved in it, for "1 ball" when exactly one did (the page\'s own shot, the others at rest), for "idle" when none did before the first shot. Balls stop at different times, so the 8-ball frames are the first second or so of each simultaneous shot.',
      `- **Long frames:** PerformanceObserver for ${data.observed.length ? data.observed.map((/** @type {string} */ t) => `\`${t}\``).join(' and ') : 'no entry type (none supported)'}, counted per phase (a long animation frame is one over 50 ms).`,
      "- **Release to first move:** a capturing `pointerup` listener on the window records the release (`event.timeStamp`) and the page's ball's `transform`; after each game callback the bench compares the ball's transform with it. \"Frames\" counts the animation frames from the release to the first with the ball moved (1: the next frame); ms is from the release to the end of that game callback, when the moved ball is in the DOM of the frame being drawn.",
      '',
    ];
    if (errors.length) lines.push(`Page errors: ${errors.map((e) => `\`${e}\``).join(', ')}`, '');
    mkdirSync(join(OUT, '..'), { recursive: true });
    writeFileSync(OUT, lines.join('\n'));
    console.log(lines.slice(9, 14).join('\n'));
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
