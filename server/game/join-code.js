/**
 * Join codes: JOIN_CODE_LENGTH characters of JOIN_CODE_ALPHABET (shared/protocol.js),
 * drawn with a cryptographic generator so that codes cannot be predicted from each other.
 * Reading a typed code is shared/protocol.js parseJoinCode, the one parser.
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
