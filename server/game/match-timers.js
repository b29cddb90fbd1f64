/**
 * The Match's timers on the injected clock: `out` asks to set one under a key (setting it
 * again replaces it) or to cancel one; when one is due, its event is applied with the time
 * it fired (shared/game/match/effects.js).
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
        this.fire({ ...event, at: this.clock.now() });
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
