/**
 * shared/game/match/rebuild.js: a room's events rebuild it, and a log that does not is a
 * RebuildError naming the place of the event that fails.
 */
import { RebuildError, rebuild } from '../../../shared/game/match/rebuild.js';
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
