/**
 * A player's connection as the room's owner sees it when the player's socket is on another
 * process (the edge): what the room sends goes back through the relay, and the edge sends
 * on the socket. It stands where a socket's Connection stands (members.js), so a room does
 * not know which of its members sit on other processes.
 */
export class RemoteConnection {
  /**
   * @param {object} options
   * @param {string} options.edge  the node that holds the socket
   * @param {string} options.id    the connection's id, given by the edge
   * @param {string} options.ip
   * @param {string | null} options.origin
   * @param {(edge: string, item: any[], text?: string) => void} options.send  the relay's
   * @param {(conn: RemoteConnection) => void} options.onClose
   */
  constructor({ edge, id, ip, origin, send, onClose }) {
    this.edge = edge;
    this.id = id;
    this.ip = ip;
    this.origin = origin;
    this.relaySend = send;
    this.onClose = onClose;
    /** Marks a connection whose edge has already applied the edge's limits. */
    this.remote = true;
    /** @type {import('../game/room.js').Room | null} */
    this.room = null;
    /** @type {Promise<void> | null} */
    this.pending = null;
    /** @type {null} */
    this.relay = null;
    this.closed = false;
  }

  /** @param {string} text */
  send(text) {
    if (!this.closed) this.relaySend(this.edge, ['out', this.id], text);
  }

  /**
   * @param {number} code
   * @param {string} reason
   */
  close(code, reason) {
    if (this.closed) return;
    this.closed = true;
    this.relaySend(this.edge, ['close', this.id, code, reason]);
    this.onClose(this);
  }

  /** The socket on the edge is gone (closed there, or the edge died). */
  gone() {
    if (this.closed) return;
    this.closed = true;
    const room = this.room;
    this.room = null;
    room?.disconnect(this);
    this.onClose(this);
  }
}
