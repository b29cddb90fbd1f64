/**
 * The pixel size of an embedded raster image (a data: URL), read from its header. A browser
 * decodes the whole image before painting it, at about 25 ns a pixel here, and deflate packs a
 * plain image 1000:1: a 300 KB PNG can hold 64 million pixels, 1.6 s and 256 MB to decode
 * (docs/bench/levels.md, "Render budget"). The header says how many before anything is decoded.
 */

const BASE64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
const BASE64_VALUE = new Int16Array(128).fill(-1);
for (let k = 0; k < BASE64.length; k += 1) BASE64_VALUE[BASE64.charCodeAt(k)] = k;

/**
 * The bytes of base64 text (whitespace skipped, stopping at "=" or anything else).
 * @param {string} text
 * @returns {Uint8Array}
 */
export function decodeBase64(text) {
  const out = new Uint8Array(Math.floor((text.length * 3) / 4) + 3);
  let n = 0;
  let bits = 0;
  let count = 0;
  for (let i = 0; i < text.length; i += 1) {
    const c = text.charCodeAt(i);
    if (c === 32 || c === 9 || c === 10 || c === 13) continue;
    const v = c < 128 ? BASE64_VALUE[c] : -1;
    if (v < 0) break;
    bits = (bits << 6) | v;
    count += 6;
    if (count >= 8) {
      count -= 8;
      out[n] = (bits >> count) & 0xff;
      n += 1;
    }
  }
  return out.subarray(0, n);
}

/**
 * @param {Uint8Array} b
 * @param {number} at
 */
const u16be = (b, at) => (b[at] << 8) | b[at + 1];
/**
 * @param {Uint8Array} b
 * @param {number} at
 */
const u32be = (b, at) => ((b[at] << 24) >>> 0) + (b[at + 1] << 16) + (b[at + 2] << 8) + b[at + 3];
/**
 * @param {Uint8Array} b
 * @param {number} at
 */
const u16le = (b, at) => b[at] | (b[at + 1] << 8);
/**
 * @param {Uint8Array} b
 * @param {number} at
 */
const u24le = (b, at) => b[at] | (b[at + 1] << 8) | (b[at + 2] << 16);

/**
 * Width and height in pixels of a PNG, JPEG, GIF or WebP image, or null when its header
 * cannot be read (a browser cannot decode it either, and shows nothing).
 * @param {Uint8Array} b
 * @returns {{ width: number, height: number } | null}
 */
export function imageSize(b) {
  // PNG: the signature, then IHDR (width, height) first (PNG 1.2, 11.2.2).
  if (b.length >= 24 && b[0] === 0x89 && b[1] === 0x50 && b[2] === 0x4e && b[3] === 0x47) {
    return { width: u32be(b, 16), height: u32be(b, 20) };
  }
  // GIF: the logical screen's width and height, little-endian (GIF89a, section 18).
  if (b.length >= 10 && b[0] === 0x47 && b[1] === 0x49 && b[2] === 0x46) {
    return { width: u16le(b, 6), height: u16le(b, 8) };
  }
  // WebP: RIFF....WEBP, then a VP8 (lossy), VP8L (lossless) or VP8X (extended) chunk.
  if (b.length >= 30 && b[0] === 0x52 && b[8] === 0x57 && b[9] === 0x45 && b[10] === 0x42) {
    const kind = String.fromCharCode(b[12], b[13], b[14], b[15]);
    if (kind === 'VP8X') return { width: u24le(b, 24) + 1, height: u24le(b, 27) + 1 };
    if (kind === 'VP8L') {
      const bits = b[21] | (b[22] << 8) | (b[23] << 16) | (b[24] << 24);
      return { width: (bits & 0x3fff) + 1, height: ((bits >>> 14) & 0x3fff) + 1 };
    }
    if (kind === 'VP8 ') return { width: u16le(b, 26) & 0x3fff, height: u16le(b, 28) & 0x3fff };
    return null;
  }
  // JPEG: the first start-of-frame segment (any SOFn but DHT, JPG and DAC) holds the size.
  if (b.length >= 4 && b[0] === 0xff && b[1] === 0xd8) {
    let at = 2;
    while (at + 9 < b.length) {
      if (b[at] !== 0xff) return null;
      const marker = b[at + 1];
      if (marker === 0xff) {
        at += 1; // fill byte
        continue;
      }
      if (
        marker >= 0xc0 &&
        marker <= 0xcf &&
        marker !== 0xc4 &&
        marker !== 0xc8 &&
        marker !== 0xcc
      ) {
        return { width: u16be(b, at + 7), height: u16be(b, at + 5) };
      }
      if (marker === 0xd9 || marker === 0xda) return null; // end, or scan data before a frame
      at += 2 + u16be(b, at + 2);
    }
  }
  return null;
}

/**
 * The pixel size of a data:image/...;base64 URL.
 * @param {string} href
 * @returns {{ width: number, height: number } | null}
 */
export function dataImageSize(href) {
  const comma = href.indexOf(',');
  if (comma < 0) return null;
  return imageSize(decodeBase64(href.slice(comma + 1)));
}
