/**
 * The hole clock's rules (shared/game/hole-clock.js): which tick a moment is in, which tick a
 * shot is played at, and when its ball rests. Checked against arithmetic written here in
 * integers and exact fractions, not against the module's own formulas.
 */
import {
  holeTick,
  shotRestAt,
  shotTick,
  SHOT_TICK_WINDOW,
  tickTimeMs,
} from '../../../shared/game/hole-clock.js';

const hole = (dtS, startedAt = 1_700_000_000_000) => ({ startedAt, dtS });

describe('the hole clock', () => {
  test('a whole second into a hole at 1/120 s is tick 120, not 119 (the division rounds down)', () => {
    const h = hole(1 / 120);
    expect(holeTick(h, h.startedAt + 1000)).toBe(120);
    expect(holeTick(h, h.startedAt + 999)).toBe(119);
    expect(holeTick(h, h.startedAt)).toBe(0);
    expect(holeTick(h, h.startedAt - 5000)).toBe(0);
  });

  test.each([30, 60, 120, 240, 480, 960])(
    'at 1/%i s every ms of an hour is in the tick an integer count says',
    (perS) => {
      const h = hole(1 / perS, 1_234_567);
      // Tick k begins at k * 1000 / perS ms: the last k with k * 1000 <= elapsed * perS.
      for (let elapsed = 0; elapsed < 3_600_000; elapsed += 997) {
        const expected = Math.floor((elapsed * perS) / 1000);
        const got = holeTick(h, h.startedAt + elapsed);
        if (got !== expected) throw new Error(`at ${elapsed} ms: ${got}, expected ${expected}`);
        // The tick holeTick names has begun, and the next has not.
        expect(tickTimeMs(h, got)).toBeLessThanOrEqual(h.startedAt + elapsed);
        expect(tickTimeMs(h, got + 1)).toBeGreaterThan(h.startedAt + elapsed);
      }
    },
  );

  test('a shot is played at the tick its player sent, within the window', () => {
    const h = hole(1 / 120);
    const at = h.startedAt + 60_000; // tick 7200
    expect(shotTick(h, at)).toBe(7200);
    expect(shotTick(h, at, 7200)).toBe(7200);
    expect(shotTick(h, at, 7200 - 120)).toBe(7080); // sent 1 s ago
    expect(shotTick(h, at, 7200 + 30)).toBe(7230); // 250 ms ahead
  });

  test('a tick outside the window is moved to its nearest end, never refused', () => {
    const h = hole(1 / 120);
    const at = h.startedAt + 60_000;
    // The window's ends are the ticks of the moments pastMs before and aheadMs after.
    const pastTicks = 7200 - Math.floor(((60_000 - SHOT_TICK_WINDOW.pastMs) * 120) / 1000);
    const aheadTicks = Math.floor(((60_000 + SHOT_TICK_WINDOW.aheadMs) * 120) / 1000) - 7200;
    expect(pastTicks).toBe(120);
    expect(aheadTicks).toBe(30);
    expect(shotTick(h, at, 0)).toBe(7200 - pastTicks);
    expect(shotTick(h, at, 7200 - pastTicks - 1)).toBe(7200 - pastTicks);
    expect(shotTick(h, at, 7200 + aheadTicks + 1)).toBe(7200 + aheadTicks);
    expect(shotTick(h, at, Number.MAX_SAFE_INTEGER)).toBe(7200 + aheadTicks);
    // Early in the hole the window stops at tick 0.
    expect(shotTick(h, h.startedAt + 100, 0)).toBe(0);
  });

  test('the ball rests its simulated time after its tick began, rounded up, never before it arrived', () => {
    const h = hole(1 / 120, 1000);
    // Tick 7 begins at 1000 + 58.333... ms; 1.5 s later is 2558.33..., rounded up 2559.
    expect(shotRestAt(h, 7, 1.5, 1060)).toBe(2559);
    // A shot sent 2 s in the past that rolled for 1 s rests when it arrives.
    expect(shotRestAt(h, 0, 1, 3000)).toBe(3000);
  });
});
