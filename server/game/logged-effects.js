/**
 * An event's effects wait for its log: a room carries out what an event asks (messages,
 * timers, a seat's connection attached or detached) only once the event is in the room's
 * event log, and in the order the events were applied. With a log that appends at once
 * (memory, files: `append` returns nothing) every effect runs at once, as if this were not
 * here; with one that answers later (Redis: a promise) the effects queue behind it.
 *
 * When an append fails, the event was applied but never logged: no one hears of it, and
 * `onLost` ends the room (its log, without that event, is what a rebuild starts from).
 */
export class LoggedEffects {
  /** @param {(err: unknown) => void} onLost */
  constructor(onLost) {
    this.onLost = onLost;
    /** @type {Promise<void> | null} the last queued work, while any is waiting */
    this.tail = null;
    this.waiting = 0;
    this.lost = false;
  }

  /**
   * Runs `work` once `logged` (what the log's append returned) has settled, after every
   * work queued before it; at once when nothing waits and the append was synchronous.
   * @param {unknown} logged
   * @param {() => void} work
   */
  after(logged, work) {
    const later = typeof (/** @type {any} */ (logged)?.then) === 'function';
    // Its outcome is taken now, whether the work before it has run or not: an append that
    // fails while an earlier one still waits must not be a rejection nobody handles (it
    // would end the process), and one made after the room is lost neither.
    const outcome = later
      ? Promise.resolve(logged).then(
          () => null,
          (err) => ({ err }),
        )
      : null;
    if (this.lost) return;
    if (!later && this.waiting === 0) {
      work();
      return;
    }
    this.waiting += 1;
    const previous = this.tail ?? Promise.resolve();
    this.tail = previous
      .then(() => outcome)
      .then((failed) => {
        if (this.lost) return;
        if (failed) {
          this.lost = true;
          this.onLost(failed.err);
          return;
        }
        try {
          work();
        } catch (err) {
          // An effect that cannot be carried out leaves the room in no known state.
          this.lost = true;
          this.onLost(err);
        }
      })
      .finally(() => {
        this.waiting -= 1;
        if (this.waiting === 0) this.tail = null;
      });
  }

  /** Nothing waits (an event's effects would run at once, were its log synchronous). */
  get settled() {
    return this.waiting === 0 && !this.lost;
  }

  /** Settles once every queued work has run (tests, shutdown). */
  async idle() {
    while (this.tail) await this.tail;
  }
}
