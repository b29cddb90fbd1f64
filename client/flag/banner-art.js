/**
 * What is printed on the cloth, drawn on a 2D canvas that becomes its texture: the game
 * banner's hole number and course name, or the lab's pattern. The canvas has the
 * flag's aspect; the top of the canvas is the top of the flag, its left edge the pole.
 */

/** Canvas pixels per metre of cloth. */
const PIXELS_PER_M = 512;

/**
 * @param {{ widthM: number, heightM: number }} params
 * @param {HTMLCanvasElement} [canvas]
 */
export function clothCanvas({ widthM, heightM }, canvas = document.createElement('canvas')) {
  canvas.width = Math.round(widthM * PIXELS_PER_M);
  canvas.height = Math.round(heightM * PIXELS_PER_M);
  return canvas;
}

/**
 * Fits `text` into `maxWidth` by shrinking the font, never below 40 % of `size`, and
 * truncating with an ellipsis if it still does not fit.
 * @param {CanvasRenderingContext2D} ctx @param {string} text @param {number} size @param {number} maxWidth
 * @param {string} weight
 */
function fitText(ctx, text, size, maxWidth, weight) {
  let px = size;
  ctx.font = `${weight} ${px}px system-ui, sans-serif`;
  while (ctx.measureText(text).width > maxWidth && px > size * 0.4) {
    px *= 0.92;
    ctx.font = `${weight} ${px}px system-ui, sans-serif`;
  }
  let shown = text;
  while (shown.length > 1 && ctx.measureText(shown).width > maxWidth)
    shown = `${shown.slice(0, -2)}…`;
  return shown;
}

/**
 * The game banner: the hole number large, the course name beneath, on the club colours.
 * @param {HTMLCanvasElement} canvas  from clothCanvas
 * @param {{ holeNumber?: number | string | null, courseName?: string | null, mirrored?: boolean }} info
 *   mirrored: the view flips the flag (pole on the right); draw mirrored so it reads right
 */
export function drawBanner(canvas, { holeNumber = null, courseName = null, mirrored = false }) {
  const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
  const { width, height } = canvas;
  ctx.save();
  if (mirrored) {
    ctx.translate(width, 0);
    ctx.scale(-1, 1);
  }
  ctx.fillStyle = '#c8102e';
  ctx.fillRect(0, 0, width, height);
  ctx.fillStyle = '#f4f1e8';
  ctx.fillRect(0, height * 0.84, width, height * 0.06);
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  const hole = holeNumber === null || holeNumber === undefined ? '' : String(holeNumber);
  const margin = width * 0.08;
  if (hole) {
    ctx.font = `800 ${height * 0.5}px system-ui, sans-serif`;
    const shown = fitText(ctx, hole, height * 0.5, width - 2 * margin, '800');
    ctx.fillText(shown, width / 2, height * 0.4);
  }
  if (courseName) {
    const shown = fitText(ctx, String(courseName), height * 0.14, width - 2 * margin, '600');
    ctx.fillText(shown, width / 2, hole ? height * 0.74 : height * 0.45);
  }
  ctx.restore();
}

/**
 * The lab's cloth: stripes and a grid, so stretching and folding show.
 * @param {HTMLCanvasElement} canvas
 */
export function drawLabPattern(canvas) {
  const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
  const { width, height } = canvas;
  const stripes = ['#1d4e89', '#f4f1e8', '#c8102e'];
  stripes.forEach((colour, k) => {
    ctx.fillStyle = colour;
    ctx.fillRect((k * width) / 3, 0, width / 3 + 1, height);
  });
  ctx.strokeStyle = 'rgba(0, 0, 0, 0.25)';
  ctx.lineWidth = 2;
  for (let k = 1; k < 10; k += 1) {
    ctx.beginPath();
    ctx.moveTo(0, (k * height) / 10);
    ctx.lineTo(width, (k * height) / 10);
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo((k * width) / 10, 0);
    ctx.lineTo((k * width) / 10, height);
    ctx.stroke();
  }
  ctx.fillStyle = '#111';
  ctx.font = `700 ${height * 0.16}px system-ui, sans-serif`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText('FLAGSTICK', width / 2, height / 2);
}
