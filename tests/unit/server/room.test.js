import { makeRoom, fakeConnection, twoHoleCourse } from './fake-room-deps.js';

/** Runs fn and returns the GameError code it threw. */
function codeOf(fn) {
  try {
    fn();
  } catch (err) {
    return err.code;
  }
  return null;
}

/** A room with n seated players; returns their connections and ids. */
function seated(n, overrides) {
  const setup = makeRoom(overrides);
  const conns = [];
  const ids = [];
  for (let i = 0; i < n; i += 1) {
    const conn = fakeConnection(`c${i}`);
    ids.push(setup.room.join(conn, { name: `P${i}` }).id);
    conns.push(conn);
  }
  return { ...setup, conns, ids };
}

const FULL = { type: 'shot', vx: 1, vy: 0 }; // scripted: holes out after 2 s
const TAP = { type: 'shot', vx: 0.2, vy: 0 }; // scripted: rests 100 further after 1 s
const WATER = { type: 'shot', vx: 0, vy: 0.5 }; // scripted: water after 1.5 s

describe('Room: joining', () => {
  test('the first player is host; seats, colours and ids are distinct; others hear of joins', () => {
    const { conns, ids, room } = seated(3);
    expect(room.hostId).toBe(ids[0]);
    const welcome = conns[2].last('welcome');
    expect(welcome.you).toEqual({
      id: ids[2],
      role: 'player',
      name: 'P2',
      token: 'ABC234.secret3',
    });
    expect(welcome.room.players.map((p) => p.seat)).toEqual([0, 1, 2]);
    expect(new Set(welcome.room.players.map((p) => p.color)).size).toBe(3);
    expect(welcome.room.phase).toBe('lobby');
    expect(welcome.room.sharePath).toBe('/join/ABC234');
    expect(conns[0].of('playerJoined').map((m) => m.player.id)).toEqual([ids[1], ids[2]]);
    expect(conns[2].of('playerJoined')).toEqual([]);
  });

  test('a name already taken gets a number', () => {
    const { room } = makeRoom();
    room.join(fakeConnection(), { name: 'Ada' });
    const b = fakeConnection();
    room.join(b, { name: 'ada' });
    expect(b.last('welcome').you.name).toBe('ada (2)');
  });

  test('a full room refuses the next player, and a freed seat is reused', () => {
    const { room, conns } = seated(2, { limits: { maxPlayers: 2 } });
    expect(codeOf(() => room.join(fakeConnection(), { name: 'late' }))).toBe('ROOM_FULL');
    const { room: solo } = seated(1, { limits: { maxPlayers: 1 } });
    expect(() => solo.join(fakeConnection(), { name: 'late' })).toThrow(/is full \(1 player\)$/);
    room.leave(conns[0]);
    const c = fakeConnection();
    room.join(c, { name: 'late' });
    expect(c.last('welcome').room.players.find((p) => p.name === 'late').seat).toBe(0);
  });

  test('spectators get a full snapshot, cannot shoot, and are limited', () => {
    const { room, conns } = seated(1);
    room.handle(conns[0], { type: 'start' });
    const watcher = fakeConnection();
    room.join(watcher, { name: 'tv', spectator: true });
    const welcome = watcher.last('welcome');
    expect(welcome.you.role).toBe('spectator');
    expect(welcome.you.token).toBeUndefined();
    expect(welcome.room.hole.world).toMatchObject({ radius: 5, segments: [[0, 0, 400, 0]] });
    expect(welcome.room.spectators).toBe(1);
    expect(conns[0].last('spectators').count).toBe(1);
    expect(codeOf(() => room.handle(watcher, TAP))).toBe('NOT_A_PLAYER');
    for (let i = 0; i < 3; i += 1) room.join(fakeConnection(), { name: 's', spectator: true });
    expect(codeOf(() => room.join(fakeConnection(), { name: 's', spectator: true }))).toBe(
      'SPECTATORS_FULL',
    );
  });
});

describe('Room: host', () => {
  test('only the host configures and starts, and only between courses', () => {
    const { room, conns } = seated(2);
    expect(codeOf(() => room.handle(conns[1], { type: 'start' }))).toBe('NOT_HOST');
    expect(codeOf(() => room.handle(conns[1], { type: 'configure', maxStrokes: 3 }))).toBe(
      'NOT_HOST',
    );
    room.handle(conns[0], { type: 'configure', maxStrokes: 3, mode: 'turns' });
    expect(conns[1].last('options').options).toMatchObject({ maxStrokes: 3, mode: 'turns' });
    room.handle(conns[0], { type: 'start' });
    expect(codeOf(() => room.handle(conns[0], { type: 'configure', maxStrokes: 4 }))).toBe(
      'WRONG_PHASE',
    );
    expect(codeOf(() => room.handle(conns[0], { type: 'start' }))).toBe('WRONG_PHASE');
  });

  test('maxPlayers cannot go below the seated count or above the server limit', () => {
    const { room, conns } = seated(3, { limits: { maxPlayers: 6 } });
    expect(codeOf(() => room.handle(conns[0], { type: 'configure', maxPlayers: 2 }))).toBe(
      'BAD_OPTIONS',
    );
    expect(codeOf(() => room.handle(conns[0], { type: 'configure', maxPlayers: 7 }))).toBe(
      'BAD_OPTIONS',
    );
  });

  test('passes on when the host leaves, to the next connected seat', () => {
    const { room, conns, ids } = seated(3);
    room.disconnect(conns[1]);
    room.leave(conns[0]);
    expect(room.hostId).toBe(ids[2]);
    expect(conns[2].last('hostChanged').hostId).toBe(ids[2]);
    expect(conns[0].last('left')).toBeDefined();
    expect(conns[2].of('playerLeft')).toEqual([
      expect.objectContaining({ playerId: ids[0], reason: 'left' }),
    ]);
    room.handle(conns[2], { type: 'start' });
    expect(conns[2].last('holeStart')).toBeDefined();
  });

  test('passes on after the host has been away for the hand-over time, unless back in time', () => {
    const { room, conns, ids, clock } = seated(2);
    room.disconnect(conns[0]);
    clock.advance(9_000);
    const back = fakeConnection();
    room.resume(back, 'ABC234.secret1');
    clock.advance(5_000);
    expect(room.hostId).toBe(ids[0]);
    room.disconnect(back);
    clock.advance(10_000);
    expect(room.hostId).toBe(ids[1]);
  });
});

describe('Room: a simultaneous game', () => {
  test('three players play two holes to a final scoreboard', () => {
    const { room, conns, ids, clock, counts } = seated(3);
    room.handle(conns[0], { type: 'start' });
    const start = conns[1].last('holeStart');
    expect(start.hole).toMatchObject({
      index: 0,
      count: 2,
      levelId: 'test-1',
      tee: { x: 50, y: 100 },
    });
    expect(start.players.every((p) => p.ball.x === 50 && p.strokes === 0)).toBe(true);
    expect(start.turn).toBeNull();

    // Hole 1: P0 holes in one, P1 taps twice then holes, P2 goes in the water then holes.
    room.handle(conns[0], FULL);
    room.handle(conns[1], TAP);
    room.handle(conns[2], WATER);
    const shot = conns[2].of('shot')[0].shot;
    expect(shot).toMatchObject({
      playerId: ids[0],
      start: { x: 50, y: 100 },
      vector: { x: 1, y: 0 },
      velocity: { vx: 750, vy: 0 },
      strokes: 1,
      tick: 0,
    });
    expect(codeOf(() => room.handle(conns[1], TAP))).toBe('BALL_MOVING');
    clock.advance(1000);
    const tap = conns[0].last('shotResult');
    expect(tap).toMatchObject({
      playerId: ids[1],
      outcome: 'rest',
      ball: { x: 150, y: 100 },
      strokes: 1,
    });
    room.handle(conns[1], TAP);
    expect(conns[0].last('shot').shot.start).toEqual({ x: 150, y: 100 });
    clock.advance(500);
    const water = conns[0].last('shotResult');
    expect(water).toMatchObject({
      playerId: ids[2],
      outcome: 'water',
      end: { x: 50, y: 190 },
      ball: { x: 50, y: 100 },
      penalty: 1,
      strokes: 2,
    });
    clock.advance(500);
    expect(conns[1].of('shotResult').find((m) => m.playerId === ids[0])).toMatchObject({
      playerId: ids[0],
      holeStatus: 'holed',
      strokes: 1,
    });
    expect(conns[1].last('holeTimer').remainingMs).toBe(60_000);
    room.handle(conns[2], FULL);
    room.handle(conns[1], FULL);
    expect(codeOf(() => room.handle(conns[0], TAP))).toBe('HOLE_DONE');
    clock.advance(2000);
    const end = conns[0].last('holeEnd');
    expect(end.results).toEqual([
      { playerId: ids[0], strokes: 1, status: 'holed' },
      { playerId: ids[1], strokes: 3, status: 'holed' },
      { playerId: ids[2], strokes: 3, status: 'holed' },
    ]);
    expect(end.nextHoleAt).toBe(clock.now() + 4000);
    expect(room.phase).toBe('between');
    expect(codeOf(() => room.handle(conns[0], TAP))).toBe('NOT_PLAYING');

    // Hole 2 after the pause: everyone holes in one.
    clock.advance(4000);
    expect(conns[2].last('holeStart').hole).toMatchObject({ index: 1, levelId: 'test-2' });
    for (const c of conns) room.handle(c, FULL);
    clock.advance(2000);
    const final = conns[1].last('courseEnd').scoreboard;
    expect(final.rows.map((r) => [r.playerId, r.scores, r.total, r.rank])).toEqual([
      [ids[0], [1, 1], 2, 1],
      [ids[1], [3, 1], 4, 2],
      [ids[2], [3, 1], 4, 2],
    ]);
    expect(room.phase).toBe('finished');
    expect(counts.accepted).toBe(9);

    // Rematch: the host starts again, scores reset.
    room.handle(conns[0], { type: 'start' });
    expect(conns[1].last('holeStart').players.every((p) => p.total === 0)).toBe(true);
  });

  test('strokes are capped at max strokes, penalties included', () => {
    const { room, conns, clock } = seated(1);
    room.handle(conns[0], { type: 'configure', maxStrokes: 2 });
    room.handle(conns[0], { type: 'start' });
    room.handle(conns[0], TAP);
    clock.advance(1000);
    room.handle(conns[0], WATER);
    clock.advance(1500);
    expect(conns[0].last('shotResult')).toMatchObject({
      strokes: 2,
      penalty: 1,
      holeStatus: 'capped',
    });
    expect(conns[0].last('holeEnd').results[0]).toMatchObject({ strokes: 2, status: 'capped' });
  });

  test('the hole time limit times out the slow, lets rolling balls finish, then ends the hole', () => {
    const { room, conns, ids, clock } = seated(3);
    room.handle(conns[0], { type: 'configure', holeTimeLimitS: 10 });
    room.handle(conns[0], { type: 'start' });
    room.handle(conns[0], FULL);
    clock.advance(2000); // P0 holed: 10 s from now
    clock.advance(9500);
    room.handle(conns[1], FULL); // rolls until 2 s later, past the deadline
    clock.advance(600);
    expect(codeOf(() => room.handle(conns[2], TAP))).toBe('TIME_UP');
    expect(conns[0].of('holeEnd')).toEqual([]);
    clock.advance(1400);
    const end = conns[0].last('holeEnd');
    expect(end.results).toEqual([
      { playerId: ids[0], strokes: 1, status: 'holed' },
      { playerId: ids[1], strokes: 1, status: 'holed' },
      { playerId: ids[2], strokes: 10, status: 'timeout' },
    ]);
  });

  test('a player joining mid-course scores the cap for the holes missed, and plays on', () => {
    const { room, conns, clock } = seated(1);
    room.handle(conns[0], { type: 'start' });
    room.handle(conns[0], FULL);
    clock.advance(6000); // hole 1 over, hole 2 started
    const late = fakeConnection();
    room.join(late, { name: 'late' });
    const me = late.last('welcome').room.players.find((p) => p.name === 'late');
    expect(me).toMatchObject({ scores: [10, null], ball: { x: 60, y: 100 }, holeStatus: null });
    room.handle(late, FULL);
    room.handle(conns[0], FULL);
    clock.advance(2000);
    expect(late.last('courseEnd').scoreboard.rows.map((r) => r.total)).toEqual([2, 11]);
  });

  test('a player joining after the hole time ran out waits for the next hole', () => {
    const { room, conns, clock } = seated(2);
    room.handle(conns[0], { type: 'configure', holeTimeLimitS: 10 });
    room.handle(conns[0], { type: 'start' });
    room.handle(conns[0], FULL);
    clock.advance(2000 + 9000);
    room.handle(conns[1], FULL); // still rolling at the deadline
    clock.advance(1500);
    const late = fakeConnection();
    room.join(late, { name: 'late' });
    expect(late.last('welcome').room.players[2]).toMatchObject({
      holeStatus: 'timeout',
      strokes: 10,
    });
    clock.advance(500);
    expect(late.last('holeEnd').results.map((r) => r.status)).toEqual([
      'holed',
      'holed',
      'timeout',
    ]);
  });

  test('a room whose players all leave goes back to the lobby', () => {
    const { room, conns } = seated(1);
    room.handle(conns[0], { type: 'start' });
    const watcher = fakeConnection();
    room.join(watcher, { name: 'tv', spectator: true });
    room.leave(conns[0]);
    expect(room.phase).toBe('lobby');
    expect(room.hostId).toBeNull();
  });
});

describe('Room: turn-based', () => {
  test('players shoot one at a time in seat order; done players are skipped', () => {
    const { room, conns, ids, clock } = seated(3);
    room.handle(conns[0], { type: 'configure', mode: 'turns' });
    room.handle(conns[0], { type: 'start' });
    expect(conns[1].last('holeStart').turn).toMatchObject({ playerId: ids[0] });
    expect(codeOf(() => room.handle(conns[1], TAP))).toBe('NOT_YOUR_TURN');
    room.handle(conns[0], FULL);
    expect(codeOf(() => room.handle(conns[1], TAP))).toBe('NOT_YOUR_TURN');
    clock.advance(2000);
    expect(conns[2].last('turn').playerId).toBe(ids[1]);
    room.handle(conns[1], TAP);
    clock.advance(1000);
    expect(conns[2].last('turn').playerId).toBe(ids[2]);
    room.handle(conns[2], TAP);
    clock.advance(1000);
    expect(conns[2].last('turn').playerId).toBe(ids[1]); // P0 holed: skipped
  });

  test('the turn passes on after the turn time limit, without a stroke', () => {
    const { room, conns, ids, clock } = seated(2);
    room.handle(conns[0], { type: 'configure', mode: 'turns', turnTimeLimitS: 30 });
    room.handle(conns[0], { type: 'start' });
    clock.advance(30_000);
    expect(conns[0].last('turn').playerId).toBe(ids[1]);
    expect(room.snapshot().players[0].strokes).toBe(0);
  });

  test('a disconnected player is skipped and rejoins the rotation on resume', () => {
    const { room, conns, ids, clock } = seated(2);
    room.handle(conns[0], { type: 'configure', mode: 'turns', turnTimeLimitS: 0 });
    room.handle(conns[0], { type: 'start' });
    room.disconnect(conns[1]);
    room.handle(conns[0], TAP);
    clock.advance(1000);
    expect(conns[0].last('turn').playerId).toBe(ids[0]);
    room.handle(conns[0], TAP);
    const back = fakeConnection();
    room.resume(back, 'ABC234.secret2');
    clock.advance(1000);
    expect(back.last('turn').playerId).toBe(ids[1]);
  });
});

describe('Room: reconnect', () => {
  test('resume restores seat, strokes and ball, and the snapshot has the shot in flight', () => {
    const { room, conns, ids, clock } = seated(2);
    room.handle(conns[0], { type: 'start' });
    room.handle(conns[1], TAP);
    clock.advance(1000);
    room.handle(conns[1], TAP);
    clock.advance(400);
    room.disconnect(conns[1]);
    expect(conns[0].last('playerConnection')).toMatchObject({
      playerId: ids[1],
      connected: false,
      expiresAt: clock.now() + 120_000,
    });
    clock.advance(300);
    const back = fakeConnection();
    room.resume(back, 'ABC234.secret2');
    const me = back.last('welcome').room.players.find((p) => p.id === ids[1]);
    expect(me).toMatchObject({ seat: 1, strokes: 2, ball: { x: 150, y: 100 } });
    expect(me.shot).toMatchObject({ start: { x: 150, y: 100 }, elapsedMs: 700 });
    expect(conns[0].last('playerConnection')).toMatchObject({ connected: true });
    clock.advance(300);
    expect(back.last('shotResult')).toMatchObject({ playerId: ids[1], ball: { x: 250, y: 100 } });
  });

  test('the game goes on while a player is away: the hole ends without them, the seat expires', () => {
    const { room, conns, ids, clock } = seated(2);
    room.handle(conns[0], { type: 'start' });
    room.disconnect(conns[1]);
    room.handle(conns[0], FULL);
    clock.advance(2000);
    expect(conns[0].last('holeEnd')).toBeUndefined(); // 2 s away: maybe a reload
    clock.advance(8000); // TURN_RESUME_GRACE_MS: no longer waited for
    expect(conns[0].last('holeEnd').results[1]).toEqual({
      playerId: ids[1],
      strokes: 10,
      status: 'absent',
    });
    clock.advance(110_000);
    expect(conns[0].last('playerLeft')).toMatchObject({ playerId: ids[1], reason: 'expired' });
    expect(codeOf(() => room.resume(fakeConnection(), 'ABC234.secret2'))).toBe('TOKEN_INVALID');
  });

  test('a drop, a quick resume and a second drop: the hole ends at the end of the grace', () => {
    // A clock whose timers fire a millisecond early, as Node's may (match-timers.js).
    const { room, conns, ids, clock } = seated(2, { earlyMs: 1 });
    room.handle(conns[0], { type: 'start' });
    room.disconnect(conns[1]);
    clock.advance(300);
    const back = fakeConnection();
    room.resume(back, 'ABC234.secret2');
    clock.advance(10);
    room.disconnect(back);
    room.handle(conns[0], FULL);
    clock.advance(2000);
    expect(conns[0].last('holeEnd')).toBeUndefined();
    clock.advance(8310);
    expect(conns[0].last('holeEnd').results[1]).toMatchObject({
      playerId: ids[1],
      status: 'absent',
    });
  });

  test('resuming a seat that is still connected closes the old connection with 4010', () => {
    const { room, conns } = seated(1);
    const second = fakeConnection();
    room.resume(second, 'ABC234.secret1');
    expect(conns[0].closed).toEqual({ code: 4010, reason: expect.any(String) });
    room.handle(second, { type: 'sync' });
    expect(second.last('snapshot').room.players).toHaveLength(1);
  });
});

describe('Room: lifetime', () => {
  test('an empty room is disposed after the TTL, unless someone comes back', () => {
    const { room, conns, clock, disposed } = seated(1);
    room.disconnect(conns[0]);
    clock.advance(100_000);
    room.resume(fakeConnection(), 'ABC234.secret1');
    clock.advance(400_000);
    expect(disposed).toEqual([]);
    const { room: other, conns: c2, clock: clock2, disposed: d2 } = seated(1);
    other.leave(c2[0]);
    clock2.advance(299_999);
    expect(d2).toEqual([]);
    clock2.advance(1);
    expect(d2).toEqual([other]);
    expect(clock2.pending).toBe(0);
  });

  test('dispose closes every connection with 4011 and stops every timer', () => {
    const { room, conns, clock } = seated(2);
    room.handle(conns[0], { type: 'start' });
    room.handle(conns[0], TAP);
    room.dispose();
    expect(conns.map((c) => c.closed?.code)).toEqual([4011, 4011]);
    expect(clock.pending).toBe(0);
  });
});

describe('Room: replay reports', () => {
  test('a mismatch is counted once per connection and shot; agreeing reports are not', () => {
    const { room, conns, clock, counts } = seated(2);
    room.handle(conns[0], { type: 'start' });
    room.handle(conns[0], TAP);
    clock.advance(1000);
    const { shotId, hash } = conns[1].last('shotResult');
    room.handle(conns[1], { type: 'desync', shotId, hash });
    expect(counts.mismatches).toBe(0);
    room.handle(conns[1], { type: 'desync', shotId, hash: 'other' });
    room.handle(conns[1], { type: 'desync', shotId, hash: 'other' });
    room.handle(conns[0], { type: 'desync', shotId, hash: 'other' });
    expect(counts.mismatches).toBe(2);
    expect(codeOf(() => room.handle(conns[1], { type: 'desync', shotId: 999, hash: 'x' }))).toBe(
      'UNKNOWN_SHOT',
    );
  });

  test('a shot still rolling has no result to disagree with; spectators may not report', () => {
    const { room, conns, clock, counts } = seated(1);
    room.handle(conns[0], { type: 'start' });
    const watcher = fakeConnection();
    room.join(watcher, { name: 'tv', spectator: true });
    room.handle(conns[0], TAP);
    const { shotId } = conns[0].last('shot').shot;
    expect(codeOf(() => room.handle(conns[0], { type: 'desync', shotId, hash: 'x' }))).toBe(
      'UNKNOWN_SHOT',
    );
    clock.advance(1000);
    expect(codeOf(() => room.handle(watcher, { type: 'desync', shotId, hash: 'x' }))).toBe(
      'NOT_A_PLAYER',
    );
    expect(counts.mismatches).toBe(0);
  });
});

describe('Room: bad shots', () => {
  test.each([
    [{ vx: NaN, vy: 0 }, 'SHOT_NOT_FINITE'],
    [{ vx: Infinity, vy: 0 }, 'SHOT_NOT_FINITE'],
    [{ vx: 0.9, vy: 0.9 }, 'SHOT_OUT_OF_RANGE'],
    [{ vx: 0, vy: 0 }, 'SHOT_ZERO'],
  ])('%p is refused with %s and costs no stroke', (vector, code) => {
    const { room, conns, counts } = seated(1);
    room.handle(conns[0], { type: 'start' });
    expect(codeOf(() => room.handle(conns[0], { type: 'shot', ...vector }))).toBe(code);
    expect(room.snapshot().players[0].strokes).toBe(0);
    expect(counts.rejected).toEqual([code]);
  });

  test('a shot in the lobby is refused', () => {
    const { room, conns } = seated(1);
    expect(codeOf(() => room.handle(conns[0], TAP))).toBe('NOT_PLAYING');
  });

  test('start without a course is refused', () => {
    const { room, conns } = seated(1, { course: null });
    expect(codeOf(() => room.handle(conns[0], { type: 'start' }))).toBe('NO_COURSE');
    room.handle(conns[0], { type: 'configure', course: twoHoleCourse() });
    room.handle(conns[0], { type: 'start' });
    expect(room.phase).toBe('playing');
  });
});

describe('Room: hole start in turn-based mode', () => {
  test('holeStart is followed at once by the turn it names, on every hole; not in simultaneous mode', () => {
    const { room, conns, ids, clock } = seated(2);
    room.handle(conns[0], { type: 'configure', mode: 'turns', turnTimeLimitS: 30 });
    conns[1].clear();
    room.handle(conns[0], { type: 'start' });
    const [start, turn] = conns[1].messages;
    expect(start.type).toBe('holeStart');
    expect(turn).toEqual({
      v: 1,
      type: 'turn',
      playerId: ids[0],
      deadline: clock.now() + 30_000,
    });
    expect(start.turn).toEqual({ playerId: turn.playerId, deadline: turn.deadline });
    // Both hole out; the next hole starts the same way.
    room.handle(conns[0], FULL);
    clock.advance(2000);
    room.handle(conns[1], FULL);
    clock.advance(2000);
    conns[1].clear();
    clock.advance(5000);
    expect(conns[1].messages.map((m) => m.type)).toEqual(['holeStart', 'turn']);

    const simultaneous = seated(2);
    simultaneous.room.handle(simultaneous.conns[0], { type: 'start' });
    expect(simultaneous.conns[1].of('turn')).toEqual([]);
    expect(simultaneous.conns[1].last('holeStart').turn).toBeNull();
  });
});

describe('Room: snapshots from cached text', () => {
  test('sync answers the same room as snapshot(), and follows the hole deadline', () => {
    const course = twoHoleCourse();
    const { room, conns, clock } = seated(2, { course });
    room.handle(conns[0], { type: 'start' });
    room.handle(conns[0], { type: 'sync', ref: 0 });
    const first = conns[0].last('snapshot');
    expect(first.ref).toBe(0);
    expect(first.room).toEqual(room.snapshot());
    expect(first.room.hole).toEqual(conns[0].last('holeStart').hole);
    expect(first.room.hole.world).toEqual(course.holes[0].physics.world);
    expect(first.room.hole.deadline).toBeNull();
    room.handle(conns[0], FULL);
    clock.advance(2000); // holed: the hole timer starts
    const deadline = conns[1].last('holeTimer').deadline;
    room.handle(conns[1], { type: 'sync' });
    const second = conns[1].last('snapshot');
    expect(second.ref).toBeUndefined();
    expect(second.room.hole.deadline).toBe(deadline);
    expect(second.room).toEqual(room.snapshot());
    const late = fakeConnection();
    room.join(late, { name: 'Late' });
    expect(late.last('welcome').room.hole.deadline).toBe(deadline);
  });
});
