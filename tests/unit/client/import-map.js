/**
 * The page's import map for Jest: client modules import `@shared/...` as the browser does
 * (client/index.html maps it to /shared/). Jest runs them in Node, where that bare
 * specifier means nothing, so each test maps the shared modules it needs onto the real
 * files before importing the client module (dynamically, after the mapping).
 */
import { jest } from '@jest/globals';

const SHARED = new URL('../../../shared/', import.meta.url);

/** @param {...string} paths  e.g. 'protocol.js', 'game/index.js' */
export function mapShared(...paths) {
  for (const path of paths) {
    jest.unstable_mockModule(`@shared/${path}`, () => import(new URL(path, SHARED).href), {
      virtual: true,
    });
  }
}
