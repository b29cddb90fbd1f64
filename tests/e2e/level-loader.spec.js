/**
 * The level loader gives the same answer in Chromium (DOMParser adapter, the
 * svg-path-parser the server vendors through the page's import map) as in Node
 * (@xmldom/xmldom): every built-in hole, loaded and sanitized in both, compared
 * exactly; and hostile files (the short list here, and every case of the shared fixtures) are
 * rejected or stripped with the same codes.
 */
import { readFileSync } from 'node:fs';
import { loadLevel, sanitizeSvg } from '../../shared/level/index.js';
import { parseXml } from '../../shared/level/xml-xmldom.js';
import { HOSTILE } from '../fixtures/levels/hostile.js';
import { test, expect } from './fixtures.js';

const levels = new URL('../../levels/', import.meta.url);
const course = JSON.parse(readFileSync(new URL('classic/course.json', levels), 'utf8'));
const files = [
  ...course.holes.map((h) => ({
    name: h.file,
    text: readFileSync(new URL(`classic/${h.file}`, levels), 'utf8'),
  })),
  { name: 'template.svg', text: readFileSync(new URL('template.svg', levels), 'utf8') },
];

const hostile = [
  {
    name: 'xxe',
    text: '<!DOCTYPE svg [<!ENTITY x SYSTEM "file:///etc/passwd">]><svg xmlns="http://www.w3.org/2000/svg">&x;</svg>',
  },
  {
    name: 'two roots',
    text: '<svg xmlns="http://www.w3.org/2000/svg"/><svg xmlns="http://www.w3.org/2000/svg"/>',
  },
  { name: 'unbound prefix', text: '<svg xmlns="http://www.w3.org/2000/svg"><evil:g/></svg>' },
  { name: 'unclosed', text: '<svg xmlns="http://www.w3.org/2000/svg"><g></svg>' },
  { name: 'not svg', text: '<html xmlns="http://www.w3.org/1999/xhtml"/>' },
  {
    name: 'deep',
    text: `<svg xmlns="http://www.w3.org/2000/svg">${'<g>'.repeat(70000)}${'</g>'.repeat(70000)}</svg>`,
  },
];

/** Loads (and sanitizes) every file in the page, through the browser adapter. */
async function inBrowser(page, list) {
  return page.evaluate(async (items) => {
    const { loadLevel, sanitizeSvg } = await import('/shared/level/index.js');
    const { parseXml } = await import('/shared/level/xml-dom.js');
    return items.map(({ name, text }) => {
      const level = loadLevel(text, { parseXml, fileName: name });
      let svg;
      try {
        svg = sanitizeSvg(text, { parseXml });
      } catch (err) {
        svg = { code: err.code };
      }
      return { level, svg };
    });
  }, list);
}

function inNode(list) {
  return list.map(({ name, text }) => {
    const level = loadLevel(text, { parseXml, fileName: name });
    let svg;
    try {
      svg = sanitizeSvg(text, { parseXml });
    } catch (err) {
      svg = { code: err.code };
    }
    // The same structured clone the page's result goes through.
    return JSON.parse(JSON.stringify({ level, svg }));
  });
}

test.beforeEach(async ({ page }) => {
  // The page is the real server's, for its import map; the app itself is not needed here.
  await page.route('**/main.js', (route) =>
    route.fulfill({ contentType: 'text/javascript', body: '' }),
  );
  await page.goto('/');
});

test('every built-in hole loads and sanitizes identically in Chromium and in Node', async ({
  page,
  consoleErrors,
}) => {
  const browser = await inBrowser(page, files);
  const node = inNode(files);
  expect(browser).toHaveLength(files.length);
  for (let i = 0; i < files.length; i += 1) {
    expect(browser[i].level.ok, files[i].name).toBe(true);
    expect(browser[i].level.walls.length, files[i].name).toBeGreaterThan(0);
    expect(browser[i], files[i].name).toEqual(node[i]);
  }
  expect(consoleErrors).toEqual([]);
});

test('hostile files get the same error codes in Chromium as in Node', async ({
  page,
  consoleErrors,
}) => {
  const browser = await inBrowser(page, hostile);
  const node = inNode(hostile);
  const codes = (results) =>
    results.map(({ level, svg }) => ({
      ok: level.ok,
      errors: level.errors.map((e) => e.code),
      svg: svg.code,
    }));
  expect(codes(browser)).toEqual(codes(node));
  expect(codes(node).map((c) => c.errors[0])).toEqual([
    'DOCTYPE_FORBIDDEN',
    'XML_MALFORMED',
    'XML_MALFORMED',
    'XML_MALFORMED',
    'NOT_SVG',
    'TOO_DEEP',
  ]);
  // Chromium styles the <parsererror> it builds for malformed XML inline, which the
  // page's CSP reports; nothing else may reach the console.
  expect(consoleErrors.filter((e) => !/^Applying inline style violates/.test(e))).toEqual([]);
});

test('messages echoing file text stay inert when a page shows them as text', async ({ page }) => {
  const label = '&lt;img src=x onerror=&quot;window.pwned=1&quot;&gt;';
  const text = `<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" viewBox="0 0 10 10"><g inkscape:groupmode="layer" inkscape:label="${label}"/></svg>`;
  const shown = await page.evaluate(async (svgText) => {
    const { loadLevel } = await import('/shared/level/index.js');
    const { parseXml } = await import('/shared/level/xml-dom.js');
    const level = loadLevel(svgText, { parseXml });
    const list = document.createElement('ul');
    for (const e of level.errors) {
      const item = document.createElement('li');
      item.textContent = e.message;
      list.append(item);
    }
    document.body.append(list);
    await new Promise((resolve) => setTimeout(resolve, 50));
    return {
      text: list.textContent,
      images: list.querySelectorAll('img').length,
      pwned: 'pwned' in window,
    };
  }, text);
  expect(shown.text).toContain('<img src=x onerror="window.pwned=1">');
  expect(shown.images).toBe(0);
  expect(shown.pwned).toBe(false);
});

test('every shared hostile fixture gets the same errors and warnings in Chromium as in Node', async ({
  page,
}) => {
  const list = HOSTILE.map((c) => ({ name: c.name, text: c.text() }));
  const codes = (results) =>
    results.map(({ level, svg }, i) => ({
      name: list[i].name,
      ok: level.ok,
      errors: level.errors.map((e) => [e.code, e.element]),
      warnings: level.warnings.map((e) => [e.code, e.element]),
      svg: typeof svg === 'string' ? 'ok' : svg.code,
    }));
  const browser = codes(await inBrowser(page, list));
  const node = codes(inNode(list));
  expect(browser).toEqual(node);
  // And each is the answer the fixture expects.
  HOSTILE.forEach((c, i) => {
    expect(node[i].errors[0]?.[0] ?? null, c.name).toBe(c.error);
    if (c.warning)
      expect(
        node[i].warnings.map(([code]) => code),
        c.name,
      ).toContain(c.warning);
  });
});
