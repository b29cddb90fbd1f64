/**
 * A log-log line chart as a standalone SVG string, for the physics bench report. Each series
 * is a polyline with a marker and a label per point; zero and negative values are drawn at
 * the floor of their axis.
 */

const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b'];

/**
 * @param {{ title: string, xLabel: string, yLabel: string, floorY?: number,
 *   series: { name: string, points: { x: number, y: number, label?: string }[] }[] }} chart
 * @returns {string}
 */
export function logLogChart({ title, xLabel, yLabel, floorY = 1e-16, series }) {
  const width = 760;
  const height = 500;
  const m = { left: 78, right: 150, top: 40, bottom: 56 };
  const all = series.flatMap((s) => s.points);
  const xs = all.map((p) => p.x).filter((v) => v > 0);
  const ys = all.map((p) => Math.max(p.y, floorY));
  const x0 = Math.floor(Math.log10(Math.min(...xs)));
  const x1 = Math.ceil(Math.log10(Math.max(...xs)));
  const y0 = Math.floor(Math.log10(Math.min(...ys)));
  const y1 = Math.max(Math.ceil(Math.log10(Math.max(...ys))), y0 + 1);
  const px = (v) => m.left + ((Math.log10(v) - x0) / (x1 - x0 || 1)) * (width - m.left - m.right);
  const py = (v) =>
    height -
    m.bottom -
    ((Math.log10(Math.max(v, floorY)) - y0) / (y1 - y0)) * (height - m.top - m.bottom);
  const out = [];
  out.push(
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${width} ${height}" width="${width}" height="${height}" font-family="sans-serif" font-size="12">`,
    `<rect width="${width}" height="${height}" fill="#fff"/>`,
    `<text x="${width / 2}" y="22" text-anchor="middle" font-size="15">${escape(title)}</text>`,
  );
  for (let e = x0; e <= x1; e++) {
    const x = px(10 ** e);
    out.push(
      `<line x1="${x}" y1="${m.top}" x2="${x}" y2="${height - m.bottom}" stroke="#ddd"/>`,
      `<text x="${x}" y="${height - m.bottom + 16}" text-anchor="middle">1e${e}</text>`,
    );
  }
  const yStep = Math.max(1, Math.ceil((y1 - y0) / 12));
  for (let e = y0; e <= y1; e += yStep) {
    const y = py(10 ** e);
    out.push(
      `<line x1="${m.left}" y1="${y}" x2="${width - m.right}" y2="${y}" stroke="#ddd"/>`,
      `<text x="${m.left - 6}" y="${y + 4}" text-anchor="end">1e${e}</text>`,
    );
  }
  out.push(
    `<rect x="${m.left}" y="${m.top}" width="${width - m.left - m.right}" height="${height - m.top - m.bottom}" fill="none" stroke="#333"/>`,
    `<text x="${(m.left + width - m.right) / 2}" y="${height - 14}" text-anchor="middle">${escape(xLabel)}</text>`,
    `<text transform="translate(16 ${(m.top + height - m.bottom) / 2}) rotate(-90)" text-anchor="middle">${escape(yLabel)}</text>`,
  );
  series.forEach((s, i) => {
    const color = COLORS[i % COLORS.length];
    const pts = s.points.filter((p) => p.x > 0);
    out.push(
      `<polyline fill="none" stroke="${color}" stroke-width="2" points="${pts.map((p) => `${px(p.x).toFixed(1)},${py(p.y).toFixed(1)}`).join(' ')}"/>`,
    );
    for (const p of pts) {
      out.push(
        `<circle cx="${px(p.x).toFixed(1)}" cy="${py(p.y).toFixed(1)}" r="3.5" fill="${color}"/>`,
      );
      if (p.label) {
        out.push(
          `<text x="${(px(p.x) + 5).toFixed(1)}" y="${(py(p.y) - 5).toFixed(1)}" font-size="10" fill="${color}">${escape(p.label)}</text>`,
        );
      }
    }
    const ly = m.top + 14 + i * 20;
    out.push(
      `<line x1="${width - m.right + 12}" y1="${ly}" x2="${width - m.right + 36}" y2="${ly}" stroke="${color}" stroke-width="2"/>`,
      `<text x="${width - m.right + 42}" y="${ly + 4}">${escape(s.name)}</text>`,
    );
  });
  out.push('</svg>');
  return `${out.join('\n')}\n`;
}

/** @param {string} text */
function escape(text) {
  return text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}
