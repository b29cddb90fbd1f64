/**
 * A room while its event log cannot take events (server/game/log-gate.js): what players ask
 * is refused with SERVICE_UNAVAILABLE and nothing is applied; a timer firing and a dropped
 * connection are held, in order, and applied once the log is back; the game goes on.
 */
import { ERROR } from '../../../shared/protocol.js';
import { RETRY_MS } from '../../../server/game/log-gate.js';
import { memoryEventLog } from '../../../server/game/event-log.js';
import { makeRoom, fakeConnection } from './fake-room-deps.js';

/** A memory log that can be switched off, as a Redis log is while Redis is away. */
function switchableLog() {
  const log = memoryEventLog();
  return Object.assign(log, { up: true, ready: () => log.up });
}
const types = (log) => log.lines.map((line) => JSON.parse(line).type);

test('while the log is away, players are refused and nothing is applied', () => {
  const log = switchableLog();
  const { room } = makeRoom({ eventLog: log });
  const a = fakeConnection('a');
  room.join(a, { name: 'Ada' });
  room.handle(a, { type: 'start' });
  log.up = false;
  const before = [room.stateHash(), log.lines.length];
  const refusals = [
    () => room.join(fakeConnection('b'), { name: 'Bob' }),
    () => room.resume(fakeConnection('c'), 'ABC234.secret1'),
    () => room.handle(a, { type: 'shot', vx: 0.2, vy: 0 }),
    () => room.handle(a, { type: 'configure', maxStrokes: 5 }),
    () => room.leave(a),
  ];
  for (const refuse of refusals)
    expect(refuse).toThrow(expect.objectContaining({ code: ERROR.SERVICE_UNAVAILABLE }));
  expect([room.stateHash(), log.lines.length]).toEqual(before);
  // Reading is not an event: a snapshot is still answered.
  room.handle(a, { type: 'sync' });
  expect(a.last('snapshot')).toBeDefined();
  log.up = true;
  room.handle(a, { type: 'shot', vx: 0.2, vy: 0 });
  expect(types(log).at(-1)).toBe('shot');
});

test('a timer and a drop while the log is away are held, then applied in order', () => {
  const log = switchableLog();
  const { room, clock } = makeRoom({ eventLog: log });
  const a = fakeConnection('a');
  const b = fakeConnection('b');
  room.join(a, { name: 'Ada' });
  room.join(b, { name: 'Bob' });
  room.handle(a, { type: 'start' });
  room.handle(a, { type: 'shot', vx: 0.2, vy: 0 }); // rests after 1 s
  log.up = false;
  const before = [room.stateHash(), log.lines.length];
  clock.advance(1500); // the shot's end is due: held
  room.disconnect(b); // held too
  expect([room.stateHash(), log.lines.length]).toEqual(before);
  expect(a.of('shotResult')).toEqual([]);
  // While events are held, the log counts as away even if it answers again: order first.
  log.up = true;
  expect(() => room.handle(a, { type: 'shot', vx: 0.2, vy: 0 })).toThrow(
    expect.objectContaining({ code: ERROR.SERVICE_UNAVAILABLE }),
  );
  clock.advance(RETRY_MS);
  expect(types(log).slice(-2)).toEqual(['shotEnd', 'disconnect']);
  expect(a.of('shotResult')).toHaveLength(1);
  expect(room.state.players.find((p) => p.name === 'Bob')?.connected).toBe(false);
  room.handle(a, { type: 'shot', vx: 0.2, vy: 0 });
  expect(types(log).at(-1)).toBe('shot');
});

test('held events wait as long as the log is away, and a room that ends drops them', () => {
  const log = switchableLog();
  const { room, clock } = makeRoom({ eventLog: log });
  const a = fakeConnection('a');
  room.join(a, { name: 'Ada' });
  log.up = false;
  room.disconnect(a);
  clock.advance(RETRY_MS * 20);
  expect(types(log)).toEqual(['create', 'join']);
  room.dispose();
  log.up = true;
  clock.advance(RETRY_MS * 2);
  expect(types(log)).toEqual(['create', 'join']);
});
