/**
 * A strip that scrolls sideways says so: `data-overflows` on it is "end", "start", "both" or
 * "none", by which edges have more to scroll to, and the CSS fades those edges (lobby.css).
 * Kept up to date as it scrolls and as the window changes size.
 */

/** @param {HTMLElement} el */
function mark(el) {
  const more = el.scrollWidth - el.clientWidth;
  const start = el.scrollLeft > 1;
  const end = more - el.scrollLeft > 1;
  el.dataset.overflows = start && end ? 'both' : end ? 'end' : start ? 'start' : 'none';
}

/**
 * @param {HTMLElement} el  an element with `overflow-x: auto`
 */
export function showsItScrolls(el) {
  el.addEventListener('scroll', () => mark(el), { passive: true });
  // Measured once laid out (and again when an image inside it loads and sizes it).
  requestAnimationFrame(() => mark(el));
  el.addEventListener('load', () => mark(el), true);
  if (typeof ResizeObserver === 'function') new ResizeObserver(() => mark(el)).observe(el);
}
