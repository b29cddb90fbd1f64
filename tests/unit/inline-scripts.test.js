import { mkdtempSync, writeFileSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { collectImportMaps } from '../../server/http/inline-scripts.js';
import { pageCsp, scriptHash } from '../../server/http/security.js';

describe('collectImportMaps', () => {
  let dir;
  beforeEach(() => {
    dir = mkdtempSync(join(tmpdir(), 'flagstick-pages-'));
  });
  afterEach(() => rmSync(dir, { recursive: true, force: true }));

  test('returns the text of every inline import map in nested pages, once each', () => {
    const map = '{"imports":{"three":"/vendor/three/three.module.js"}}';
    mkdirSync(join(dir, 'flag'));
    writeFileSync(join(dir, 'index.html'), `<script type="importmap">${map}</script>`);
    writeFileSync(join(dir, 'flag', 'index.html'), `<script type="importmap">${map}</script>`);
    writeFileSync(join(dir, 'other.html'), '<script type="module" src="/main.js"></script>');
    expect(collectImportMaps(dir)).toEqual([map]);
  });

  test('rejects any other inline script, naming the file', () => {
    writeFileSync(join(dir, 'bad.html'), '<script>alert(1)</script>');
    expect(() => collectImportMaps(dir)).toThrow(/bad\.html: inline <script> is not allowed/);
  });
});

describe('the page CSP', () => {
  test('allows scripts from self and the given hashes only', () => {
    const hash = scriptHash('{}');
    expect(hash).toBe("'sha256-RBNvo1WzZ4oRRq0W9+hknpT7T8If536DEMBg9hyq/4o='");
    const csp = pageCsp([hash]);
    expect(csp).toContain(`script-src 'self' ${hash}`);
    expect(csp).toContain("object-src 'none'");
    expect(csp).not.toMatch(/unsafe-(inline|eval)/);
  });
});
