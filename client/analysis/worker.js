/**
 * The hole analysis off the page's thread (a module worker): the upload screen posts the
 * loaded level (plain data: loadLevel's output, already checked on the page) and gets back
 * the analysis, its warnings and the heatmap, all computed by the same shared/analysis as
 * the server's level workers and level-check, so the preview shows what the server will say.
 *
 *   in:  { id, level }
 *   out: { id, analysis, problems, heatmap } | { id, error }
 */
import { analyzeHole } from '../../shared/analysis/index.js';
import { heatmapSvg } from '../../shared/analysis/heatmap.js';

self.addEventListener('message', (event) => {
  const { id, level } = event.data ?? {};
  try {
    const analysed = analyzeHole(level);
    if (!analysed) {
      self.postMessage({ id, analysis: null, problems: [], heatmap: null });
      return;
    }
    const heatmap =
      analysed.scan && analysed.distance
        ? heatmapSvg(analysed.scan, level, analysed.distance)
        : null;
    self.postMessage({ id, analysis: analysed.analysis, problems: analysed.problems, heatmap });
  } catch (err) {
    self.postMessage({ id, error: String(/** @type {Error} */ (err)?.message ?? err) });
  }
});
