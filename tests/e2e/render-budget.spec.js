/**
 * End to end: the render budget (issue 10), against the real server and Debian's Chromium.
 *
 * Every artwork of the heavy corpus (tests/fixtures/levels/heavy/corpus.js) is uploaded: the
 * ones within the budget are accepted and, as the server serves them, paint at full size
 * within 200 ms; the ones past a bound are refused with their code. Issue 10's upload (50
 * rectangles under a huge filter chain, which froze every lobby) is refused, and a copy stored
 * before the budget, written into the data directory as an upload was, is not served heavy:
 * the lobby that lists it paints as fast as one without it.
 *
 * Paint time is measured as `npm run bench:render` measures it
 * (tests/fixtures/levels/heavy/paint.js): cold paints of an <img> at full size, from setting
 * its src to its Element Timing renderTime. The check is on the CPU time the page's renderer
 * and Chromium's GPU and browser processes spend meanwhile, plus one frame of waiting to be
 * presented, and on the least of 3 runs. This machine is shared with other builds: while they
 * run, a paint waits for a core (its wall time has been 1 to 3 times its CPU time at a load
 * average of 6), and even its CPU time grows (117 to 230 ms for one artwork at a load average
 * of 10), but only ever grows: the least of the runs is the artwork's own cost. The margin is
 * in the budget: an artwork at it is estimated at 140 ms and the estimate is an upper bound
 * (bench:render measures such artworks at 60 to 175 ms of CPU in a median of 5). Every run's
 * CPU and wall time is attached to the test's report.
 */
import { createHash } from 'node:crypto';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test, expect } from './fixtures.js';
import { spawnServer } from '../helpers/spawn-server.js';
import { HEAVY, attack, hole } from '../fixtures/levels/heavy/corpus.js';
import {
  FRAME_MS,
  cpuMeter,
  fullSize,
  paintMedian,
  viewBoxOf,
} from '../fixtures/levels/heavy/paint.js';

/** The promise. */
const PAINT_BUDGET_MS = 200;

/** @param {string} url @param {string} text */
const upload = async (url, text) => {
  const res = await fetch(`${url}/api/levels`, {
    method: 'POST',
    headers: { 'content-type': 'image/svg+xml' },
    body: text,
  });
  return { status: res.status, body: await res.json() };
};

/**
 * A data directory holding these files as stored uploads (the embedded store's layout:
 * server/store/file-level-store.js), as if uploaded before the render budget existed.
 * @param {{ name: string, text: string }[]} levels
 */
function dataDirWith(levels) {
  const dir = mkdtempSync(join(tmpdir(), 'flagstick-render-'));
  mkdirSync(join(dir, 'levels'));
  const ids = levels.map(({ name, text }, k) => {
    const bytes = Buffer.from(text);
    const sha256 = createHash('sha256').update(bytes).digest('hex');
    const id = `u-${sha256.slice(0, 16)}`;
    writeFileSync(join(dir, 'levels', `${id}.svg`), bytes);
    const createdAt = new Date(Date.UTC(2026, 0, 1, 0, 0, k)).toISOString();
    const meta = { id, sha256, name, par: null, bytes: bytes.length, createdAt };
    writeFileSync(join(dir, 'levels', `${id}.json`), JSON.stringify(meta));
    return id;
  });
  return { dir, ids };
}

test.describe('every heavy artwork', () => {
  /** @type {Awaited<ReturnType<typeof spawnServer>>} */
  let server;
  test.beforeAll(async () => {
    server = await spawnServer({ UPLOADS_PER_IP_PER_HOUR: '0' });
  });
  test.afterAll(async () => {
    await server?.stop();
  });

  for (const c of HEAVY) {
    if (c.refused) {
      test(`${c.name}: refused with ${c.refused}`, async () => {
        const { status, body } = await upload(server.url, c.text());
        expect(status).toBe(400);
        expect(body.errors.map((/** @type {any} */ e) => e.code)).toContain(c.refused);
      });
      continue;
    }
    test(`${c.name}: accepted, and paints at full size within ${PAINT_BUDGET_MS} ms`, async ({
      browser,
    }, testInfo) => {
      const text = c.text();
      const { status, body } = await upload(server.url, text);
      expect({ status, errors: body.errors }).toEqual({ status: 201, errors: undefined });
      if (c.warning) {
        expect(body.warnings.map((/** @type {any} */ w) => w.code)).toContain(c.warning);
      }
      const size = fullSize(viewBoxOf(text));
      const paint = await paintMedian(browser, {
        url: `/api/levels/${body.id}/svg`,
        origin: server.url,
        ...size,
      });
      const runs = paint.times.map(
        (t) => `${t.cpuMs.toFixed(0)} ms CPU, ${t.wallMs.toFixed(0)} ms wall`,
      );
      testInfo.annotations.push({ type: 'paint', description: runs.join('; ') });
      expect(
        paint.leastCpuMs + FRAME_MS,
        `CPU time of each run: ${runs.join('; ')}`,
      ).toBeLessThanOrEqual(PAINT_BUDGET_MS);
    });
  }
});

test.describe("issue 10's upload", () => {
  const plain = (/** @type {number} */ k) =>
    hole(`Plain ${k}`, `<rect x="${100 * k}" y="100" width="80" height="80" fill="#4a8"/>`);
  /** @type {{ dir: string, ids: string[] }[]} */
  const dirs = [];
  test.afterAll(() => {
    for (const { dir } of dirs) rmSync(dir, { recursive: true, force: true });
  });

  /**
   * How long the lobby takes to show its uploaded holes' thumbnails, from creating a room
   * to the first frame after every thumbnail has loaded (or failed), and the CPU time of its
   * renderer meanwhile (measured once on the page: it stays in one renderer from there).
   * @param {import('@playwright/test').Browser} browser
   * @param {string} url
   * @param {number} cards
   */
  async function lobbyPaint(browser, url, cards) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    try {
      const page = await context.newPage();
      await page.goto(url);
      await page.getByTestId('player-name').fill('Ada');
      const cpu = await cpuMeter(browser, page);
      const start = Date.now();
      const before = cpu();
      await page.getByTestId('create-room').click();
      const thumbs = page.locator('#upload-list img');
      await expect(thumbs).toHaveCount(cards, { timeout: 30_000 });
      await page.waitForFunction(
        () =>
          [...document.querySelectorAll('#upload-list img')].every(
            (img) => /** @type {HTMLImageElement} */ (img).complete,
          ),
        null,
        { timeout: 60_000 },
      );
      await page.evaluate(
        () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
      );
      await page.screenshot(); // a new frame, rasterized and presented
      return { wallMs: Date.now() - start, cpuMs: cpu() - before };
    } finally {
      await context.close();
    }
  }

  test('is refused, naming its filter', async () => {
    const server = await spawnServer({ UPLOADS_PER_IP_PER_HOUR: '0' });
    try {
      const { status, body } = await upload(server.url, attack());
      expect(status).toBe(400);
      expect(body.errors).toContainEqual(
        expect.objectContaining({ code: 'FILTER_TOO_COMPLEX', element: 'freeze' }),
      );
      const list = await (await fetch(`${server.url}/api/levels`)).json();
      expect(JSON.stringify(list)).not.toContain('Freeze');
    } finally {
      await server.stop();
    }
  });

  test('a copy stored before the budget is not served heavy, and the lobby paints as fast with it', async ({
    browser,
  }, testInfo) => {
    test.setTimeout(180_000);
    const withAttack = dataDirWith([
      { name: 'Plain 1', text: plain(1) },
      { name: 'Freeze', text: attack() },
      { name: 'Plain 2', text: plain(2) },
    ]);
    const without = dataDirWith([
      { name: 'Plain 1', text: plain(1) },
      { name: 'Plain 2', text: plain(2) },
    ]);
    dirs.push(withAttack, without);
    const attacked = await spawnServer({ DATA_DIR: withAttack.dir });
    const clean = await spawnServer({ DATA_DIR: without.dir });
    try {
      // The stored copy no longer loads: it is not served at all, or served without its filter.
      const res = await fetch(`${attacked.url}/api/levels/${withAttack.ids[1]}/svg`);
      if (res.ok) expect(await res.text()).not.toMatch(/<filter|filter=/);
      else expect(res.status).toBe(404);

      const times = { with: /** @type {number[]} */ ([]), without: /** @type {number[]} */ ([]) };
      for (let run = 0; run < 3; run += 1) {
        times.with.push((await lobbyPaint(browser, attacked.url, 3)).cpuMs);
        times.without.push((await lobbyPaint(browser, clean.url, 2)).cpuMs);
      }
      testInfo.annotations.push({
        type: 'lobby CPU ms',
        description: `with the stored copy ${times.with.map(Math.round).join(', ')}; without ${times.without.map(Math.round).join(', ')}`,
      });
      // Issue 10: 114 s with it, 0.66 s without. Now within a third of the lobby without it
      // (one more card to lay out), on the least of three runs (see the top of this file).
      expect(Math.min(...times.with)).toBeLessThanOrEqual(Math.min(...times.without) * 1.33 + 50);
    } finally {
      await attacked.stop();
      await clean.stop();
    }
  });
});
