/**
 * A room rebuilt from its event log: its events applied in order from its `create`, with
 * nothing but the Match. Whoever holds a log uses it: tools/replay-room.js for a file, a
 * cluster process taking over a room whose owner died (server/cluster/), the tests.
 */
import { apply } from './index.js';

/** A log that does not rebuild a room: `index` is the failing event's place, from 0. */
export class RebuildError extends Error {
  /**
   * @param {number} index
   * @param {string} message
   */
  constructor(index, message) {
    super(message);
    this.index = index;
  }
}

/**
 * @param {Array<Record<string, any>>} events
 * @param {(state: import('./state.js').MatchState, index: number) => void} [after]  called
 *   after each event, with the state it made
 * @returns {import('./state.js').MatchState}
 */
export function rebuild(events, after) {
  if (events.length === 0) throw new RebuildError(0, 'the log is empty: a room starts with create');
  /** @type {any} */
  let state = null;
  events.forEach((event, index) => {
    if (index === 0 && event?.type !== 'create') {
      throw new RebuildError(
        0,
        `a room's log starts with create, not ${JSON.stringify(event?.type)}`,
      );
    }
    try {
      state = apply(state, event).state;
    } catch (err) {
      const e = /** @type {any} */ (err);
      if (!e?.code) throw err;
      throw new RebuildError(index, `${event.type} does not apply: ${e.code}: ${e.message}`);
    }
    after?.(state, index);
  });
  return state;
}
