/**
 * Where a room's accepted events go: its event log, one JSON object a line (JSONL), in
 * the order they were applied. `node tools/replay-room.js LOG.jsonl` rebuilds the room
 * from it. Two sinks here: in memory (tests, tools) and files in DATA_DIR/rooms/ (the
 * server with ROOM_LOGS=1); a store shared by processes would be a third.
 *
 * A log holds no secret: the match keeps only the hashes of reconnect tokens.
 */
import { createWriteStream, mkdirSync } from 'node:fs';
import { join } from 'node:path';

/**
 * @typedef {object} EventLog
 * @property {(event: Record<string, any>) => unknown} append  nothing, or a promise that
 *   settles once the event is stored (the room's effects wait for it: logged-effects.js)
 * @property {(event: Record<string, any>, sends: Send[]) => { logged: unknown, later: Send[] }}
 *   [appendSending]  an append that carries out, in the same step, what it can of the
 *   event's sends (a cluster's log: the sends to sockets on other processes ride on it, and
 *   Redis publishes them once the event is stored; stream-event-log.js); `later` is what is
 *   left, to send once `logged` settles
 * @property {() => boolean} [ready]  false while the log cannot take events (log-gate.js)
 * @property {boolean} [rebuildable]  another process can rebuild the room from this log (a
 *   cluster's stream): a room whose append failed hands itself over instead of closing
 * @property {() => void} [close]
 */

/**
 * A text for a connection (members.js).
 * @typedef {[import('./members.js').Connection, string]} Send
 */

/** @returns {EventLog & { lines: string[], text: () => string }} */
export function memoryEventLog() {
  /** @type {string[]} */
  const lines = [];
  return {
    lines,
    append: (event) => lines.push(JSON.stringify(event)),
    text: () => lines.map((line) => `${line}\n`).join(''),
  };
}

/**
 * One file per room, `<CODE>-<createdAt>.jsonl` (a code may be used again once its room
 * has ended), appended through a buffered stream: the game never waits for the disk. A
 * write error is logged once and the room plays on without its log.
 * @param {string} dir
 * @param {{ warn: Function }} [log]
 * @returns {(code: string, createdAt: number) => EventLog}
 */
export function fileEventLogs(dir, log) {
  let made = false;
  return (code, createdAt) => {
    if (!made) {
      mkdirSync(dir, { recursive: true });
      made = true;
    }
    const path = join(dir, `${code}-${createdAt}.jsonl`);
    const stream = createWriteStream(path, { flags: 'a' });
    let failed = false;
    stream.on('error', (err) => {
      if (!failed)
        log?.warn({ event: 'room_log_failed', room: code, path, err }, 'room log failed');
      failed = true;
    });
    return {
      append(event) {
        if (!failed) stream.write(`${JSON.stringify(event)}\n`);
      },
      close() {
        stream.end();
      },
    };
  };
}
