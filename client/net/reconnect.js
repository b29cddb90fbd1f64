/**
 * When to try again after a dropped connection (pure): exponential back-off from 250 ms,
 * doubling up to 4 s, with up to 20 % jitter so that a room full of players whose Wi-Fi
 * blinked does not knock on the server in the same millisecond.
 *
 * @param {number} attempt  0 for the first retry
 * @param {number} [random] a number in [0, 1), Math.random() by default
 */
export function reconnectDelayMs(attempt, random = Math.random()) {
  const base = Math.min(4000, 250 * 2 ** Math.max(0, Math.min(attempt, 10)));
  return Math.round(base * (1 + 0.2 * random));
}

/** Close codes after which reconnecting would be wrong (docs/protocol.md, close codes). */
export const FINAL_CLOSE_CODES = Object.freeze({
  1000: 'left',
  4003: 'refused',
  4010: 'replaced',
  4011: 'room-closed',
});

/**
 * Whether to reconnect after a close, given its code.
 * @param {number} code
 */
export function shouldReconnect(code) {
  return !(code in FINAL_CLOSE_CODES);
}
