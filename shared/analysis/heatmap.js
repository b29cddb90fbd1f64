/**
 * The heatmap of the tee scan (tee-scan.js): where shots from the tee end, by direction and
 * power. Two panels, as one SVG document:
 *   - a polar chart: a cell per aim, its angle the direction (as on the hole: +x to the right,
 *     y down, so clockwise on screen) and its distance from the centre the power; coloured by
 *     where the shot ended (in the cup, water, off the page, or at rest shaded by how far from
 *     the cup around the walls), the hole-in-one cells outlined;
 *   - the hole: its walls, the cup, the tee, and a dot where each shot came to rest.
 * The document holds only numbers and fixed words (no text from the level file), so the
 * browser may parse and show it like the sanitizer's output.
 */
import { SCAN_OUTCOMES, NOT_PLAYED } from './tee-scan.js';

/** Colours (fixed; the legend names them). */
const COLOURS = Object.freeze({
  holed: '#ffd23f',
  water: '#2f7fd1',
  out: '#3a3a3a',
  timeout: '#b04bd6',
  notPlayed: '#ffffff',
});

const CHART = 360;
const RADIUS = 160;
const INNER = 12;

/** A number for SVG: at most 2 decimals, no exponent. */
const num = (/** @type {number} */ v) => (Math.round(v * 100) / 100).toString();

/**
 * The colour of a resting shot, from light pink near the cup to dark purple at the farthest
 * resting shot (`t` from 0 to 1): apart from the gold of the cup, the blue of water and the
 * green of the felt the hole is drawn on.
 * @param {number} t
 */
function restColour(t) {
  const u = Math.max(0, Math.min(1, t));
  const r = Math.round(253 - 131 * u);
  const g = Math.round(224 - 223 * u);
  const b = Math.round(221 - 102 * u);
  return `rgb(${r},${g},${b})`;
}

/**
 * @param {import('./tee-scan.js').TeeScan} scan
 * @param {{ viewBox: number[], walls: Array<{ segments: number[][] }>,
 *   cup: { x: number, y: number, r: number }, ball: { x: number, y: number, r: number } }} level
 * @param {(x: number, y: number) => number} distance  to the cup around the walls
 * @returns {string}  a standalone SVG document
 */
export function heatmapSvg(scan, level, distance) {
  const { directions, powers, outcomes, aims, ends } = scan;
  const n = directions * powers;
  const rest = SCAN_OUTCOMES.indexOf('rest');
  const holed = SCAN_OUTCOMES.indexOf('holed');
  const far = new Float64Array(n);
  let farthest = 0;
  for (let i = 0; i < n; i += 1) {
    if (outcomes[i] !== rest) continue;
    far[i] = distance(ends[2 * i], ends[2 * i + 1]);
    if (far[i] < Infinity && far[i] > farthest) farthest = far[i];
  }
  const colour = (/** @type {number} */ i) => {
    const o = outcomes[i];
    if (o === NOT_PLAYED) return COLOURS.notPlayed;
    if (o === rest) return restColour(far[i] < Infinity ? far[i] / (farthest || 1) : 1);
    return COLOURS[/** @type {'holed' | 'water' | 'out' | 'timeout'} */ (SCAN_OUTCOMES[o])];
  };
  const cx = CHART / 2;
  const cy = CHART / 2;
  const ring = (/** @type {number} */ k) => INNER + ((RADIUS - INNER) * k) / powers;
  const cells = [];
  const aces = [];
  for (let d = 0; d < directions; d += 1) {
    for (let k = 0; k < powers; k += 1) {
      const i = d * powers + k;
      // The cell spans half a step either side of its aim's direction.
      const ux = aims[2 * (d * powers + powers - 1)];
      const uy = aims[2 * (d * powers + powers - 1) + 1];
      const half = Math.PI / directions;
      const a = Math.atan2(uy, ux);
      const path = wedge(cx, cy, ring(k), ring(k + 1), a - half, a + half);
      // Stroked in its own colour, so no seam shows between neighbouring cells.
      cells.push(`<path d="${path}" fill="${colour(i)}" stroke="${colour(i)}"/>`);
      if (outcomes[i] === holed) aces.push(`<path d="${path}"/>`);
    }
  }
  const [vx, vy, vw, vh] = level.viewBox;
  const size = 340;
  const scale = size / Math.max(vw, vh);
  const mapX = CHART + 30;
  const map = (/** @type {number} */ x, /** @type {number} */ y) =>
    `${num(mapX + (x - vx) * scale)},${num(10 + (y - vy) * scale)}`;
  const walls = level.walls
    .flatMap((w) => w.segments)
    .map(([x1, y1, x2, y2]) => `M${map(x1, y1)}L${map(x2, y2)}`)
    .join('');
  const dots = [];
  for (let i = 0; i < n; i += 1) {
    if (outcomes[i] !== rest) continue;
    const [px, py] = map(ends[2 * i], ends[2 * i + 1]).split(',');
    dots.push(`<circle cx="${px}" cy="${py}" r="1.4" fill="${colour(i)}"/>`);
  }
  const [cupX, cupY] = map(level.cup.x, level.cup.y).split(',');
  const [teeX, teeY] = map(level.ball.x, level.ball.y).split(',');
  const legend = [
    ['holed', COLOURS.holed, 'in the cup (hole in one)'],
    ['near', restColour(0), 'rests near the cup'],
    ['far', restColour(1), 'rests far from the cup'],
    ['water', COLOURS.water, 'water'],
    ['out', COLOURS.out, 'off the page'],
  ]
    .map(
      ([, fill, label], j) =>
        `<rect x="${10 + 150 * (j % 3)}" y="${CHART + 8 + 20 * Math.floor(j / 3)}" width="14" height="14" fill="${fill}" stroke="#000" stroke-width="0.5"/>` +
        `<text x="${30 + 150 * (j % 3)}" y="${CHART + 19 + 20 * Math.floor(j / 3)}">${label}</text>`,
    )
    .join('');
  const width = mapX + size + 10;
  const height = CHART + 52;
  return (
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${width} ${height}" width="${width}" height="${height}" font-family="sans-serif" font-size="12">` +
    `<title>Where shots from the tee end, by direction and power</title>` +
    `<rect width="${width}" height="${height}" fill="#f6f4ee"/>` +
    `<g data-part="chart" stroke-width="0.6">${cells.join('')}</g>` +
    `<g data-part="aces" fill="none" stroke="#7a3b00" stroke-width="1.2">${aces.join('')}</g>` +
    `<circle cx="${cx}" cy="${cy}" r="${INNER}" fill="#fff" stroke="#555"/>` +
    `<text x="${cx}" y="${cy + 4}" text-anchor="middle" font-size="9">tee</text>` +
    `<text x="${cx}" y="14" text-anchor="middle">full power at the rim</text>` +
    `<g data-part="hole"><rect x="${mapX}" y="10" width="${num(vw * scale)}" height="${num(vh * scale)}" fill="#3c7a33"/>` +
    `<path d="${walls}" stroke="#f3e3c3" stroke-width="2" fill="none" stroke-linecap="round"/>` +
    `${dots.join('')}` +
    `<circle cx="${cupX}" cy="${cupY}" r="${num(Math.max(2, level.cup.r * scale))}" fill="#111" stroke="${COLOURS.holed}"/>` +
    `<circle cx="${teeX}" cy="${teeY}" r="${num(Math.max(2, level.ball.r * scale))}" fill="#fff" stroke="#000"/></g>` +
    `<g data-part="legend">${legend}</g>` +
    `</svg>\n`
  );
}

/**
 * An annular sector's path.
 * @param {number} cx
 * @param {number} cy
 * @param {number} r0
 * @param {number} r1
 * @param {number} a0  radians, y down
 * @param {number} a1
 */
function wedge(cx, cy, r0, r1, a0, a1) {
  const p = (/** @type {number} */ r, /** @type {number} */ a) =>
    `${num(cx + r * Math.cos(a))},${num(cy + r * Math.sin(a))}`;
  return `M${p(r0, a0)}L${p(r1, a0)}A${num(r1)},${num(r1)} 0 0 1 ${p(r1, a1)}L${p(r0, a1)}A${num(r0)},${num(r0)} 0 0 0 ${p(r0, a0)}Z`;
}
