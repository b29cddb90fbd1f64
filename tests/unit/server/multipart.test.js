import { boundaryOf, parseParts, isFile } from '../../../server/http/multipart.js';

/** The first file part, as the levels API takes it (null: none, or a malformed body). */
const firstFilePart = (body, boundary) => parseParts(body, boundary)?.find(isFile) ?? null;
import { multipart } from '../../integration/helpers/svg.js';

describe('multipart', () => {
  test('finds the boundary, quoted or not', () => {
    expect(boundaryOf('multipart/form-data; boundary=abc')).toBe('abc');
    expect(boundaryOf('multipart/form-data; charset=x; boundary="a b"')).toBe('a b');
    expect(boundaryOf('multipart/form-data')).toBeNull();
  });

  test('returns the file part, not the other fields, byte for byte', () => {
    const content = Buffer.from([0x3c, 0x73, 0x0d, 0x0a, 0x2d, 0x2d, 0xff, 0x3e]);
    const { body, contentType } = multipart(content, { filename: 'x.svg' });
    const part = firstFilePart(body, /** @type {string} */ (boundaryOf(contentType)));
    expect(part?.filename).toBe('x.svg');
    expect(part?.contentType).toBe('image/svg+xml');
    expect(Buffer.compare(part?.data ?? Buffer.alloc(0), content)).toBe(0);
  });

  test('gives null for a truncated or foreign body', () => {
    const { body } = multipart('<svg/>');
    expect(
      firstFilePart(body.subarray(0, body.length - 30), '----flagstick-test-boundary'),
    ).toBeNull();
    expect(firstFilePart(Buffer.from('hello'), 'b')).toBeNull();
  });
});

describe('multipart parts', () => {
  const boundary = 'b0undary';
  /** @param {string[]} parts  each "headers\r\n\r\ncontent" */
  const body = (parts) =>
    Buffer.from(`${parts.map((p) => `--${boundary}\r\n${p}\r\n`).join('')}--${boundary}--\r\n`);

  test('lists every part with its field name; only parts with a file count as files', () => {
    const parts = parseParts(
      body([
        'Content-Disposition: form-data; name="note"\r\n\r\nhello',
        'Content-Disposition: form-data; name="level"; filename=""\r\nContent-Type: application/octet-stream\r\n\r\n',
      ]),
      boundary,
    );
    expect(parts?.map((p) => [p.name, p.filename, isFile(p)])).toEqual([
      ['note', null, false],
      ['level', '', false], // an empty file input, as browsers send it
    ]);
    expect(
      firstFilePart(body(['Content-Disposition: form-data; name="note"\r\n\r\nhi']), boundary),
    ).toBeNull();
  });
});
