/**
 * Toasts: the game's own short notices (the hole starting, a splash, the hole clock, a
 * refused shot, the hole's results), one line each, that fade on their own. They sit in the
 * news row beside the announcements, never over the course (game.css `.news`); the
 * container is an aria-live region, so screen readers hear each one.
 */
import { h } from './dom.js';

const MAX_TOASTS = 3;

/**
 * @param {HTMLElement} container
 * @param {unknown[] | string} content  text or nodes
 * @param {{ durationMs?: number, kind?: string }} [options]
 */
export function showToast(container, content, { durationMs = 3500, kind = '' } = {}) {
  const toast = h(
    'div',
    { class: `toast ${kind}`.trim(), 'data-testid': 'toast' },
    ...[content].flat(),
  );
  container.append(toast);
  while (container.children.length > MAX_TOASTS) container.firstElementChild?.remove();
  window.setTimeout(() => {
    toast.classList.add('leaving');
    window.setTimeout(() => toast.remove(), 350);
  }, durationMs);
  return toast;
}

/**
 * Removes every toast at once: a new hole makes the last hole's messages stale.
 * @param {HTMLElement} container
 */
export function clearToasts(container) {
  container.replaceChildren();
}
