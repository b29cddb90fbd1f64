/**
 * The camera of a zoomed course: which part of the hole the outer <svg> shows, frame by
 * frame. It glides after the point it follows (layout.js glide), never lets that point
 * come nearer an edge of the view than MARGIN of the view's size (keepInside), and never
 * shows past the hole's bounds (cameraBox). At zoom 1 it shows the fit's whole hole.
 * No DOM here: the course view writes the box it answers into the viewBox.
 */
import { cameraBox, glide, keepInside } from './layout.js';

/** The glide's time constant, ms: a ball at rest is centred within about half a second. */
export const GLIDE_TAU_MS = 120;
/** How near an edge of the view the followed point may come, as a fraction of its size. */
export const MARGIN = 0.2;

/**
 * @typedef {{ scale: number, displayViewBox: [number, number, number, number] }} Fit
 */

export function createCamera() {
  /** @type {Fit} */
  let fit = { scale: 1, displayViewBox: [0, 0, 1, 1] };
  let widthPx = 1;
  let heightPx = 1;
  let zoom = 1;
  /** @type {[number, number, number, number]} */
  let box = [0, 0, 1, 1];
  /** The point followed, display units; null: the camera stays where it is. */
  let target = /** @type {{ x: number, y: number } | null} */ (null);
  /** The next step jumps to the target instead of gliding (a new fit, a first target). */
  let jump = true;
  let lastMs = /** @type {number | null} */ (null);

  const holeCenter = () => {
    const [x, y, w, h] = fit.displayViewBox;
    return { x: x + w / 2, y: y + h / 2 };
  };

  return {
    /**
     * A new fit, stage size or zoom: the box is recomputed at once around the target.
     * @param {Fit} nextFit
     * @param {number} stageWidthPx
     * @param {number} stageHeightPx
     * @param {number} nextZoom
     */
    setFit(nextFit, stageWidthPx, stageHeightPx, nextZoom) {
      fit = nextFit;
      widthPx = stageWidthPx;
      heightPx = stageHeightPx;
      zoom = nextZoom;
      box = cameraBox(fit, widthPx, heightPx, zoom, target ?? holeCenter());
      jump = target === null;
    },

    /**
     * The point to follow from now on (display units), or null to stay.
     * @param {{ x: number, y: number } | null} point
     */
    follow(point) {
      if (point && !target) jump = true;
      target = point ? { x: point.x, y: point.y } : null;
    },

    /**
     * Moves the box one frame towards the target.
     * @param {number} nowMs
     * @returns {boolean} whether the box moved
     */
    step(nowMs) {
      const dtMs = lastMs === null ? 0 : nowMs - lastMs;
      lastMs = nowMs;
      if (!target) return false;
      const [x0, y0, w, h] = box;
      const [tx, ty] = cameraBox(fit, widthPx, heightPx, zoom, target);
      let x = jump ? tx : glide(x0, tx, dtMs, GLIDE_TAU_MS);
      let y = jump ? ty : glide(y0, ty, dtMs, GLIDE_TAU_MS);
      jump = false;
      x = keepInside(x, w, target.x, MARGIN * w);
      y = keepInside(y, h, target.y, MARGIN * h);
      const next = cameraBox(fit, widthPx, heightPx, zoom, { x: x + w / 2, y: y + h / 2 });
      // Under a thousandth of a screen pixel: done, and the DOM is left alone.
      const eps = 1e-3 / (fit.scale * zoom);
      if (Math.abs(next[0] - x0) < eps && Math.abs(next[1] - y0) < eps) return false;
      box = next;
      return true;
    },

    /** The viewBox to show, display units. */
    get box() {
      return box;
    },
  };
}
