/**
 * Level files written in the test, in the layer convention of docs/levels.md.
 */

/**
 * A valid hole: a bordered 400 × 200 green, tee on the left, cup on the right.
 * @param {{ title?: string, extraWalls?: string, extra?: string, par?: number }} [options]
 */
export function holeSvg({ title = 'Uploaded', extraWalls = '', extra = '', par = 3 } = {}) {
  return `<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"
     id="root" width="400" height="200" viewBox="0 0 400 200" data-par="${par}">
  <title>${title}</title>
  ${extra}
  <g inkscape:groupmode="layer" inkscape:label="walls" id="layer-walls">
    <rect id="border" x="10" y="10" width="380" height="180" style="fill:none;stroke:#5d4037;stroke-width:4"/>
    ${extraWalls}
  </g>
  <g inkscape:groupmode="layer" inkscape:label="tee" id="layer-tee">
    <circle id="tee" cx="60" cy="100" r="5"/>
  </g>
  <g inkscape:groupmode="layer" inkscape:label="cup" id="layer-cup">
    <circle id="cup" cx="340" cy="100" r="9"/>
  </g>
</svg>
`;
}

/** A hole without a tee layer: the loader must refuse it, naming what is missing. */
export function holeWithoutTee() {
  return holeSvg().replace(/<g [^>]*inkscape:label="tee"[\s\S]*?<\/g>/, '');
}

/**
 * A wall of `n` zig-zag segments, one unit high, along the top edge: a large world in every
 * snapshot. Its points are small integers, scaled into place, so that 19,000 segments still
 * paint within the artwork's render budget (shared/level/render-budget.js charges point data
 * by its length and each edge by the height it spans).
 */
export function zigzag(n) {
  let points = '';
  for (let i = 0; i <= n; i += 1) points += `${i === 0 ? '' : ' '}${i},${i % 2}`;
  const sx = 340 / n;
  return `<polyline id="zigzag" transform="translate(20 20) scale(${sx} 1)" points="${points}" style="fill:none;stroke:#000;stroke-width:0.5"/>`;
}

/**
 * A multipart/form-data body with one file part.
 * @param {string | Buffer} content
 * @param {{ filename?: string, type?: string }} [options]
 */
export function multipart(content, { filename = 'hole.svg', type = 'image/svg+xml' } = {}) {
  const boundary = '----flagstick-test-boundary';
  const body = Buffer.concat([
    Buffer.from(
      `--${boundary}\r\nContent-Disposition: form-data; name="note"\r\n\r\nhello\r\n` +
        `--${boundary}\r\nContent-Disposition: form-data; name="level"; filename="${filename}"\r\n` +
        `Content-Type: ${type}\r\n\r\n`,
    ),
    Buffer.from(content),
    Buffer.from(`\r\n--${boundary}--\r\n`),
  ]);
  return { body, contentType: `multipart/form-data; boundary=${boundary}` };
}
