/**
 * Edit tokens: what lets the browser that uploaded a level replace or delete it. An upload
 * makes one (32 random bytes, base64url: shared/protocol.js EDIT_TOKEN_PATTERN) and answers
 * it once; the server keeps only its SHA-256, so a copy of the data directory or of Redis
 * edits nothing. A token is checked by hashing it and comparing the two hashes in constant
 * time, so the time an answer takes says nothing about how much of the hash a guess matched.
 */
import { createHash, randomBytes, timingSafeEqual } from 'node:crypto';
import { API_ERROR, EDIT_TOKEN_PATTERN } from '../../shared/protocol.js';

/** A new edit token. */
export const newEditToken = () => randomBytes(32).toString('base64url');

/**
 * What is stored of a token: its SHA-256, hex.
 * @param {string} token
 */
export const hashEditToken = (token) => createHash('sha256').update(token, 'utf8').digest('hex');

/**
 * Why `token` may not edit a level whose stored hash is `hash`, or null when it may.
 * @param {string | null} token  as the request gave it (null: none)
 * @param {string | null} hash   the level's (null: it has no token, as uploads from before
 *   tokens existed)
 * @param {string} levelId       for the message
 * @returns {{ code: string, message: string } | null}
 */
export function editRefusal(token, hash, levelId) {
  if (token === null || token === '') {
    return {
      code: API_ERROR.EDIT_TOKEN_MISSING,
      message: `replacing or deleting level "${levelId}" needs its edit token (Authorization: Bearer TOKEN), which its upload answered`,
    };
  }
  if (hash === null) {
    return {
      code: API_ERROR.EDIT_TOKEN_WRONG,
      message: `level "${levelId}" was uploaded before holes could be edited: it has no edit token, so nobody can change it`,
    };
  }
  const wanted = Buffer.from(hash, 'hex');
  const given = createHash('sha256').update(token, 'utf8').digest();
  // Both are 32 bytes, so timingSafeEqual compares every byte whatever the token.
  if (!EDIT_TOKEN_PATTERN.test(token) || !timingSafeEqual(given, wanted)) {
    return {
      code: API_ERROR.EDIT_TOKEN_WRONG,
      message: `this is not the edit token of level "${levelId}": only the browser that uploaded it can change it`,
    };
  }
  return null;
}
