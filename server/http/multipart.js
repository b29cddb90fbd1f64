/**
 * The one part of a multipart/form-data body that holds a file, from a body already read
 * into memory (uploads are small and size-limited before this runs). RFC 7578: parts are
 * separated by `--boundary` lines; each has headers, a blank line, then its bytes.
 */

/**
 * @param {string} contentType  the request's Content-Type header
 * @returns {string | null}     the boundary, or null when missing or malformed
 */
export function boundaryOf(contentType) {
  const match = /;\s*boundary=(?:"([^"]{1,70})"|([^\s;]{1,70}))/i.exec(contentType);
  return match ? (match[1] ?? match[2]) : null;
}

/**
 * @typedef {{ name: string | null, filename: string | null, contentType: string | null,
 *   data: Buffer }} Part
 */

/**
 * A file part: one with a filename. Browsers send an empty file input as a part with
 * `filename=""` and no bytes, which is no file either.
 * @param {Part} part
 */
export function isFile(part) {
  return part.filename !== null && (part.filename !== '' || part.data.length > 0);
}

/**
 * @param {Buffer} body
 * @param {string} boundary
 * @returns {Part[] | null}  every part, or null when the body is malformed
 */
export function parseParts(body, boundary) {
  const delimiter = Buffer.from(`--${boundary}`);
  let at = body.indexOf(delimiter);
  if (at < 0) return null;
  /** @type {Part[]} */
  const parts = [];
  for (;;) {
    at += delimiter.length;
    if (body[at] === 0x2d && body[at + 1] === 0x2d) break; // closing "--boundary--"
    if (body[at] === 0x0d && body[at + 1] === 0x0a) at += 2;
    else return null;
    const headerEnd = body.indexOf('\r\n\r\n', at);
    if (headerEnd < 0) return null;
    const headers = body.subarray(at, headerEnd).toString('utf8');
    const next = body.indexOf(Buffer.from(`\r\n--${boundary}`), headerEnd + 4);
    if (next < 0) return null;
    const disposition = /^content-disposition:(.*)$/im.exec(headers)?.[1] ?? '';
    const name = /;\s*name="([^"]*)"/i.exec(disposition)?.[1] ?? null;
    const filename = /;\s*filename="([^"]*)"/i.exec(disposition)?.[1] ?? null;
    const type = /^content-type:\s*([^\r\n;]+)/im.exec(headers)?.[1]?.trim().toLowerCase() ?? null;
    parts.push({ name, filename, contentType: type, data: body.subarray(headerEnd + 4, next) });
    at = next + 2;
  }
  return parts;
}
