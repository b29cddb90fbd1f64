import { checkRaw, firstInvalidUtf8 } from '../../../shared/level/raw.js';
import { LIMITS } from '../../../shared/level/index.js';
import { errorCodes, hole, load } from './svg.js';

const code = (input, limits = LIMITS) => {
  const r = checkRaw(input, limits);
  return 'problem' in r ? r.problem.code : null;
};
const withBody = (text) => hole({ layers: `<desc>${text}</desc>` });

describe('strict UTF-8', () => {
  test.each([
    ['a lone continuation byte', [0x80]],
    ['an invalid byte', [0xff]],
    ['an overlong "/"', [0xc0, 0xaf]],
    ['an overlong three-byte form', [0xe0, 0x80, 0xaf]],
    ['an encoded surrogate', [0xed, 0xa0, 0x80]],
    ['a code point above U+10FFFF', [0xf4, 0x90, 0x80, 0x80]],
    ['a sequence cut short', [0xe2, 0x82]],
    ['a start byte followed by ASCII', [0xe2, 0x41, 0x41]],
  ])('rejects %s, giving the byte offset', (_name, seq) => {
    const head = new TextEncoder().encode('<svg xmlns="http://www.w3.org/2000/svg">\n<desc>');
    const tail = new TextEncoder().encode('</desc></svg>');
    const input = new Uint8Array([...head, ...seq, ...tail]);
    expect(firstInvalidUtf8(input)).toBe(head.length);
    const level = load(Buffer.from(input));
    expect(errorCodes(level)).toEqual(['NOT_UTF8']);
    expect(level.errors[0].message).toContain(`byte ${head.length}`);
    expect(level.errors[0].message).toContain('line 2');
  });

  test('accepts every valid length of UTF-8 sequence and a UTF-8 byte order mark', () => {
    const text = withBody('café ↗ 🏌️ ⛳');
    const encoded = new TextEncoder().encode(text);
    expect(firstInvalidUtf8(encoded)).toBe(-1);
    expect(load(encoded).ok).toBe(true);
    expect(load(new Uint8Array([0xef, 0xbb, 0xbf, ...encoded])).ok).toBe(true);
    expect(load(`\ufeff${text}`).ok).toBe(true);
  });

  test('rejects UTF-16 files by their byte order mark', () => {
    const utf16 = Buffer.from(`\ufeff${hole()}`, 'utf16le');
    expect(errorCodes(load(utf16))).toEqual(['NOT_UTF8']);
    expect(load(utf16).errors[0].message).toMatch(/UTF-16/);
  });

  test('rejects a string with an unpaired surrogate, which UTF-8 cannot encode', () => {
    expect(code(withBody('\ud800x'))).toBe('NOT_UTF8');
    expect(code(withBody('x\udc00'))).toBe('NOT_UTF8');
    expect(code(withBody('\ud83c\udfcc'))).toBeNull();
  });

  test('rejects a declared encoding other than UTF-8', () => {
    const latin = hole().replace('encoding="UTF-8"', 'encoding="ISO-8859-1"');
    expect(code(latin)).toBe('NOT_UTF8');
    expect(code(hole().replace('encoding="UTF-8"', "encoding='utf8'"))).toBeNull();
  });
});

describe('size', () => {
  const padded = (totalBytes, filler = 'x') => {
    const base = hole({ layers: '<desc>@</desc>' });
    const pad = totalBytes - Buffer.byteLength(base) + 1;
    return base.replace('@', filler.repeat(Math.floor(pad / Buffer.byteLength(filler))));
  };

  test('exactly 512 KiB is accepted, one byte more is not', () => {
    const exact = padded(LIMITS.maxBytes);
    expect(Buffer.byteLength(exact)).toBe(LIMITS.maxBytes);
    expect(code(exact)).toBeNull();
    expect(code(Buffer.from(exact))).toBeNull();
    expect(code(`${exact} `)).toBe('FILE_TOO_LARGE');
    expect(code(Buffer.from(`${exact} `))).toBe('FILE_TOO_LARGE');
  });

  test('a string is measured in UTF-8 bytes, not characters', () => {
    const wide = padded(LIMITS.maxBytes + 2, 'é');
    expect(wide.length).toBeLessThan(LIMITS.maxBytes);
    expect(code(wide)).toBe('FILE_TOO_LARGE');
  });

  test('the message gives the size and the limit', () => {
    const level = load('x'.repeat(600 * 1024));
    expect(level.errors[0].message).toMatch(/The file is 600 KB; the limit is 512 KB/);
  });

  test('a reader that stopped after the limit passes the whole size (or Infinity) as totalBytes', () => {
    const head = Buffer.from(hole()).subarray(0, 100);
    const known = load(head, { totalBytes: 2048 * 1024 });
    expect(errorCodes(known)).toEqual(['FILE_TOO_LARGE']);
    expect(known.errors[0].message).toMatch(/The file is 2048 KB; the limit is 512 KB/);
    const unknown = load(head, { totalBytes: Infinity });
    expect(unknown.errors[0].message).toMatch(/larger than the limit of 512 KB/);
    // A size within the limit changes nothing: the bytes themselves are checked.
    expect(load(Buffer.from(hole()), { totalBytes: 5000 }).ok).toBe(true);
    expect(() => load(head, { totalBytes: -1 })).toThrow(/totalBytes/);
    expect(() => load(head, { totalBytes: '2 MB' })).toThrow(/totalBytes/);
  });
});

describe('characters, declarations and processing instructions', () => {
  test('control characters that XML forbids are rejected with their line', () => {
    const level = load(withBody('\u0001'));
    expect(errorCodes(level)).toEqual(['INVALID_CHARACTER']);
    expect(level.errors[0].message).toMatch(/U\+0001 at line \d+/);
    expect(code(withBody('\ufffe'))).toBe('INVALID_CHARACTER');
    expect(code(withBody('\t\r\n ok'))).toBeNull();
  });

  test('character references to characters XML forbids are rejected too, as Chromium does', () => {
    // @xmldom/xmldom would decode &#0; into the title; a browser's parser refuses the file.
    const level = load(hole({ title: 'a&#0;b&#x1b;[31m' }));
    expect(errorCodes(level)).toEqual(['INVALID_CHARACTER']);
    expect(level.errors[0].message).toMatch(
      /^The file refers to the character U\+0000 \(&#0;\) at line 3, column 9, which XML does not allow\./,
    );
    expect(load(withBody('&#99999999999;')).errors[0].message).toMatch(
      /refers to a code point beyond U\+10FFFF \(&#99999999999;\)/,
    );
    for (const ref of ['&#x1B;', '&#27;', '&#xD800;', '&#xfffe;', '&#x110000;', '&#99999999999;']) {
      expect([ref, code(withBody(ref))]).toEqual([ref, 'INVALID_CHARACTER']);
    }
    expect(code(hole({ walls: '<rect id="b" data-x="&#1;" width="9" height="9"/>' }))).toBe(
      'INVALID_CHARACTER',
    );
    // Allowed characters, and references that are not decoded (comments, CDATA, the end).
    expect(code(withBody('&#9;&#x41;&#xe9;&#x10FFFF;&#x7f;&#x202e;'))).toBeNull();
    expect(code(withBody('<!-- &#0; --><![CDATA[ &#0; ]]>'))).toBeNull();
    expect(code(`${hole()}<!-- &#0; -->`)).toBeNull();
    expect(code(`${hole()}&#0;`)).toBe('INVALID_CHARACTER');
  });

  test('DOCTYPE and ENTITY declarations are rejected, but not inside comments or CDATA', () => {
    expect(code(hole({ head: '<!DOCTYPE svg>' }))).toBe('DOCTYPE_FORBIDDEN');
    expect(code(hole({ head: '<!doctype svg>' }))).toBe('DOCTYPE_FORBIDDEN');
    expect(code(withBody('<!ENTITY x "y">'))).toBe('DOCTYPE_FORBIDDEN');
    expect(code(hole({ head: '<!-- <!DOCTYPE svg> -->' }))).toBeNull();
    expect(code(withBody('<![CDATA[ <!DOCTYPE x> <?php ?> ]]>'))).toBeNull();
  });

  test('only the XML declaration, at the very start, may be a processing instruction', () => {
    expect(code(hole())).toBeNull();
    expect(code(hole({ head: '<?xml-stylesheet href="a.css"?>' }))).toBe('PROCESSING_INSTRUCTION');
    expect(code(`\n${hole()}`)).toBe('PROCESSING_INSTRUCTION');
    expect(code(hole().replace('<?xml version="1.0" encoding="UTF-8"?>', ''))).toBeNull();
    const level = load(withBody('<?php echo 1; ?>'));
    expect(level.errors[0]).toMatchObject({ code: 'PROCESSING_INSTRUCTION', element: null });
    expect(level.errors[0].message).toMatch(/<\?php \.\.\.\?> at line/);
  });

  test('quoted ">" and "<!" inside attribute values do not confuse the scan', () => {
    expect(code(withBody('<g data-x="a > b" data-y=\'<!DOCTYPE\'/>'))).toBeNull();
  });
});

describe('depth and element count, before parsing', () => {
  const nested = (n) =>
    `<svg xmlns="http://www.w3.org/2000/svg">${'<g>'.repeat(n)}${'</g>'.repeat(n)}</svg>`;

  test('nesting up to the limit is fine, one more level is not', () => {
    const limits = { ...LIMITS, maxDepth: 10 };
    expect(code(nested(9), limits)).toBeNull();
    expect(code(nested(10), limits)).toBe('TOO_DEEP');
    // Empty elements do not nest.
    expect(
      code(`<svg xmlns="http://www.w3.org/2000/svg">${'<g/>'.repeat(50)}</svg>`, limits),
    ).toBeNull();
  });

  test('more elements than the limit are rejected', () => {
    const many = (n) => `<svg xmlns="http://www.w3.org/2000/svg">${'<g/>'.repeat(n)}</svg>`;
    const limits = { ...LIMITS, maxElements: 100 };
    expect(code(many(99), limits)).toBeNull();
    expect(code(many(100), limits)).toBe('TOO_MANY_ELEMENTS');
  });

  test('limits can be lowered per call and unknown limits are a programming error', () => {
    expect(errorCodes(load(hole(), { limits: { maxBytes: 100 } }))).toEqual(['FILE_TOO_LARGE']);
    expect(() => load(hole(), { limits: { maxWidgets: 1 } })).toThrow(/unknown level limit/);
    expect(() => load(hole(), { limits: { maxBytes: -1 } })).toThrow(/positive/);
  });
});
