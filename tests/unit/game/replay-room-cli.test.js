/**
 * tools/replay-room.js as a command: a real room's log (the Room with an in-memory event
 * log, playing two holes) rebuilt to the live room's state hash; truncated and corrupted
 * logs refused with the line named; unreadable input exit 2.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { makeRoom, fakeConnection } from '../server/fake-room-deps.js';
import { memoryEventLog } from '../../../server/game/event-log.js';

const TOOL = fileURLToPath(new URL('../../../tools/replay-room.js', import.meta.url));
let dir;
beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'replay-room-'));
});
afterAll(() => rmSync(dir, { recursive: true, force: true }));

/** @param {string | Buffer} content */
function run(content, ...flags) {
  const file = join(dir, `log-${Math.random().toString(36).slice(2)}.jsonl`);
  writeFileSync(file, content);
  return runFile(file, ...flags);
}
function runFile(...args) {
  const r = spawnSync(process.execPath, [TOOL, ...args], { encoding: 'utf8' });
  return { code: r.status, out: r.stdout, err: r.stderr };
}

/** A whole game of two players over two holes, with a drop and a resume. */
function playedRoom() {
  const log = memoryEventLog();
  const { room, clock } = makeRoom({ eventLog: log });
  const a = fakeConnection();
  const b = fakeConnection();
  room.join(a, { name: 'Ada' });
  room.join(b, { name: 'Bob' });
  room.handle(a, { type: 'configure', maxStrokes: 6 });
  room.handle(a, { type: 'start' });
  room.handle(a, { type: 'shot', vx: 1, vy: 0 });
  room.handle(b, { type: 'shot', vx: 0.2, vy: 0 });
  room.disconnect(b);
  clock.advance(1500);
  const back = fakeConnection();
  room.resume(back, 'ABC234.secret2');
  room.handle(back, { type: 'shot', vx: 1, vy: 0 });
  clock.advance(2000 + 4000);
  room.handle(a, { type: 'shot', vx: 0, vy: 0.5 });
  room.handle(back, { type: 'shot', vx: 1, vy: 0 });
  clock.advance(1500);
  room.handle(a, { type: 'shot', vx: 1, vy: 0 });
  clock.advance(2000);
  return { room, log };
}

describe('tools/replay-room.js', () => {
  test('rebuilds a room from its log: the live room’s phase, scores and state hash', () => {
    const { room, log } = playedRoom();
    expect(room.phase).toBe('finished');
    const r = run(log.text(), '--json');
    expect(r.err).toBe('');
    expect(r.code).toBe(0);
    const out = JSON.parse(r.out);
    expect(out).toMatchObject({
      events: log.lines.length,
      phase: 'finished',
      holeIndex: 1,
      stateHash: room.stateHash(),
    });
    expect(out.scoreboard).toEqual(room.snapshot().scoreboard);
    expect(out.scoreboard.rows.map((row) => [row.name, row.scores])).toEqual([
      ['Bob', [2, 1]],
      ['Ada', [1, 3]],
    ]);
    const human = run(log.text());
    expect(human.code).toBe(0);
    expect(human.out).toContain(`state hash ${room.stateHash()}`);
    expect(human.out).toMatch(/1\. Bob: 3 {2}\[2 1\]/);
  });

  test('the log holds no reconnect token, only its hash', () => {
    const { log } = playedRoom();
    expect(log.text()).not.toContain('secret');
    expect(log.text()).toContain('"tokenHash"');
  });

  test('a log cut at a line is a shorter game; cut mid-line, the last line is named', () => {
    const { log } = playedRoom();
    const prefix = log.lines
      .slice(0, 8)
      .map((l) => `${l}\n`)
      .join('');
    const shorter = run(prefix, '--json');
    expect(shorter.code).toBe(0);
    expect(JSON.parse(shorter.out)).toMatchObject({ events: 8, phase: 'playing', holeIndex: 0 });
    const cut = prefix + log.lines[8].slice(0, 20);
    const r = run(cut, '--json');
    expect(r.code).toBe(1);
    expect(r.out).toBe('');
    expect(r.err).toMatch(/line 9: not a JSON event \(the log ends mid-line: truncated\?\)/);
  });

  test('a corrupted log is refused at the line that does not apply, saying why', () => {
    const { log } = playedRoom();
    const lines = [...log.lines];
    const shot = lines.findIndex((l) => l.includes('"type":"shot"'));
    lines[shot] = lines[shot].replace(/"playerId":"p1"/, '"playerId":"p9"');
    const r = run(lines.join('\n'), '--json');
    expect(r.code).toBe(1);
    expect(r.err).toContain(`line ${shot + 1}: shot does not apply: NOT_IN_ROOM`);

    const edited = [...log.lines];
    const start = edited.findIndex((l) => l.includes('"type":"start"'));
    edited.splice(start, 1); // the shots now come before any hole
    const r2 = run(edited.join('\n'));
    expect(r2.code).toBe(1);
    expect(r2.err).toMatch(new RegExp(`line ${start + 1}: shot does not apply: NOT_PLAYING`));

    const garbage = [...log.lines];
    garbage[3] = '{"type":"shot","at":1,"playerId":"p1"}';
    expect(run(garbage.join('\n')).err).toContain(
      'line 4: shot does not apply: BAD_MESSAGE: event: shot.vx: required',
    );

    expect(run('{"type":"join","at":1,"name":"A","tokenHash":"x"}\n').err).toContain(
      'line 1: a room\'s log starts with create, not "join"',
    );
    expect(run('\n\n').err).toContain('line 1: the log is empty');
  });

  test('unreadable input exits 2', () => {
    expect(runFile(join(dir, 'no-such.jsonl')).code).toBe(2);
    expect(runFile(join(dir, 'no-such.jsonl')).err).toMatch(/cannot read .*ENOENT/);
    const notUtf8 = run(Buffer.from([0x7b, 0xff, 0xfe, 0x7d]));
    expect(notUtf8.code).toBe(2);
    expect(notUtf8.err).toMatch(/not UTF-8/);
    expect(runFile().code).toBe(2);
    expect(runFile(dir).code).toBe(2); // a directory
  });
});
