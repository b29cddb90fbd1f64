/**
 * A level's record tables (GET /api/levels/:id/records) as lists: all time, this week and
 * today, each finish with its player, strokes, date and a link to its replay; the replay
 * being watched is marked.
 */
import { h, clear } from './dom.js';
import { replayPath } from './hole-replays.js';

const PERIODS = /** @type {const} */ ([
  ['allTime', 'All time'],
  ['week', 'This week'],
  ['day', 'Today'],
]);

/**
 * @param {HTMLElement} container
 * @param {{ allTime: any[], week: any[], day: any[] } | null} tables  null: not readable now
 * @param {{ current?: string }} [options]  the replay on screen
 */
export function renderRecordTables(container, tables, { current } = {}) {
  clear(container);
  if (!tables) {
    container.append(h('p', { class: 'muted' }, 'The records cannot be read now.'));
    return;
  }
  for (const [key, title] of PERIODS) {
    const entries = tables[key] ?? [];
    container.append(
      h(
        'section',
        { class: 'record-table', 'data-period': key },
        h('h3', {}, title),
        entries.length === 0
          ? h('p', { class: 'muted' }, 'No finish yet.')
          : h(
              'ol',
              {},
              entries.map((e) =>
                h(
                  'li',
                  {
                    'data-player': e.name,
                    'data-strokes': String(e.strokes),
                    class: e.replayId === current ? 'current' : null,
                  },
                  h('span', { class: 'record-name' }, e.name),
                  h(
                    'span',
                    { class: 'record-strokes' },
                    `${e.strokes} ${e.strokes === 1 ? 'stroke' : 'strokes'}`,
                  ),
                  h(
                    'time',
                    { datetime: new Date(e.at).toISOString(), class: 'muted' },
                    new Date(e.at).toLocaleDateString(undefined, { dateStyle: 'medium' }),
                  ),
                  e.replayId === current
                    ? h('span', { class: 'muted' }, 'this replay')
                    : h('a', { href: replayPath(e.replayId) }, 'watch'),
                ),
              ),
            ),
      ),
    );
  }
}
