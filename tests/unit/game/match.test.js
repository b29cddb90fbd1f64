/**
 * The Match on its own: events in, state and `out` out, no server around it. The Room
 * tests (tests/unit/server/room.test.js) drive the same rules through the shell; these
 * check what the match alone promises: refusals change nothing, stale timers change
 * nothing, the social rules, and the words of announcements.
 */
import { apply, stateHash, eventProblem, snapshotView } from '../../../shared/game/match/index.js';

const hole = (levelId, teeX) => ({
  levelId,
  name: levelId,
  par: 3,
  tee: { x: teeX, y: 100 },
  dtS: 1 / 120,
  maxTimeS: 60,
  maxShotSpeed: 750,
});
const COURSE = { id: 'test', name: 'Test', holes: [hole('one', 50), hole('two', 60)] };
const LIMITS = {
  maxPlayers: 8,
  maxSpectators: 4,
  reconnectGraceMs: 120_000,
  hostHandoverMs: 10_000,
  betweenHolesMs: 4_000,
  resumeGraceMs: 10_000,
};
const REST = { x: 150, y: 100, t: 1, outcome: 'rest', hash: 'r' };
const HOLED = { x: 350, y: 100, t: 2, outcome: 'holed', hash: 'h' };

/**
 * A match driven by hand: `at` moves only when told, and due timers fire in order, as
 * the shell would fire them.
 */
function match(limits = {}) {
  let at = 1_000_000;
  let { state } = apply(null, {
    type: 'create',
    at,
    code: 'ABC234',
    limits: { ...LIMITS, ...limits },
    course: COURSE,
  });
  /** @type {Map<string, { at: number, event: any }>} */
  const timers = new Map();
  /** @type {any[]} every message sent, with its recipient */
  const sent = [];
  const run = (event) => {
    const result = apply(state, { at, ...event });
    state = result.state;
    for (const e of result.out) {
      if (e.kind === 'timer') timers.set(e.key, { at: e.at, event: e.event });
      else if (e.kind === 'cancel') timers.delete(e.key);
      else sent.push({ to: e.to, except: e.except, ...e.message });
    }
    return result.out;
  };
  const m = {
    get state() {
      return state;
    },
    get at() {
      return at;
    },
    sent,
    timers,
    run,
    /** @param {number} ms */
    advance(ms) {
      const end = at + ms;
      for (;;) {
        let next = null;
        for (const [key, t] of timers)
          if (t.at <= end && (!next || t.at < next.t.at)) next = { key, t };
        if (!next) break;
        timers.delete(next.key);
        at = next.t.at;
        run(next.t.event);
      }
      at = end;
    },
    join(name) {
      run({ type: 'join', name, tokenHash: `hash-${name}` });
      return state.players.find((p) => p.name === name).id;
    },
    of(type) {
      return sent.filter((msg) => msg.type === type);
    },
    codeOf(event) {
      try {
        run(event);
      } catch (err) {
        return err.code;
      }
      return null;
    },
  };
  return m;
}

describe('Match: events', () => {
  test('a refused event changes nothing, and says why with the protocol code', () => {
    const m = match();
    const a = m.join('Ada');
    const b = m.join('Bob');
    const before = stateHash(m.state);
    expect(m.codeOf({ type: 'start', playerId: b })).toBe('NOT_HOST');
    expect(m.codeOf({ type: 'shot', playerId: a, vx: 1, vy: 0, result: REST })).toBe('NOT_PLAYING');
    expect(m.codeOf({ type: 'configure', playerId: a, options: { maxStrokes: 0 } })).toBe(
      'BAD_OPTIONS',
    );
    expect(m.codeOf({ type: 'resume', tokenHash: 'nope' })).toBe('TOKEN_INVALID');
    expect(stateHash(m.state)).toBe(before);
  });

  test('events of the wrong shape are named, field by field', () => {
    expect(eventProblem({ type: 'shot', at: 1, playerId: 'p1', vx: 1, vy: 0 })).toBe(
      'shot.result: required',
    );
    expect(eventProblem({ type: 'fly', at: 1 })).toMatch(/^type: one of create, join/);
    expect(eventProblem({ type: 'start', at: 'now', playerId: 'p1' })).toBe(
      'at: expected a time in ms',
    );
    expect(eventProblem({ type: 'start', at: 1, playerId: 'p1', extra: 1 })).toBe(
      'start.extra: unknown field',
    );
    expect(() => apply(null, { type: 'start', at: 1, playerId: 'p1' })).toThrow(/before create/);
  });

  test('a timer that is no longer due changes nothing', () => {
    const m = match();
    const a = m.join('Ada');
    m.run({ type: 'start', playerId: a });
    const before = stateHash(m.state);
    m.run({ type: 'shotEnd', playerId: a, shotId: 99 });
    m.run({ type: 'nextHole', index: 1 });
    m.run({ type: 'holeDeadline', index: 1 });
    m.run({ type: 'turnDeadline', seq: 7 });
    m.run({ type: 'reconnectExpiry', playerId: a });
    expect(stateHash(m.state)).toBe(before);
  });

  test('the state is plain JSON: a copy through JSON applies on exactly as the original', () => {
    const m = match();
    const a = m.join('Ada');
    m.run({ type: 'start', playerId: a });
    const copy = JSON.parse(JSON.stringify(m.state));
    const event = { type: 'shot', at: m.at, playerId: a, vx: 1, vy: 0, result: HOLED };
    const one = apply(m.state, event);
    const two = apply(copy, event);
    expect(stateHash(two.state)).toBe(stateHash(one.state));
    expect(two.out).toEqual(one.out);
  });
});

describe('Match: nobody waits for an absent player', () => {
  test('the hole ends when the connected are done; the one away scores the cap, absent', () => {
    const m = match();
    const a = m.join('Ada');
    const b = m.join('Bob');
    m.run({ type: 'start', playerId: a });
    m.run({ type: 'disconnect', memberId: b });
    m.run({ type: 'shot', playerId: a, vx: 1, vy: 0, result: HOLED });
    m.advance(2000); // holed; Bob dropped 2 s ago: a reload, still waited for
    expect(m.of('holeEnd')).toEqual([]);
    m.advance(8000); // the reload grace is over
    const [end] = m.of('holeEnd');
    expect(end.results).toEqual([
      { playerId: a, strokes: 1, status: 'holed' },
      { playerId: b, strokes: 10, status: 'absent' },
    ]);
  });

  test('a hole with everyone away waits for someone to come back', () => {
    const m = match();
    const a = m.join('Ada');
    m.run({ type: 'start', playerId: a });
    m.run({ type: 'disconnect', memberId: a });
    m.advance(60_000);
    expect(m.of('holeEnd')).toEqual([]);
    m.run({ type: 'resume', tokenHash: 'hash-Ada' });
    m.run({ type: 'shot', playerId: a, vx: 1, vy: 0, result: HOLED });
    m.advance(2000);
    expect(m.of('holeEnd')).toHaveLength(1);
  });

  test('a ball still rolling is waited for, even its absent owner’s', () => {
    const m = match({ resumeGraceMs: 0 });
    const a = m.join('Ada');
    const b = m.join('Bob');
    m.run({ type: 'start', playerId: a });
    m.run({ type: 'shot', playerId: b, vx: 0.2, vy: 0, result: { ...REST, t: 5 } });
    m.run({ type: 'disconnect', memberId: b });
    m.run({ type: 'shot', playerId: a, vx: 1, vy: 0, result: HOLED });
    m.advance(2000);
    expect(m.of('holeEnd')).toEqual([]);
    m.advance(3000);
    expect(m.of('holeEnd')[0].results[1]).toEqual({ playerId: b, strokes: 10, status: 'absent' });
  });
});

describe('Match: a quick reload keeps your turn', () => {
  test('back within the grace: the turn and its deadline are unchanged', () => {
    const m = match();
    const a = m.join('Ada');
    const b = m.join('Bob');
    m.run({ type: 'configure', playerId: a, options: { mode: 'turns', turnTimeLimitS: 30 } });
    m.run({ type: 'start', playerId: a });
    const { deadline } = m.state.turn;
    m.advance(1000);
    m.run({ type: 'disconnect', memberId: a });
    m.advance(4000);
    m.run({ type: 'resume', tokenHash: 'hash-Ada' });
    expect(m.state.turn).toMatchObject({ playerId: a, deadline });
    expect(m.of('turn').map((t) => t.playerId)).toEqual([a]); // no change was announced
    m.run({ type: 'shot', playerId: a, vx: 0.2, vy: 0, result: REST });
    m.advance(1000);
    expect(m.state.turn.playerId).toBe(b);
  });

  test('away longer: the turn passes at the end of the grace, and they are skipped', () => {
    const m = match();
    const a = m.join('Ada');
    const b = m.join('Bob');
    m.run({ type: 'configure', playerId: a, options: { mode: 'turns', turnTimeLimitS: 0 } });
    m.run({ type: 'start', playerId: a });
    m.run({ type: 'disconnect', memberId: a });
    m.advance(9999);
    expect(m.state.turn.playerId).toBe(a);
    m.advance(1);
    expect(m.state.turn.playerId).toBe(b);
    m.run({ type: 'shot', playerId: b, vx: 0.2, vy: 0, result: REST });
    m.advance(1000);
    expect(m.state.turn.playerId).toBe(b); // Ada is away: skipped
  });

  test('someone else going away leaves the turn where it is', () => {
    const m = match();
    const a = m.join('Ada');
    const b = m.join('Bob');
    m.run({ type: 'configure', playerId: a, options: { mode: 'turns', turnTimeLimitS: 0 } });
    m.run({ type: 'start', playerId: a });
    m.run({ type: 'disconnect', memberId: b });
    m.advance(20_000);
    expect(m.state.turn.playerId).toBe(a);
    expect(m.of('turn')).toHaveLength(1);
  });

  test('the turn deadline still runs while its holder is reloading', () => {
    const m = match();
    const a = m.join('Ada');
    const b = m.join('Bob');
    m.run({ type: 'configure', playerId: a, options: { mode: 'turns', turnTimeLimitS: 5 } });
    m.run({ type: 'start', playerId: a });
    m.run({ type: 'disconnect', memberId: a });
    m.advance(5000);
    expect(m.state.turn.playerId).toBe(b);
  });
});

describe('Match: who came and went', () => {
  test('departed players keep their rows and scores, marked left, ranked last', () => {
    const m = match();
    const a = m.join('Ada');
    const b = m.join('Bob');
    const c = m.join('Cy');
    m.run({ type: 'start', playerId: a });
    for (const p of [a, b, c]) m.run({ type: 'shot', playerId: p, vx: 1, vy: 0, result: HOLED });
    m.advance(2000 + 4000); // hole 1: one stroke each; hole 2 starts
    m.run({ type: 'leave', memberId: b });
    m.run({ type: 'disconnect', memberId: c });
    m.advance(120_000); // Cy's seat expires
    const rows = snapshotView(m.state, m.at).scoreboard.rows;
    expect(rows.map((r) => [r.playerId, r.scores, r.left])).toEqual([
      [a, [1, null], false],
      [b, [1, null], true],
      [c, [1, null], true],
    ]);
    expect(m.state.departed.map((d) => d.reason)).toEqual(['left', 'expired']);
    m.run({ type: 'shot', playerId: a, vx: 1, vy: 0, result: HOLED });
    m.advance(2000);
    const final = m.of('courseEnd')[0].scoreboard.rows;
    expect(final.map((r) => [r.playerId, r.total, r.rank, r.left])).toEqual([
      [a, 2, 1, false],
      [b, 1, 2, true],
      [c, 1, 2, true],
    ]);
    m.run({ type: 'start', playerId: a }); // a new course starts without them
    expect(snapshotView(m.state, m.at).scoreboard.rows.map((r) => r.playerId)).toEqual([a]);
  });

  test('everyone is told, by name, who disconnected, came back, left and holed out', () => {
    const m = match();
    const a = m.join('Ada');
    const b = m.join('Bob');
    m.run({ type: 'start', playerId: a });
    m.run({ type: 'disconnect', memberId: b });
    m.run({ type: 'resume', tokenHash: 'hash-Bob' });
    m.run({ type: 'shot', playerId: b, vx: 1, vy: 0, result: HOLED });
    m.advance(2000);
    m.run({ type: 'leave', memberId: b });
    const said = m.of('announcement').map((x) => [x.kind, x.text, x.except ?? null]);
    expect(said).toEqual([
      ['disconnected', 'Bob disconnected', null],
      ['back', 'Bob is back', b],
      ['holed', 'Bob: hole in one!', null],
      ['left', 'Bob left', b],
    ]);
    expect(m.of('announcement')[2]).toMatchObject({ playerId: b, strokes: 1, score: 'ace' });
  });

  test('score names against par: birdie, par, bogey; none far over par', () => {
    const m = match({});
    const a = m.join('Ada');
    m.run({ type: 'start', playerId: a });
    for (let i = 0; i < 3; i += 1) {
      m.run({ type: 'shot', playerId: a, vx: 0.2, vy: 0, result: REST });
      m.advance(1000);
    }
    m.run({ type: 'shot', playerId: a, vx: 1, vy: 0, result: HOLED });
    m.advance(2000);
    expect(m.of('announcement').at(-1)).toMatchObject({ score: 'bogey', text: 'Ada: bogey' });
  });

  test('a taken name with its suffix still fits the limit', () => {
    const m = match();
    m.join('Abcdefghijklmnopqrstuvwx'); // 24 characters
    m.run({ type: 'join', name: 'ABCDEFGHIJKLMNOPQRSTUVWX', tokenHash: 'x' });
    const second = m.state.players[1].name;
    expect(second).toBe('ABCDEFGHIJKLMNOPQRST (2)');
    expect([...second].length).toBe(24);
  });
});

describe('Match: names, colours and hosts', () => {
  test('names that differ only by joiners, case or compatibility forms are the same name', () => {
    const m = match();
    m.join('AB');
    m.run({ type: 'join', name: 'A\u200dB', tokenHash: 'x1' });
    m.run({ type: 'join', name: 'ａｂ', tokenHash: 'x2' });
    expect(m.state.players.map((p) => p.name)).toEqual(['AB', 'A\u200dB (2)', 'ａｂ (3)']);
  });

  test('a newcomer in a seat freed during the course gets a colour no row has', () => {
    const m = match();
    const a = m.join('Ada');
    const b = m.join('Bob');
    m.run({ type: 'start', playerId: a });
    const bobColor = m.state.players[1].color;
    m.run({ type: 'leave', memberId: b });
    const c = m.join('Cy');
    const cy = m.state.players.find((p) => p.id === c);
    expect(cy.seat).toBe(1);
    expect(cy.color).not.toBe(bobColor);
    expect(new Set([...m.state.players, ...m.state.departed].map((p) => p.color)).size).toBe(3);
  });

  test('the first back after everyone was away long becomes host, and its welcome says so', () => {
    const m = match({ hostHandoverMs: 1000 });
    const a = m.join('Ada');
    const b = m.join('Bob');
    m.run({ type: 'disconnect', memberId: a });
    m.run({ type: 'disconnect', memberId: b });
    m.advance(5000);
    const out = m.run({ type: 'resume', tokenHash: 'hash-Bob' });
    const welcome = out.find((e) => e.kind === 'send' && e.message.type === 'welcome');
    expect(welcome.message.room.hostId).toBe(b);
    const changed = out.find((e) => e.kind === 'send' && e.message.type === 'hostChanged');
    expect(changed).toMatchObject({ except: b, message: { hostId: b } });
  });
});

describe('Match: the hole clock (shared/game/hole-clock.js)', () => {
  const shotEndAt = (m) => [...m.timers.values()].find((t) => t.event.type === 'shotEnd')?.at;

  test('a shot is played at the tick its player sent, and its ball rests on that clock', () => {
    const m = match();
    const a = m.join('Ada');
    m.run({ type: 'start', playerId: a });
    const startedAt = m.state.hole.startedAt;
    m.advance(10_000); // tick 1200 of 1/120 s
    // Sent at tick 1170 (250 ms ago): 1170 / 120 s = 9750 ms into the hole, resting 1 s later.
    m.run({ type: 'shot', playerId: a, vx: 1, vy: 0, tick: 1170, result: REST });
    expect(m.of('shot')[0].shot.tick).toBe(1170);
    expect(m.state.hole.shots[0].tick).toBe(1170); // the replay's
    expect(shotEndAt(m)).toBe(startedAt + 10_750);
    m.advance(749);
    expect(m.of('shotResult')).toEqual([]);
    m.advance(1);
    expect(m.of('shotResult')).toHaveLength(1);
  });

  test('a tick outside the window is played at its nearest end', () => {
    const m = match();
    const a = m.join('Ada');
    const b = m.join('Bob');
    m.run({ type: 'start', playerId: a });
    m.advance(10_000);
    m.run({ type: 'shot', playerId: a, vx: 1, vy: 0, tick: 0, result: REST });
    m.run({ type: 'shot', playerId: b, vx: 1, vy: 0, tick: 99_999, result: REST });
    // 1 s back (tick 1080) and 250 ms ahead (tick 1230).
    expect(m.of('shot').map((s) => s.shot.tick)).toEqual([1080, 1230]);
  });

  test('a shot event without a tick (a log from before the hole clock) is at the clock’s tick', () => {
    const m = match();
    const a = m.join('Ada');
    m.run({ type: 'start', playerId: a });
    const startedAt = m.state.hole.startedAt;
    m.advance(1000);
    m.run({ type: 'shot', playerId: a, vx: 1, vy: 0, result: REST });
    expect(m.of('shot')[0].shot.tick).toBe(120);
    expect(shotEndAt(m)).toBe(startedAt + 2000);
  });

  test('a tick that is not a whole number is a broken event, named', () => {
    expect(
      eventProblem({ type: 'shot', at: 1, playerId: 'p1', vx: 1, vy: 0, tick: 1.5, result: REST }),
    ).toBe('shot.tick: expected an integer');
  });
});
