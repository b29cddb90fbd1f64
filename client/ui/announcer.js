/**
 * Announcements on screen: a strip of one-line notices, each its own element
 * (`data-testid="announcement"`), newest last, that go away on their own. The strip is a
 * `role="log"` live region, so a screen reader reads each one as it comes. On the game
 * screen it has a row of its own between the HUD and the course, of a fixed height, so
 * that it never covers the course and the course never changes size when one comes.
 */
import { h } from './dom.js';

/** More than this and the oldest goes at once: the strip shows at most two lines. */
const MAX_SHOWN = 4;
/** How long the fade out takes, in ms (game.css `.announcement.leaving`). */
const FADE_MS = 400;

/**
 * @param {HTMLElement} container  the role="log" strip
 */
export function createAnnouncer(container) {
  /** @type {Set<number>} */
  const timers = new Set();

  /** @param {() => void} fn @param {number} ms */
  function later(fn, ms) {
    const id = window.setTimeout(() => {
      timers.delete(id);
      fn();
    }, ms);
    timers.add(id);
  }

  return {
    /** @param {import('../game/announcements.js').ShownAnnouncement} a */
    show(a) {
      const el = h(
        'p',
        {
          class: `announcement announcement-${a.kind}${a.big ? ' big' : ''}`,
          'data-testid': 'announcement',
          'data-kind': a.kind,
          'data-player-id': a.playerId,
        },
        a.text,
      );
      container.append(el);
      while (container.children.length > MAX_SHOWN) container.firstElementChild?.remove();
      later(() => {
        el.classList.add('leaving');
        later(() => el.remove(), FADE_MS);
      }, a.durationMs);
      return el;
    },
    /** Takes every announcement down at once (leaving the room). */
    clear() {
      for (const id of timers) window.clearTimeout(id);
      timers.clear();
      container.replaceChildren();
    },
  };
}
