/**
 * Clients' replay reports (`desync`): the server's hash of each recent shot's end, and who
 * has reported it, so a disagreeing replay is counted once per connection and shot. Not
 * part of the game (nothing it holds changes a rule), so it lives in the shell.
 */
import { ERROR } from '../../shared/protocol.js';
import { GameError } from '../../shared/game/game-error.js';

/** How many finished shots are remembered. */
export const RECENT_SHOTS = 256;

export class ReplayReports {
  /**
   * @param {{ replayMismatch: () => void }} metrics
   * @param {{ warn: Function } | undefined} log
   * @param {string} room  the room's code, for the log
   */
  constructor(metrics, log, room) {
    this.metrics = metrics;
    this.log = log;
    this.room = room;
    /** @type {Map<number, { hash: string | null, reported: Set<unknown> }>} */
    this.shots = new Map();
  }

  /**
   * A shot's result was announced (shotResult).
   * @param {number} shotId
   * @param {string | null} hash
   */
  remember(shotId, hash) {
    this.shots.set(shotId, { hash, reported: new Set() });
    if (this.shots.size > RECENT_SHOTS) {
      this.shots.delete(/** @type {number} */ (this.shots.keys().next().value));
    }
  }

  /**
   * A client's replay disagreed: count it once per connection and shot, if it really does.
   * A shot still rolling has no result to disagree with yet: UNKNOWN_SHOT.
   * @param {unknown} conn
   * @param {number} shotId
   * @param {string} hash
   */
  report(conn, shotId, hash) {
    const known = this.shots.get(shotId);
    if (!known) {
      throw new GameError(ERROR.UNKNOWN_SHOT, `shot ${shotId} has no result yet or is not known`);
    }
    if (known.reported.has(conn) || known.hash === hash) return;
    known.reported.add(conn);
    this.metrics.replayMismatch();
    this.log?.warn(
      { event: 'replay_mismatch', room: this.room, shotId, server: known.hash, client: hash },
      'client replay disagreed',
    );
  }
}
