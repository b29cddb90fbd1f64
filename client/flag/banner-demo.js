// The banner demo page (/flag/banner.html): mounts the game banner with the options in
// the URL: hole, course, wind (m/s), dir (degrees, 0 = away from the pole, 90 = toward
// the viewer), gust (0 to 1), mode (static forces the fallback).
import { mountFlagBanner } from './banner.js';

const query = new URLSearchParams(location.search);
const number = (/** @type {string} */ key, /** @type {number} */ fallback) => {
  const value = Number(query.get(key));
  return query.has(key) && Number.isFinite(value) ? value : fallback;
};
const banner = mountFlagBanner(/** @type {HTMLElement} */ (document.getElementById('banner')), {
  holeNumber: query.get('hole') ?? 3,
  courseName: query.get('course') ?? 'Classic Nine',
  wind: {
    speedMps: number('wind', 6),
    directionDeg: number('dir', 20),
    gust: number('gust', 0.35),
  },
  mode: query.get('mode') === 'static' ? 'static' : 'auto',
});
const modeText = /** @type {HTMLElement} */ (document.getElementById('mode'));
banner.ready.then((mode) => {
  modeText.textContent = `Banner mode: ${mode}`;
  modeText.dataset.mode = mode;
});
