/**
 * A room with no connection ends after a while: the timer starts when the last connection
 * goes and stops when one comes, on the room's injected clock.
 */
export class EmptyTimer {
  /**
   * @param {import('./clock.js').Clock} clock
   * @param {number} ttlMs
   * @param {() => void} onExpired
   */
  constructor(clock, ttlMs, onExpired) {
    this.clock = clock;
    this.ttlMs = ttlMs;
    this.onExpired = onExpired;
    /** @type {unknown} */
    this.handle = null;
  }

  /** @param {boolean} empty  whether the room has no connection now */
  update(empty) {
    if (!empty) this.stop();
    else if (!this.handle) {
      this.handle = this.clock.setTimeout(() => {
        this.handle = null;
        this.onExpired();
      }, this.ttlMs);
    }
  }

  stop() {
    if (this.handle) this.clock.clearTimeout(this.handle);
    this.handle = null;
  }
}
