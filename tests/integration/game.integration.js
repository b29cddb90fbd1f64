/**
 * Whole games against the real server process, with real WebSocket clients that replay
 * every shot with shared/physics the way the browser does.
 */
import { connect, ask } from './helpers/ws-client.js';
import { startGameServer, aimAt, replayChecker, SHORT, INTO_POND } from './helpers/game.js';

let server;
beforeAll(async () => {
  server = await startGameServer();
});
afterAll(() => server.stop());

/** Creates a room with `names[0]` as host and seats the others; returns the clients. */
async function room(names) {
  const clients = [];
  const welcomes = [];
  for (const [i, name] of names.entries()) {
    const c = await connect(server.url);
    c.checks = replayChecker(c);
    const welcome =
      i === 0
        ? await ask(c, { type: 'create', name }, 'welcome')
        : await ask(c, { type: 'join', code: welcomes[0].room.code, name }, 'welcome');
    expect(welcome.type).toBe('welcome');
    clients.push(c);
    welcomes.push(welcome);
  }
  for (const [i, c] of clients.entries()) c.me = welcomes[i].you;
  return { clients, code: welcomes[0].room.code };
}

/** Shoots and waits for this shot's result, as seen by the shooter. */
async function shoot(client, vector) {
  client.send({ type: 'shot', ...vector });
  const shot = await client.next('shot', (m) => m.shot.playerId === client.me.id);
  return client.next('shotResult', (m) => m.shotId === shot.shot.shotId);
}

const closeAll = (clients) => Promise.all(clients.map((c) => c.close()));

/**
 * Turn-based: a hole starts with `holeStart` and, as the very next message, the `turn` that
 * gives the first shot (the same as holeStart.turn). Returns the holeStart.
 */
async function holeStartThenTurn(client) {
  const start = await client.next('holeStart');
  const turn = await client.next('turn');
  expect(client.messages.indexOf(turn)).toBe(client.messages.indexOf(start) + 1);
  expect(turn).toEqual({
    v: 1,
    type: 'turn',
    playerId: start.turn.playerId,
    deadline: start.turn.deadline,
  });
  expect(turn.playerId).not.toBeNull();
  return start;
}

describe('a full 2-hole game with 3 players', () => {
  test('simultaneous: everyone shoots at will; penalties, scores and the final board agree', async () => {
    const { clients } = await room(['Ada', 'Grace', 'Linus']);
    const [ada, grace, linus] = clients;
    ada.send({ type: 'start' });
    const starts = await Promise.all(clients.map((c) => c.next('holeStart')));
    const hole1 = starts[0].hole;
    expect(hole1).toMatchObject({ index: 0, count: 2, name: 'Straight', par: 2 });
    expect(starts.every((s) => s.hole.levelId === hole1.levelId)).toBe(true);

    // Hole 1: Ada holes in one while Grace and Linus putt short at the same time.
    const results = await Promise.all([
      shoot(ada, aimAt(hole1.tee, hole1)),
      shoot(grace, SHORT),
      shoot(linus, SHORT),
    ]);
    expect(results.map((r) => r.outcome)).toEqual(['holed', 'rest', 'rest']);
    expect((await grace.next('holeTimer')).remainingMs).toBe(60000);
    await Promise.all([
      shoot(grace, aimAt(results[1].ball, hole1)),
      shoot(linus, aimAt(results[2].ball, hole1)),
    ]);
    const ends = await Promise.all(clients.map((c) => c.next('holeEnd')));
    expect(ends[0].results.map((r) => [r.strokes, r.status])).toEqual([
      [1, 'holed'],
      [2, 'holed'],
      [2, 'holed'],
    ]);
    expect(ends[1]).toEqual(ends[0]);

    // Hole 2: Linus finds the pond first (1 stroke + 1 penalty, back on the tee).
    const hole2 = (await linus.next('holeStart')).hole;
    expect(hole2).toMatchObject({ index: 1, name: 'Pond' });
    const splash = await shoot(linus, INTO_POND);
    expect(splash).toMatchObject({ outcome: 'water', penalty: 1, strokes: 2, ball: hole2.tee });
    await Promise.all([
      shoot(ada, aimAt(hole2.tee, hole2)),
      shoot(grace, aimAt(hole2.tee, hole2)),
      shoot(linus, aimAt(hole2.tee, hole2)),
    ]);
    const finals = await Promise.all(clients.map((c) => c.next('courseEnd')));
    const board = finals[0].scoreboard;
    expect(board.rows.map((r) => [r.name, r.scores, r.total, r.toPar, r.rank])).toEqual([
      ['Ada', [1, 1], 2, -3, 1],
      ['Grace', [2, 1], 3, -2, 2],
      ['Linus', [2, 3], 5, 0, 3],
    ]);
    expect(finals[1]).toEqual(finals[0]);
    expect(finals[2]).toEqual(finals[0]);
    const snapshot = await ask(grace, { type: 'sync' }, 'snapshot');
    expect(snapshot.room.phase).toBe('finished');
    expect(snapshot.room.scoreboard).toEqual(board);

    // In simultaneous mode no one has a turn: no `turn` message, holeStart.turn null.
    for (const c of clients) expect(c.all('turn')).toEqual([]);
    expect(starts[0].turn).toBeNull();

    // Every client's replay of every shot matched the server bit for bit.
    for (const c of clients) {
      expect(c.checks).toHaveLength(9);
      expect(c.checks.every((x) => x.agrees)).toBe(true);
    }
    const metrics = await (await fetch(`${server.url}/metrics`)).text();
    expect(metrics).toMatch(/^flagstick_shots_total \d+/m);
    expect(metrics).toMatch(/^flagstick_simulation_seconds_count \d+/m);
    expect(metrics).toMatch(/^flagstick_replay_mismatches_total 0$/m);

    // Rematch: the host starts the same course again.
    ada.send({ type: 'start' });
    const again = await grace.next('holeStart');
    expect(again.hole.index).toBe(0);
    expect(again.players.every((p) => p.total === 0 && p.strokes === 0)).toBe(true);
    await closeAll(clients);
  }, 30000);

  test('turn-based: one shot at a time in seat order, to the end of the course', async () => {
    const { clients } = await room(['Ada', 'Grace', 'Linus']);
    const [ada, grace] = clients;
    await ask(ada, { type: 'configure', mode: 'turns' }, 'options');
    ada.send({ type: 'start' });
    const start = await holeStartThenTurn(grace);
    expect(start.turn.playerId).toBe(ada.me.id);
    expect((await ask(grace, { type: 'shot', ...SHORT }, 'shot')).code).toBe('NOT_YOUR_TURN');

    // On hole 1 Ada putts short, everyone else holes in one: the turn comes back to Ada,
    // skipping the players who are done. On hole 2 everyone holes in one.
    const order = [];
    const played = new Map();
    const balls = new Map();
    let hole = start.hole;
    for (const c of clients) balls.set(c.me.id, hole.tee);
    const byId = new Map(clients.map((c) => [c.me.id, c]));
    let turn = start.turn.playerId;
    for (;;) {
      const shooter = byId.get(turn);
      order.push(shooter.me.name);
      const n = played.get(turn) ?? 0;
      played.set(turn, n + 1);
      const putt = hole.index === 0 && shooter === ada && n === 0;
      const result = await shoot(shooter, putt ? SHORT : aimAt(balls.get(turn), hole));
      balls.set(turn, result.ball);
      const next = await grace.next(['turn', 'holeEnd'], (m) => m.playerId !== null);
      if (next.type === 'holeEnd') {
        if (next.index === 1) break;
        const nextStart = await holeStartThenTurn(grace);
        hole = nextStart.hole;
        played.clear();
        for (const c of clients) balls.set(c.me.id, hole.tee);
        turn = nextStart.turn.playerId;
      } else {
        turn = next.playerId;
      }
    }
    const names = ['Ada', 'Grace', 'Linus'];
    expect(order).toEqual([...names, 'Ada', ...names]);
    const final = (await grace.next('courseEnd')).scoreboard;
    expect(final.rows.map((r) => [r.name, r.scores, r.rank])).toEqual([
      ['Grace', [1, 1], 1],
      ['Linus', [1, 1], 1],
      ['Ada', [2, 1], 3],
    ]);
    for (const c of clients) expect(c.checks.every((x) => x.agrees)).toBe(true);
    await closeAll(clients);
  }, 30000);
});

describe('invalid shots', () => {
  test('NaN, Infinity, a vector above 1, not your turn, a moving ball, and no game are refused', async () => {
    const { clients } = await room(['Ada', 'Grace']);
    const [ada] = clients;
    expect((await ask(ada, { type: 'shot', ...SHORT }, 'shot')).code).toBe('NOT_PLAYING');
    ada.send({ type: 'start' });
    const { hole } = await ada.next('holeStart');

    ada.sendRaw('{"v":1,"type":"shot","vx":NaN,"vy":0}');
    expect((await ada.next('error')).code).toBe('BAD_JSON');
    ada.send({ type: 'shot', vx: NaN, vy: 0 }); // JSON.stringify(NaN) is null
    expect(await ada.next('error')).toMatchObject({ code: 'BAD_MESSAGE', field: 'vx' });
    ada.sendRaw('{"v":1,"type":"shot","vx":1e999,"vy":0}');
    expect((await ada.next('error')).code).toBe('SHOT_NOT_FINITE');
    expect((await ask(ada, { type: 'shot', vx: 0.8, vy: 0.61 }, 'shot')).code).toBe(
      'SHOT_OUT_OF_RANGE',
    );
    expect((await ask(ada, { type: 'shot', vx: 0, vy: 0 }, 'shot')).code).toBe('SHOT_ZERO');

    const accepted = await ask(ada, { type: 'shot', ...aimAt(hole.tee, hole) }, 'shot');
    expect(accepted.type).toBe('shot');
    expect((await ask(ada, { type: 'shot', ...SHORT }, 'shot')).code).toBe('BALL_MOVING');
    const result = await ada.next('shotResult');
    expect(result.strokes).toBe(1); // refused shots cost nothing
    expect((await ask(ada, { type: 'shot', ...SHORT }, 'shot')).code).toBe('HOLE_DONE');
    expect(ada.ws.readyState).toBe(1);
    const metrics = await (await fetch(`${server.url}/metrics`)).text();
    expect(metrics).toMatch(/^flagstick_shots_rejected_total\{code="SHOT_OUT_OF_RANGE"\} [1-9]/m);
    await closeAll(clients);
  });

  test('in turn-based mode the others wait for their turn', async () => {
    const { clients } = await room(['Ada', 'Grace']);
    const [ada, grace] = clients;
    await ask(ada, { type: 'configure', mode: 'turns' }, 'options');
    ada.send({ type: 'start' });
    await holeStartThenTurn(grace);
    expect((await ask(grace, { type: 'shot', ...SHORT }, 'shot')).code).toBe('NOT_YOUR_TURN');
    await shoot(ada, SHORT);
    expect((await grace.next('turn')).playerId).toBe(grace.me.id);
    expect((await ask(ada, { type: 'shot', ...SHORT }, 'shot')).code).toBe('NOT_YOUR_TURN');
    await closeAll(clients);
  });
});

describe('reconnect', () => {
  test('in the middle of a hole: same seat, strokes and ball, while the room plays on', async () => {
    const { clients } = await room(['Ada', 'Grace']);
    const [ada, grace] = clients;
    ada.send({ type: 'start' });
    const { hole } = await grace.next('holeStart');
    const putt = await shoot(grace, SHORT);
    grace.ws.terminate(); // a network drop, not a leave
    const away = await ada.next('playerConnection');
    expect(away).toMatchObject({ playerId: grace.me.id, connected: false });
    expect(away.expiresAt - Date.now()).toBeGreaterThan(100000);
    await shoot(ada, SHORT); // the room keeps playing

    const back = await connect(server.url);
    const welcome = await ask(back, { type: 'resume', token: grace.me.token }, 'welcome');
    const me = welcome.room.players.find((p) => p.id === grace.me.id);
    expect(me).toMatchObject({ seat: 1, strokes: 1, ball: putt.ball, connected: true });
    expect(welcome.room.players.find((p) => p.id === ada.me.id).strokes).toBe(1);
    expect((await ada.next('playerConnection')).connected).toBe(true);
    back.me = grace.me;
    const holed = await shoot(back, aimAt(me.ball, hole));
    expect(holed).toMatchObject({ outcome: 'holed', strokes: 2 });
    await closeAll([ada, back]);
  });

  test('during a shot: the snapshot has the ball in flight, and its result arrives', async () => {
    const { clients } = await room(['Ada', 'Grace']);
    const [ada, grace] = clients;
    ada.send({ type: 'start' });
    const { hole } = await grace.next('holeStart');
    grace.send({ type: 'shot', ...aimAt(hole.tee, hole) });
    const { shot } = await grace.next('shot');
    grace.ws.terminate();
    const back = await connect(server.url);
    const checks = replayChecker(back);
    const welcome = await ask(back, { type: 'resume', token: grace.me.token }, 'welcome');
    const me = welcome.room.players.find((p) => p.id === grace.me.id);
    expect(me.shot).toMatchObject({ shotId: shot.shotId, start: hole.tee });
    expect(me.shot.elapsedMs).toBeGreaterThanOrEqual(0);
    const result = await back.next('shotResult', (m) => m.shotId === shot.shotId);
    expect(result.outcome).toBe('holed');
    expect(checks).toEqual([]); // the replay starts from the snapshot; no shot message was missed
    await closeAll([ada, back]);
  });

  test('an unknown token is refused and the connection stays usable', async () => {
    const c = await connect(server.url);
    expect((await ask(c, { type: 'resume', token: 'ABC234.nope' }, 'welcome')).code).toBe(
      'TOKEN_INVALID',
    );
    expect((await ask(c, { type: 'ping' }, 'pong')).type).toBe('pong');
    await c.close();
  });
});

describe('the host', () => {
  test('leaving hands the role to the next player, who can start the game', async () => {
    const { clients } = await room(['Ada', 'Grace', 'Linus']);
    const [ada, grace, linus] = clients;
    expect((await ask(grace, { type: 'start' }, 'holeStart')).code).toBe('NOT_HOST');
    expect((await ask(ada, { type: 'leave' }, 'left')).type).toBe('left');
    expect((await ada.closed).code).toBe(1000);
    expect((await linus.next('playerLeft')).playerId).toBe(ada.me.id);
    expect((await linus.next('hostChanged')).hostId).toBe(grace.me.id);
    const start = await ask(grace, { type: 'start' }, 'holeStart');
    expect(start.players.map((p) => p.name)).toEqual(['Grace', 'Linus']);
    await closeAll([grace, linus]);
  });
});

describe('spectators', () => {
  test('joining mid-hole get a full snapshot, see every shot, and cannot play', async () => {
    const { clients, code } = await room(['Ada']);
    const [ada] = clients;
    ada.send({ type: 'start' });
    const { hole } = await ada.next('holeStart');
    await shoot(ada, SHORT);
    const tv = await connect(server.url);
    const checks = replayChecker(tv);
    const welcome = await ask(tv, { type: 'join', code, name: 'TV', spectator: true }, 'welcome');
    expect(welcome.you.role).toBe('spectator');
    expect(welcome.room.hole.world.segments.length).toBeGreaterThan(0);
    expect(welcome.room.players[0].strokes).toBe(1);
    expect((await ada.next('spectators')).count).toBe(1);
    expect((await ask(tv, { type: 'shot', ...SHORT }, 'shot')).code).toBe('NOT_A_PLAYER');
    expect((await ask(tv, { type: 'start' }, 'holeStart')).code).toBe('NOT_A_PLAYER');
    const ball = welcome.room.players[0].ball;
    await shoot(ada, aimAt(ball, hole));
    await tv.next('shotResult');
    expect(checks).toEqual([expect.objectContaining({ agrees: true })]);
    await closeAll([ada, tv]);
  });
});
