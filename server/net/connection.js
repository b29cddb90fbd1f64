/**
 * One client socket as the game sees it: `send(text)` and `close(code, reason)`, with the
 * limits a public server needs applied at the edge:
 *  - flooding: more than LIMITS.maxMessagesPerS messages in a second closes with 4008, by
 *    when they arrived (proved bounds, see chunkRead), so a stall of the server never
 *    closes a client that kept to the limit (rate-limit.js SlidingWindow);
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
 * What Node asks the kernel for in one read of a TCP socket (libuv's 64 KiB): a shorter chunk
 * means the read emptied the socket's receive queue.
 */
export const READ_BYTES = 64 * 1024;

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
   * @param {number} [options.openedAt]  a time before the upgrade was answered (default: now)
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
    // The arrival bounds (see chunkRead). The client cannot send before the upgrade is
    // answered, and every read from now on comes after this constructor has run.
    /** The earliest the messages of the chunk being handled can have arrived. */
    this.bound = options.openedAt ?? options.now();
    /** The same for the next chunk. */
    this.nextBound = this.bound;
    /** When the last chunk was handled (the next read of the socket comes after it). */
    this.handledAt = options.now();
    /** @type {import('../game/room.js').Room | null} */
    this.room = null;
    /** In a cluster, while this socket's room is on another node (cluster-node.js). */
    /** @type {{ node: string, id: string } | null} */
    this.relay = null;
    /** In a cluster, what takes this socket's seat back when its room moves. */
    /** @type {Record<string, any> | null} */
    this.seat = null;
    /** @type {'join' | 'reseat' | null} the owner's answer awaited (cluster-node.js) */
    this.awaiting = null;
    /** A `leave` sent while the seat was being taken back: carried out once it is. */
    /** @type {Record<string, any> | null} */
    this.leaveAfterReseat = null;
    /** Since when a join or resume has been looked up again (0: it is not). */
    this.movedSince = 0;
    /** False here; true for a member relayed from another node (remote-connection.js). */
    this.remote = false;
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

  /** Whether the socket is closing or closed (by either side). */
  get closed() {
    return this.closing || this.ws.readyState >= WebSocket.CLOSING;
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
   * The socket delivered a chunk of `bytes` (before ws parses it). The earliest its messages
   * can have arrived, proved from what JavaScript can see: chunks are handled one after the
   * other, each read of the kernel's queue coming after the previous chunk was handled.
   * When read k emptied the queue (a chunk shorter than READ_BYTES), what chunk k + 1
   * holds came after that read, so after chunk k − 1 was handled. A time taken when a chunk
   * arrives is no bound for the next one: the process may stop between the kernel's read
   * and this call (a stop, a long collection), while the next chunk's messages arrive. After
   * a full read the bound stays where it was: the queue may still hold older bytes.
   * @param {number} bytes
   */
  chunkRead(bytes) {
    this.bound = this.nextBound;
    if (bytes < READ_BYTES) this.nextBound = this.handledAt;
  }

  /** The chunk's messages have been handled. */
  chunkHandled() {
    this.handledAt = this.now();
  }

  /** Counts one incoming message; false (and the connection closing) when it floods. */
  admit() {
    if (this.closing) return false;
    if (this.messages.take(this.bound)) return true;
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
