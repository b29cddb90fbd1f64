/**
 * One client socket as the game sees it: `send(text)` and `close(code, reason)`, with the
 * limits a public server needs applied at the edge:
 *  - flooding: more than LIMITS.maxMessagesPerS messages in a second closes with 4008, by
 *    when they arrived (at the latest, the socket's previous read), so a stall of the
 *    server never closes a client that kept to the limit (rate-limit.js SlidingWindow);
 *  - slow readers: when the bytes queued for the socket (ws `bufferedAmount`) pass the
 *    limit, the connection is closed with 4009 instead of growing memory without bound;
 *    the player's seat is kept and `resume` brings a fresh snapshot;
 *  - heartbeat: a peer that has not answered the previous ping is terminated.
 */
import WebSocket from 'ws';
import { CLOSE } from '../../shared/protocol.js';
import { SlidingWindow, TokenBucket } from './rate-limit.js';

/** A closing socket that does not finish its close handshake in this time is destroyed. */
const CLOSE_TIMEOUT_MS = 2000;

/**
 * The last text sent and its UTF-8 bytes. A room broadcasts one text to each of its members
 * in turn, so the text is encoded once per broadcast instead of once per recipient (ws would
 * measure and encode a string for every socket; a hole's world is tens of kilobytes).
 */
let lastText = '';
let lastBytes = Buffer.alloc(0);
const TEXT_FRAME = Object.freeze({ binary: false });

export class Connection {
  /**
   * @param {WebSocket} ws
   * @param {object} options
   * @param {string} options.ip
   * @param {string | null} options.origin   scheme://host the client reached us at
   * @param {number} options.maxMessagesPerS
   * @param {number} options.slowReaderBytes
   * @param {number} options.syncBurst        `sync` messages at once
   * @param {number} options.syncIntervalMs   then one per this long (0 = no limit)
   * @param {() => number} options.now
   * @param {(conn: Connection, reason: string) => void} options.onLimit  flood or slow reader
   */
  constructor(ws, options) {
    this.ws = ws;
    this.ip = options.ip;
    this.origin = options.origin;
    this.slowReaderBytes = options.slowReaderBytes;
    this.onLimit = options.onLimit;
    // Never more than N messages in any one second.
    this.messages = new SlidingWindow({
      limit: options.maxMessagesPerS,
      windowMs: 1000,
      now: options.now,
    });
    // A snapshot may carry a megabyte of hole: `sync` is cheap to ask for, dear to answer.
    this.syncs =
      options.syncIntervalMs > 0
        ? new TokenBucket({
            capacity: options.syncBurst,
            refillPerS: 1000 / options.syncIntervalMs,
            now: options.now,
          })
        : null;
    this.now = options.now;
    /** When the socket was last read: every message read later arrived after it. */
    this.readAt = options.now();
    /** When the chunk being handled now was read (it becomes readAt once handled). */
    this.chunkAt = this.readAt;
    /** @type {import('../game/room.js').Room | null} */
    this.room = null;
    this.alive = true;
    this.closing = false;
    /** Messages are handled one after another, even when one waits for storage. */
    this.queue = Promise.resolve();
  }

  /** @param {string} text  one encoded message */
  send(text) {
    if (this.closing || this.ws.readyState !== WebSocket.OPEN) return;
    if (this.ws.bufferedAmount > this.slowReaderBytes) {
      this.onLimit(this, 'slow_reader');
      this.close(CLOSE.SLOW_READER, 'slow reader: resume to resync');
      return;
    }
    if (text !== lastText) {
      lastText = text;
      lastBytes = Buffer.from(text, 'utf8');
    }
    this.ws.send(lastBytes, TEXT_FRAME);
  }

  /**
   * @param {number} code
   * @param {string} reason
   */
  close(code, reason) {
    if (this.closing) return;
    this.closing = true;
    if (this.ws.readyState === WebSocket.OPEN || this.ws.readyState === WebSocket.CONNECTING) {
      this.ws.close(code, reason);
    }
    // A peer that never reads never sees the close frame either.
    const force = setTimeout(() => this.ws.terminate(), CLOSE_TIMEOUT_MS);
    force.unref();
    this.ws.once('close', () => clearTimeout(force));
  }

  /**
   * The socket delivered a chunk of bytes, read from the kernel just now: messages in later
   * chunks arrived after this moment. Taken when the chunk arrives, not once its messages
   * are handled: the process may stall while it handles them (a stop, a long collection,
   * the machine's other work), and messages that arrive meanwhile must not look newer.
   */
  chunkRead() {
    this.chunkAt = this.now();
  }

  /** The chunk's messages have been handled: the next chunk's arrived after it was read. */
  chunkHandled() {
    this.readAt = this.chunkAt;
  }

  /** Counts one incoming message; false (and the connection closing) when it floods. */
  admit() {
    if (this.closing) return false;
    if (this.messages.take(this.readAt)) return true;
    this.onLimit(this, 'flooding');
    this.close(CLOSE.FLOODING, 'flooding');
    return false;
  }

  /**
   * Counts one `sync`: 0 when it may be answered, else the milliseconds until one may.
   * @returns {number}
   */
  takeSync() {
    if (!this.syncs || this.syncs.take()) return 0;
    return this.syncs.retryAfterMs();
  }

  /** One heartbeat tick: false when the previous ping went unanswered. */
  heartbeat() {
    if (!this.alive) {
      this.ws.terminate();
      return false;
    }
    this.alive = false;
    try {
      this.ws.ping();
    } catch {
      this.ws.terminate();
      return false;
    }
    return true;
  }
}
