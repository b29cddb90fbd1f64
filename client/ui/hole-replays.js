/**
 * The replays of the holes played so far, in the scoreboard panel (which opens at each
 * hole's end and on the results): per hole, the records its finishes set, a link that
 * watches it (/replay/ID) and a "Share replay" button that copies that link. Drawn again
 * only when the list changes, so a button's "Copied!" stays while the board refreshes.
 */
import { h, clear } from './dom.js';
import { attachCopy } from './copy.js';
import { recordBadges } from '../game/results.js';

/** The replay page's path (server/http/replay-page.js). */
export const replayPath = (/** @type {string} */ id) => `/replay/${encodeURIComponent(id)}`;

/**
 * @param {HTMLElement} section  shown once there is a replay
 * @param {HTMLElement} list     a <ul>
 */
export function createHoleReplays(section, list) {
  let shown = '';
  return {
    /** @param {import('../game/room-state.js').HoleKept[]} kept */
    render(kept) {
      const key = JSON.stringify(kept);
      if (key === shown) return;
      shown = key;
      section.hidden = kept.length === 0;
      clear(list);
      for (const hole of [...kept].reverse()) {
        const url = `${location.origin}${replayPath(hole.replayId)}`;
        const field = /** @type {HTMLInputElement} */ (
          h('input', {
            type: 'text',
            readonly: '',
            class: 'share-field',
            value: url,
            'aria-label': `Link to the replay of hole ${hole.index + 1}`,
            hidden: '',
          })
        );
        const share = /** @type {HTMLButtonElement} */ (
          h(
            'button',
            {
              type: 'button',
              'data-testid': 'share-replay',
              'data-replay-id': hole.replayId,
              'aria-label': `Share the replay of hole ${hole.index + 1}`,
            },
            'Share replay',
          )
        );
        attachCopy(share, () => url, field);
        const news = hole.records.flatMap((n) =>
          recordBadges(n).map((badge) => h('li', { 'data-player': n.name }, `${n.name}: ${badge}`)),
        );
        list.append(
          h(
            'li',
            { class: 'hole-replay', 'data-hole': String(hole.index) },
            h('span', { class: 'hole-replay-name' }, `Hole ${hole.index + 1} · ${hole.name}`),
            news.length
              ? h('ul', { class: 'record-news', 'data-testid': 'record-news' }, news)
              : null,
            h(
              'span',
              { class: 'hole-replay-actions' },
              h(
                'a',
                {
                  href: replayPath(hole.replayId),
                  target: '_blank',
                  rel: 'noopener',
                  'data-testid': 'watch-replay',
                },
                'Watch',
              ),
              share,
            ),
            field,
          ),
        );
      }
    },
  };
}
