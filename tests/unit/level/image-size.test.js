import { dataImageSize, decodeBase64, imageSize } from '../../../shared/level/image-size.js';
import { flatPng } from '../../fixtures/levels/heavy/corpus.js';

const bytes = (hex) => new Uint8Array(Buffer.from(hex.replace(/\s/g, ''), 'hex'));

describe('the pixel size of an embedded image, from its header', () => {
  test('PNG: the IHDR chunk', () => {
    expect(imageSize(new Uint8Array(flatPng(1500, 1000)))).toEqual({ width: 1500, height: 1000 });
    const url = `data:image/png;base64,${flatPng(7, 3).toString('base64')}`;
    expect(dataImageSize(url)).toEqual({ width: 7, height: 3 });
  });

  test('GIF: the logical screen', () => {
    expect(imageSize(bytes('474946383961 2003 5802 000000'))).toEqual({ width: 800, height: 600 });
  });

  test('JPEG: the first start-of-frame segment, past the others', () => {
    const app0 = 'ffe0 0010 4a46494600 0101 00 0001 0001 0000'; // JFIF, 16 bytes
    const sof0 = 'ffc0 0011 08 0258 0320 03 012200 021101 031101';
    expect(imageSize(bytes(`ffd8 ${app0} ${sof0} ffd9`))).toEqual({ width: 800, height: 600 });
    // A DHT segment (C4) is not a frame.
    const dht = 'ffc4 0004 0000';
    expect(imageSize(bytes(`ffd8 ${dht} ${sof0}`))).toEqual({ width: 800, height: 600 });
    expect(imageSize(bytes('ffd8 ffda 0004 0000 0000 0000'))).toBeNull();
  });

  test('WebP: lossy, lossless and extended', () => {
    const riff = (chunk) => `52494646 00000000 57454250 ${chunk}`;
    const vp8x = riff('56503858 0a000000 00000000 1f0300 570200');
    expect(imageSize(bytes(vp8x))).toEqual({ width: 800, height: 600 });
    // VP8L: 14 bits of width - 1, then 14 of height - 1, after the signature byte 0x2f.
    const bits = (799 | (599 << 14)) >>> 0;
    const le = Buffer.alloc(4);
    le.writeUInt32LE(bits);
    const vp8l = riff(`5650384c 00000000 2f ${le.toString('hex')} 000000000000`);
    expect(imageSize(bytes(vp8l))).toEqual({ width: 800, height: 600 });
    const vp8 = riff('56503820 00000000 000000 9d012a 2003 5802');
    expect(imageSize(bytes(vp8))).toEqual({ width: 800, height: 600 });
  });

  test('anything else reads as no image', () => {
    expect(imageSize(bytes('00010203'))).toBeNull();
    expect(dataImageSize('data:image/png;base64')).toBeNull();
  });

  test('base64 with whitespace decodes; it stops at padding', () => {
    expect([...decodeBase64('aGVs\nbG8=')]).toEqual([...Buffer.from('hello')]);
  });
});
