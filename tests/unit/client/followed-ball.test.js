import { followedBall } from '../../../client/game/followed-ball.js';

describe('whose ball a zoomed course follows', () => {
  test('your own ball at rest, while you still play the hole', () => {
    expect(followedBall({ mine: 'p1', minePlaying: true, rolling: [] })).toBe('p1');
  });

  test('your own shot while it rolls, even when others roll too', () => {
    const rolling = [
      { id: 'p2', startMs: 900 },
      { id: 'p1', startMs: 100 },
    ];
    expect(followedBall({ mine: 'p1', minePlaying: true, rolling })).toBe('p1');
  });

  test("someone else's shot while yours rests: the one begun last", () => {
    const rolling = [
      { id: 'p2', startMs: 100 },
      { id: 'p3', startMs: 500 },
    ];
    expect(followedBall({ mine: 'p1', minePlaying: true, rolling })).toBe('p3');
    expect(followedBall({ mine: null, minePlaying: false, rolling })).toBe('p3');
  });

  test('nobody once you have holed out and nothing rolls, nor for a spectator', () => {
    expect(followedBall({ mine: 'p1', minePlaying: false, rolling: [] })).toBeNull();
    expect(followedBall({ mine: null, minePlaying: false, rolling: [] })).toBeNull();
  });
});
