/**
 * A clock for tests: time stands still until `advance(ms)`, which runs every timer due
 * on the way in order, so minutes of game time take microseconds.
 */
export function createManualClock(start = 1_700_000_000_000, { earlyMs = 0 } = {}) {
  let now = start;
  let seq = 0;
  /** @type {Map<number, { at: number, fn: () => void, seq: number }>} */
  const timers = new Map();
  return {
    now: () => now,
    setTimeout(fn, ms) {
      const id = ++seq;
      timers.set(id, { at: now + Math.max(0, ms), fn, seq: id });
      return id;
    },
    clearTimeout(id) {
      timers.delete(id);
    },
    /** @param {number} ms */
    advance(ms) {
      const end = now + ms;
      for (;;) {
        let next = null;
        for (const [id, t] of timers) {
          if (
            t.at <= end &&
            (!next || t.at < next.t.at || (t.at === next.t.at && t.seq < next.t.seq))
          ) {
            next = { id, t };
          }
        }
        if (!next) break;
        timers.delete(next.id);
        // earlyMs: like Node, where a timer may fire while the wall clock still reads a
        // millisecond before its time.
        now = next.t.at - earlyMs;
        next.t.fn();
        now = next.t.at;
      }
      now = end;
    },
    get pending() {
      return timers.size;
    },
  };
}
