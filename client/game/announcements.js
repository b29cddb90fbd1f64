/**
 * Which of the server's `announcement` messages a player is shown, in which words and with
 * what weight (pure). The words are the game's (shared/game/announcements.js, the same
 * function the server wrote `text` with), so a browser and a bot read the same sentence;
 * the big scores of shared/game (an ace, an albatross, an eagle …) get the big treatment.
 */
import { ANNOUNCE, announcementText } from '@shared/game/announcements.js';
import { isBigScore } from './results.js';

/** How long an announcement stays on screen, in ms: long enough to read a name twice. */
export const ANNOUNCEMENT_MS = 6000;
/** A big moment stays a little longer. */
export const BIG_ANNOUNCEMENT_MS = 9000;

/**
 * @typedef {object} ShownAnnouncement
 * @property {string} kind      ANNOUNCE
 * @property {string} playerId
 * @property {string} text      the sentence, naming the player
 * @property {boolean} big      a big score (BIG_SCORES)
 * @property {number} durationMs
 */

/**
 * @param {any} msg  an `announcement` message (docs/protocol.md)
 * @param {string | null} myId  the local player or spectator
 * @returns {ShownAnnouncement | null}  null when it is no news to this player
 */
export function shownAnnouncement(msg, myId) {
  if (!msg || typeof msg.kind !== 'string' || typeof msg.name !== 'string') return null;
  // Your own connection coming and going is the connection banner's to tell ("Reconnecting…",
  // "Rejoining room …"); the others are told of it by name.
  if (msg.playerId === myId && (msg.kind === ANNOUNCE.DISCONNECTED || msg.kind === ANNOUNCE.BACK)) {
    return null;
  }
  const text = typeof msg.text === 'string' && msg.text ? msg.text : announcementText(msg);
  const big = msg.kind === ANNOUNCE.HOLED && isBigScore(msg.score);
  return {
    kind: msg.kind,
    playerId: String(msg.playerId ?? ''),
    text,
    big,
    durationMs: big ? BIG_ANNOUNCEMENT_MS : ANNOUNCEMENT_MS,
  };
}
