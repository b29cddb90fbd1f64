import {
  resultName,
  formatToPar,
  holeToastLines,
  shotOutcomeText,
} from '../../../client/game/results.js';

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

  test('caps, timeouts and missed holes say so', () => {
    expect(resultName(10, 3, 'capped')).toBe('Capped at 10');
    expect(resultName(10, 3, 'timeout')).toBe('Out of time');
    expect(resultName(10, 3, 'missed')).toMatch(/joined late/);
  });

  test('strokes to par: E, +n, -n', () => {
    expect(formatToPar(0)).toBe('E');
    expect(formatToPar(3)).toBe('+3');
    expect(formatToPar(-2)).toBe('-2');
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
      { playerId: 'p1', name: 'Ada', strokes: 2, text: 'Birdie' },
      { playerId: 'p2', name: 'Grace', strokes: 4, text: 'Bogey' },
    ]);
  });

  test('shot outcomes worth a toast', () => {
    expect(shotOutcomeText('water', 3)).toMatch(/\+1 stroke/);
    expect(shotOutcomeText('out', 3)).toMatch(/Out of bounds/);
    expect(shotOutcomeText('holed', 1)).toBe('Hole in one!');
    expect(shotOutcomeText('holed', 4)).toBe('In the cup in 4!');
    expect(shotOutcomeText('rest', 2)).toBeNull();
  });
});
