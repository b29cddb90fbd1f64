import { MatchTimers } from '../../../server/game/match-timers.js';

/**
 * A clock like Node's: a timer may fire while the wall clock still reads a millisecond
 * before the time it was set for (timers run on the loop's cached monotonic time).
 */
function earlyClock() {
  let now = 1000;
  const pending = [];
  return {
    now: () => now,
    setTimeout(fn, ms) {
      const timer = { at: now + ms, fn };
      pending.push(timer);
      return timer;
    },
    clearTimeout(timer) {
      pending.splice(pending.indexOf(timer), 1);
    },
    /** Fires every timer due by `to`, each with the clock 1 ms short of its time. */
    runUntil(to) {
      for (const timer of pending.splice(0).sort((a, b) => a.at - b.at)) {
        now = timer.at - 1;
        timer.fn();
      }
      now = to;
    },
  };
}

describe('MatchTimers', () => {
  test('a timer that fires early still carries the time it was due, never before', () => {
    const clock = earlyClock();
    const fired = [];
    const timers = new MatchTimers(clock, (event) => fired.push(event));
    timers.set('grace:p2', 11_000, { type: 'resumeGraceEnd', playerId: 'p2' });
    clock.runUntil(20_000);
    expect(fired).toEqual([{ type: 'resumeGraceEnd', playerId: 'p2', at: 11_000 }]);
  });

  test('setting a key again replaces its timer; a cancelled one never fires', () => {
    const clock = earlyClock();
    const fired = [];
    const timers = new MatchTimers(clock, (event) => fired.push(event.type));
    timers.set('turn', 2000, { type: 'first' });
    timers.set('turn', 3000, { type: 'second' });
    timers.set('hole', 4000, { type: 'cancelled' });
    timers.cancel('hole');
    clock.runUntil(10_000);
    expect(fired).toEqual(['second']);
  });
});
