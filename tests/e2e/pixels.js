/**
 * Pixel statistics of screenshots, decoded by the page itself (createImageBitmap on a
 * Blob needs no URL, so the page's CSP is not involved): how many distinct colours the
 * first has (blank or not), and what share of its pixels differ in the second (animated
 * or not). Two pixels differ when their RGB channels differ by more than 24 in total.
 *
 * @param {import('@playwright/test').Page} page
 * @param {Buffer[]} pngs  one or two PNG screenshots
 * @param {{ stride?: number, colourBits?: number }} [options]
 *   stride: count the colours of every stride-th pixel; colourBits: bits kept per channel
 * @returns {Promise<{ colours: number, changedShare: number }>}  changedShare is 0 for one PNG
 */
export async function pixelStats(page, pngs, { stride = 1, colourBits = 8 } = {}) {
  return page.evaluate(
    async ({ encoded, stride, colourBits }) => {
      const frames = [];
      for (const b64 of encoded) {
        const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
        const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
        const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
        const ctx = canvas.getContext('2d');
        ctx.drawImage(bitmap, 0, 0);
        frames.push(ctx.getImageData(0, 0, bitmap.width, bitmap.height).data);
      }
      const [a, b] = frames;
      const shift = 8 - colourBits;
      const colours = new Set();
      for (let k = 0; k < a.length; k += 4 * stride) {
        colours.add(
          ((a[k] >> shift) << (2 * colourBits)) |
            ((a[k + 1] >> shift) << colourBits) |
            (a[k + 2] >> shift),
        );
      }
      let changed = 0;
      if (b) {
        for (let k = 0; k < a.length; k += 4) {
          const d =
            Math.abs(a[k] - b[k]) + Math.abs(a[k + 1] - b[k + 1]) + Math.abs(a[k + 2] - b[k + 2]);
          if (d > 24) changed += 1;
        }
      }
      return { colours: colours.size, changedShare: b ? changed / (a.length / 4) : 0 };
    },
    { encoded: pngs.map((png) => png.toString('base64')), stride, colourBits },
  );
}

/**
 * How many pixels in the outer `ring` pixels of a screenshot are not sky: the banner's
 * sky is a light blue (blue above red by 45 or more in both of its gradients), while the
 * cloth (red, white), the pole and the knob are not (blue minus red under 25).
 * @param {import('@playwright/test').Page} page
 * @param {Buffer} png
 * @param {{ ring?: number }} [options]
 * @returns {Promise<{ notSky: number, ringPixels: number, width: number, height: number }>}
 */
export async function edgeNotSky(page, png, { ring = 2 } = {}) {
  return page.evaluate(
    async ({ b64, ring }) => {
      const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
      const { width, height } = bitmap;
      const canvas = new OffscreenCanvas(width, height);
      const ctx = /** @type {OffscreenCanvasRenderingContext2D} */ (canvas.getContext('2d'));
      ctx.drawImage(bitmap, 0, 0);
      const data = ctx.getImageData(0, 0, width, height).data;
      let notSky = 0;
      let ringPixels = 0;
      for (let y = 0; y < height; y += 1) {
        for (let x = 0; x < width; x += 1) {
          if (x >= ring && x < width - ring && y >= ring && y < height - ring) continue;
          ringPixels += 1;
          const k = 4 * (y * width + x);
          if (data[k + 2] - data[k] < 25) notSky += 1;
        }
      }
      return { notSky, ringPixels, width, height };
    },
    { b64: png.toString('base64'), ring },
  );
}
