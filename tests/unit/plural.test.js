import { plural } from '../../shared/plural.js';

describe('plural: a count with its noun', () => {
  test('one is singular; zero, many and fractions are plural', () => {
    expect(plural(1, 'hole')).toBe('1 hole');
    expect(plural(0, 'hole')).toBe('0 holes');
    expect(plural(2, 'problem')).toBe('2 problems');
    expect(plural(1.5, 'stroke')).toBe('1.5 strokes');
    expect(plural(-1, 'point')).toBe('-1 points');
  });

  test('takes an irregular plural', () => {
    expect(plural(1, 'entry', 'entries')).toBe('1 entry');
    expect(plural(3, 'entry', 'entries')).toBe('3 entries');
  });
});
