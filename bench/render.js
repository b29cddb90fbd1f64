#!/usr/bin/env node
/**
 * The render budget against Chromium (issue 10): `npm run bench:render`.
 *
 * Every artwork the sanitizer serves must paint at full size within 200 ms. Measured here with
 * the method the browser test uses (tests/fixtures/levels/heavy/paint.js: a fresh context per
 * run, a warm-up image, then the artwork as an <img> at full size and its Element Timing
 * renderTime; the median of RUNS runs), on Debian's Chromium with the flags of
 * playwright.config.js:
 *   - the unit costs: for each figure of RENDER_COSTS (shared/level/limits.js), a file where
 *     that cost dominates against a twin without it, the difference per unit beside the
 *     figure the budget uses (the budget must not be below what was measured);
 *   - the corpus (tests/fixtures/levels/heavy/corpus.js): every heavy artwork, accepted or
 *     not, as the sanitizer serves it (a refused file stored before the bounds is served
 *     simplified), with the budget's estimate beside the measured time;
 *   - issue 10's upload as it was served before the budget (it does not paint in the timeout).
 * A minimal hole's artwork is the baseline, measured between groups: the machine is shared,
 * so every time is also given as a ratio to the baseline measured nearest to it.
 * Writes the "Render budget" section of docs/bench/levels.md (bench/levels.js keeps it).
 *   node bench/render.js [--quick] [--only REGEX]   (--quick: 1 run a case, to a temp dir)
 */
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus, loadavg, platform, release, tmpdir, totalmem } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright';
import config from '../playwright.config.js';
import { loadLevel, sanitizeSvg } from '../shared/level/index.js';
import { LIMITS, RENDER_COSTS } from '../shared/level/limits.js';
import { costAt } from '../shared/level/filter-cost.js';
import { parseXml } from '../shared/level/xml-xmldom.js';
import {
  HEAVY,
  PAGE,
  attack,
  estimate,
  flatPng,
  hole,
} from '../tests/fixtures/levels/heavy/corpus.js';
import { FRAME_MS, fullSize, paintMedian } from '../tests/fixtures/levels/heavy/paint.js';
import { RENDER_SECTION, withSection } from './sections.js';

const QUICK = process.argv.includes('--quick');
const ONLY = process.argv.includes('--only')
  ? new RegExp(process.argv[process.argv.indexOf('--only') + 1])
  : null;
const RUNS = QUICK ? 1 : 5;
const PAINT_BUDGET_MS = 200;
/** The bounds lifted, to measure what the budget refuses. */
const UNBOUNDED = Object.freeze({
  renderBudgetMs: 1e9,
  maxBlurPx: 1e9,
  maxMorphologyPx: 1e9,
  maxConvolveKernel: 1e9,
  maxDisplacementPx: 1e9,
  maxTurbulenceOctaves: 1e9,
  maxFilteredObjects: 1e9,
  maxImagePixels: 1e9,
});
const ROOT = fileURLToPath(new URL('../', import.meta.url));
const OUT = QUICK
  ? join(tmpdir(), 'flagstick-bench', 'levels.md')
  : join(ROOT, 'docs/bench/levels.md');

const SIZE = fullSize(PAGE);
const SCALE = SIZE.width / PAGE[2];
const PAGE_PX = SIZE.width * SIZE.height;
const C = RENDER_COSTS;
const P = /** @type {Record<string, any>} */ (C.primitiveNsPerPx);

/** @param {number} n @param {(k: number) => string} f */
const repeat = (n, f) => Array.from({ length: n }, (_, k) => f(k)).join('');
/** Small rects in a grid. */
const small = (/** @type {number} */ n, attrs = '') =>
  repeat(
    n,
    (k) =>
      `<rect x="${(k % 120) * 8}" y="${(Math.floor(k / 120) * 6) % 600}" width="3" height="3"${attrs}/>`,
  );
const fullRect = (attrs = '') => `<rect width="960" height="600" fill="#4a8"${attrs}/>`;
/** A zigzag path of n full-height edges. */
const zigzag = (/** @type {number} */ n, attrs = 'fill="#396"') => {
  let d = 'M0 0';
  for (let k = 1; k <= n; k += 1) d += `L${((k * 960) / n).toFixed(2)} ${k % 2 ? 600 : 0}`;
  return `<path d="${d}" ${attrs}/>`;
};
const filtered = (/** @type {string} */ body) =>
  hole(
    'Unit',
    fullRect(' filter="url(#f)"'),
    `<filter id="f" x="0" y="0" width="1" height="1">${body}</filter>`,
  );
const px = (/** @type {number} */ p) => p / SCALE;
const stops = (/** @type {number} */ n) =>
  repeat(
    n,
    (k) =>
      `<stop offset="${(k / n).toFixed(4)}" stop-color="#${(k * 4099).toString(16).padStart(6, '0').slice(-6)}"/>`,
  );

/**
 * @typedef {object} Unit
 * @property {string} term     what it measures
 * @property {string} file     the file's content (a hole)
 * @property {string} twin     the same without the cost measured
 * @property {number} units    how many of the unit the file has more than its twin
 * @property {number} model    what RENDER_COSTS charges a unit
 * @property {string} unit     ms, or ns/px
 */

/** @returns {Unit[]} */
function units() {
  const N = 3000;
  const spans = (/** @type {number} */ n) => n * 600 * SCALE;
  const mask =
    '<mask id="m"><rect width="960" height="600" fill="#fff" fill-opacity="0.5"/></mask>';
  const oneText = '<text x="10" y="590" font-size="10">.</text>';
  const glyphs = (/** @type {number} */ sizePx) =>
    repeat(
      200,
      (k) =>
        `<text x="${(k * 37) % 900}" y="${100 + ((k * 53) % 480)}" font-size="${px(sizePx)}">W</text>`,
    );
  const longPath = `<path d="M480 300${repeat(20000, (k) => `l${(k % 7) - 3} ${(k % 5) - 2}`)}" fill="none"/>`;
  /** @type {Unit[]} */
  const list = [
    {
      term: 'elementMs',
      file: hole('U', small(N)),
      twin: hole('U', ''),
      units: N,
      model: C.elementMs,
      unit: 'ms',
    },
    {
      term: 'pathDataCharMs',
      file: hole('U', longPath),
      twin: hole('U', '<path d="M480 300l1 1" fill="none"/>'),
      units: longPath.length,
      model: C.pathDataCharMs,
      unit: 'ms',
    },
    {
      term: 'areaNsPerPx',
      file: hole(
        'U',
        repeat(200, () => fullRect(' fill-opacity="0.3"')),
      ),
      twin: hole('U', small(200, ' fill-opacity="0.3"')),
      units: 200 * PAGE_PX,
      model: C.areaNsPerPx,
      unit: 'ns/px',
    },
    {
      term: 'fillEdgeNsPerPx',
      file: hole('U', zigzag(2000)),
      twin: hole('U', ''),
      units: spans(2000),
      model: C.fillEdgeNsPerPx + (zigzag(2000).length * C.pathDataCharMs * 1e6) / spans(2000),
      unit: 'ns/px',
    },
    {
      term: 'strokeEdgeNsPerPx',
      file: hole('U', zigzag(4000, 'fill="none" stroke="#396" stroke-width="2"')),
      twin: hole('U', ''),
      units: 2 * spans(4000),
      model: C.strokeEdgeNsPerPx,
      unit: 'ns/px',
    },
    {
      term: 'strokeEdgeNsPerPx (round joins)',
      file: hole(
        'U',
        zigzag(4000, 'fill="none" stroke="#396" stroke-width="3" stroke-linejoin="round"'),
      ),
      twin: hole('U', ''),
      units: 2 * spans(4000),
      model: C.strokeEdgeNsPerPx,
      unit: 'ns/px',
    },
    {
      term: 'dashMs',
      file: hole(
        'U',
        zigzag(200, 'fill="none" stroke="#396" stroke-width="2" stroke-dasharray="1"'),
      ),
      twin: hole('U', zigzag(200, 'fill="none" stroke="#396" stroke-width="2"')),
      units: (200 * Math.hypot(960 / 200, 600)) / 2,
      model: C.dashMs,
      unit: 'ms',
    },
    {
      term: 'textMs',
      file: hole('U', oneText),
      twin: hole('U', ''),
      units: 1,
      model: C.textMs + C.elementMs,
      unit: 'ms',
    },
    {
      term: 'characterMs',
      file: hole(
        'U',
        repeat(
          200,
          (k) =>
            `<text x="10" y="${k * 3}" font-size="3">${'Lorem ipsum dolor sit amet, putt. '.repeat(6)}</text>`,
        ),
      ),
      twin: hole(
        'U',
        repeat(200, (k) => `<text x="10" y="${k * 3}" font-size="3">.</text>`),
      ),
      units: 200 * (34 * 6 - 1),
      model: C.characterMs,
      unit: 'ms',
    },
    ...[32, 64, 128, 256, 512].map((size) => ({
      term: `glyphs of ${size} px`,
      file: hole('U', glyphs(size)),
      twin: hole('U', glyphs(8)),
      units: 200 * size,
      model: size > C.glyphCachePx ? C.glyphNsPerFontPx : 0,
      unit: 'ns/px',
    })),
    {
      term: 'gradientMs',
      file: hole(
        'U',
        small(N, ' fill="url(#g)"'),
        `<linearGradient id="g">${stops(2)}</linearGradient>`,
      ),
      twin: hole('U', small(N)),
      units: N,
      model: C.gradientMs,
      unit: 'ms',
    },
    {
      term: 'gradientStopMs',
      file: hole(
        'U',
        small(1000, ' fill="url(#g)"'),
        `<linearGradient id="g">${stops(LIMITS.maxGradientStops)}</linearGradient>`,
      ),
      twin: hole(
        'U',
        small(1000, ' fill="url(#g)"'),
        `<linearGradient id="g">${stops(2)}</linearGradient>`,
      ),
      units: 1000 * (LIMITS.maxGradientStops - 2),
      model: C.gradientStopMs,
      unit: 'ms',
    },
    {
      term: 'patternMs',
      file: hole(
        'U',
        small(N, ' fill="url(#p)"'),
        '<pattern id="p" width="2" height="2" patternUnits="userSpaceOnUse"><circle cx="1" cy="1" r="0.8"/></pattern>',
      ),
      twin: hole('U', small(N)),
      units: N,
      model: C.patternMs + C.elementMs * 2,
      unit: 'ms',
    },
    {
      term: 'markerMs',
      file: hole(
        'U',
        `<polyline fill="none" stroke="#333" marker-mid="url(#m)" points="${repeat(N, (k) => `${(k * 0.3).toFixed(2)},${(k * 37) % 600} `)}"/>`,
        '<marker id="m" markerWidth="4" markerHeight="4" refX="2" refY="2"><circle cx="2" cy="2" r="2"/></marker>',
      ),
      twin: hole(
        'U',
        `<polyline fill="none" stroke="#333" points="${repeat(N, (k) => `${(k * 0.3).toFixed(2)},${(k * 37) % 600} `)}"/>`,
      ),
      units: N,
      model: C.markerMs + 2 * C.elementMs,
      unit: 'ms',
    },
    {
      term: 'clipMs',
      file: hole(
        'U',
        small(N, ' clip-path="url(#c)"'),
        '<clipPath id="c" clipPathUnits="objectBoundingBox"><circle cx="0.5" cy="0.5" r="0.5"/></clipPath>',
      ),
      twin: hole('U', small(N)),
      units: N,
      model: C.clipMs + 2 * C.elementMs,
      unit: 'ms',
    },
    {
      term: 'maskSetupMs',
      file: hole('U', '<rect width="3" height="3" mask="url(#m)"/>', mask),
      twin: hole('U', '<rect width="3" height="3"/>'),
      units: 1,
      model: C.maskSetupMs + C.maskMs,
      unit: 'ms',
    },
    {
      term: 'maskMs',
      file: hole('U', small(1000, ' mask="url(#m)"'), mask),
      twin: hole('U', `${small(999)}<rect width="3" height="3" mask="url(#m)"/>`, mask),
      units: 999,
      model: C.maskMs + 2 * C.elementMs,
      unit: 'ms',
    },
    {
      term: 'maskNsPerPx',
      file: hole(
        'U',
        repeat(40, () => fullRect(' mask="url(#m)"')),
        mask,
      ),
      twin: hole('U', small(40, ' mask="url(#m)"'), mask),
      units: 40 * PAGE_PX,
      model: C.maskNsPerPx,
      unit: 'ns/px',
    },
    {
      term: 'nestedMaskNsPerPx',
      file: hole(
        'U',
        fullRect(' mask="url(#m2)"'),
        `${mask}<mask id="m2"><rect width="960" height="600" fill="#fff" mask="url(#m)"/></mask>`,
      ),
      twin: hole(
        'U',
        fullRect(' mask="url(#m2)"'),
        `${mask}<mask id="m2"><rect width="960" height="600" fill="#fff"/></mask>`,
      ),
      units: PAGE_PX,
      model: C.nestedMaskNsPerPx,
      unit: 'ns/px',
    },
    {
      term: 'layerMs',
      file: hole(
        'U',
        repeat(
          N,
          (k) =>
            `<g opacity="0.5"><rect x="${(k % 120) * 8}" y="${(Math.floor(k / 120) * 6) % 600}" width="3" height="3"/><rect x="${(k % 120) * 8 + 1}" y="${(Math.floor(k / 120) * 6) % 600}" width="3" height="3"/></g>`,
        ),
      ),
      twin: hole(
        'U',
        repeat(
          N,
          (k) =>
            `<g><rect x="${(k % 120) * 8}" y="${(Math.floor(k / 120) * 6) % 600}" width="3" height="3"/><rect x="${(k % 120) * 8 + 1}" y="${(Math.floor(k / 120) * 6) % 600}" width="3" height="3"/></g>`,
        ),
      ),
      units: N,
      model: C.layerMs,
      unit: 'ms',
    },
    {
      term: 'layerNsPerPx',
      file: hole(
        'U',
        repeat(100, () => `<g opacity="0.5">${fullRect()}<rect width="1" height="1"/></g>`),
      ),
      twin: hole(
        'U',
        repeat(100, () => `<g>${fullRect()}<rect width="1" height="1"/></g>`),
      ),
      units: 100 * PAGE_PX,
      model: C.layerNsPerPx,
      unit: 'ns/px',
    },
    {
      term: 'imageDecodeNsPerPx',
      file: hole(
        'U',
        `<image width="960" height="600" href="data:image/png;base64,${flatPng(C.referenceWidthPx, C.referenceHeightPx).toString('base64')}"/>`,
      ),
      twin: hole('U', fullRect()),
      units: C.referenceWidthPx * C.referenceHeightPx,
      model: C.imageDecodeNsPerPx,
      unit: 'ns/px',
    },
    {
      term: 'filterMs',
      file: hole(
        'U',
        small(400, ' filter="url(#f)"'),
        '<filter id="f"><feOffset dx="1"/></filter>',
      ),
      twin: hole('U', small(400)),
      units: 400,
      model: C.filterMs + (C.filterNsPerPx + P.feOffset) * 9 * 1.44 * SCALE * SCALE * 1e-6,
      unit: 'ms',
    },
  ];
  /** A primitive over the whole page, per px, against the page without it. */
  const primitive = (
    /** @type {string} */ term,
    /** @type {string} */ body,
    /** @type {number} */ model,
  ) =>
    list.push({
      term,
      file: filtered(body),
      twin: hole('U', fullRect()),
      units: PAGE_PX,
      model: model + C.filterNsPerPx + (C.filterMs / PAGE_PX) * 1e6,
      unit: 'ns/px',
    });
  for (const s of [2, 20, 40, 80, LIMITS.maxBlurPx]) {
    primitive(
      `feGaussianBlur ${s} px`,
      `<feGaussianBlur stdDeviation="${px(s)}"/>`,
      costAt(P.feGaussianBlur, s),
    );
  }
  for (const r of [1, 5, 10, 20, LIMITS.maxMorphologyPx]) {
    primitive(
      `feMorphology ${r} px`,
      `<feMorphology radius="${px(r)}"/>`,
      costAt(P.feMorphology, r),
    );
  }
  for (const o of [3, 5]) {
    const kernel = repeat(o * o, (k) => `${(k % 3) - 1} `).trim();
    primitive(
      `feConvolveMatrix ${o} × ${o}`,
      `<feConvolveMatrix order="${o}" kernelMatrix="${kernel}"/>`,
      costAt(P.feConvolveMatrix, o * o),
    );
  }
  for (const o of [1, 4, 8, LIMITS.maxTurbulenceOctaves]) {
    primitive(
      `feTurbulence ${o} octaves`,
      `<feTurbulence baseFrequency="0.02" numOctaves="${o}"/>`,
      costAt(P.feTurbulence, o),
    );
  }
  for (const f of [0.0001, 1000]) {
    primitive(
      `feTurbulence 4 octaves, baseFrequency ${f}`,
      `<feTurbulence baseFrequency="${f}" numOctaves="4"/>`,
      costAt(P.feTurbulence, 4),
    );
  }
  for (const s of [8, LIMITS.maxDisplacementPx]) {
    primitive(
      `feDisplacementMap ${s} px (after a 1-octave turbulence)`,
      `<feTurbulence baseFrequency="0.05" result="t"/><feDisplacementMap in="SourceGraphic" in2="t" scale="${px(s)}"/>`,
      costAt(P.feDisplacementMap, s) + costAt(P.feTurbulence, 1),
    );
  }
  primitive(
    'feMerge 10 inputs',
    `<feMerge>${repeat(10, () => '<feMergeNode in="SourceGraphic"/>')}</feMerge>`,
    costAt(P.feMerge, 10),
  );
  primitive(
    'feDropShadow 8 px',
    `<feDropShadow stdDeviation="${px(8)}"/>`,
    P.feDropShadow + costAt(P.feGaussianBlur, 8),
  );
  primitive(
    'feDiffuseLighting',
    '<feDiffuseLighting surfaceScale="5"><feDistantLight azimuth="45" elevation="45"/></feDiffuseLighting>',
    P.feDiffuseLighting,
  );
  primitive(
    'feSpecularLighting',
    '<feSpecularLighting specularExponent="128" surfaceScale="5"><fePointLight x="200" y="100" z="50"/></feSpecularLighting>',
    P.feSpecularLighting,
  );
  primitive('feOffset', '<feOffset dx="20" dy="10"/>', P.feOffset);
  primitive('feFlood', '<feFlood flood-color="#c33"/>', P.feFlood);
  primitive('feColorMatrix', '<feColorMatrix type="saturate" values="0.3"/>', P.feColorMatrix);
  primitive(
    'feComponentTransfer',
    '<feComponentTransfer><feFuncR type="gamma" amplitude="2" exponent="3"/><feFuncG type="table" tableValues="0 0.5 1"/></feComponentTransfer>',
    P.feComponentTransfer,
  );
  primitive(
    'feComposite arithmetic',
    '<feComposite in2="SourceGraphic" operator="arithmetic" k1="1" k2="1"/>',
    P.feComposite,
  );
  primitive(
    'feBlend (after a flood)',
    '<feFlood flood-color="#c33" result="a"/><feBlend in="SourceGraphic" in2="a" mode="multiply"/>',
    P.feBlend + P.feFlood,
  );
  primitive(
    'feTile (after a flood)',
    '<feFlood x="0" y="0" width="20" height="20" flood-color="#c33"/><feTile/>',
    P.feTile + P.feFlood,
  );
  return list;
}

const ms = (/** @type {number} */ v) =>
  v >= 1000 ? `${(v / 1000).toFixed(1)} s` : v < 10 ? v.toFixed(1) : Math.round(v).toString();
/** A time with its unit: ms() leaves "ms" to the table's heading. */
const withUnit = (/** @type {number} */ v) => (v >= 1000 ? ms(v) : `${ms(v)} ms`);
const escape = (/** @type {string} */ s) => s.replace(/\|/g, '\\|').replace(/</g, '&lt;');

async function main() {
  const started = new Date();
  const load0 = loadavg();
  const browser = await chromium.launch(/** @type {any} */ (config).use.launchOptions);
  const measure = (/** @type {string} */ svg, runs = RUNS, timeoutMs = 10_000) =>
    paintMedian(browser, { svg, ...SIZE, timeoutMs }, runs);
  const baselineSvg = sanitizeSvg(hole('Baseline', ''), { parseXml });
  /** @type {{ wallMs: number, cpuMs: number }[]} */
  const baselines = [];
  const baseline = async () => {
    const b = await measure(baselineSvg);
    baselines.push(b);
    return b;
  };

  // Unit costs, on CPU time (what the other work on the machine changes least).
  const unitRows = [];
  let base = await baseline();
  for (const [k, u] of units().entries()) {
    if (ONLY && !ONLY.test(u.term)) continue;
    if (k > 0 && k % 8 === 0) base = await baseline();
    const file = await measure(sanitizeSvg(u.file, { parseXml, limits: UNBOUNDED }));
    const twin = await measure(sanitizeSvg(u.twin, { parseXml, limits: UNBOUNDED }));
    const perUnit = ((file.cpuMs - twin.cpuMs) / u.units) * (u.unit === 'ns/px' ? 1e6 : 1);
    unitRows.push({ ...u, file, twin, perUnit, base });
    console.log(
      `${u.term}: CPU ${ms(file.cpuMs)} vs ${ms(twin.cpuMs)} -> ${perUnit.toPrecision(3)} ${u.unit} (budget ${u.model.toPrecision(3)}); wall ${ms(file.wallMs)} vs ${ms(twin.wallMs)}`,
    );
  }

  // The corpus, as the sanitizer serves it.
  const corpusRows = [];
  base = await baseline();
  for (const [k, c] of HEAVY.entries()) {
    if (ONLY && !ONLY.test(c.name)) continue;
    if (k > 0 && k % 8 === 0) base = await baseline();
    const text = c.text();
    const level = loadLevel(text, { parseXml });
    const errors = level.errors.map((e) => e.code);
    const warnings = [...new Set(level.warnings.map((w) => w.code))];
    const right = c.refused
      ? errors.includes(c.refused)
      : level.ok && (!c.warning || warnings.includes(c.warning));
    const estimated = estimate(text).costMs;
    const paint = await measure(sanitizeSvg(text, { parseXml }));
    corpusRows.push({ c, right, estimated, paint, base, kb: text.length / 1024 });
    console.log(
      `${c.name}: ${right ? 'right' : 'WRONG'}, ${c.refused ?? 'accepted'}; estimate ${ms(estimated)}, CPU ${ms(paint.cpuMs)}, wall ${ms(paint.wallMs)}`,
    );
  }

  // Issue 10's upload as it was served before the budget.
  let before = null;
  if (!ONLY || ONLY.test('attack')) {
    before = await measure(sanitizeSvg(attack(), { parseXml, limits: UNBOUNDED }), 1);
    console.log(`issue 10 before the budget: wall ${ms(before.wallMs)}, CPU ${ms(before.cpuMs)}`);
  }
  const endBase = await baseline();
  const version = browser.version();
  await browser.close();
  const load1 = loadavg();

  const limit = PAINT_BUDGET_MS - FRAME_MS;
  const accepted = corpusRows.filter((r) => !r.c.refused);
  const slowest = [...corpusRows].sort((a, b) => b.paint.cpuMs - a.paint.cpuMs)[0];
  const over = corpusRows.filter((r) => r.paint.cpuMs > limit);
  const slowWall = corpusRows.filter((r) => r.paint.wallMs > PAINT_BUDGET_MS);
  const wrong = corpusRows.filter((r) => !r.right);
  // Above the budget's figure by more than 10 %, and by more than 2 ms in all (below that, the
  // difference between a file and its twin is within the noise of a run).
  const low = unitRows.filter(
    (u) =>
      u.model < u.perUnit * 0.9 &&
      (u.perUnit - u.model) * u.units * (u.unit === 'ns/px' ? 1e-6 : 1) > 2,
  );
  const cpu = cpus();
  const ratio = (/** @type {number} */ v, /** @type {number} */ b) => (v / b).toFixed(1);
  const lines = [
    RENDER_SECTION.start,
    '',
    '## Render budget: every served artwork paints at full size within 200 ms',
    '',
    `Command: \`npm run bench:render\` (\`node bench/render.js\`), ${started.toISOString().slice(0, 16).replace('T', ' ')} UTC.`,
    `Machine: ${cpu[0]?.model ?? 'unknown CPU'}, ${cpu.length} cores, ${Math.round(totalmem() / 2 ** 30)} GiB, ${platform()} ${release()}; Chromium ${version} (Debian's, headless, software raster on one raster thread, the flags of playwright.config.js); load average ${load0[0].toFixed(1)} at the start, ${load1[0].toFixed(1)} at the end (the machine is shared with two other engineers' builds and tests).`,
    '',
    `**Verdict:** ${over.length === 0 ? `every artwork of the corpus, as served, paints within ${PAINT_BUDGET_MS} ms of CPU time, one frame included` : `OVER ${PAINT_BUDGET_MS} ms: ${over.map((r) => `"${r.c.name}" (${ms(r.paint.cpuMs)})`).join(', ')}`}; the slowest is "${slowest?.c.name}" at ${ms(slowest?.paint.cpuMs ?? 0)} ms of CPU (${ms(slowest?.paint.wallMs ?? 0)} ms wall, ${ratio(slowest?.paint.cpuMs ?? 0, slowest?.base.cpuMs ?? 1)}× the baseline). ${slowWall.length === 0 ? `No wall time is over ${PAINT_BUDGET_MS} ms either.` : `Wall times over ${PAINT_BUDGET_MS} ms, while waiting for a core: ${slowWall.map((r) => `"${r.c.name}" (${ms(r.paint.wallMs)})`).join(', ')}.`} ${wrong.length === 0 ? 'Every case got its expected verdict.' : `WRONG VERDICTS: ${wrong.map((r) => `"${r.c.name}"`).join(', ')}.`} ${low.length === 0 ? 'No unit cost measured more than 10 % above what the budget charges for it.' : `Measured more than 10 % above what the budget charges: ${low.map((u) => u.term).join(', ')}.`}${before ? ` Issue 10's upload as served before the budget: ${before.wallMs >= 10_000 ? 'not painted after 10 s' : withUnit(before.wallMs)} (${withUnit(before.cpuMs)} of CPU by then).` : ''}`,
    '',
    `Method (tests/fixtures/levels/heavy/paint.js, which tests/e2e/render-budget.spec.js runs in CI): each run opens a fresh browser context (no cache carries over), paints a one-rectangle warm-up image at full size, then sets the artwork as the \`src\` of an \`<img elementtiming>\` at full size (the ${PAGE[2]} × ${PAGE[3]} page fitted into ${C.referenceWidthPx} × ${C.referenceHeightPx}: ${SIZE.width} × ${SIZE.height} px) and waits for its Element Timing entry, whose \`renderTime\` is the presentation of the first frame with the image painted (parsed, laid out, its images decoded, its tiles rasterized). **Wall** is \`renderTime\` less the moment \`src\` was set; **CPU** is the time every thread of the page's renderer and of Chromium's GPU and browser processes (compositing, font look-ups) ran meanwhile (\`/proc/PID/task/TID/schedstat\`), which the other work on this shared machine barely changes; on an idle machine the wall time is at most the CPU time plus one frame (${FRAME_MS.toFixed(1)} ms) of waiting to be presented, so ${PAINT_BUDGET_MS} ms is checked as CPU ≤ ${limit.toFixed(0)} ms. Each figure is the median of ${RUNS} runs; the browser test checks the least of 3 (other work on the machine only ever adds CPU time: under a load average of 10, one artwork's three runs took 117, 198 and 230 ms), so this report's verdict is the stricter. The baseline is the artwork of a minimal hole (border, tee, cup), measured between groups: CPU ${baselines.map((b) => ms(b.cpuMs)).join(', ')} ms, wall ${baselines.map((b) => ms(b.wallMs)).join(', ')} ms (the last ${ms(endBase.cpuMs)} and ${ms(endBase.wallMs)}); "× base" divides by the CPU time of the nearest one before.`,
    '',
    '### What painting costs: the figures of RENDER_COSTS',
    '',
    "Each file against its twin without the cost (the bounds lifted), on CPU time; the difference per unit beside what shared/level/limits.js charges. A model ÷ measured of 1 or more means the budget's estimate is an upper bound.",
    '',
    '| cost | file CPU (wall), ms | twin CPU (wall), ms | measured per unit | budget charges | model ÷ measured |',
    '| ---- | ------------------: | ------------------: | ----------------: | -------------: | ---------------: |',
    ...unitRows.map(
      (u) =>
        `| ${escape(u.term)} | ${ms(u.file.cpuMs)} (${ms(u.file.wallMs)}) | ${ms(u.twin.cpuMs)} (${ms(u.twin.wallMs)}) | ${u.perUnit.toPrecision(3)} ${u.unit} | ${u.model.toPrecision(3)} ${u.unit} | ${u.perUnit > 0 ? (u.model / u.perUnit).toFixed(2) : '—'} |`,
    ),
    '',
    '### The heavy corpus, as served',
    '',
    `tests/fixtures/levels/heavy/corpus.js: artworks sized to 97 % of the ${LIMITS.renderBudgetMs} ms estimate, or with one parameter at its bound; their twins one step past it, refused (and served simplified, had they been stored before the bounds); issue 10's upload. Times are of the artwork the sanitizer serves.`,
    '',
    '| case | verdict | KB | estimate, ms | CPU, ms | wall, ms | × base | runs, CPU ms |',
    '| ---- | ------- | -: | -----------: | ------: | -------: | -----: | ------------ |',
    ...corpusRows.map(
      (r) =>
        `| ${escape(r.c.name)} | ${r.right ? '' : 'WRONG: '}${r.c.refused ? `refused \`${r.c.refused}\`` : `accepted${r.c.warning ? ` (\`${r.c.warning}\`)` : ''}`} | ${r.kb.toFixed(0)} | ${ms(r.estimated)} | ${ms(r.paint.cpuMs)} | ${ms(r.paint.wallMs)} | ${ratio(r.paint.cpuMs, r.base.cpuMs)} | ${r.paint.times.map((t) => ms(t.cpuMs)).join(', ')} |`,
    ),
    '',
    `Accepted: ${accepted.length}, the slowest ${ms(Math.max(0, ...accepted.map((r) => r.paint.cpuMs)))} ms of CPU; refused: ${corpusRows.length - accepted.length}, served simplified, the slowest ${ms(Math.max(0, ...corpusRows.filter((r) => r.c.refused).map((r) => r.paint.cpuMs)))} ms.`,
    '',
    RENDER_SECTION.end,
  ];
  mkdirSync(join(OUT, '..'), { recursive: true });
  const doc = existsSync(OUT) ? readFileSync(OUT, 'utf8') : ''; // --quick: a fresh file
  writeFileSync(OUT, withSection(doc, RENDER_SECTION, lines.join('\n')));
  console.log(`wrote ${OUT}`);
  if (wrong.length > 0 || over.length > 0) process.exitCode = 1;
}

main().catch((err) => {
  console.error(err);
  process.exitCode = 1;
});
