/**
 * Reconnect tokens: `CODE.secret`, where the secret is 24 random bytes (192 bits a guesser
 * would have to find) and the code lets the registry find the room without an index. Only
 * the token's SHA-256 enters the match state and its event log, so a log (or a store
 * holding it) never holds a token that takes a seat.
 */
import { createHash, randomBytes } from 'node:crypto';

/** @returns {string} */
export const newSecret = () => randomBytes(24).toString('base64url');

/**
 * @param {string} token
 * @returns {string}
 */
export const hashToken = (token) => createHash('sha256').update(token).digest('base64url');
