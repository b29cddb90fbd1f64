import { readFileSync } from 'node:fs';
import { attr } from '../../../shared/level/dom.js';
import { sanitizeSvg } from '../../../shared/level/index.js';
import {
  inertSvgNamespace,
  parseXml as parseWithDomParser,
} from '../../../shared/level/xml-dom.js';
import { parseXml } from '../../../shared/level/xml-xmldom.js';
import { hole, load } from './svg.js';

describe('the xmldom adapter', () => {
  test('returns a namespace-aware DOM Core document', () => {
    const doc = parseXml(hole());
    expect(doc.documentElement.namespaceURI).toBe('http://www.w3.org/2000/svg');
    expect(doc.documentElement.localName).toBe('svg');
  });

  test.each([
    ['<svg xmlns="http://www.w3.org/2000/svg"><g></svg>', /mismatch.*line 1/],
    ['<svg xmlns="http://www.w3.org/2000/svg">&nbsp;</svg>', /entity not found/],
    ['', /root element/],
  ])('throws a readable error for %j', (text, message) => {
    expect(() => parseXml(text)).toThrow(message);
  });
});

describe('reading attributes (dom.js attr)', () => {
  test('tells a missing attribute (null) from an empty one, and matches the namespace', () => {
    const el = parseXml(
      '<svg xmlns="http://www.w3.org/2000/svg" xmlns:x="urn:x" id="a" x:id="b" e="" x:only="c"/>',
    ).documentElement;
    expect(attr(el, 'id')).toBe('a');
    expect(attr(el, 'id', 'urn:x')).toBe('b');
    expect(attr(el, 'e')).toBe('');
    expect(attr(el, 'missing')).toBeNull();
    expect(attr(el, 'only')).toBeNull();
    expect(attr(el, 'only', 'urn:x')).toBe('c');
    expect(attr(el, 'e', 'urn:x')).toBeNull();
  });
});

describe('the DOMParser adapter', () => {
  test('says what to use instead when there is no DOMParser (Node)', () => {
    expect(() => parseWithDomParser(hole())).toThrow(/DOMParser is not available.*xml-xmldom\.js/);
  });

  test('points only real SVG namespace declarations at the inert namespace', () => {
    const text = `<?xml version="1.0"?><!-- xmlns="http://www.w3.org/2000/svg" --><svg a='x xmlns="http://www.w3.org/2000/svg"' xmlns="http://www.w3.org/2000/svg" xmlns:svg='http://www.w3.org/2000/svg' xmlns:x="http://www.w3.org/2000/svgx"><desc> xmlns="http://www.w3.org/2000/svg"</desc><![CDATA[ <g xmlns="http://www.w3.org/2000/svg"> ]]><g xmlns = "http://www.w3.org/2000/svg"/></svg>`;
    expect(inertSvgNamespace(text)).toBe(
      `<?xml version="1.0"?><!-- xmlns="http://www.w3.org/2000/svg" --><svg a='x xmlns="http://www.w3.org/2000/svg"' xmlns="urn:x-flagstick:inert-svg" xmlns:svg='urn:x-flagstick:inert-svg' xmlns:x="http://www.w3.org/2000/svgx"><desc> xmlns="http://www.w3.org/2000/svg"</desc><![CDATA[ <g xmlns="http://www.w3.org/2000/svg"> ]]><g xmlns = "urn:x-flagstick:inert-svg"/></svg>`,
    );
    expect(inertSvgNamespace('<svg xmlns="http://www.w3.org/2000/svg"><g')).toBe(
      '<svg xmlns="urn:x-flagstick:inert-svg"><g',
    );
  });

  test('the loader and the sanitizer give the same results on the inert namespace', () => {
    const inert = (text) => parseXml(inertSvgNamespace(text));
    for (const file of ['01-first-putt.svg', '06-zigzag.svg', '08-lakeside.svg']) {
      const text = readFileSync(
        new URL(`../../../levels/classic/${file}`, import.meta.url),
        'utf8',
      );
      expect(load(text, { parseXml: inert })).toEqual(load(text));
      expect(sanitizeSvg(text, { parseXml: inert })).toBe(sanitizeSvg(text, { parseXml }));
    }
  });
});
