/**
 * Finds the inline import maps of the client's pages, so the CSP can allow
 * exactly those by hash. Import maps cannot be loaded from a file, and they are the
 * only inline script the pages may have; any other inline <script> is an error.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

const INLINE_SCRIPT = /<script\b([^>]*)>([\s\S]*?)<\/script>/gi;

/**
 * @param {string} dir  the client folder
 * @returns {string[]}  the text of every inline import map, one per page that has one
 */
export function collectImportMaps(dir) {
  const maps = new Set();
  for (const entry of readdirSync(dir, { recursive: true, withFileTypes: true })) {
    if (!entry.isFile() || !entry.name.endsWith('.html')) continue;
    const file = join(entry.parentPath, entry.name);
    const html = readFileSync(file, 'utf8');
    for (const [, attributes, body] of html.matchAll(INLINE_SCRIPT)) {
      if (/\bsrc\s*=/.test(attributes)) continue;
      if (!/\btype\s*=\s*["']?importmap\b/.test(attributes)) {
        throw new Error(`${file}: inline <script> is not allowed (CSP); move it to a module file`);
      }
      maps.add(body);
    }
  }
  return [...maps];
}
