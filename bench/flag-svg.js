/**
 * Minimal SVG charts for docs/bench/flag.md: log-log (or log-linear) axes with decade
 * ticks, lines and markers per series, a legend. No dependencies; the output is a
 * self-contained SVG file that renders on GitHub and in any browser.
 */

const COLOURS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b'];

/** @param {string} text */
function escape(text) {
  return String(text).replace(
    /[&<>"]/g,
    (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c],
  );
}

/**
 * @typedef {object} Series
 * @property {string} name
 * @property {[number, number][]} points
 * @property {boolean} [line]     join the points (default true)
 * @property {boolean} [markers]  draw a marker at each point (default true)
 * @property {boolean} [dashed]
 * @property {number} [colour]    index into the palette (default: the series index)
 */

/**
 * @param {{ title: string, xLabel: string, yLabel: string, series: Series[],
 *   logX?: boolean, logY?: boolean, width?: number, height?: number }} chart
 * @returns {string} SVG text
 */
export function lineChart({
  title,
  xLabel,
  yLabel,
  series,
  logX = true,
  logY = true,
  width = 720,
  height = 420,
}) {
  const margin = { left: 78, right: 180, top: 36, bottom: 52 };
  const plotW = width - margin.left - margin.right;
  const plotH = height - margin.top - margin.bottom;
  const all = series
    .flatMap((s) => s.points)
    .filter(([x, y]) => Number.isFinite(x) && Number.isFinite(y));
  const tx = (/** @type {number} */ v) => (logX ? Math.log10(v) : v);
  const ty = (/** @type {number} */ v) => (logY ? Math.log10(v) : v);
  let [x0, x1] = [Math.min(...all.map((p) => tx(p[0]))), Math.max(...all.map((p) => tx(p[0])))];
  let [y0, y1] = [Math.min(...all.map((p) => ty(p[1]))), Math.max(...all.map((p) => ty(p[1])))];
  if (logX) [x0, x1] = [Math.floor(x0), Math.ceil(x1)];
  if (logY) [y0, y1] = [Math.floor(y0), Math.ceil(y1)];
  if (x1 === x0) x1 = x0 + 1;
  if (y1 === y0) y1 = y0 + 1;
  if (!logY) {
    const pad = (y1 - y0) * 0.05;
    [y0, y1] = [Math.min(0, y0 - pad), y1 + pad];
  }
  const px = (/** @type {number} */ v) => margin.left + ((tx(v) - x0) / (x1 - x0)) * plotW;
  const py = (/** @type {number} */ v) => margin.top + plotH - ((ty(v) - y0) / (y1 - y0)) * plotH;
  const out = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" font-family="system-ui, sans-serif" font-size="12">`,
    `<rect width="${width}" height="${height}" fill="#fff"/>`,
    `<text x="${margin.left}" y="22" font-size="15" font-weight="600">${escape(title)}</text>`,
  ];
  // Grid and ticks.
  const ticks = (lo, hi, log) => {
    if (log) return Array.from({ length: hi - lo + 1 }, (_, k) => 10 ** (lo + k));
    const step = niceStep((hi - lo) / 6);
    const first = Math.ceil(lo / step) * step;
    return Array.from({ length: Math.floor((hi - first) / step) + 1 }, (_, k) => first + k * step);
  };
  const label = (/** @type {number} */ v, /** @type {boolean} */ log) =>
    log ? `1e${Math.round(Math.log10(v))}` : Number(v.toPrecision(3)).toString();
  for (const v of ticks(x0, x1, logX)) {
    const x = px(v);
    out.push(
      `<line x1="${x}" y1="${margin.top}" x2="${x}" y2="${margin.top + plotH}" stroke="#e4e4e4"/>`,
    );
    out.push(
      `<text x="${x}" y="${margin.top + plotH + 16}" text-anchor="middle">${label(v, logX)}</text>`,
    );
  }
  for (const v of ticks(y0, y1, logY)) {
    const y = py(v);
    out.push(
      `<line x1="${margin.left}" y1="${y}" x2="${margin.left + plotW}" y2="${y}" stroke="#e4e4e4"/>`,
    );
    out.push(
      `<text x="${margin.left - 6}" y="${y + 4}" text-anchor="end">${label(v, logY)}</text>`,
    );
  }
  out.push(
    `<rect x="${margin.left}" y="${margin.top}" width="${plotW}" height="${plotH}" fill="none" stroke="#444"/>`,
  );
  out.push(
    `<text x="${margin.left + plotW / 2}" y="${height - 12}" text-anchor="middle">${escape(xLabel)}</text>`,
    `<text transform="translate(16 ${margin.top + plotH / 2}) rotate(-90)" text-anchor="middle">${escape(yLabel)}</text>`,
  );
  series.forEach((s, k) => {
    const colour = COLOURS[(s.colour ?? k) % COLOURS.length];
    const pts = s.points.filter(
      ([x, y]) => Number.isFinite(x) && Number.isFinite(y) && (!logX || x > 0) && (!logY || y > 0),
    );
    if (s.line !== false && pts.length > 1) {
      out.push(
        `<polyline fill="none" stroke="${colour}" stroke-width="2"${s.dashed ? ' stroke-dasharray="6 4"' : ''} points="${pts.map(([x, y]) => `${px(x).toFixed(1)},${py(y).toFixed(1)}`).join(' ')}"/>`,
      );
    }
    if (s.markers !== false) {
      for (const [x, y] of pts)
        out.push(
          `<circle cx="${px(x).toFixed(1)}" cy="${py(y).toFixed(1)}" r="3.5" fill="${colour}"/>`,
        );
    }
    const ly = margin.top + 14 + k * 20;
    const lx = margin.left + plotW + 14;
    out.push(
      `<line x1="${lx}" y1="${ly - 4}" x2="${lx + 22}" y2="${ly - 4}" stroke="${colour}" stroke-width="2"${s.dashed ? ' stroke-dasharray="6 4"' : ''}${s.line === false ? ' stroke-opacity="0"' : ''}/>`,
    );
    if (s.markers !== false)
      out.push(`<circle cx="${lx + 11}" cy="${ly - 4}" r="3.5" fill="${colour}"/>`);
    out.push(`<text x="${lx + 28}" y="${ly}">${escape(s.name)}</text>`);
  });
  out.push('</svg>');
  return `${out.join('\n')}\n`;
}

/** A 1, 2 or 5 times a power of ten near `raw`. @param {number} raw */
function niceStep(raw) {
  const power = 10 ** Math.floor(Math.log10(raw));
  const fraction = raw / power;
  return (fraction < 1.5 ? 1 : fraction < 3.5 ? 2 : fraction < 7.5 ? 5 : 10) * power;
}

/**
 * A grouped bar chart on a log axis: one group per category, one bar per series.
 * @param {{ title: string, yLabel: string, categories: string[], series: { name: string, values: number[] }[], width?: number, height?: number }} chart
 */
export function barChart({ title, yLabel, categories, series, width = 720, height = 400 }) {
  const margin = { left: 78, right: 200, top: 36, bottom: 52 };
  const plotW = width - margin.left - margin.right;
  const plotH = height - margin.top - margin.bottom;
  const values = series.flatMap((s) => s.values).filter((v) => v > 0);
  const y0 = Math.floor(Math.log10(Math.min(...values)));
  const y1 = Math.ceil(Math.log10(Math.max(...values)));
  const py = (/** @type {number} */ v) =>
    margin.top + plotH - ((Math.log10(v) - y0) / (y1 - y0)) * plotH;
  const out = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" font-family="system-ui, sans-serif" font-size="12">`,
    `<rect width="${width}" height="${height}" fill="#fff"/>`,
    `<text x="${margin.left}" y="22" font-size="15" font-weight="600">${escape(title)}</text>`,
  ];
  for (let e = y0; e <= y1; e += 1) {
    const y = py(10 ** e);
    out.push(
      `<line x1="${margin.left}" y1="${y}" x2="${margin.left + plotW}" y2="${y}" stroke="#e4e4e4"/>`,
    );
    out.push(`<text x="${margin.left - 6}" y="${y + 4}" text-anchor="end">1e${e}</text>`);
  }
  const groupW = plotW / categories.length;
  const barW = (groupW * 0.8) / series.length;
  categories.forEach((category, c) => {
    const gx = margin.left + c * groupW + groupW * 0.1;
    out.push(
      `<text x="${gx + groupW * 0.4}" y="${margin.top + plotH + 16}" text-anchor="middle">${escape(category)}</text>`,
    );
    series.forEach((s, k) => {
      const v = s.values[c];
      if (!(v > 0)) return;
      const y = py(v);
      out.push(
        `<rect x="${(gx + k * barW).toFixed(1)}" y="${y.toFixed(1)}" width="${(barW - 2).toFixed(1)}" height="${(margin.top + plotH - y).toFixed(1)}" fill="${COLOURS[k % COLOURS.length]}"/>`,
      );
    });
  });
  out.push(
    `<rect x="${margin.left}" y="${margin.top}" width="${plotW}" height="${plotH}" fill="none" stroke="#444"/>`,
  );
  out.push(
    `<text transform="translate(16 ${margin.top + plotH / 2}) rotate(-90)" text-anchor="middle">${escape(yLabel)}</text>`,
  );
  series.forEach((s, k) => {
    const ly = margin.top + 14 + k * 20;
    const lx = margin.left + plotW + 14;
    out.push(
      `<rect x="${lx}" y="${ly - 10}" width="14" height="12" fill="${COLOURS[k % COLOURS.length]}"/>`,
    );
    out.push(`<text x="${lx + 20}" y="${ly}">${escape(s.name)}</text>`);
  });
  out.push('</svg>');
  return `${out.join('\n')}\n`;
}
