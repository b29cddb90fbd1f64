/**
 * The replay page's clock (client/replay/playback-clock.js): hole time from wall time while
 * it plays, pauses, seeks and changes speed, without a jump and never past the end.
 */
import { createPlaybackClock, SPEEDS } from '../../../client/replay/playback-clock.js';

describe('the replay clock', () => {
  test('stands at 0, paused, until played', () => {
    const clock = createPlaybackClock({ durationS: 4 });
    expect([clock.timeAt(0), clock.timeAt(5000), clock.isPlaying(5000)]).toEqual([0, 0, false]);
  });

  test('runs at real time from where it was played, and pauses where it stands', () => {
    const clock = createPlaybackClock({ durationS: 4 });
    clock.play(1000);
    expect(clock.timeAt(2500)).toBeCloseTo(1.5, 12);
    expect(clock.isPlaying(2500)).toBe(true);
    clock.pause(2500);
    expect(clock.timeAt(9000)).toBeCloseTo(1.5, 12);
    clock.play(10_000);
    expect(clock.timeAt(10_500)).toBeCloseTo(2, 12);
  });

  test('stops exactly at the end, then plays again from the start', () => {
    const clock = createPlaybackClock({ durationS: 4 });
    clock.play(0);
    expect(clock.timeAt(60_000)).toBe(4);
    expect([clock.isPlaying(60_000), clock.isEnded(60_000)]).toEqual([false, true]);
    clock.play(60_000);
    expect(clock.timeAt(60_000)).toBe(0);
    expect(clock.timeAt(61_000)).toBeCloseTo(1, 12);
  });

  test('changes speed where it stands, without a jump', () => {
    const clock = createPlaybackClock({ durationS: 20 });
    clock.play(0);
    clock.setSpeed(4, 1000);
    expect(clock.timeAt(1000)).toBeCloseTo(1, 12);
    expect(clock.timeAt(2000)).toBeCloseTo(5, 12);
    clock.setSpeed(0.5, 2000);
    expect(clock.timeAt(4000)).toBeCloseTo(6, 12);
    expect(clock.speed).toBe(0.5);
  });

  test('seeks within the hole, playing or paused', () => {
    const clock = createPlaybackClock({ durationS: 4 });
    clock.seek(3, 100);
    expect(clock.timeAt(5000)).toBe(3);
    clock.seek(-2, 100);
    expect(clock.timeAt(100)).toBe(0);
    clock.seek(99, 100);
    expect(clock.isEnded(100)).toBe(true);
    clock.play(200);
    clock.seek(1, 300);
    expect(clock.timeAt(1300)).toBeCloseTo(2, 12);
  });

  test('offers 0.5x to 4x and refuses other speeds and durations', () => {
    expect(SPEEDS).toEqual([0.5, 1, 2, 4]);
    expect(() => createPlaybackClock({ durationS: 1, speed: 3 })).toThrow(/speed must be one of/);
    expect(() => createPlaybackClock({ durationS: NaN })).toThrow(/durationS/);
    expect(() => createPlaybackClock({ durationS: 1 }).setSpeed(8, 0)).toThrow(RangeError);
  });

  test('a hole without time never plays', () => {
    const clock = createPlaybackClock({ durationS: 0 });
    clock.play(0);
    expect([clock.isPlaying(10), clock.isEnded(10), clock.timeAt(10)]).toEqual([false, true, 0]);
  });
});
