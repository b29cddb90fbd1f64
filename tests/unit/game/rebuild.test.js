/**
 * shared/game/match/rebuild.js: a room's events rebuild it, and a log that does not is a
 * RebuildError naming the place of the event that fails.
 */
import { RebuildError, rebuild, restore } from '../../../shared/game/match/rebuild.js';
import { stateHash } from '../../../shared/game/match/index.js';
import { memoryEventLog } from '../../../server/game/event-log.js';
import { makeRoom, fakeConnection } from '../server/fake-room-deps.js';

function playedLog() {
  const log = memoryEventLog();
  const { room } = makeRoom({ eventLog: log });
  const a = fakeConnection();
  room.join(a, { name: 'Ada' });
  room.join(fakeConnection(), { name: 'Bob' });
  room.handle(a, { type: 'start' });
  room.handle(a, { type: 'shot', vx: 1, vy: 0 });
  return { room, events: log.lines.map((line) => JSON.parse(line)) };
}

test("rebuilds the live room's state, calling back after every event", () => {
  const { room, events } = playedLog();
  const seen = [];
  const state = rebuild(events, (_s, index) => seen.push(index));
  expect(stateHash(state)).toBe(room.stateHash());
  expect(seen).toEqual(events.map((_, k) => k));
});

test.each([
  ['an empty log', () => [], 0, /empty/],
  ['a log that does not start with create', (e) => e.slice(1), 0, /starts with create, not "join"/],
  [
    'an event the match refuses (a shot before the start)',
    (e) => [...e.slice(0, 2), e.find((x) => x.type === 'shot')],
    2,
    /shot does not apply: NOT_PLAYING/,
  ],
])('%s is a RebuildError at its event', (_name, cut, index, message) => {
  const { events } = playedLog();
  const error = (() => {
    try {
      rebuild(cut(events));
    } catch (err) {
      return err;
    }
  })();
  expect(error).toBeInstanceOf(RebuildError);
  expect([error.index, error.message]).toEqual([index, expect.stringMatching(message)]);
});

test('restore gives the timers the live room waits for: set, not cancelled, replaced or fired', () => {
  const log = memoryEventLog();
  const { room, clock } = makeRoom({ eventLog: log });
  const events = () => log.lines.map((line) => JSON.parse(line));
  const pending = () =>
    restore(events())
      .timers.map((t) => t.key)
      .sort();
  const live = () => [...room.timers.handles.keys()].sort();
  const a = fakeConnection();
  const b = fakeConnection();
  room.join(a, { name: 'Ada' });
  const bob = room.join(b, { name: 'Bob' });
  room.handle(a, { type: 'start' });
  const seen = [];
  const check = () => {
    expect(pending()).toEqual(live());
    seen.push(live().join(','));
  };
  check();
  room.handle(a, { type: 'shot', vx: 1, vy: 0 });
  check(); // the shot's end is due
  clock.advance(20_000);
  check(); // it fired
  room.disconnect(b);
  check(); // Bob's seat expiry
  room.resume(fakeConnection(), bob.token);
  check(); // cancelled
  room.disconnect(a);
  check(); // Ada is host: a hand-over too
  const { state, timers } = restore(events());
  expect(stateHash(state)).toBe(room.stateHash());
  for (const t of timers) expect(t.at).toBeGreaterThanOrEqual(clock.now());
  expect(new Set(seen).size).toBeGreaterThan(3); // the checks saw different sets of timers
});
