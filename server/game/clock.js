/**
 * Time as rooms see it: injected so that tests run minutes of game time in milliseconds.
 * @typedef {object} Clock
 * @property {() => number} now  milliseconds since the Unix epoch
 * @property {(fn: () => void, ms: number) => unknown} setTimeout
 * @property {(handle: unknown) => void} clearTimeout
 */

/** @type {Clock} */
export const systemClock = Object.freeze({
  now: () => Date.now(),
  setTimeout: (fn, ms) => {
    const handle = setTimeout(fn, ms);
    // Game timers never keep the process alive on their own; the sockets do.
    handle.unref();
    return handle;
  },
  clearTimeout: (handle) => clearTimeout(/** @type {NodeJS.Timeout} */ (handle)),
});
