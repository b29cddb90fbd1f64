/**
 * The ball's fate, animated on the course: short effects drawn from a shot's moments
 * (client/game/shot-moments.js), so every player sees them when the ball on their screen
 * gets there, at the same time of the shot.
 *
 *   a hard wall hit   the wall flashes where the ball struck it (FLASH_MS);
 *   sand              a puff of sand where the ball runs in (PUFF_MS);
 *   water             a splash, and the ball sinks where it went in (SPLASH_MS, SINK_MS)
 *                     before it is put back;
 *   the cup           the ball sinks into the cup and a ripple spreads from it;
 *   a big score       (an ace, an albatross, an eagle) a burst of gold at the cup.
 *
 * Each is purely visual: nothing waits for it (the next shot is never delayed), and with
 * `prefers-reduced-motion: reduce` none is drawn (the game screen asks before adding).
 * `momentEffects` and `effectShape` are pure; `createFateLayer` draws them in an SVG group,
 * one frame at a time, on the game's own clock (performance.now).
 */
import { s } from '../ui/dom.js';
import { distanceToSegment } from '@shared/level/geometry.js';
import { MOMENT } from '../game/shot-moments.js';

/** The kinds of effect, by name (`data-kind` of each effect on the page). */
export const EFFECT = Object.freeze({
  FLASH: 'flash',
  PUFF: 'puff',
  SPLASH: 'splash',
  SINK: 'sink',
  RIPPLE: 'ripple',
  BURST: 'burst',
});

/** How long each effect lasts, in ms: short, so the course is clear for the next shot. */
export const EFFECT_MS = Object.freeze({
  flash: 220,
  puff: 550,
  splash: 750,
  sink: 420,
  ripple: 700,
  burst: 1200,
});

/** A wall hit flashes when its impact speed is at least this fraction of maxShotSpeed. */
export const HARD_HIT_FRACTION = 0.25;

/** The flash lights this many ball radii of the wall, centred where the ball struck. */
const FLASH_LENGTH_RADII = 7;

/** A contact this far (in ball radii) from every wall is not a wall's (a teleporter, say). */
const WALL_REACH_RADII = 1.5;

/**
 * @typedef {object} Effect
 * @property {string} kind  EFFECT
 * @property {number} x     scene units
 * @property {number} y
 * @property {string} [color]  the ball's colour (sink)
 * @property {number[]} [line]  [x1, y1, x2, y2], the lit stretch of wall (flash)
 */

/**
 * The lit stretch of the wall segment nearest to a contact, or null when no wall is within
 * reach (the ball's centre is r from the face it touches).
 * @param {number} x  the ball's centre at the contact
 * @param {number} y
 * @param {number[][]} segments  every wall segment, [x1, y1, x2, y2]
 * @param {number} r  the ball's radius
 * @returns {number[] | null}
 */
export function litStretch(x, y, segments, r) {
  let best = null;
  let bestDistance = WALL_REACH_RADII * r;
  for (const seg of segments) {
    const d = distanceToSegment(x, y, seg);
    if (d <= bestDistance) {
      bestDistance = d;
      best = seg;
    }
  }
  if (!best) return null;
  const [x1, y1, x2, y2] = best;
  const dx = x2 - x1;
  const dy = y2 - y1;
  const length = Math.hypot(dx, dy);
  if (!(length > 0)) return [x1, y1, x2, y2];
  // The foot of the perpendicular, and half the stretch either side, within the segment.
  const along = ((x - x1) * dx + (y - y1) * dy) / length;
  const half = (FLASH_LENGTH_RADII * r) / 2;
  const from = Math.max(0, along - half) / length;
  const to = Math.min(length, along + half) / length;
  return [x1 + dx * from, y1 + dy * from, x1 + dx * to, y1 + dy * to];
}

/**
 * The effects a moment of a shot makes.
 * @param {import('../game/shot-moments.js').Moment} moment
 * @param {{ maxShotSpeed: number, segments: number[][], r: number, color: string }} context
 *   segments: every wall segment; color: the ball's
 * @returns {Effect[]}
 */
export function momentEffects(moment, { maxShotSpeed, segments, r, color }) {
  const { x, y } = moment;
  switch (moment.kind) {
    case MOMENT.WALL: {
      if (!(maxShotSpeed > 0 && moment.speed >= HARD_HIT_FRACTION * maxShotSpeed)) return [];
      const line = litStretch(x, y, segments, r);
      return line ? [{ kind: EFFECT.FLASH, x, y, line }] : [];
    }
    case MOMENT.SAND:
      return [{ kind: EFFECT.PUFF, x, y }];
    case MOMENT.WATER:
      return [
        { kind: EFFECT.SPLASH, x, y },
        { kind: EFFECT.SINK, x, y, color },
      ];
    case MOMENT.CUP:
      return [
        { kind: EFFECT.SINK, x, y, color },
        { kind: EFFECT.RIPPLE, x, y },
      ];
    default:
      return [];
  }
}

/**
 * How an effect looks at progress p (0 at its start, 1 at its end): sizes in ball radii
 * (`spread`: how far its parts have flown from its centre), opacity 0 to 1.
 * @param {string} kind
 * @param {number} p
 * @returns {{ size: number, spread: number, opacity: number }}
 */
export function effectShape(kind, p) {
  const q = p < 0 ? 0 : p > 1 ? 1 : p;
  const out = 1 - (1 - q) * (1 - q); // ease out
  switch (kind) {
    case EFFECT.FLASH:
      return { size: 0.7 + 0.5 * out, spread: 0, opacity: 1 - q };
    case EFFECT.PUFF:
      return { size: 0.35 + 0.5 * out, spread: 0.4 + 2.2 * out, opacity: 0.85 * (1 - q) };
    case EFFECT.SPLASH:
      return { size: 1 + 3.5 * out, spread: 0.6 + 3 * out, opacity: 0.9 * (1 - q) };
    case EFFECT.SINK:
      // The ball shrinks as it drops, and darkens away.
      return { size: 1 - 0.85 * out, spread: 0, opacity: 1 - 0.8 * q };
    case EFFECT.RIPPLE:
      return { size: 1 + 2.5 * out, spread: 0, opacity: 0.8 * (1 - q) };
    case EFFECT.BURST:
      return {
        size: 0.8 + 0.4 * (1 - q),
        spread: 1.5 + 7 * out,
        opacity: q < 0.6 ? 1 : (1 - q) / 0.4,
      };
    default:
      return { size: 1, spread: 0, opacity: 0 };
  }
}

/** Finished effects kept per kind for reuse (createFateLayer). */
const POOL_SIZE = 24;

/** Puff grains, splash drops and burst sparks: evenly round, the same on every screen. */
const PUFF_GRAINS = 7;
const SPLASH_DROPS = 8;
const BURST_SPARKS = 14;
const BURST_COLORS = ['#ffd34d', '#fff3b0', '#ff9f1c', '#ffffff'];

/**
 * @param {SVGGElement} group  the layer, in scene units, above the ground and under the balls
 * @param {{ r: number, cupR: number }} sizes  the ball's and the cup's radius, scene units
 */
export function createFateLayer(group, { r, cupR }) {
  /** @type {Array<{ effect: Effect, atMs: number, tS: number, node: SVGElement, parts: SVGElement[], shown: boolean }>} */
  let live = [];
  /**
   * Effects that are over, out of the page, by kind, to be used again: eight balls off the
   * walls make a flash every few frames, and building its three elements was most of the
   * cost of such a frame. At most POOL_SIZE of a kind are kept.
   * @type {Map<string, Array<{ node: SVGElement, parts: SVGElement[] }>>}
   */
  const pool = new Map();

  /** @param {Effect} effect */
  function build(effect) {
    /** @type {SVGElement[]} */
    const parts = [];
    const part = (
      /** @type {string} */ tag,
      /** @type {Record<string, string | number>} */ attrs,
    ) => {
      const el = s(tag, attrs);
      parts.push(el);
      return el;
    };
    switch (effect.kind) {
      case EFFECT.FLASH: {
        const [x1, y1, x2, y2] = /** @type {number[]} */ (effect.line);
        part('line', { class: 'fate-flash-glow', x1, y1, x2, y2 });
        part('line', { class: 'fate-flash', x1, y1, x2, y2 });
        break;
      }
      case EFFECT.PUFF:
        for (let i = 0; i < PUFF_GRAINS; i++) part('circle', { class: 'fate-puff' });
        break;
      case EFFECT.SPLASH:
        part('circle', { class: 'fate-splash-ring' });
        part('circle', { class: 'fate-splash-ring' });
        for (let i = 0; i < SPLASH_DROPS; i++) part('circle', { class: 'fate-splash-drop' });
        break;
      case EFFECT.SINK:
        part('circle', { class: 'fate-sink', fill: effect.color ?? '#fff' });
        break;
      case EFFECT.RIPPLE:
        part('circle', { class: 'fate-ripple' });
        break;
      case EFFECT.BURST:
        for (let i = 0; i < BURST_SPARKS; i++) {
          part('line', { class: 'fate-spark', stroke: BURST_COLORS[i % BURST_COLORS.length] });
        }
        break;
    }
    return parts;
  }

  /**
   * @param {Effect} effect
   * @param {SVGElement[]} parts
   * @param {number} p
   */
  function draw(effect, parts, p) {
    const { size, spread, opacity } = effectShape(effect.kind, p);
    const { x, y } = effect;
    const ring = (/** @type {number} */ n, /** @type {number} */ i, /** @type {number} */ turn) => {
      const a = (2 * Math.PI * (i + turn)) / n;
      return { cx: x + Math.cos(a) * spread * r, cy: y + Math.sin(a) * spread * r };
    };
    switch (effect.kind) {
      case EFFECT.FLASH:
        parts[0].setAttribute('stroke-width', String(size * 1.6 * r));
        parts[1].setAttribute('stroke-width', String(size * 0.5 * r));
        break;
      case EFFECT.PUFF:
        parts.forEach((el, i) => {
          const { cx, cy } = ring(PUFF_GRAINS, i, 0.3);
          el.setAttribute('cx', String(cx));
          el.setAttribute('cy', String(cy));
          el.setAttribute('r', String(size * r * (i % 2 ? 0.8 : 1)));
        });
        break;
      case EFFECT.SPLASH:
        parts.forEach((el, i) => {
          if (i < 2) {
            el.setAttribute('cx', String(x));
            el.setAttribute('cy', String(y));
            el.setAttribute('r', String(size * r * (i === 0 ? 1 : 0.6)));
            el.setAttribute('stroke-width', String(0.35 * r));
          } else {
            const { cx, cy } = ring(SPLASH_DROPS, i - 2, 0);
            el.setAttribute('cx', String(cx));
            el.setAttribute('cy', String(cy));
            el.setAttribute('r', String(0.35 * r));
          }
        });
        break;
      case EFFECT.SINK:
        parts[0].setAttribute('cx', String(x));
        parts[0].setAttribute('cy', String(y));
        parts[0].setAttribute('r', String(size * r));
        break;
      case EFFECT.RIPPLE:
        parts[0].setAttribute('cx', String(x));
        parts[0].setAttribute('cy', String(y));
        parts[0].setAttribute('r', String(cupR + (size - 1) * r));
        parts[0].setAttribute('stroke-width', String(0.3 * r));
        break;
      case EFFECT.BURST:
        parts.forEach((el, i) => {
          const a = (2 * Math.PI * i) / BURST_SPARKS;
          const inner = spread * r;
          const outer = inner + size * 2 * r;
          el.setAttribute('x1', String(x + Math.cos(a) * inner));
          el.setAttribute('y1', String(y + Math.sin(a) * inner));
          el.setAttribute('x2', String(x + Math.cos(a) * outer));
          el.setAttribute('y2', String(y + Math.sin(a) * outer));
          el.setAttribute('stroke-width', String(0.45 * r));
        });
        break;
    }
    parts[0].parentElement?.setAttribute('opacity', String(opacity));
  }

  /**
   * Takes an effect out of the page, into the pool.
   * @param {{ effect: Effect, node: SVGElement, parts: SVGElement[] }} e
   */
  function retire({ effect, node, parts }) {
    node.remove();
    let kept = pool.get(effect.kind);
    if (!kept) pool.set(effect.kind, (kept = []));
    if (kept.length < POOL_SIZE) kept.push({ node, parts });
  }

  return {
    /**
     * Adds an effect that starts at `atMs` (it is not drawn before).
     * @param {Effect} effect
     * @param {number} atMs  performance.now() time of its start
     * @param {number} tS    the moment's time in its shot (for tests: `data-t`)
     */
    add(effect, atMs, tS) {
      const reused = pool.get(effect.kind)?.pop();
      if (reused) {
        // As build() and s() would make it: hidden, its moment's time, and the attributes
        // build() gives from the effect (draw() sets the rest before it is shown).
        const { node, parts } = reused;
        node.setAttribute('data-t', String(Math.round(tS * 1e6) / 1e6));
        node.setAttribute('visibility', 'hidden');
        node.removeAttribute('opacity');
        delete node.dataset.shownAtMs;
        if (effect.kind === EFFECT.FLASH) {
          const [x1, y1, x2, y2] = /** @type {number[]} */ (effect.line);
          for (const line of parts) {
            line.setAttribute('x1', String(x1));
            line.setAttribute('y1', String(y1));
            line.setAttribute('x2', String(x2));
            line.setAttribute('y2', String(y2));
          }
        } else if (effect.kind === EFFECT.SINK) {
          parts[0].setAttribute('fill', effect.color ?? '#fff');
        }
        group.append(node);
        live.push({ effect, atMs, tS, node, parts, shown: false });
        return;
      }
      const parts = build(effect);
      const node = s(
        'g',
        {
          class: `fate fate-${effect.kind}`,
          'data-testid': 'fate-effect',
          'data-kind': effect.kind,
          'data-t': String(Math.round(tS * 1e6) / 1e6),
          visibility: 'hidden',
        },
        ...parts,
      );
      group.append(node);
      live.push({ effect, atMs, tS, node, parts, shown: false });
    },

    /**
     * Draws every effect as it is at `nowMs`; those that are over are removed.
     * @param {number} nowMs
     */
    frame(nowMs) {
      if (live.length === 0) return;
      let kept = 0;
      for (const e of live) {
        const p =
          (nowMs - e.atMs) / EFFECT_MS[/** @type {keyof typeof EFFECT_MS} */ (e.effect.kind)];
        if (p >= 1) {
          retire(e);
          continue;
        }
        live[kept++] = e;
        if (p < 0) continue;
        if (!e.shown) {
          e.shown = true;
          e.node.setAttribute('visibility', 'visible');
          e.node.dataset.shownAtMs = String(Math.round(nowMs));
        }
        draw(e.effect, e.parts, p);
      }
      live.length = kept;
    },

    /** How many effects are waiting or on screen. */
    get size() {
      return live.length;
    },

    /** Takes every effect down (a new hole, a snapshot). */
    clear() {
      for (const e of live) retire(e);
      live = [];
    },
  };
}
