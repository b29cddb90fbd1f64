/**
 * Which connection is which member of a room: a member id of the Match (`p1` for a seat,
 * `s1` for a spectator) for every attached connection, and back. A seat has at most one
 * connection; resuming it on another replaces the first.
 *
 * A connection attached by a join or resume hears nothing until its welcome is sent
 * (`welcomed`): with an event log that answers later, the broadcasts of events applied
 * before its join are still on their way, and its welcome already holds what they say.
 *
 * A connection is anything with `send(text)` and `close(code, reason)`: the socket layer's
 * (server/net/connection.js), or a test's.
 * @typedef {object} Connection
 * @property {(text: string) => void} send
 * @property {(code: number, reason: string) => void} close
 */

/**
 * A text sent on its connection at once.
 * @param {Connection} conn
 * @param {string} text
 */
export const sendNow = (conn, text) => conn.send(text);

export class Members {
  constructor() {
    /** @type {Map<Connection, string>} */
    this.ids = new Map();
    /** @type {Map<string, Connection>} */
    this.conns = new Map();
    /** @type {Set<Connection>} attached, not yet welcomed */
    this.waiting = new Set();
  }

  get size() {
    return this.ids.size;
  }

  /** @param {string} id  whether a member has a connection */
  has(id) {
    return this.conns.has(id);
  }

  /** @param {Connection} conn */
  idOf(conn) {
    return this.ids.get(conn);
  }

  /**
   * @param {Connection} conn
   * @param {string} id
   * @returns {Connection | null}  the connection this one replaces, if any
   */
  attach(conn, id) {
    const previous = this.conns.get(id);
    const replaced = previous && previous !== conn ? previous : null;
    if (replaced) this.detach(replaced);
    this.ids.set(conn, id);
    this.conns.set(id, conn);
    this.waiting.add(conn);
    return replaced;
  }

  /** @param {Connection} conn  its welcome is being sent: from now on it hears everything */
  welcomed(conn) {
    this.waiting.delete(conn);
  }

  /** @param {Connection} conn */
  detach(conn) {
    const id = this.ids.get(conn);
    this.ids.delete(conn);
    this.waiting.delete(conn);
    if (id !== undefined && this.conns.get(id) === conn) this.conns.delete(id);
  }

  /**
   * The same text to every attached connection, but the member `except`'s.
   * @param {string} text
   * @param {string} [except]
   * @param {(conn: Connection, text: string) => void} [send]  how (at once by default)
   */
  sendAll(text, except, send = sendNow) {
    const skip = except === undefined ? undefined : this.conns.get(except);
    for (const conn of this.ids.keys()) {
      if (conn !== skip && !this.waiting.has(conn)) send(conn, text);
    }
  }

  /**
   * @param {number} code
   * @param {string} reason
   */
  closeAll(code, reason) {
    for (const conn of this.ids.keys()) conn.close(code, reason);
    this.ids.clear();
    this.conns.clear();
    this.waiting.clear();
  }
}
