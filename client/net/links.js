/**
 * Which room a page address names (pure). A share link is `${origin}/join/CODE`
 * (SHARE_PATH_PREFIX in shared/protocol.js); `?room=CODE` and `#/join/CODE` are accepted
 * too, so a link mangled by a chat app still works. `#/upload` opens the upload screen.
 */

import { SHARE_PATH_PREFIX, parseJoinCode } from '@shared/protocol.js';

/**
 * @param {{ pathname: string, search: string, hash: string }} location
 * @returns {{ code: string | null, screen: 'upload' | null }}
 */
export function parseLocation({ pathname, search, hash }) {
  const prefix = SHARE_PATH_PREFIX;
  // As typed into the home screen's code field (shared/protocol.js parseJoinCode).
  const check = (/** @type {string} */ text) => parseJoinCode(decodeURIComponentSafe(text));
  let code = null;
  if (pathname.startsWith(prefix)) code = check(pathname.slice(prefix.length).replace(/\/+$/, ''));
  if (!code) {
    const room = new URLSearchParams(search).get('room');
    if (room) code = check(room);
  }
  const route = hash.replace(/^#\/?/, '');
  if (!code && route.startsWith(prefix.replace(/^\//, ''))) {
    code = check(route.slice(prefix.length - 1).replace(/\/+$/, ''));
  }
  return { code, screen: route === 'upload' ? 'upload' : null };
}

/** @param {string} text */
function decodeURIComponentSafe(text) {
  try {
    return decodeURIComponent(text);
  } catch {
    return '';
  }
}

/**
 * The page path of a room (what the address bar shows while in it).
 * @param {string} code
 * @param {string} prefix
 */
export function roomPath(code, prefix) {
  return `${prefix}${encodeURIComponent(code)}`;
}
