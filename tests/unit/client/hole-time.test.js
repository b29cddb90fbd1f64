/**
 * The hole clock read on a screen (client/game/hole-time.js): the server's hole clock through
 * the offset between the two clocks, on the local time line.
 */
import { mapShared } from './import-map.js';

mapShared('game/hole-clock.js');
const { localHoleClock } = await import('../../../client/game/hole-time.js');

// The server is 5 s ahead of performance.now() here; the hole started at server time 100000.
const hole = { startedAt: 100_000, dtS: 1 / 120 };
const clock = localHoleClock(hole, 5000);

test('the hole time at a local moment is the server time since the hole began', () => {
  expect(clock.holeS(95_000)).toBe(0);
  expect(clock.holeS(96_500)).toBe(1.5);
});

test('the tick at a local moment is the one a shot sent then is hit at', () => {
  expect(clock.tickAt(95_000)).toBe(0);
  expect(clock.tickAt(96_000)).toBe(120); // a whole second: tick 120, not 119
  expect(clock.tickAt(96_004)).toBe(120);
  expect(clock.tickAt(96_009)).toBe(121);
  expect(clock.tickAt(90_000)).toBe(0); // before the hole: its first tick
});

test('a tick begins on the local time line where the server clock has it begin', () => {
  expect(clock.tickStartMs(0)).toBe(95_000);
  expect(clock.tickStartMs(120)).toBeCloseTo(96_000, 9);
  // Round trip: the tick at a tick's start is that tick.
  for (const tick of [1, 77, 1200, 86_400])
    expect(clock.tickAt(clock.tickStartMs(tick))).toBe(tick);
});
