/**
 * The hole analysis on screen: run in a module worker (worker.js) for the upload preview, and
 * shown as a short panel, what a designer reads (the lobby's one-line label of it is
 * client/ui/level-label.js). The numbers are shared/analysis's, the same as level-check
 * --json and the server's answer.
 */
import { h } from '../ui/dom.js';
import { plural } from '@shared/plural.js';
import { difficultyWord } from '../ui/level-label.js';

/**
 * @typedef {import('@shared/analysis/index.js').Analysis} Analysis
 * @typedef {{ analysis: Analysis | null, problems: any[], heatmap: string | null }} Analysed
 */

let worker = /** @type {Worker | null} */ (null);
let nextId = 1;
/** @type {Map<number, { resolve: (a: Analysed) => void, reject: (e: Error) => void }>} */
const waiting = new Map();

/**
 * Analyses a loaded level (loadLevel's output) off the page's thread.
 * @param {any} level
 * @returns {Promise<Analysed>}
 */
export function analyse(level) {
  if (!worker) {
    worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    worker.addEventListener('message', (event) => {
      const { id, error, ...result } = event.data;
      const pending = waiting.get(id);
      waiting.delete(id);
      if (!pending) return;
      if (error) pending.reject(new Error(error));
      else pending.resolve(/** @type {Analysed} */ (result));
    });
    worker.addEventListener('error', (event) => {
      for (const pending of waiting.values()) pending.reject(new Error(event.message));
      waiting.clear();
      worker?.terminate();
      worker = null;
    });
  }
  const id = nextId++;
  // Plain data only: the loader's output without functions or DOM nodes.
  const plain = JSON.parse(JSON.stringify(level));
  return new Promise((resolve, reject) => {
    waiting.set(id, { resolve, reject });
    worker?.postMessage({ id, level: plain });
  });
}

/** @param {{ vx: number, vy: number }} s */
const vector = (s) => `(${s.vx.toFixed(2)}, ${s.vy.toFixed(2)})`;

/**
 * The analysis as a list a designer reads, with the heatmap when there is one.
 * @param {Analysis} a
 * @param {string | null} heatmapUrl  an object URL of the heatmap's SVG
 * @returns {HTMLElement}
 */
export function analysisPanel(a, heatmapUrl) {
  const ace = a.holeInOne;
  const e = a.expectedStrokes;
  const row = (
    /** @type {string} */ name,
    /** @type {string} */ label,
    /** @type {string} */ text,
  ) => [h('dt', {}, label), h('dd', { 'data-testid': `analysis-${name}` }, text)];
  return h(
    'section',
    { class: 'analysis', 'data-testid': 'analysis', 'aria-label': 'Hole analysis' },
    h('h3', {}, 'The machine played it first'),
    h(
      'dl',
      {},
      row(
        'solvable',
        'Can be finished',
        a.solvable === 'yes'
          ? `yes, in ${plural(/** @type {number} */ (a.minStrokes.strokes), 'stroke')}: ${a.minStrokes.shots.map(vector).join(', ')}`
          : a.solvable === 'no'
            ? 'no: no route reaches the cup'
            : 'not found within the budget',
      ),
      row(
        'hole-in-one',
        'Hole in one',
        ace.possible === true
          ? `from ${(100 * ace.fraction).toFixed(1)} % of the aims, e.g. ${vector(/** @type {any} */ (ace.shot))}`
          : ace.possible === false
            ? 'impossible'
            : 'none found',
      ),
      row(
        'expected',
        'A good player takes',
        e.mean === null || e.low === null || e.high === null
          ? 'unknown'
          : `${e.mean.toFixed(1)} strokes on average (${e.low.toFixed(1)} to ${e.high.toFixed(1)})`,
      ),
      row(
        'suggested-par',
        'Suggested par',
        a.suggestedPar === null ? 'none' : String(a.suggestedPar),
      ),
      row(
        'difficulty',
        'Difficulty',
        a.difficulty === null ? 'unknown' : `${a.difficulty} of 5, ${difficultyWord(a.difficulty)}`,
      ),
      row('budget', 'Played', `${plural(a.budget.shotsSimulated, 'shot')} in ${a.budget.ms} ms`),
    ),
    heatmapUrl
      ? h(
          'figure',
          {},
          h('img', {
            src: heatmapUrl,
            'data-testid': 'analysis-heatmap',
            alt: 'Where shots from the tee end, by direction and power',
            width: '740',
            height: '412',
          }),
          h(
            'figcaption',
            { class: 'muted' },
            'Where shots from the tee end: direction around, power outwards. Gold: in the cup.',
          ),
        )
      : null,
  );
}
