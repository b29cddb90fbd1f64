/**
 * A request the game refuses: carries a stable protocol error code (shared/protocol.js
 * ERROR) and, where one field is at fault, its name. The socket layer turns it into an
 * `error` message; the connection stays open.
 */
export class GameError extends Error {
  /**
   * @param {string} code
   * @param {string} message
   * @param {{ field?: string, retryAfterMs?: number }} [details]
   */
  constructor(code, message, details = {}) {
    super(message);
    this.name = 'GameError';
    this.code = code;
    this.field = details.field;
    this.retryAfterMs = details.retryAfterMs;
  }
}
