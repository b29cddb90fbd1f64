import { mapShared } from './import-map.js';

mapShared('protocol.js', 'game/announcements.js');
const {
  resultName,
  statusLabel,
  isBigScore,
  formatToPar,
  totalText,
  holeToastLines,
  recordBadges,
  shotOutcomeText,
} = await import('../../../client/game/results.js');
const { scoreName, BIG_SCORES } = await import('../../../shared/game/announcements.js');

describe('score words', () => {
  test('names results against par the way golfers do', () => {
    expect(resultName(1, 3, 'holed')).toBe('Hole in one!');
    expect(resultName(2, 5, 'holed')).toBe('Albatross');
    expect(resultName(2, 4, 'holed')).toBe('Eagle');
    expect(resultName(2, 3, 'holed')).toBe('Birdie');
    expect(resultName(3, 3, 'holed')).toBe('Par');
    expect(resultName(4, 3, 'holed')).toBe('Bogey');
    expect(resultName(5, 3, 'holed')).toBe('Double bogey');
    expect(resultName(6, 3, 'holed')).toBe('Triple bogey');
    expect(resultName(8, 3, 'holed')).toBe('5 over par');
    expect(resultName(3, null, 'holed')).toBe('3 strokes');
  });

  test("the names are the shared rule's, the one the announcements use", () => {
    for (let par = 1; par <= 6; par++) {
      for (let strokes = 1; strokes <= par + 3; strokes++) {
        const name = scoreName(strokes, par);
        const shown = resultName(strokes, par, 'holed').toLowerCase();
        expect(shown).toBe(name === 'ace' ? 'hole in one!' : name);
      }
    }
    expect(resultName(1, 5, 'holed')).toBe('Hole in one!');
    expect(resultName(1, 6, 'holed')).toBe('Hole in one!');
    expect(resultName(2, 7, 'holed')).toBe('5 under par');
  });

  test('caps, timeouts, missed and absent holes say so', () => {
    expect(resultName(10, 3, 'capped')).toBe('Capped at 10');
    expect(resultName(10, 3, 'timeout')).toBe('Out of time');
    expect(resultName(10, 3, 'missed')).toMatch(/joined late/);
    expect(resultName(10, 3, 'absent')).toMatch(/^Absent/);
  });

  test('a scoreboard cell says why a hole was not holed out, in words', () => {
    expect(statusLabel('timeout')).toBe('out of time');
    expect(statusLabel('absent')).toBe('absent');
    expect(statusLabel('capped')).toBe('capped');
    expect(statusLabel('missed')).toBe('missed');
    expect(statusLabel('holed')).toBeNull();
    expect(statusLabel(null)).toBeNull();
  });

  test('the big scores are the shared ones', () => {
    for (const name of BIG_SCORES) expect(isBigScore(name)).toBe(true);
    for (const name of ['birdie', 'par', 'bogey', null, undefined]) {
      expect(isBigScore(name)).toBe(false);
    }
  });

  test('strokes to par: E, +n, -n', () => {
    expect(formatToPar(0)).toBe('E');
    expect(formatToPar(3)).toBe('+3');
    expect(formatToPar(-2)).toBe('-2');
  });

  test('a row that finished no hole has no total, not "0 (E)"; one in play or scored has', () => {
    const left = { scores: [null, null], total: 0, toPar: 0, live: null };
    expect(totalText(left)).toEqual({ total: '–', toPar: '–' });
    expect(totalText({ ...left, live: { strokes: 2, status: null } })).toEqual({
      total: '0',
      toPar: 'E',
    });
    expect(totalText({ scores: [4, null], total: 4, toPar: 1, live: null })).toEqual({
      total: '4',
      toPar: '+1',
    });
  });

  test('the hole toast lists players best first with their names', () => {
    const lines = holeToastLines(
      [
        { playerId: 'p2', strokes: 4, status: 'holed' },
        { playerId: 'p1', strokes: 2, status: 'holed' },
      ],
      new Map([
        ['p1', 'Ada'],
        ['p2', 'Grace'],
      ]),
      3,
    );
    expect(lines).toEqual([
      { playerId: 'p1', name: 'Ada', strokes: 2, text: 'Birdie', badges: [] },
      { playerId: 'p2', name: 'Grace', strokes: 4, text: 'Bogey', badges: [] },
    ]);
  });

  test('the hole toast names the records each finish set', () => {
    const lines = holeToastLines(
      [
        { playerId: 'p1', strokes: 2, status: 'holed' },
        { playerId: 'p2', strokes: 3, status: 'holed' },
        { playerId: 'p3', strokes: 4, status: 'holed' },
      ],
      { p1: 'Ada', p2: 'Grace', p3: 'Cy' },
      3,
      [
        { playerId: 'p1', record: 'allTime', personalBest: true },
        { playerId: 'p2', record: 'day', personalBest: false },
        { playerId: 'p3', record: null, personalBest: true },
      ],
    );
    expect(lines.map((l) => [l.name, l.badges])).toEqual([
      ['Ada', ['New hole record', 'New personal best']],
      ['Grace', ['Best today']],
      ['Cy', ['New personal best']],
    ]);
    expect(recordBadges({ record: 'week', personalBest: false })).toEqual(['Best this week']);
    expect(recordBadges(undefined)).toEqual([]);
    expect(recordBadges({ record: 'bogus', personalBest: false })).toEqual([]);
  });

  test('shot outcomes worth a toast of their own', () => {
    expect(shotOutcomeText('water')).toMatch(/\+1 stroke/);
    expect(shotOutcomeText('out')).toMatch(/Out of bounds/);
    expect(shotOutcomeText('rest')).toBeNull();
    // A hole-out is everyone's news: the announcement says it, to the player too.
    expect(shotOutcomeText('holed')).toBeNull();
  });
});
