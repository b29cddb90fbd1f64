/**
 * Files that are not SVG drawings are named for what they are. tests/fixtures/not-svg/ holds
 * real files: the PNG, JPEG and WebP were encoded by Chromium's canvas, the PDF printed by
 * Chromium, the GIF is the classic 1 × 1 GIF89a, the ZIP and the .svgz are levels/template.svg
 * zipped and gzipped, the text a designer's note.
 */
import { readFileSync } from 'node:fs';
import { LIMITS } from '../../../shared/level/index.js';
import { errorCodes, hole, load } from './svg.js';

const file = (name) => readFileSync(new URL(`../../fixtures/not-svg/${name}`, import.meta.url));
const FIX = 'Fix: Save your hole from Inkscape as SVG.';

describe('a file that is not an SVG drawing', () => {
  test.each([
    ['hole.png', 'a PNG image'],
    ['hole.jpg', 'a JPEG image'],
    ['hole.gif', 'a GIF image'],
    ['hole.webp', 'a WebP image'],
    ['hole.pdf', 'a PDF document'],
    ['hole.zip', 'a ZIP archive'],
    ['hole.txt', 'plain text'],
  ])('%s is named as %s, with the one fix', (name, what) => {
    const level = load(file(name), { fileName: name });
    expect(level.ok).toBe(false);
    expect(level.errors).toEqual([
      {
        code: 'FILE_NOT_SVG',
        message: `This is ${what}, not an SVG drawing. ${FIX}`,
        element: null,
      },
    ]);
    expect(level.warnings).toEqual([]);
  });

  test('a gzipped SVG (.svgz) is told to be saved uncompressed', () => {
    const level = load(file('hole.svgz'));
    expect(errorCodes(level)).toEqual(['FILE_NOT_SVG']);
    expect(level.errors[0].message).toBe(
      'This is a gzip-compressed file (a compressed SVG, .svgz), not an SVG drawing. Fix: Save your hole from Inkscape as Inkscape SVG or Plain SVG, not as Compressed Inkscape SVG.',
    );
  });

  test('plain text is recognised from a string too, and after a BOM and blank lines', () => {
    expect(errorCodes(load('walls, tee and cup'))).toEqual(['FILE_NOT_SVG']);
    const bytes = Buffer.concat([Buffer.from([0xef, 0xbb, 0xbf]), Buffer.from('\n\n  par 3\n')]);
    expect(load(bytes).errors[0].message).toMatch(/^This is plain text, not an SVG drawing\./);
  });

  test('a photo over the size limit is named as a photo, not as too large', () => {
    const big = Buffer.concat([file('hole.jpg'), Buffer.alloc(LIMITS.maxBytes)]);
    expect(errorCodes(load(big))).toEqual(['FILE_NOT_SVG']);
    // What level-check passes for a file it read only the start of.
    expect(errorCodes(load(file('hole.png'), { totalBytes: 10 * LIMITS.maxBytes }))).toEqual([
      'FILE_NOT_SVG',
    ]);
  });

  test.each([
    ['a PNG signature cut short', [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a], 'NOT_UTF8'],
    [
      'a PNG signature with one byte wrong',
      [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0b],
      'NOT_UTF8',
    ],
    ['a JPEG start of image without its marker', [0xff, 0xd8, 0x00], 'NOT_UTF8'],
    ['"GIF88a", no GIF version', Array.from(Buffer.from('GIF88a<svg/>')), 'FILE_NOT_SVG'],
    [
      'a RIFF file of another form (WAVE)',
      Array.from(Buffer.from('RIFF\u0004\u0000\u0000\u0000WAVE')),
      'INVALID_CHARACTER',
    ],
    ['"PK" and text', Array.from(Buffer.from('PK<svg')), 'FILE_NOT_SVG'],
  ])('%s is not taken for that type', (_name, bytes, code) => {
    const level = load(Buffer.from(bytes));
    expect(errorCodes(level)).toEqual([code]);
    expect(level.errors[0].message).not.toMatch(/image|PDF|archive|gzip/);
  });

  test('"%PDF" alone, without the header\'s dash, is plain text', () => {
    expect(load(Buffer.from('%PDF')).errors[0].message).toMatch(/^This is plain text,/);
  });

  test.each([
    [
      'with a UTF-8 byte order mark',
      (text) => Buffer.concat([Buffer.from([0xef, 0xbb, 0xbf]), Buffer.from(text)]),
    ],
    ['with an XML declaration', (text) => Buffer.from(text)],
    [
      'without the declaration, after blank lines',
      (text) => Buffer.from(`\n\n  ${text.replace(/^<\?xml[^>]*>\s*/, '')}`),
    ],
    [
      'starting with a comment',
      (text) => Buffer.from(`<!-- made in Inkscape -->${text.replace(/^<\?xml[^>]*>\s*/, '')}`),
    ],
    ['as a string with a BOM', (text) => `\ufeff${text}`],
  ])('a real SVG %s still loads', (_name, encode) => {
    const text = hole();
    expect(text.startsWith('<?xml version="1.0" encoding="UTF-8"?>')).toBe(true);
    const level = load(encode(text));
    expect(level.errors).toEqual([]);
    expect(level.ok).toBe(true);
  });

  test('an empty or blank file is still malformed XML, not plain text', () => {
    expect(errorCodes(load(''))).toEqual(['XML_MALFORMED']);
    expect(errorCodes(load(Buffer.from(' \n\t')))).toEqual(['XML_MALFORMED']);
  });
});
