import { mapShared } from './import-map.js';

mapShared('protocol.js', 'game/shootability.js');
const {
  createRoomState,
  applyMessage,
  me,
  findPlayer,
  shootability,
  refusalNow,
  serverNow,
  leaveNeedsConfirm,
  keptHoles,
} = await import('../../../client/game/room-state.js');

const player = (id, seat, extra = {}) => ({
  id,
  name: `P${seat}`,
  color: '#ffffff',
  seat,
  host: seat === 0,
  connected: true,
  ball: { x: 10, y: 10 },
  shot: null,
  strokes: 0,
  holeStatus: null,
  scores: [null, null],
  total: 0,
  ...extra,
});

const hole = (index) => ({
  index,
  count: 2,
  levelId: `l${index}`,
  name: `Hole ${index}`,
  par: 2,
  startedAt: 1000,
  deadline: null,
  tee: { x: 10, y: 10 },
  dtS: 1 / 120,
  maxTimeS: 60,
  maxShotSpeed: 100,
  world: {},
});

function welcomed(phase = 'lobby', options = { mode: 'simultaneous' }) {
  const state = createRoomState();
  applyMessage(
    state,
    {
      type: 'welcome',
      you: { id: 'p1', role: 'player', name: 'P0', token: 't' },
      room: {
        code: 'K7M2QX',
        phase,
        hostId: 'p1',
        options,
        course: { id: 'classic', name: 'Classic', holes: [] },
        players: [player('p1', 0), player('p2', 1)],
        spectators: 0,
        hole: phase === 'playing' ? hole(0) : null,
        turn: null,
        scoreboard: null,
        nextHoleAt: null,
      },
      serverTime: 5000,
    },
    4000,
  );
  return state;
}

describe('room state', () => {
  test('welcome sets who I am, the room, and the clock offset', () => {
    const state = welcomed();
    expect(state.you.id).toBe('p1');
    expect(me(state).name).toBe('P0');
    expect(state.clockOffsetMs).toBe(1000);
    expect(serverNow(state, 4500)).toBe(5500);
  });

  test('players joining, leaving, dropping and the host passing on', () => {
    const state = welcomed();
    applyMessage(state, { type: 'playerJoined', player: player('p3', 2) });
    expect(state.room.players.map((p) => p.id)).toEqual(['p1', 'p2', 'p3']);
    applyMessage(state, {
      type: 'playerConnection',
      playerId: 'p2',
      connected: false,
      expiresAt: 9,
    });
    expect(findPlayer(state, 'p2')).toMatchObject({ connected: false, expiresAt: 9 });
    applyMessage(state, { type: 'playerLeft', playerId: 'p1', reason: 'left' });
    applyMessage(state, { type: 'hostChanged', hostId: 'p2' });
    expect(state.room.hostId).toBe('p2');
    expect(state.room.players.map((p) => [p.id, p.host])).toEqual([
      ['p2', true],
      ['p3', false],
    ]);
  });

  test('a player who leaves during a course keeps a row, marked left; in the lobby they are gone', () => {
    const lobby = welcomed();
    applyMessage(lobby, { type: 'playerLeft', playerId: 'p2', reason: 'left' });
    expect(lobby.room.players.map((p) => p.id)).toEqual(['p1']);
    expect(lobby.room.departed ?? []).toEqual([]);

    // During the first hole there is no scoreboard yet: the departure is kept on its own.
    const playing = welcomed('playing');
    findPlayer(playing, 'p2').scores = [null, null];
    applyMessage(playing, { type: 'playerLeft', playerId: 'p2', reason: 'expired' });
    expect(playing.room.players.map((p) => p.id)).toEqual(['p1']);
    expect(playing.room.departed).toEqual([
      {
        playerId: 'p2',
        name: 'P1',
        color: '#ffffff',
        scores: [null, null],
        statuses: [],
        reason: 'expired',
      },
    ]);

    // Later the server's scoreboard has the row: it is marked, scores and all.
    const between = welcomed('playing');
    applyMessage(between, {
      type: 'holeEnd',
      index: 0,
      results: [],
      scoreboard: {
        holes: [{ index: 0, name: 'Hole 0', par: 2 }],
        rows: [
          { playerId: 'p1', name: 'P0', scores: [2], statuses: ['holed'], total: 2, rank: 1 },
          { playerId: 'p2', name: 'P1', scores: [3], statuses: ['holed'], total: 3, rank: 2 },
        ],
      },
      nextHoleAt: 1,
    });
    applyMessage(between, { type: 'playerLeft', playerId: 'p2', reason: 'left' });
    expect(between.room.scoreboard.rows.map((r) => [r.playerId, r.left ?? false])).toEqual([
      ['p1', false],
      ['p2', true],
    ]);
    expect(between.room.departed[0]).toMatchObject({ playerId: 'p2', scores: [3] });

    // A new course starts without them.
    applyMessage(between, {
      type: 'holeStart',
      hole: hole(0),
      players: [player('p1', 0)],
      turn: null,
    });
    expect(between.room.departed).toEqual([]);
    expect(between.room.scoreboard).toBeNull();
  });

  test('leaving asks first only for a player in a course being played', () => {
    expect(leaveNeedsConfirm(createRoomState())).toBe(false);
    expect(leaveNeedsConfirm(welcomed('lobby'))).toBe(false);
    const state = welcomed('playing');
    expect(leaveNeedsConfirm(state)).toBe(true);
    state.room.phase = 'between';
    expect(leaveNeedsConfirm(state)).toBe(true);
    state.room.phase = 'finished';
    expect(leaveNeedsConfirm(state)).toBe(false);
    const watching = welcomed('playing');
    watching.you = { id: 's1', role: 'spectator', name: 'Eve' };
    expect(leaveNeedsConfirm(watching)).toBe(false);
  });

  test('options replace the options and the course', () => {
    const state = welcomed();
    const course = {
      id: null,
      name: 'Custom course',
      holes: [{ levelId: 'u-1', name: 'Loop', par: 3 }],
    };
    applyMessage(state, { type: 'options', options: { mode: 'turns', maxStrokes: 8 }, course });
    expect(state.room.options).toEqual({ mode: 'turns', maxStrokes: 8 });
    expect(state.room.course).toEqual(course);
    course.name = 'changed later';
    expect(state.room.course.name).toBe('Custom course');
  });

  test('a shot, its result, the hole end and the course end', () => {
    const state = welcomed();
    applyMessage(state, {
      type: 'holeStart',
      hole: hole(0),
      players: [player('p1', 0), player('p2', 1)],
      turn: null,
    });
    expect(state.room.phase).toBe('playing');
    const shot = {
      shotId: 1,
      playerId: 'p1',
      hole: 0,
      start: { x: 10, y: 10 },
      velocity: { vx: 5, vy: 0 },
      strokes: 1,
    };
    applyMessage(state, { type: 'shot', shot });
    expect(me(state)).toMatchObject({ strokes: 1, shot: { shotId: 1 } });
    applyMessage(state, {
      type: 'shotResult',
      shotId: 1,
      playerId: 'p1',
      outcome: 'holed',
      ball: { x: 50, y: 10 },
      strokes: 1,
      holeStatus: 'holed',
    });
    expect(me(state)).toMatchObject({ shot: null, ball: { x: 50, y: 10 }, holeStatus: 'holed' });
    applyMessage(state, { type: 'holeTimer', deadline: 99999, remainingMs: 60000 });
    expect(state.room.hole.deadline).toBe(99999);
    const scoreboard = {
      holes: [
        { index: 0, name: 'Hole 0', par: 2 },
        { index: 1, name: 'Hole 1', par: 2 },
      ],
      rows: [
        {
          playerId: 'p1',
          name: 'P0',
          color: '#fff',
          scores: [1, null],
          statuses: ['holed', null],
          total: 1,
          toPar: -1,
          rank: 1,
        },
        {
          playerId: 'p2',
          name: 'P1',
          color: '#fff',
          scores: [10, null],
          statuses: ['capped', null],
          total: 10,
          toPar: 8,
          rank: 2,
        },
      ],
    };
    applyMessage(state, {
      type: 'holeEnd',
      index: 0,
      results: [{ playerId: 'p2', strokes: 10, status: 'capped' }],
      scoreboard,
      nextHoleAt: 12345,
    });
    expect(state.room).toMatchObject({ phase: 'between', nextHoleAt: 12345 });
    expect(findPlayer(state, 'p2')).toMatchObject({
      strokes: 10,
      holeStatus: 'capped',
      scores: [10, null],
      total: 10,
    });
    applyMessage(state, { type: 'courseEnd', scoreboard });
    expect(state.room.phase).toBe('finished');
    expect(state.room.scoreboard.rows[0].playerId).toBe('p1');
  });

  test("each hole's replay and the records it set are kept for the course, named", () => {
    const state = welcomed('playing');
    const end = (index, extra) => ({
      type: 'holeEnd',
      index,
      results: [],
      scoreboard: { holes: [], rows: [] },
      nextHoleAt: 1,
      ...extra,
    });
    applyMessage(state, end(0, {}));
    expect(keptHoles(state.room)).toEqual([]); // no replay kept: nothing to share
    applyMessage(
      state,
      end(0, {
        replayId: 'r-0123456789abcdef',
        records: [{ playerId: 'p2', record: 'allTime', personalBest: true }],
      }),
    );
    expect(keptHoles(state.room)).toEqual([
      {
        index: 0,
        name: 'Hole 0',
        replayId: 'r-0123456789abcdef',
        records: [{ playerId: 'p2', name: 'P1', record: 'allTime', personalBest: true }],
      },
    ]);
    // A reload: the snapshot names the holes kept (the room remembers them), by the names
    // of the course played and of its players, a player who left included.
    const room = {
      ...state.room,
      scoreboard: {
        holes: [{ index: 0, name: 'Loop', par: 2 }],
        rows: [{ playerId: 'p9', name: 'Gone', scores: [3], statuses: ['holed'] }],
      },
      replays: [
        {
          index: 0,
          replayId: 'r-0123456789abcdef',
          records: [
            { playerId: 'p2', record: 'allTime', personalBest: true },
            { playerId: 'p9', record: null, personalBest: true },
          ],
        },
      ],
    };
    const reloaded = createRoomState();
    applyMessage(reloaded, { type: 'welcome', you: state.you, room });
    expect(keptHoles(reloaded.room)).toEqual([
      {
        index: 0,
        name: 'Loop',
        replayId: 'r-0123456789abcdef',
        records: [
          { playerId: 'p2', name: 'P1', record: 'allTime', personalBest: true },
          { playerId: 'p9', name: 'Gone', record: null, personalBest: true },
        ],
      },
    ]);
    applyMessage(state, { type: 'snapshot', room });
    expect(keptHoles(state.room)).toHaveLength(1);
    applyMessage(state, {
      type: 'holeStart',
      hole: hole(0),
      players: [player('p1', 0)],
      turn: null,
    });
    expect(keptHoles(state.room)).toEqual([]);
  });

  test('turn-based: the turn that follows holeStart (the same one) changes nothing', () => {
    const turns = { mode: 'turns' };
    const start = {
      type: 'holeStart',
      hole: hole(0),
      players: [player('p1', 0), player('p2', 1)],
      turn: { playerId: 'p2', deadline: 70000 },
    };
    const once = welcomed('lobby', turns);
    applyMessage(once, structuredClone(start));
    const twice = welcomed('lobby', turns);
    applyMessage(twice, structuredClone(start));
    applyMessage(twice, { type: 'turn', playerId: 'p2', deadline: 70000 });
    expect(twice).toEqual(once);
    expect(twice.room.turn).toEqual({ playerId: 'p2', deadline: 70000 });
    expect(shootability(twice)).toEqual({ ok: false, reason: 'not-your-turn' });
    // Any later turn moves it on.
    applyMessage(twice, { type: 'turn', playerId: 'p1', deadline: 80000 });
    expect(shootability(twice)).toEqual({ ok: true, reason: 'ready' });
  });

  test('a shot result for an older shot does not clear a newer shot in flight', () => {
    const state = welcomed('playing');
    applyMessage(state, {
      type: 'shot',
      shot: {
        shotId: 5,
        playerId: 'p1',
        start: { x: 1, y: 1 },
        velocity: { vx: 1, vy: 0 },
        strokes: 2,
      },
    });
    applyMessage(state, {
      type: 'shotResult',
      shotId: 4,
      playerId: 'p1',
      ball: { x: 2, y: 2 },
      strokes: 2,
      holeStatus: null,
    });
    expect(me(state).shot).toMatchObject({ shotId: 5 });
  });

  test('messages before any welcome change nothing', () => {
    const state = createRoomState();
    applyMessage(state, { type: 'playerJoined', player: player('p3', 2) });
    expect(state.room).toBeNull();
  });
});

describe('shootability', () => {
  test('says why a shot is not allowed', () => {
    expect(shootability(welcomed('lobby'))).toEqual({ ok: false, reason: 'not-playing' });
    const state = welcomed('playing');
    expect(shootability(state)).toEqual({ ok: true, reason: 'ready' });
    expect(shootability(state, { moving: true })).toEqual({ ok: false, reason: 'moving' });
    me(state).holeStatus = 'holed';
    expect(shootability(state).reason).toBe('holed');
  });

  test("says the shared rule's refusal, with its code and message, for the note under the ball", () => {
    const state = welcomed('playing', { mode: 'turns' });
    applyMessage(state, { type: 'turn', playerId: 'p2', deadline: null });
    expect(refusalNow(state)).toEqual({ code: 'NOT_YOUR_TURN', message: 'it is not your turn' });
    applyMessage(state, { type: 'turn', playerId: 'p1', deadline: null });
    expect(refusalNow(state)).toBeNull();
    expect(refusalNow(state, { moving: true })).toEqual({
      code: 'BALL_MOVING',
      message: 'your ball is still moving',
    });
  });

  test('in turn-based mode only on my turn', () => {
    const state = welcomed('playing', { mode: 'turns' });
    applyMessage(state, { type: 'turn', playerId: 'p2', deadline: null });
    expect(shootability(state)).toEqual({ ok: false, reason: 'not-your-turn' });
    applyMessage(state, { type: 'turn', playerId: 'p1', deadline: null });
    expect(shootability(state).ok).toBe(true);
  });

  test('not after the hole time limit has run out (server clock)', () => {
    const state = welcomed('playing');
    state.clockOffsetMs = 0;
    state.room.hole.deadline = Date.now() - 1;
    expect(shootability(state).reason).toBe('time-up');
  });

  test('a spectator never shoots', () => {
    const state = welcomed('playing');
    state.you = { id: 's1', role: 'spectator', name: 'S' };
    expect(shootability(state)).toEqual({ ok: false, reason: 'spectating' });
  });
});
