import { boundaryOf, firstFilePart } from '../../../server/http/multipart.js';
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
