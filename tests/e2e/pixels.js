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
