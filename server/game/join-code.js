/**
 * Join codes: JOIN_CODE_LENGTH characters of JOIN_CODE_ALPHABET (shared/protocol.js),
 * drawn with a cryptographic generator so that codes cannot be predicted from each other.
 */
import { randomInt } from 'node:crypto';
import { JOIN_CODE_ALPHABET, JOIN_CODE_LENGTH } from '../../shared/protocol.js';

/**
 * @param {(max: number) => number} [random]  uniform integer in [0, max)
 * @returns {string}
 */
export function generateJoinCode(random = randomInt) {
  let code = '';
  for (let i = 0; i < JOIN_CODE_LENGTH; i += 1) {
    code += JOIN_CODE_ALPHABET[random(JOIN_CODE_ALPHABET.length)];
  }
  return code;
}

/**
 * A code as typed by a person, normalized; null when it cannot be a join code.
 * @param {string} text
 */
export function parseJoinCode(text) {
  const code = text.trim().toUpperCase();
  if (code.length !== JOIN_CODE_LENGTH) return null;
  for (const ch of code) if (!JOIN_CODE_ALPHABET.includes(ch)) return null;
  return code;
}
