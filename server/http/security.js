/**
 * Security headers for every response.
 *
 * Pages run under a strict Content-Security-Policy with no inline script: the only
 * inline script allowed is the import map, by its hash (import maps cannot be loaded
 * from a file). Uploaded level bytes are never served; see docs/architecture.md.
 */
import { createHash } from 'node:crypto';

/**
 * The CSP hash source for an inline script's exact text.
 * @param {string} text
 */
export function scriptHash(text) {
  return `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;
}

/**
 * The page policy.
 * @param {string[]} scriptHashes  hash sources of the allowed inline scripts (the import map)
 */
export function pageCsp(scriptHashes = []) {
  return [
    "default-src 'self'",
    `script-src 'self' ${scriptHashes.join(' ')}`.trim(),
    "style-src 'self'",
    "img-src 'self' data: blob:",
    "connect-src 'self'",
    "font-src 'self'",
    "object-src 'none'",
    "base-uri 'none'",
    "form-action 'self'",
    "frame-ancestors 'none'",
  ].join('; ');
}

/**
 * Express middleware setting the headers shared by every response.
 * @param {{ csp: string }} options
 * @returns {import('express').RequestHandler}
 */
export function securityHeaders({ csp }) {
  return (_req, res, next) => {
    res.setHeader('Content-Security-Policy', csp);
    res.setHeader('X-Content-Type-Options', 'nosniff');
    res.setHeader('X-Frame-Options', 'DENY');
    res.setHeader('Referrer-Policy', 'no-referrer');
    res.setHeader('Cross-Origin-Opener-Policy', 'same-origin');
    res.setHeader('Cross-Origin-Resource-Policy', 'same-origin');
    res.setHeader('Permissions-Policy', 'camera=(), microphone=(), geolocation=()');
    next();
  };
}
