/**
 * What applying one event asks the world to do: the `out` list of `apply`. Three kinds:
 *
 *   { kind: 'send', to: 'all' | memberId, except?: memberId, reply?: true, message }
 *       a server message (docs/protocol.md) to every member, or to one. `reply` marks the
 *       direct answer to the member whose event this is (welcome, left): the shell adds
 *       what only it knows (the request's `ref`, the reconnect token in `welcome`).
 *   { kind: 'timer', key, at, event }
 *       when the clock reaches `at` (server ms), apply `event` with its `at` set to the
 *       time it fires. Setting a key again replaces the earlier timer.
 *   { kind: 'cancel', key }
 *       the timer with this key, if any, is not to fire.
 *   { kind: 'replay', replay, at, index, identities }
 *       hole `index` has ended at `at`: its replay (shared/game/replay/replay.js) is to be
 *       kept, and its finishes counted for the records under the players' identity hashes
 *       (kept out of the replay, which anyone may fetch); the shell then applies `holeKept`.
 *
 * Hole views in messages carry no `world`: the shell splices in the hole's world, which it
 * encodes once per level (server/game/message-text.js).
 */

/**
 * @typedef {{ kind: 'send', to: string, except?: string, reply?: boolean, message: Record<string, any> } |
 *   { kind: 'timer', key: string, at: number, event: Record<string, any> } |
 *   { kind: 'cancel', key: string } |
 *   { kind: 'replay', replay: import('../replay/replay.js').HoleReplay, at: number,
 *     index: number, identities: Record<string, string | null> }} Effect
 */

export class Effects {
  constructor() {
    /** @type {Effect[]} */
    this.out = [];
  }

  /**
   * @param {Record<string, any>} message
   * @param {string} [except]  a member id left out
   */
  broadcast(message, except) {
    this.out.push(
      except === undefined
        ? { kind: 'send', to: 'all', message }
        : { kind: 'send', to: 'all', except, message },
    );
  }

  /**
   * The direct answer to the member whose event is being applied.
   * @param {string} memberId
   * @param {Record<string, any>} message
   */
  reply(memberId, message) {
    this.out.push({ kind: 'send', to: memberId, reply: true, message });
  }

  /**
   * @param {string} key
   * @param {number} at
   * @param {Record<string, any>} event  without `at`
   */
  timer(key, at, event) {
    this.out.push({ kind: 'timer', key, at, event });
  }

  /** @param {string} key */
  cancel(key) {
    this.out.push({ kind: 'cancel', key });
  }

  /**
   * A hole has ended: its replay is to be kept (the shell stores it), and its finishes
   * counted for the records, at the hole's end, under each player's identity.
   * @param {import('../replay/replay.js').HoleReplay} replay
   * @param {{ at: number, index: number, identities: Record<string, string | null> }} hole
   *   its end (server ms), its index in the course, each player's identity hash
   */
  replay(replay, { at, index, identities }) {
    this.out.push({ kind: 'replay', replay, at, index, identities });
  }
}

/** Timer keys, one per thing that can be due. */
export const TIMER = Object.freeze({
  shot: (/** @type {string} */ playerId) => `shot:${playerId}`,
  expiry: (/** @type {string} */ playerId) => `expiry:${playerId}`,
  handover: (/** @type {string} */ playerId) => `handover:${playerId}`,
  grace: (/** @type {string} */ playerId) => `grace:${playerId}`,
  TURN: 'turn',
  HOLE_DEADLINE: 'holeDeadline',
  NEXT_HOLE: 'nextHole',
});
