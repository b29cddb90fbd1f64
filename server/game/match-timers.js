/**
 * The Match's timers on the injected clock: `out` asks to set one under a key (setting it
 * again replaces it) or to cancel one; when one is due, its event is applied with the time
 * it fired (shared/game/match/effects.js), and never with a time before it was due: Node
 * fires a timer by its loop's cached monotonic time, which may be a few milliseconds behind
 * the wall clock, so `clock.now()` can read just short of the time the timer was set for,
 * and the Match would find it not yet due (a reload grace "not over" and nothing left to
 * end the hole).
 */
export class MatchTimers {
  /**
   * @param {import('./clock.js').Clock} clock
   * @param {(event: Record<string, any>) => void} fire  applies a due timer's event
   */
  constructor(clock, fire) {
    this.clock = clock;
    this.fire = fire;
    /** @type {Map<string, unknown>} */
    this.handles = new Map();
  }

  /**
   * @param {string} key
   * @param {number} at  server ms
   * @param {Record<string, any>} event  without `at`
   */
  set(key, at, event) {
    this.cancel(key);
    const handle = this.clock.setTimeout(
      () => {
        this.handles.delete(key);
        this.fire({ ...event, at: Math.max(at, this.clock.now()) });
      },
      Math.max(0, at - this.clock.now()),
    );
    this.handles.set(key, handle);
  }

  /** @param {string} key */
  cancel(key) {
    const handle = this.handles.get(key);
    if (handle === undefined) return;
    this.clock.clearTimeout(handle);
    this.handles.delete(key);
  }

  clear() {
    for (const handle of this.handles.values()) this.clock.clearTimeout(handle);
    this.handles.clear();
  }
}
