import {
  scoreShot,
  timeoutScore,
  missedScore,
  isHoleOver,
  isCourseOver,
  nextTurnSeat,
  buildScoreboard,
} from '../../../shared/game/scoring.js';

describe('scoreShot', () => {
  test('a shot that comes to rest counts as the one stroke already counted', () => {
    expect(scoreShot({ strokes: 3, maxStrokes: 10, outcome: 'rest' })).toEqual({
      strokes: 3,
      penalty: 0,
      status: null,
      backToStart: false,
    });
  });

  test.each(['water', 'out'])('%s adds one penalty stroke and sends the ball back', (outcome) => {
    expect(scoreShot({ strokes: 3, maxStrokes: 10, outcome })).toEqual({
      strokes: 4,
      penalty: 1,
      status: null,
      backToStart: true,
    });
  });

  test('holing out is final, even on the last allowed stroke', () => {
    expect(scoreShot({ strokes: 10, maxStrokes: 10, outcome: 'holed' }).status).toBe('holed');
    expect(scoreShot({ strokes: 2, maxStrokes: 10, outcome: 'holed' }).strokes).toBe(2);
  });

  test('reaching max strokes caps the player', () => {
    expect(scoreShot({ strokes: 10, maxStrokes: 10, outcome: 'rest' })).toMatchObject({
      strokes: 10,
      status: 'capped',
    });
  });

  test('a penalty never takes the strokes above the cap', () => {
    expect(scoreShot({ strokes: 10, maxStrokes: 10, outcome: 'water' })).toMatchObject({
      strokes: 10,
      penalty: 1,
      status: 'capped',
    });
    expect(scoreShot({ strokes: 9, maxStrokes: 10, outcome: 'out' })).toMatchObject({
      strokes: 10,
      status: 'capped',
    });
  });

  test('a shot still rolling at the time limit stays where it is, without penalty', () => {
    expect(scoreShot({ strokes: 1, maxStrokes: 10, outcome: 'timeout' })).toMatchObject({
      strokes: 1,
      penalty: 0,
      status: null,
      backToStart: false,
    });
  });
});

describe('timeouts and missed holes', () => {
  test('score the cap', () => {
    expect(timeoutScore(7)).toEqual({ strokes: 7, status: 'timeout' });
    expect(missedScore(7)).toEqual({ strokes: 7, status: 'missed' });
  });
});

describe('isHoleOver', () => {
  test('is true only when every player is done and no ball rolls', () => {
    expect(
      isHoleOver([
        { status: 'holed', moving: false },
        { status: 'capped', moving: false },
      ]),
    ).toBe(true);
    expect(
      isHoleOver([
        { status: 'holed', moving: false },
        { status: null, moving: false },
      ]),
    ).toBe(false);
    expect(isHoleOver([{ status: 'timeout', moving: true }])).toBe(false);
  });

  test('never ends a hole without players', () => {
    expect(isHoleOver([])).toBe(false);
  });
});

describe('isCourseOver', () => {
  test('after the last hole only', () => {
    expect(isCourseOver(0, 2)).toBe(false);
    expect(isCourseOver(1, 2)).toBe(true);
  });
});

describe('nextTurnSeat', () => {
  const players = [
    { seat: 0, canShoot: true },
    { seat: 1, canShoot: false },
    { seat: 2, canShoot: true },
  ];

  test('goes to the next seat that can shoot, wrapping round', () => {
    expect(nextTurnSeat(players, -1)).toBe(0);
    expect(nextTurnSeat(players, 0)).toBe(2);
    expect(nextTurnSeat(players, 2)).toBe(0);
  });

  test('returns the same player when no one else can shoot, and null when no one can', () => {
    expect(nextTurnSeat([{ seat: 3, canShoot: true }], 3)).toBe(3);
    expect(nextTurnSeat([{ seat: 3, canShoot: false }], 3)).toBeNull();
  });
});

describe('buildScoreboard', () => {
  const holes = [
    { levelId: 'a', name: 'A', par: 2 },
    { levelId: 'b', name: 'B', par: null },
    { levelId: 'c', name: 'C', par: 4 },
  ];
  const row = (playerId, scores) => ({
    playerId,
    name: playerId,
    color: '#000000',
    scores,
    statuses: scores.map((s) => (s === null ? null : 'holed')),
  });

  test('sums totals, strokes to par over holes with a par, and ranks with shared places', () => {
    const board = buildScoreboard(holes, [
      row('p1', [3, 5, 4]),
      row('p2', [2, 3, 4]),
      row('p3', [2, 4, 3]),
      row('p4', [5, 5, 5]),
    ]);
    expect(board.rows.map((r) => [r.playerId, r.total, r.toPar, r.rank])).toEqual([
      ['p2', 9, 0, 1],
      ['p3', 9, -1, 1],
      ['p1', 12, 1, 3],
      ['p4', 15, 4, 4],
    ]);
    expect(board.holes[1]).toEqual({ index: 1, levelId: 'b', name: 'B', par: null });
  });

  test('counts only finished holes', () => {
    const board = buildScoreboard(holes, [row('p1', [3, null, null])]);
    expect(board.rows[0]).toMatchObject({ total: 3, toPar: 1, rank: 1 });
  });
});
