import {
  scoreShot,
  timeoutScore,
  missedScore,
  isHoleOver,
  isCourseOver,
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
  const here = (status, moving = false) => ({ status, moving, waitedFor: true });
  const away = (status, moving = false) => ({ status, moving, waitedFor: false });

  test('is true only when every player waited for is done and no ball rolls', () => {
    expect(isHoleOver([here('holed'), here('capped')])).toBe(true);
    expect(isHoleOver([here('holed'), here(null)])).toBe(false);
    expect(isHoleOver([here('timeout', true)])).toBe(false);
  });

  test('does not wait for a player who stays away, but waits for their rolling ball', () => {
    expect(isHoleOver([here('holed'), away(null)])).toBe(true);
    expect(isHoleOver([here('holed'), away(null, true)])).toBe(false);
  });

  test('never ends a hole with no one to wait for', () => {
    expect(isHoleOver([])).toBe(false);
    expect(isHoleOver([away(null), away('holed')])).toBe(false);
  });
});

describe('isCourseOver', () => {
  test('after the last hole only', () => {
    expect(isCourseOver(0, 2)).toBe(false);
    expect(isCourseOver(1, 2)).toBe(true);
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

  test('players who left keep their rows, ranked after everyone who stayed', () => {
    const left = { ...row('p9', [1, null, null]), left: true };
    const board = buildScoreboard(holes, [row('p1', [3, 5, 4]), left, row('p2', [2, 3, 4])]);
    expect(board.rows.map((r) => [r.playerId, r.total, r.rank, r.left])).toEqual([
      ['p2', 9, 1, false],
      ['p1', 12, 2, false],
      ['p9', 1, 3, true],
    ]);
  });

  test('one who left after the last hole keeps their place; one who left before is last', () => {
    const done = { ...row('p9', [1, 1, 1]), left: true };
    const quit = { ...row('p8', [1, null, null]), left: true };
    const board = buildScoreboard(holes, [row('p1', [3, 5, 4]), quit, done]);
    expect(board.rows.map((r) => [r.playerId, r.rank])).toEqual([
      ['p9', 1],
      ['p1', 2],
      ['p8', 3],
    ]);
  });

  test('counts only finished holes', () => {
    const board = buildScoreboard(holes, [row('p1', [3, null, null])]);
    expect(board.rows[0]).toMatchObject({ total: 3, toPar: 1, rank: 1 });
  });
});
