/**
 * Draws a scoreboard (game/scoreboard-model.js) into a <table>: one column per hole with
 * its par, the total and strokes to par; the hole in play shows live strokes. A hole not
 * holed out says why in its cell ("out of time", "absent", "capped", "missed"), and a
 * player who left is marked so by their name: the number alone would not tell, and a
 * tooltip is read by no one on a phone. Cells carry data-player-id / data-hole /
 * data-status so that tests and assistive tech can read them exactly.
 */
import { h, clear } from './dom.js';
import { resultName, statusLabel, totalText } from '../game/results.js';

/**
 * @param {HTMLTableElement} table
 * @param {ReturnType<typeof import('../game/scoreboard-model.js').shownScoreboard>} board
 * @param {string | null} myId
 */
export function renderScoreboard(table, board, myId) {
  clear(table);
  const { holes, rows, currentHole } = board;
  const parTotal = holes.reduce((sum, hole) => sum + (hole.par ?? 0), 0);
  table.append(
    h('caption', { class: 'visually-hidden' }, 'Strokes per hole, with par'),
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        h('th', { scope: 'col' }, 'Hole'),
        holes.map((hole) =>
          h(
            'th',
            {
              scope: 'col',
              title: hole.name,
              class: hole.index === currentHole ? 'current' : null,
            },
            String(hole.index + 1),
          ),
        ),
        h('th', { scope: 'col' }, 'Total'),
        h('th', { scope: 'col', title: 'Strokes to par' }, '±'),
      ),
      h(
        'tr',
        { class: 'par-row' },
        h('th', { scope: 'row' }, 'Par'),
        holes.map((hole) =>
          h(
            'td',
            { 'data-hole': hole.index, 'data-par': hole.par ?? '' },
            hole.par === null ? '–' : String(hole.par),
          ),
        ),
        h('td', {}, String(parTotal)),
        h('td', {}, ''),
      ),
    ),
    h(
      'tbody',
      {},
      rows.map((row) =>
        h(
          'tr',
          {
            'data-player-id': row.playerId,
            'data-player': row.name,
            'data-left': row.left ? 'true' : null,
            class:
              [row.playerId === myId ? 'mine' : '', row.left ? 'left' : ''].join(' ').trim() ||
              null,
          },
          h(
            'th',
            { scope: 'row', class: 'player-cell' },
            h('span', { class: 'rank' }, `${row.rank}. `),
            h('span', { class: 'swatch inline', style: null, 'data-color': row.color }),
            row.name,
            row.left ? h('span', { class: 'row-note', 'data-testid': 'left-mark' }, 'left') : null,
          ),
          holes.map((hole, i) => scoreCell(row, hole, i, currentHole)),
          h('td', { class: 'total', 'data-total': row.total }, totalText(row).total),
          h(
            'td',
            {
              class: row.toPar < 0 ? 'under' : row.toPar > 0 ? 'over' : null,
              'data-to-par': row.toPar,
            },
            totalText(row).toPar,
          ),
        ),
      ),
    ),
  );
  // Colours come from the server as #rrggbb; set through the CSSOM (no inline style attribute).
  for (const swatch of table.querySelectorAll('.swatch[data-color]')) {
    const color = /** @type {HTMLElement} */ (swatch).dataset.color ?? '';
    if (/^#[0-9a-f]{6}$/i.test(color))
      /** @type {HTMLElement} */ (swatch).style.setProperty('--swatch', color);
  }
}

function scoreCell(row, hole, i, currentHole) {
  const score = row.scores[i];
  const status = row.statuses[i] ?? null;
  const note = score === null ? null : statusLabel(status);
  const cls = [];
  if (i === currentHole) cls.push('current');
  if (note) cls.push('not-holed');
  if (typeof score === 'number' && typeof hole.par === 'number') {
    if (score < hole.par) cls.push('under');
    if (score > hole.par) cls.push('over');
  }
  if (score === null && row.live && i === currentHole) {
    return h(
      'td',
      {
        class: [...cls, 'live'].join(' '),
        'data-hole': i,
        'data-live': row.live.strokes,
        title: 'In play',
      },
      h('em', { class: 'strokes' }, String(row.live.strokes)),
    );
  }
  return h(
    'td',
    {
      class: cls.join(' ') || null,
      'data-hole': i,
      'data-score': score ?? '',
      'data-status': status ?? '',
      title: score === null ? null : resultName(score, hole.par, status),
    },
    score === null ? '' : h('span', { class: 'strokes' }, String(score)),
    note ? h('span', { class: 'status-note' }, note) : null,
  );
}
