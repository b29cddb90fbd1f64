/**
 * Replays (shared/game/replay): the Match makes one when a hole ends, with every shot in
 * order; simulating it again with the real physics gives every stored outcome and state
 * hash; a replay changed by hand is caught at the shot that was changed, and scores that do
 * not follow from the shots are caught too; tools/verify-replay.js says so with its exit
 * codes, and refuses a missing level, another level and a file that is not a replay.
 */
import { mkdtempSync, writeFileSync, mkdirSync, copyFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import {
  replayProblem,
  REPLAY_VERSION,
  PHYSICS_VERSION,
  physicsKnown,
  physicsRollsSame,
} from '../../../shared/game/replay/replay.js';
import { readFileSync } from 'node:fs';
import { loadLevel } from '../../../shared/level/index.js';
import { parseXml } from '../../../shared/level/xml-xmldom.js';
import { holePhysics } from '../../../shared/game/index.js';
import { verifyReplay } from '../../../shared/game/replay/verify.js';
import { levelHash } from '../../../shared/game/replay/level-hash.js';
import { main } from '../../../tools/verify-replay.js';
import { makeRoom, fakeConnection, twoHoleCourse } from '../server/fake-room-deps.js';
import { roomOnRealHole, classicFile } from './real-hole.js';
import { memoryEventLog } from '../../../server/game/event-log.js';
import { rebuild } from '../../../shared/game/match/rebuild.js';
import { stateHash } from '../../../shared/game/match/hash.js';

const file = classicFile;

/**
 * Two players play a real hole with the real physics until the stroke cap ends it.
 * @returns {{ replay: any, ended: any, def: any }}
 */
function playedHole(name = '02-dogleg.svg') {
  const { def, room, clock, replays } = roomOnRealHole(name);
  const a = fakeConnection('a');
  const b = fakeConnection('b');
  room.join(a, { name: 'Ada' });
  room.join(b, { name: 'Bob' });
  room.handle(a, { type: 'configure', maxStrokes: 3 });
  room.handle(a, { type: 'start' });
  const aims = [
    [0.9, -0.3],
    [0.4, 0.55],
    [-0.7, 0.2],
    [0.25, 0.95],
    [0.6, 0.6],
    [-0.2, -0.9],
  ];
  for (const [k, [vx, vy]] of aims.entries()) {
    const who = k % 2 === 0 ? a : b;
    if (room.phase !== 'playing') break;
    try {
      room.handle(who, { type: 'shot', vx, vy });
    } catch {
      // holed already, or capped: the other plays on
    }
    clock.advance(20_000);
  }
  expect(replays).toHaveLength(1);
  return { replay: replays[0], ended: a.last('holeEnd'), def };
}

test('a hole that ends gives its replay: every shot in order, the players and their results', () => {
  const { replay, ended, def } = playedHole();
  expect(replayProblem(replay)).toBeNull();
  expect(replay).toMatchObject({
    v: REPLAY_VERSION,
    levelId: def.levelId,
    levelName: def.name,
    maxStrokes: 3,
    hole: { tee: def.physics.tee, dtS: def.physics.dtS, maxShotSpeed: def.physics.maxShotSpeed },
    players: [
      { id: 'p1', name: 'Ada' },
      { id: 'p2', name: 'Bob' },
    ],
  });
  expect(replay.results).toEqual(ended.results);
  expect(replay.shots.length).toBeGreaterThanOrEqual(4);
  expect(replay.shots[0]).toEqual({
    playerId: 'p1',
    tick: 0,
    vx: 0.9 * def.physics.maxShotSpeed,
    vy: -0.3 * def.physics.maxShotSpeed,
    outcome: expect.any(String),
    hash: expect.stringMatching(/^[0-9a-f]+$/),
  });
  expect(replay.shots.every((s, k) => k === 0 || s.tick > replay.shots[k - 1].tick)).toBe(true);
});

test('simulated again, every shot ends with its stored outcome and hash, and the scores follow', () => {
  const { replay, def } = playedHole();
  const checked = verifyReplay(replay, createWorld(def.physics.world), simulateShot);
  expect(checked.firstMismatch).toBeNull();
  expect(checked.shots.every((s) => s.ok)).toBe(true);
  expect(checked.scores.map((s) => [s.playerId, s.strokes, s.ok])).toEqual(
    replay.results.map((r) => [r.playerId, r.strokes, true]),
  );
  expect(checked.ok).toBe(true);
});

test.each([
  ["a shot's velocity", (r) => (r.shots[2].vx += 1e-9), 2],
  [
    "one player's shots in another order",
    (r) => r.shots.splice(0, 3, r.shots[2], r.shots[1], r.shots[0]),
    0,
  ],
  ['a stored hash', (r) => (r.shots[3].hash = '0123456789abcdef'), 3],
])('a replay with %s changed is caught at that shot', (_what, edit, at) => {
  const { replay, def } = playedHole();
  edit(replay);
  const checked = verifyReplay(replay, createWorld(def.physics.world), simulateShot);
  expect([checked.ok, checked.firstMismatch]).toEqual([false, at]);
});

test("the order of different players' shots does not matter: each ball is its own", () => {
  const { replay, def } = playedHole();
  replay.shots.splice(0, 2, replay.shots[1], replay.shots[0]);
  expect(verifyReplay(replay, createWorld(def.physics.world), simulateShot).ok).toBe(true);
});

test('a replay whose result was changed (fewer strokes) is caught in the scores', () => {
  const { replay, def } = playedHole();
  replay.results[1].strokes -= 1;
  const checked = verifyReplay(replay, createWorld(def.physics.world), simulateShot);
  expect(checked.firstMismatch).toBeNull();
  expect(checked.scores.map((s) => s.ok)).toEqual([true, false]);
  expect(checked.ok).toBe(false);
});

describe('tools/verify-replay.js', () => {
  const dir = mkdtempSync(join(tmpdir(), 'flagstick-replay-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));
  async function run(argv, env = {}) {
    const out = [];
    const err = [];
    const io = { stdout: (s) => out.push(s), stderr: (s) => err.push(s) };
    const code = await main(argv, io, env);
    return { code, out: out.join(''), err: err.join('') };
  }
  async function replayFile(edit = (r) => r) {
    const { replay, def } = playedHole();
    replay.levelHash = await levelHash(def.physics);
    const path = join(dir, `r${Math.random()}.json`);
    writeFileSync(path, JSON.stringify(edit(replay)));
    return path;
  }

  test('a replay as played: exit 0, each shot and the scores, as text and as JSON', async () => {
    const path = await replayFile();
    const text = await run([path, '--level', file('02-dogleg.svg')]);
    expect([text.code, text.err]).toEqual([0, '']);
    expect(text.out).toMatch(
      /shot 1 {2}p1 {2}\w+ +at \(-?\d+\.\d{3}, -?\d+\.\d{3}\) {2}hash [0-9a-f]+\n/,
    );
    expect(text.out).toMatch(/OK: the replay is what was played\n$/);
    const json = await run([path, '--level', file('02-dogleg.svg'), '--json']);
    const report = JSON.parse(json.out);
    expect([json.code, report.ok, report.firstMismatch]).toEqual([0, true, null]);
    expect(report.scores.map((s) => s.name)).toEqual(['Ada', 'Bob']);
  });

  test('an edited replay: exit 1, naming the shot', async () => {
    const path = await replayFile((r) => {
      r.shots[1].vy *= 1.01;
      return r;
    });
    const { code, err, out } = await run([path, '--level', file('02-dogleg.svg')]);
    expect(code).toBe(1);
    expect(err).toMatch(/shot 2 \(of \d+\) does not replay as stored/);
    expect(out).toMatch(/shot 2 .* DIFFERS from the replay/);
  });

  test('counts one shot and one stroke in the singular', async () => {
    // Only Ada's first shot kept: it no longer adds up to the stored results, which is shown.
    const path = await replayFile((r) => ({ ...r, shots: r.shots.slice(0, 1) }));
    const { code, out } = await run([path, '--level', file('02-dogleg.svg')]);
    expect(code).toBe(1);
    expect(out).toMatch(/^Dogleg \(classic-02-dogleg\.svg\), 1 shot\n/);
    expect(out).toMatch(/\n {2}Ada: 1 stroke \(stored: 3 holed\) {2}DIFFERS\n/);
    expect(out).toMatch(/\n {2}Bob: 0 strokes \(stored: 3 capped\) {2}DIFFERS\n/);
  });

  test('a missing level, another level, or a file that is not a replay: exit 1 saying which', async () => {
    const path = await replayFile();
    const missing = await run([path, '--level', join(dir, 'nowhere.svg')]);
    expect([missing.code, missing.err]).toEqual([
      1,
      expect.stringMatching(/level classic-02-dogleg.svg is missing/),
    ]);
    const other = await run([path, '--level', file('01-first-putt.svg')]);
    expect([other.code, other.err]).toEqual([
      1,
      expect.stringMatching(
        /not the level this replay was played on: its content hash is [0-9a-f]{64}/,
      ),
    ]);
    const broken = await replayFile((r) => {
      delete r.shots[0].tick;
      return r;
    });
    const bad = await run([broken, '--level', file('02-dogleg.svg')]);
    expect([bad.code, bad.err]).toEqual([
      1,
      expect.stringMatching(/is not a replay: shots\[0\]\.tick: expected an integer >= 0/),
    ]);
  });

  test('without --level, the level is found by its id: a built-in of LEVELS_DIR, an upload in DATA_DIR', async () => {
    const builtin = await replayFile((r) => ({ ...r, levelId: 'classic-02-dogleg' }));
    expect(await run([builtin])).toMatchObject({ code: 0, err: '' });
    const dataDir = join(dir, 'data');
    mkdirSync(join(dataDir, 'levels'), { recursive: true });
    copyFileSync(file('02-dogleg.svg'), join(dataDir, 'levels', 'u-0123456789abcdef.svg'));
    const upload = await replayFile((r) => ({ ...r, levelId: 'u-0123456789abcdef' }));
    expect(await run([upload], { DATA_DIR: dataDir })).toMatchObject({ code: 0, err: '' });
    // Elsewhere (another DATA_DIR) it is missing, and the tool says where it looked.
    const elsewhere = await run([upload], { DATA_DIR: dir });
    expect(elsewhere.code).toBe(1);
    expect(elsewhere.err).toMatch(
      /level u-0123456789abcdef is missing: it is no built-in level of .*levels \(LEVELS_DIR\) and no upload in .* \(DATA_DIR\); give its file with --level/,
    );
    // A built-in id of another hole: found, and refused as another level.
    const other = await replayFile((r) => ({ ...r, levelId: 'classic-01-first-putt' }));
    expect((await run([other])).err).toMatch(/is not the level this replay was played on/);
  });

  test('usage errors and unreadable files: exit 2', async () => {
    expect((await run([])).code).toBe(2);
    expect(await run([join(dir, 'x.json')])).toMatchObject({
      code: 2,
      err: expect.stringMatching(/cannot read/),
    });
    const notJson = join(dir, 'not.json');
    writeFileSync(notJson, '{');
    const read = await run([notJson, '--level', file('02-dogleg.svg')]);
    expect([read.code, read.err]).toEqual([2, expect.stringMatching(/cannot read .*not JSON/)]);
  });
});

test('a player who left before finishing is in the replay with their shots, and it verifies', () => {
  const { def, room, clock, replays } = roomOnRealHole('02-dogleg.svg');
  const a = fakeConnection('a');
  const b = fakeConnection('b');
  room.join(a, { name: 'Ada' });
  room.join(b, { name: 'Bob' });
  room.handle(a, { type: 'configure', maxStrokes: 2 });
  room.handle(a, { type: 'start' });
  room.handle(b, { type: 'shot', vx: 0.3, vy: 0.2 });
  clock.advance(20_000);
  room.leave(b); // one stroke of two, then gone
  for (const [vx, vy] of [
    [0.9, -0.3],
    [0.4, 0.55],
  ]) {
    if (room.phase !== 'playing') break;
    room.handle(a, { type: 'shot', vx, vy });
    clock.advance(20_000);
  }
  expect(replays).toHaveLength(1);
  const [replay] = replays;
  expect(replayProblem(replay)).toBeNull();
  expect(replay.players.map((p) => p.name)).toEqual(['Ada', 'Bob']);
  expect(replay.results.map((r) => r.playerId)).toEqual(['p1']); // Bob has no result
  const checked = verifyReplay(replay, createWorld(def.physics.world), simulateShot);
  expect(checked.ok).toBe(true);
  // A result taken out of the replay for a player whose shots did finish is caught.
  const edited = { ...replay, results: [] };
  expect(verifyReplay(edited, createWorld(def.physics.world), simulateShot).ok).toBe(false);
});

describe('the room and its replay store', () => {
  /** A room of one whose hole ends at its first stroke (cap 1), with the store's answer given. */
  function oneStrokeHole(onReplay) {
    const { room } = makeRoom({ onReplay });
    const a = fakeConnection('a');
    room.join(a, { name: 'Ada' });
    room.handle(a, { type: 'configure', maxStrokes: 1 });
    room.handle(a, { type: 'start' });
    return { room, a };
  }
  const settle = () => new Promise((resolve) => setImmediate(resolve));

  test('the hole ends once its replay is stored, and names it and the records it set', async () => {
    let store;
    const stored = new Promise((resolve) => (store = resolve));
    const finishes = [];
    const { room, a } = oneStrokeHole((_replay, _def, finish) => {
      finishes.push(finish);
      return stored;
    });
    const shotAt = room.clock.now();
    room.handle(a, { type: 'shot', vx: 0.2, vy: 0 });
    room.clock.advance(5000); // the shot's end: the hole is over
    expect(a.of('holeEnd')).toEqual([]); // the store has not answered yet
    const records = [{ playerId: 'p1', record: 'allTime', personalBest: false }];
    store({ replayId: 'r-0123456789abcdef', records });
    await settle();
    expect(a.last('holeEnd')).toMatchObject({ replayId: 'r-0123456789abcdef', records });
    expect(room.phase).toBe('between');
    // The hole's end (when the ball stopped) and the player's identity (none: no token was
    // given) come with it.
    expect(finishes).toEqual([{ at: expect.any(Number), identities: { p1: null } }]);
    expect(finishes[0].at).toBeGreaterThan(shotAt);
    expect(finishes[0].at).toBeLessThanOrEqual(room.clock.now());
  });

  test("a player's identity token reaches the records only as its hash", () => {
    const finishes = [];
    const { room } = makeRoom({
      onReplay: (_replay, _def, finish) => {
        finishes.push(finish);
        return null;
      },
    });
    const a = fakeConnection('a');
    room.join(a, { name: 'Ada', identity: 'device-token-0123456789' });
    room.handle(a, { type: 'configure', maxStrokes: 1 });
    room.handle(a, { type: 'start' });
    room.handle(a, { type: 'shot', vx: 0.2, vy: 0 });
    room.clock.advance(5000);
    const hash = finishes[0].identities.p1;
    expect(hash).toMatch(/^[A-Za-z0-9_-]{43}$/); // a SHA-256, base64url
    expect(hash).not.toContain('device-token');
    expect(JSON.stringify(room.state)).not.toContain('device-token');
  });

  test('the room remembers each kept hole in its log: a reload names it, a rebuild has it', async () => {
    const log = memoryEventLog();
    const two = twoHoleCourse();
    const { room } = makeRoom({
      course: { ...two, holes: [two.holes[0]] },
      eventLog: log,
      onReplay: () =>
        Promise.resolve({
          replayId: 'r-0123456789abcdef',
          records: [{ playerId: 'p1', record: 'day', personalBest: false }],
        }),
    });
    const a = fakeConnection('a');
    const { token } = room.join(a, { name: 'Ada' });
    room.handle(a, { type: 'configure', maxStrokes: 1 });
    room.handle(a, { type: 'start' });
    room.handle(a, { type: 'shot', vx: 0.2, vy: 0 });
    room.clock.advance(5000);
    await settle();
    await settle();
    const kept = {
      index: 0,
      replayId: 'r-0123456789abcdef',
      records: [{ playerId: 'p1', record: 'day', personalBest: false }],
    };
    // Ada reloads: her welcome names the hole's replay and its records.
    room.disconnect(a);
    const again = fakeConnection('again');
    room.resume(again, /** @type {string} */ (token));
    expect(again.last('welcome').room.replays).toEqual([kept]);
    // The log has it, so the room rebuilt from it (another process) has it too.
    const events = log.lines.map((line) => JSON.parse(line));
    expect(events.filter((e) => e.type === 'holeKept')).toEqual([
      expect.objectContaining({ type: 'holeKept', ...kept, startedAt: expect.any(Number) }),
    ]);
    expect(stateHash(rebuild(events))).toBe(room.stateHash());
    // A hole kept for a course that is over (the store answered after a rematch began) is
    // not taken for the new course's.
    const rematch = rebuild([
      ...events,
      { type: 'start', at: room.clock.now() + 10, playerId: 'p1' },
      { type: 'holeKept', at: room.clock.now() + 20, ...kept, startedAt: 0 },
    ]);
    expect(rematch.kept).toEqual([]);
  });

  test('a replay that could not be stored is not named, and the room plays on', async () => {
    const { room, a } = oneStrokeHole(() => Promise.resolve(null));
    room.handle(a, { type: 'shot', vx: 0.2, vy: 0 });
    room.clock.advance(5000);
    await settle();
    expect(a.last('holeEnd')).toBeDefined();
    expect(a.last('holeEnd').replayId).toBeUndefined();
    expect(room.disposed).toBe(false);
  });
});

/** A level file's physics world definition, as the server sends it. */
function worldOf(path) {
  const loaded = loadLevel(readFileSync(new URL(path, import.meta.url)), {
    parseXml,
    fileName: 'level.svg',
  });
  return holePhysics(loaded.level ?? loaded).world;
}

test('a replay of an earlier physics rolls the same only where its change did not reach', () => {
  const walls = worldOf('../../../levels/classic/02-dogleg.svg');
  const windmill = worldOf('../../fixtures/levels/movers/windmill.svg');
  const gate = worldOf('../../fixtures/levels/movers/sliding-gate.svg');
  const funfairWindmill = worldOf('../../../levels/funfair/10-windmill.svg');
  expect(windmill.movers.some((m) => m.motion.kind === 'rotate')).toBe(true);
  expect(gate.movers.every((m) => m.motion.kind === 'slide')).toBe(true);

  // This version rolls every world as itself.
  expect(physicsKnown(PHYSICS_VERSION)).toBe(true);
  for (const world of [walls, windmill, gate, funfairWindmill]) {
    expect(physicsRollsSame(PHYSICS_VERSION, world)).toBe(true);
  }
  // swept-2 changed only the rotating movers: a swept-1 replay of a hole without one plays.
  expect(physicsKnown('swept-1')).toBe(true);
  expect(physicsRollsSame('swept-1', walls)).toBe(true);
  expect(physicsRollsSame('swept-1', gate)).toBe(true);
  expect(physicsRollsSame('swept-1', windmill)).toBe(false);
  expect(physicsRollsSame('swept-1', funfairWindmill)).toBe(false);
  // Any other version is unknown, on any world (a name of Object's own included).
  for (const other of ['swept-0', 'swept-3', 'discrete-1', '', 'constructor', '__proto__']) {
    expect(physicsKnown(other)).toBe(false);
    expect(physicsRollsSame(other, walls)).toBe(false);
  }
});
