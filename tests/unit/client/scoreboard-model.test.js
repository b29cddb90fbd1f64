import { mapShared } from './import-map.js';

mapShared('protocol.js');
const { shownScoreboard } = await import('../../../client/game/scoreboard-model.js');
const { buildScoreboard } = await import('../../../shared/game/index.js');

const players = [
  {
    id: 'p1',
    name: 'Ada',
    color: '#e6194b',
    seat: 0,
    strokes: 2,
    holeStatus: null,
    scores: [null, null],
  },
  {
    id: 'p2',
    name: 'Grace',
    color: '#4363d8',
    seat: 1,
    strokes: 1,
    holeStatus: 'holed',
    scores: [null, null],
  },
];
const course = {
  id: null,
  name: 'Custom',
  holes: [
    { levelId: 'a', name: 'A', par: 2 },
    { levelId: 'b', name: 'B', par: 3 },
  ],
};

describe('the scoreboard shown', () => {
  test('before any hole ends it is built with the shared rule, with live strokes on the hole in play', () => {
    const board = shownScoreboard(
      { phase: 'playing', course, players, hole: { index: 0 }, scoreboard: null },
      buildScoreboard,
    );
    expect(board.holes).toEqual([
      { index: 0, name: 'A', par: 2 },
      { index: 1, name: 'B', par: 3 },
    ]);
    expect(board.currentHole).toBe(0);
    expect(board.rows.map((r) => [r.name, r.live])).toEqual([
      ['Ada', { strokes: 2, status: null }],
      ['Grace', { strokes: 1, status: 'holed' }],
    ]);
  });

  test("uses the server's scoreboard once there is one, and its ranking", () => {
    const scoreboard = buildScoreboard(course.holes, [
      {
        playerId: 'p1',
        name: 'Ada',
        color: '#e6194b',
        scores: [4, null],
        statuses: ['holed', null],
      },
      {
        playerId: 'p2',
        name: 'Grace',
        color: '#4363d8',
        scores: [2, null],
        statuses: ['holed', null],
      },
    ]);
    const board = shownScoreboard(
      { phase: 'between', course, players, hole: { index: 0 }, scoreboard },
      buildScoreboard,
    );
    expect(board.rows.map((r) => [r.name, r.scores, r.total, r.rank, r.live])).toEqual([
      ['Grace', [2, null], 2, 1, null],
      ['Ada', [4, null], 4, 2, null],
    ]);
    expect(board.final).toBe(false);
  });

  test('a player who left keeps the row and scores, marked left and ranked after the rest; a late joiner appears', () => {
    const scoreboard = buildScoreboard(course.holes, [
      {
        playerId: 'p1',
        name: 'Ada',
        color: '#e6194b',
        scores: [4, null],
        statuses: ['holed', null],
      },
      { playerId: 'p9', name: 'Gone', color: '#fff', scores: [2, null], statuses: ['holed', null] },
    ]);
    expect(scoreboard.rows.map((r) => r.name)).toEqual(['Gone', 'Ada']);
    const late = {
      id: 'p3',
      name: 'Late',
      color: '#ffe119',
      seat: 2,
      strokes: 0,
      holeStatus: null,
      scores: [10, null],
    };
    const departed = [
      { playerId: 'p9', name: 'Gone', color: '#fff', scores: [2, null], statuses: [] },
    ];
    const board = shownScoreboard(
      {
        phase: 'playing',
        course,
        players: [players[0], late],
        hole: { index: 1 },
        scoreboard,
        departed,
      },
      buildScoreboard,
    );
    expect(board.rows.map((r) => [r.name, r.rank, r.left, r.scores, r.live])).toEqual([
      ['Ada', 1, false, [4, null], { strokes: 2, status: null }],
      ['Late', 2, false, [10, null], { strokes: 0, status: null }],
      // Gone's 2 would lead, but a player who left is ranked after everyone who stayed;
      // and is not playing the hole in play.
      ['Gone', 3, true, [2, null], null],
    ]);
  });

  test('a player who left during the first hole, before any scoreboard, keeps a row', () => {
    const board = shownScoreboard(
      {
        phase: 'playing',
        course,
        players: [players[0]],
        hole: { index: 0 },
        scoreboard: null,
        departed: [{ playerId: 'p2', name: 'Grace', color: '#4363d8', scores: [], statuses: [] }],
      },
      buildScoreboard,
    );
    expect(board.rows.map((r) => [r.name, r.left, r.scores, r.live])).toEqual([
      ['Ada', false, [null, null], { strokes: 2, status: null }],
      ['Grace', true, [null, null], null],
    ]);
  });

  test("the server's rows marked left stay (a snapshot after a reload), in the final results too", () => {
    const scoreboard = buildScoreboard(course.holes, [
      {
        playerId: 'p1',
        name: 'Ada',
        color: '#e6194b',
        scores: [4, 3],
        statuses: ['holed', 'holed'],
      },
      {
        playerId: 'p9',
        name: 'Gone',
        color: '#fff',
        scores: [10, null],
        statuses: ['timeout', null],
        left: true,
      },
    ]);
    const board = shownScoreboard(
      { phase: 'finished', course, players: [players[0]], hole: { index: 1 }, scoreboard },
      buildScoreboard,
    );
    expect(board.final).toBe(true);
    expect(board.rows.map((r) => [r.name, r.rank, r.left, r.statuses])).toEqual([
      ['Ada', 1, false, ['holed', 'holed']],
      ['Gone', 2, true, ['timeout', null]],
    ]);
  });
});
