/**
 * Structured logs: one JSON object per line on stdout (pino).
 */
import pino from 'pino';

/**
 * @param {string} level
 * @returns {import('pino').Logger}
 */
export function createLogger(level) {
  return pino({ level, base: { service: 'flagstick' } });
}
