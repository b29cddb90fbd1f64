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
  return restore(events, after).state;
}

/**
 * A room rebuilt with the timers it was waiting for: the ones its events set and neither
 * cancelled, replaced nor fired (a fired timer's event is in the log: its `event` with the
 * time it fired), so that whoever rebuilds the room sets them again.
 * @param {Array<Record<string, any>>} events
 * @param {(state: import('./state.js').MatchState, index: number) => void} [after]
 * @returns {{ state: import('./state.js').MatchState,
 *   timers: Array<{ key: string, at: number, event: Record<string, any> }> }}
 */
export function restore(events, after) {
  if (events.length === 0) throw new RebuildError(0, 'the log is empty: a room starts with create');
  /** @type {Map<string, { key: string, at: number, event: Record<string, any>, text: string }>} */
  const timers = new Map();
  /** @type {any} */
  let state = null;
  events.forEach((event, index) => {
    if (index === 0 && event?.type !== 'create') {
      throw new RebuildError(
        0,
        `a room's log starts with create, not ${JSON.stringify(event?.type)}`,
      );
    }
    if (index > 0 && event && typeof event === 'object') {
      /** @type {string | null} the event as a timer sets it: without its time */
      let text = null;
      for (const [key, timer] of timers) {
        if (timer.event.type !== event.type) continue; // most events are no timer's
        text ??= JSON.stringify({ ...event, at: undefined });
        if (timer.text === text) {
          timers.delete(key);
          break;
        }
      }
    }
    let out;
    try {
      ({ state, out } = apply(state, event));
    } catch (err) {
      const e = /** @type {any} */ (err);
      if (!e?.code) throw err;
      throw new RebuildError(index, `${event.type} does not apply: ${e.code}: ${e.message}`);
    }
    for (const effect of out) {
      if (effect.kind === 'timer') {
        const { key, at, event: due } = effect;
        timers.set(key, { key, at, event: due, text: JSON.stringify({ ...due, at: undefined }) });
      } else if (effect.kind === 'cancel') timers.delete(effect.key);
    }
    after?.(state, index);
  });
  return { state, timers: [...timers.values()].map(({ key, at, event }) => ({ key, at, event })) };
}
