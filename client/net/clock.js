/**
 * The server's clock seen from the browser (pure). The server stamps `serverTime` when
 * it answers; assuming the answer took half the round trip, the server's clock at local
 * time `receivedAtMs` is serverTime + rtt / 2.
 *
 * @param {number} sentAtMs      local Date.now() when the request went out
 * @param {number} receivedAtMs  local Date.now() when the answer came
 * @param {number} serverTimeMs  the server's clock in the answer
 * @returns {number} server time minus local time, in ms
 */
export function clockOffsetMs(sentAtMs, receivedAtMs, serverTimeMs) {
  const rtt = Math.max(0, receivedAtMs - sentAtMs);
  return serverTimeMs + rtt / 2 - receivedAtMs;
}

/**
 * Seconds left until `deadlineMs` (server clock), rounded up, never negative.
 * @param {number} deadlineMs
 * @param {number} serverNowMs
 */
export function secondsLeft(deadlineMs, serverNowMs) {
  return Math.max(0, Math.ceil((deadlineMs - serverNowMs) / 1000));
}

/**
 * A countdown as m:ss.
 * @param {number} seconds
 */
export function formatCountdown(seconds) {
  const s = Math.max(0, Math.floor(seconds));
  return `${Math.floor(s / 60)}:${String(s % 60).padStart(2, '0')}`;
}
