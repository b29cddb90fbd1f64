/**
 * A room while its event log cannot take events (Redis away: the log's `ready()` is false):
 * what a player asks (join, resume, configure, start, shot, leave) is refused with
 * SERVICE_UNAVAILABLE, never applied without being logged; what cannot be refused (a timer
 * firing, a connection dropping) is held, in order, and applied once the log is back, so the
 * game goes on where it stood. A log without `ready` (memory, files) is always ready.
 *
 * Such an event the Match refuses (a timer gone stale) is reported to `onFailed`, not thrown:
 * nobody sent it to hear why.
 */
import { ERROR } from '../../shared/protocol.js';
import { GameError } from '../../shared/game/game-error.js';

/** How often a room holding events looks whether its log is back. */
export const RETRY_MS = 250;

export class LogGate {
  /**
   * @param {{ ready?: () => boolean } | null} log
   * @param {import('./clock.js').Clock} clock
   * @param {(event: Record<string, any>) => void} run  applies an event that was held
   */
  constructor(log, clock, run) {
    this.log = log;
    this.clock = clock;
    this.run = run;
    /** @type {Record<string, any>[]} */
    this.held = [];
    /** @type {unknown} */
    this.retry = null;
    /** @type {(err: unknown, event: Record<string, any>) => void} */
    this.onFailed = () => {};
  }

  get open() {
    return this.held.length === 0 && (this.log?.ready?.() ?? true);
  }

  /** Refuses a player's request while the log is away (or events wait for it). */
  check() {
    if (!this.open) {
      throw new GameError(
        ERROR.SERVICE_UNAVAILABLE,
        "the game's log is unavailable for a moment: try again shortly",
      );
    }
  }

  /**
   * Applies an event that cannot be refused now, or holds it until the log is back.
   * @param {Record<string, any>} event
   */
  submit(event) {
    if (this.open) this.#apply(event);
    else {
      this.held.push(event);
      this.#wait();
    }
  }

  /** @param {Record<string, any>} event */
  #apply(event) {
    try {
      this.run(event);
    } catch (err) {
      this.onFailed(err, event);
    }
  }

  #wait() {
    if (this.retry) return;
    this.retry = this.clock.setTimeout(() => {
      this.retry = null;
      if (!(this.log?.ready?.() ?? true)) {
        this.#wait();
        return;
      }
      for (const event of this.held.splice(0)) this.#apply(event);
    }, RETRY_MS);
  }

  stop() {
    if (this.retry) this.clock.clearTimeout(this.retry);
    this.retry = null;
    this.held.length = 0;
  }
}
