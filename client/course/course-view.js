/**
 * The course on screen: one <svg data-testid="course"> that fills its stage, holding
 *   - the hole's artwork: the server's sanitized SVG, drawn as an <image>, so even a
 *     sanitizer bug could not run script or load anything (SVG as an image is inert);
 *   - the walls, drawn from the physics geometry on top, so what players see is what the
 *     ball hits (a wall is the segment itself: the ball touches it at distance r);
 *   - the cup's capture ring, the ball's fate (client/course/fate-effects.js: a wall's flash,
 *     a splash, the sink into the cup), the aim line, and every player's ball with a name label.
 * Balls are positioned in scene units; labels, strokes and the small-ball halo are
 * sized in screen pixels and follow the window size.
 *
 * Where the fit would draw the ball under MIN_BALL_PX across (a small phone, a big hole),
 * a game's course (`zoomToBall`) is zoomed in until it is not, and shows the part of the
 * hole around the point it is told to follow (camera.js), unless asked for the whole hole.
 */
import { s, clear } from '../ui/dom.js';
import { fitCourse, screenToSceneDirection, sceneToDisplay, zoomForBall } from './layout.js';
import { createCamera } from './camera.js';
import { createFateLayer, momentEffects, EFFECT } from './fate-effects.js';
import { MOMENT } from '../game/shot-moments.js';
import { pointInPolygon } from '@shared/level/geometry.js';

/** Screen sizes, in CSS pixels. */
const LABEL_PX = 13;
const WALL_MIN_PX = 1.6;
const HALO_MIN_PX = 9;
/**
 * The aim line's length past the ball's edge: at least AIM_LINE_PX on screen whatever the
 * power (a 3° turn moves its tip 6 px, so a small turn is plain to see), growing with power
 * to AIM_LINE_PX + AIM_POWER_PX. The power meter shows the power exactly.
 */
const AIM_LINE_PX = 150;
const AIM_POWER_PX = 90;
/** How long the note of why aiming did nothing stays, in ms. */
const NOTE_MS = 2000;

/**
 * @typedef {object} LevelGeometry  the shape of GET /api/levels/:id (= level-check --json)
 * @property {string} name
 * @property {[number, number, number, number]} viewBox
 * @property {{ x: number, y: number, r: number }} ball
 * @property {{ x: number, y: number, r: number }} cup
 * @property {{ id: string, segments: number[][] }[]} walls
 * @property {{ entry: { x: number, y: number, r: number }, exit: { x: number, y: number } }[]} [teleports]
 * @property {{ polygon: number[][], g: number[] }[]} [slopes]  g in scene units per s²
 * @property {{ segments: number[][], pivot: number[] | null }[]} [movers]  each mover's
 *   segments as drawn (its pose at u = 0) and a rotor's pivot (null: a slide)
 */

/** One colour per teleporter, its entry ring and its exit mark alike. */
const TELEPORT_COLORS = ['#b388ff', '#40c4ff', '#ffab40', '#69f0ae', '#ff80ab', '#eeff41'];

/**
 * @typedef {object} BallView
 * @property {string} id     player id
 * @property {string} name
 * @property {string} color  CSS colour
 * @property {boolean} [mine]
 * @property {boolean} [holed]
 * @property {boolean} [offline]
 * @property {boolean} [ghost]  the record holder's ghost ("Race the record"): translucent,
 *   data-testid "ghost-ball" rather than "ball"
 */

/**
 * @param {HTMLElement} stage
 * @param {{ level: LevelGeometry, artworkUrl: string, label: string, zoomToBall?: boolean,
 *   onFit?: (fit: { needsZoom: boolean }) => void }} options
 *   zoomToBall: zoom in where the ball would be drawn too small (the game; a replay shows
 *   the whole hole); onFit: told after every fit, so a "whole hole" switch can show
 *   only where the hole needs zoom
 */
export function createCourseView(
  stage,
  { level, artworkUrl, label, zoomToBall = false, onFit = () => {} },
) {
  const [vx, vy, vw, vh] = level.viewBox;
  const r = level.ball.r;

  const artwork = s('image', {
    class: 'artwork',
    href: artworkUrl,
    x: vx,
    y: vy,
    width: vw,
    height: vh,
    preserveAspectRatio: 'xMidYMid meet',
  });
  const walls = s('g', { class: 'walls', 'aria-hidden': 'true' });
  for (const wall of level.walls) {
    const d = wall.segments.map(([x1, y1, x2, y2]) => `M${x1} ${y1}L${x2} ${y2}`).join('');
    if (d) walls.append(s('path', { class: 'wall', d, 'data-wall': wall.id }));
    if (wall.id === 'one-way' && d) walls.append(oneWayArrows(wall.segments, r));
  }
  // Movers: one group per mover, its segments as drawn, moved by setMoverPoses.
  const movers = s('g', { class: 'movers', 'aria-hidden': 'true' });
  /** @type {Array<{ group: Element, pivot: number[] | null, transform: string }>} */
  const moverNodes = (level.movers ?? []).map((m, i) => {
    const d = m.segments.map(([x1, y1, x2, y2]) => `M${x1} ${y1}L${x2} ${y2}`).join('');
    const group = s(
      'g',
      { class: 'mover', 'data-mover': String(i), 'data-testid': 'mover' },
      s('path', { class: 'wall mover-wall', d }),
    );
    movers.append(group);
    return { group, pivot: m.pivot, transform: '' };
  });
  // Slopes: shaded, with arrows down the slope (longer for a steeper one).
  const slopes = s('g', { class: 'slopes', 'aria-hidden': 'true' });
  for (const slope of level.slopes ?? []) {
    const d = `M${slope.polygon.map(([x, y]) => `${x} ${y}`).join('L')}Z`;
    slopes.append(s('path', { class: 'slope', d }), slopeArrows(slope, r));
  }
  // Teleporters: each entry ringed and its exit marked in the pair's colour.
  const teleports = s('g', { class: 'teleports', 'aria-hidden': 'true' });
  (level.teleports ?? []).forEach(({ entry, exit }, i) => {
    const color = TELEPORT_COLORS[i % TELEPORT_COLORS.length];
    teleports.append(
      s('circle', {
        class: 'teleport-entry',
        'data-teleport': String(i),
        cx: entry.x,
        cy: entry.y,
        r: entry.r,
        stroke: color,
      }),
      s('circle', {
        class: 'teleport-exit',
        'data-teleport': String(i),
        cx: exit.x,
        cy: exit.y,
        r: r * 0.9,
        stroke: color,
      }),
    );
  });
  const cupRing = s('circle', {
    class: 'cup-ring',
    cx: level.cup.x,
    cy: level.cup.y,
    r: level.cup.r,
  });
  // The ball's fate: effects over the ground and the flagstick, under the balls, none of them
  // clickable.
  const fates = /** @type {SVGGElement} */ (s('g', { class: 'fates', 'aria-hidden': 'true' }));
  const fateLayer = createFateLayer(fates, { r, cupR: level.cup.r });
  const wallSegments = level.walls.flatMap((wall) => wall.segments);
  /** Balls that go out of sight at a moment (into the cup, into the water), by start time. */
  let sinking = /** @type {Array<{ id: string, atMs: number, kind: string }>} */ ([]);
  // The flagstick at the cup (flagstick.js): over the cup ring, under the fates, the aim and
  // the balls.
  const flagLayer = s('g', { class: 'flag-layer' });
  // A dark outline under a white dashed line: it reads on light and dark artwork alike.
  const aimOutline = s('line', { class: 'aim-outline' });
  const aimLine = s('line', { class: 'aim-line' });
  const aimHead = s('path', { class: 'aim-head' });
  const aim = s('g', { class: 'aim', visibility: 'hidden' }, aimOutline, aimLine, aimHead);
  const balls = s('g', { class: 'balls' });
  // Why a try to aim did nothing ("it is not your turn"), under the ball for a moment.
  const noteText = s('text', { class: 'aim-note-text' });
  const note = s(
    'g',
    { class: 'aim-note', 'data-testid': 'aim-refusal', visibility: 'hidden' },
    noteText,
  );
  const scene = s(
    'g',
    { class: 'scene' },
    artwork,
    slopes,
    walls,
    movers,
    teleports,
    cupRing,
    flagLayer,
    fates,
    aim,
    balls,
    note,
  );
  const svg = s(
    'svg',
    {
      class: 'course',
      'data-testid': 'course',
      role: 'application',
      'aria-label': label,
      'aria-roledescription': 'minigolf course',
      tabindex: '0',
      preserveAspectRatio: 'xMidYMid meet',
    },
    s('title', {}, label),
    scene,
  );
  clear(stage).append(svg);

  /** @type {Map<string, { group: SVGGElement, label: SVGGElement, view: BallView, x: number, y: number, stack?: number, sunk?: string | null }>} */
  const ballNodes = new Map();
  let fit = fitCourse(level.viewBox, stage.clientWidth, stage.clientHeight);
  /** The zoom the ball needs (1: none), and the zoom in force (1 while the whole hole shows). */
  let neededZoom = 1;
  let zoom = 1;
  let wholeHole = false;
  /** Screen px per scene unit as drawn: the fit's scale times the zoom. */
  let scale = fit.scale;
  const camera = createCamera();
  /** The point the camera follows, scene units (kept to turn it anew with a new fit). */
  let followed = /** @type {{ x: number, y: number } | null} */ (null);
  let labelsDirty = true;
  /** @type {{ x: number, y: number, dirX: number, dirY: number, power: number } | null} */
  let aimState = null;
  let noteTimer = /** @type {ReturnType<typeof setTimeout> | undefined} */ (undefined);

  function applyFit() {
    const widthPx = stage.clientWidth;
    const heightPx = stage.clientHeight;
    fit = fitCourse(level.viewBox, widthPx, heightPx);
    neededZoom = zoomToBall ? zoomForBall(fit.scale, r) : 1;
    zoom = wholeHole ? 1 : neededZoom;
    scale = fit.scale * zoom;
    camera.follow(followed && sceneToDisplay(followed.x, followed.y, fit.rotated));
    camera.setFit(fit, widthPx, heightPx, zoom);
    showBox();
    if (fit.transform) scene.setAttribute('transform', fit.transform);
    else scene.removeAttribute('transform');
    svg.dataset.rotated = String(fit.rotated);
    svg.dataset.zoom = String(zoom);
    const px = 1 / scale; // one screen pixel in scene units
    walls.setAttribute('stroke-width', String(Math.max(0.3 * r, WALL_MIN_PX * px)));
    movers.setAttribute('stroke-width', String(Math.max(0.3 * r, WALL_MIN_PX * px)));
    cupRing.setAttribute('stroke-width', String(Math.max(0.08 * r, px)));
    aimLine.setAttribute('stroke-width', String(Math.max(0.25 * r, 3 * px)));
    aimOutline.setAttribute('stroke-width', String(Math.max(0.25 * r, 3 * px) + 4 * px));
    aimHead.setAttribute('stroke-width', String(2 * px));
    for (const node of ballNodes.values()) styleBall(node);
    labelsDirty = true;
    drawAim();
    onFit({ needsZoom: neededZoom > 1 });
  }

  function showBox() {
    svg.setAttribute('viewBox', camera.box.map((v) => +v.toFixed(3)).join(' '));
  }

  /**
   * How far above the ball centre a label sits, in scene units, for the `stack`-th of
   * several balls close together (the tee, or two balls resting side by side): labels
   * stack upwards instead of printing over one another.
   * @param {number} stack
   */
  function labelOffset(stack) {
    const px = 1 / scale;
    // A label's box is about 1.15 × LABEL_PX high (the font's ascent and descent), so a step
    // of LABEL_PX + 2 left the boxes touching: + 6 leaves a 4 px gap between them.
    return -Math.max(1.7 * r, HALO_MIN_PX * px) - 4 * px - stack * (LABEL_PX + 6) * px;
  }

  /** Stacks the labels of balls that are closer than a label's width on screen. */
  function layoutLabels() {
    labelsDirty = false;
    const nodes = [...ballNodes.values()].filter((n) => !n.view.holed);
    const near = (LABEL_PX * 4) / scale;
    nodes.forEach((node, i) => {
      let stack = 0;
      for (let j = 0; j < i; j++) {
        const other = nodes[j];
        if (Math.abs(other.x - node.x) < near && Math.abs(other.y - node.y) < near) stack++;
      }
      if (node.stack !== stack) {
        node.stack = stack;
        node.label.firstElementChild?.setAttribute('y', String(labelOffset(stack)));
      }
    });
  }

  /** @param {{ group: SVGGElement, label: SVGGElement, view: BallView, stack?: number }} node */
  function styleBall(node) {
    const px = 1 / scale;
    const [halo, body] = /** @type {SVGCircleElement[]} */ ([
      ...node.group.querySelectorAll('circle'),
    ]);
    const text = /** @type {SVGTextElement} */ (node.label.firstElementChild);
    halo.setAttribute('r', String(Math.max(1.7 * r, HALO_MIN_PX * px)));
    halo.setAttribute('stroke-width', String(Math.max(0.2 * r, 2 * px)));
    body.setAttribute('stroke-width', String(Math.max(0.12 * r, 0.75 * px)));
    text.setAttribute('font-size', String(LABEL_PX * px));
    text.setAttribute('stroke-width', String(3 * px));
    text.setAttribute('y', String(labelOffset(node.stack ?? 0)));
    // Labels stay upright on a turned course.
    if (fit.rotated) node.label.setAttribute('transform', 'rotate(-90)');
    else node.label.removeAttribute('transform');
  }

  function drawAim() {
    if (!aimState) {
      aim.setAttribute('visibility', 'hidden');
      return;
    }
    const { x, y, dirX, dirY, power } = aimState;
    const px = 1 / scale;
    // From the ball's edge (and its halo): AIM_LINE_PX on screen, more with power.
    const start = Math.max(1.4 * r, (HALO_MIN_PX + 2) * px);
    const length = start + (AIM_LINE_PX + Math.min(1, Math.max(0, power)) * AIM_POWER_PX) * px;
    const ex = x + dirX * length;
    const ey = y + dirY * length;
    for (const line of [aimOutline, aimLine]) {
      line.setAttribute('x1', String(x + dirX * start));
      line.setAttribute('y1', String(y + dirY * start));
      line.setAttribute('x2', String(ex));
      line.setAttribute('y2', String(ey));
    }
    aimLine.setAttribute(
      'stroke-dasharray',
      `${Math.max(0.6 * r, 5 * px)} ${Math.max(0.4 * r, 4 * px)}`,
    );
    const head = Math.max(1.2 * r, 9 * px);
    const nx = -dirY;
    const ny = dirX;
    aimHead.setAttribute(
      'd',
      `M${ex + dirX * head} ${ey + dirY * head}L${ex + nx * head * 0.6} ${ey + ny * head * 0.6}` +
        `L${ex - nx * head * 0.6} ${ey - ny * head * 0.6}Z`,
    );
    aim.setAttribute('visibility', 'visible');
    aim.dataset.power = power.toFixed(3);
  }

  const resizeObserver = new ResizeObserver(() => applyFit());
  resizeObserver.observe(stage);
  applyFit();

  return {
    svg,
    level,
    flagLayer,

    /** The fit in force (scale = screen px per scene unit; rotated = quarter turn). */
    get fit() {
      return fit;
    },

    /** Screen px per scene unit as drawn now: the fit's, times the zoom in force. */
    get scale() {
      return scale;
    },

    /** Whether the fit draws the ball under MIN_BALL_PX, so the course is zoomed in. */
    get needsZoom() {
      return neededZoom > 1;
    },

    /**
     * The whole hole (the fit), or the zoomed view following the ball where it needs zoom.
     * @param {boolean} whole
     */
    showWholeHole(whole) {
      if (whole === wholeHole) return;
      wholeHole = whole;
      applyFit();
    },

    /**
     * The point the zoomed view keeps in sight from now on (scene units), or null to stay.
     * @param {{ x: number, y: number } | null} point
     */
    follow(point) {
      followed = point && { x: point.x, y: point.y };
      camera.follow(followed && sceneToDisplay(followed.x, followed.y, fit.rotated));
    },

    /**
     * Puts every mover where the physics has it: `poses` is shared/physics moverPosesAt's
     * (`stride` numbers per mover, c s tx ty first: a drawn point p goes to
     * pivot + R(c, s)(p - pivot) + t), written as each group's SVG matrix (once per frame).
     * @param {ArrayLike<number>} poses
     * @param {number} stride  shared/physics POSE_STRIDE
     */
    setMoverPoses(poses, stride) {
      moverNodes.forEach((node, i) => {
        const o = stride * i;
        const c = poses[o];
        const sn = poses[o + 1];
        const [px, py] = node.pivot ?? [0, 0];
        const e = px - c * px + sn * py + poses[o + 2];
        const f = py - sn * px - c * py + poses[o + 3];
        const transform = `matrix(${c} ${sn} ${-sn} ${c} ${e} ${f})`;
        if (transform === node.transform) return;
        node.transform = transform;
        node.group.setAttribute('transform', transform);
      });
    },

    /**
     * Glides the zoomed view one frame after the point it follows (once per frame).
     * @param {number} nowMs
     */
    moveCamera(nowMs) {
      if (camera.step(nowMs)) showBox();
    },

    /**
     * Creates, updates and removes balls to match `views`; positions are kept.
     * @param {(BallView & { x: number, y: number })[]} views
     */
    setBalls(views) {
      const seen = new Set();
      for (const view of views) {
        seen.add(view.id);
        let node = ballNodes.get(view.id);
        if (!node) {
          const text = s('text', { class: 'label' });
          const labelGroup = /** @type {SVGGElement} */ (s('g', { class: 'label-group' }, text));
          const group = /** @type {SVGGElement} */ (
            s(
              'g',
              // A named picture: "Ada's ball" (a <g> with a name and no role is one that
              // screen readers may skip, and axe asks about).
              { class: 'ball', role: 'img', 'data-testid': view.ghost ? 'ghost-ball' : 'ball' },
              s('circle', { class: 'halo', r: 1, fill: 'none' }),
              s('circle', { class: 'body', r }),
              labelGroup,
            )
          );
          node = { group, label: labelGroup, view, x: view.x, y: view.y };
          ballNodes.set(view.id, node);
          balls.append(group);
          styleBall(node);
          this.setBallPosition(view.id, view.x, view.y);
        }
        node.view = view;
        const [halo, body] = node.group.querySelectorAll('circle');
        node.group.dataset.player = view.name;
        node.group.dataset.playerId = view.id;
        node.group.classList.toggle('mine', !!view.mine);
        node.group.classList.toggle('holed', !!view.holed);
        node.group.classList.toggle('offline', !!view.offline);
        node.group.classList.toggle('ghost', !!view.ghost);
        node.group.setAttribute('aria-label', view.ghost ? view.name : `${view.name}'s ball`);
        body.setAttribute('fill', view.color);
        halo.setAttribute('stroke', view.color);
        halo.setAttribute('stroke-opacity', view.mine ? '0.9' : '0.45');
        node.label.firstElementChild.textContent = view.name;
      }
      for (const [id, node] of ballNodes) {
        if (!seen.has(id)) {
          node.group.remove();
          ballNodes.delete(id);
        }
      }
      // Own ball drawn last, on top.
      for (const node of ballNodes.values()) if (node.view.mine) balls.append(node.group);
      labelsDirty = true;
    },

    /**
     * @param {string} id
     * @param {number} x  scene units
     * @param {number} y
     */
    setBallPosition(id, x, y) {
      const node = ballNodes.get(id);
      // Called every frame for every ball: touch the DOM only when the ball moved.
      if (!node || (node.x === x && node.y === y && node.group.hasAttribute('transform'))) return;
      node.x = x;
      node.y = y;
      node.group.setAttribute('transform', `translate(${x} ${y})`);
      node.group.dataset.x = String(x);
      node.group.dataset.y = String(y);
      labelsDirty = true;
    },

    /** Re-stacks the labels if a ball moved since the last call (once per frame). */
    layoutLabels() {
      if (labelsDirty) layoutLabels();
    },

    /**
     * A moment of a ball's shot (client/game/shot-moments.js), due at `atMs`: its effects are
     * drawn from then on when `animate` (not under prefers-reduced-motion), and a ball that
     * goes into the cup or the water leaves sight at that moment either way.
     * @param {string} id  the ball's player id
     * @param {import('../game/shot-moments.js').Moment} moment
     * @param {number} atMs  performance.now() time of the moment
     * @param {{ animate: boolean, maxShotSpeed: number }} options
     */
    playFate(id, moment, atMs, { animate, maxShotSpeed }) {
      const color = ballNodes.get(id)?.view.color ?? '#ffffff';
      if (animate) {
        for (const effect of momentEffects(moment, {
          maxShotSpeed,
          segments: wallSegments,
          r,
          color,
        }))
          fateLayer.add(effect, atMs, moment.tS);
      }
      if (moment.kind === MOMENT.CUP || moment.kind === MOMENT.WATER)
        sinking.push({ id, atMs, kind: moment.kind });
    },

    /**
     * A big score's burst of gold at the cup, from `atMs`.
     * @param {number} atMs
     * @param {number} tS  its time in the shot
     */
    playBurst(atMs, tS) {
      fateLayer.add({ kind: EFFECT.BURST, x: level.cup.x, y: level.cup.y }, atMs, tS);
    },

    /**
     * Draws the fate effects of this frame, and takes out of sight the balls whose moment came.
     * @param {number} nowMs
     */
    frameFates(nowMs) {
      fateLayer.frame(nowMs);
      if (sinking.length === 0) return;
      sinking = sinking.filter(({ id, atMs, kind }) => {
        if (atMs > nowMs) return true;
        const node = ballNodes.get(id);
        if (node) {
          node.sunk = kind;
          node.group.classList.add('sunk');
        }
        return false;
      });
    },

    /**
     * A ball at rest again: one that went into the water is back in sight where it was put
     * (it fades in, when `animate`). A ball in the cup stays out of sight.
     * @param {string} id
     * @param {{ animate: boolean }} options
     */
    reviveBall(id, { animate }) {
      const node = ballNodes.get(id);
      if (!node || node.sunk !== MOMENT.WATER) return;
      node.sunk = null;
      node.group.classList.remove('sunk');
      if (animate) {
        node.group.animate([{ opacity: 0 }, { opacity: 1 }], { duration: 350, easing: 'ease-out' });
      }
    },

    /** Takes every fate effect down and every ball back in sight (a new hole, a snapshot). */
    clearFates() {
      fateLayer.clear();
      sinking = [];
      for (const node of ballNodes.values()) {
        node.sunk = null;
        node.group.classList.remove('sunk');
      }
    },

    /** @param {string} id */
    ballPosition(id) {
      const node = ballNodes.get(id);
      return node ? { x: node.x, y: node.y } : null;
    },

    /**
     * Shows a short note under a ball (scene units) for `forMs`: why aiming did nothing.
     * @param {string} text
     * @param {number} x
     * @param {number} y
     * @param {number} [forMs]
     */
    showNote(text, x, y, forMs = NOTE_MS) {
      const px = 1 / scale;
      noteText.textContent = text;
      noteText.setAttribute('font-size', String(LABEL_PX * px));
      noteText.setAttribute('stroke-width', String(3 * px));
      // Below the ball, where no name label is; upright on a turned course.
      const below = Math.max(1.7 * r, HALO_MIN_PX * px) + (LABEL_PX + 4) * px;
      noteText.setAttribute('y', String(below));
      note.setAttribute('transform', `translate(${x} ${y})${fit.rotated ? ' rotate(-90)' : ''}`);
      note.setAttribute('visibility', 'visible');
      clearTimeout(noteTimer);
      noteTimer = setTimeout(() => note.setAttribute('visibility', 'hidden'), forMs);
    },

    /** @param {{ x: number, y: number, dirX: number, dirY: number, power: number } | null} state */
    setAim(state) {
      aimState = state;
      drawAim();
    },

    /**
     * A screen-space direction (pixels, y down) as a unit direction in scene units.
     * @param {number} dx
     * @param {number} dy
     */
    sceneDirection(dx, dy) {
      const d = screenToSceneDirection(dx, dy, fit.rotated);
      const length = Math.sqrt(d.x * d.x + d.y * d.y);
      return length > 0 ? { x: d.x / length, y: d.y / length } : { x: 0, y: 0 };
    },

    /**
     * The screen position (client pixels) of a scene point, for tests and overlays.
     * @param {number} x
     * @param {number} y
     */
    toClient(x, y) {
      const matrix = /** @type {SVGGElement} */ (scene).getScreenCTM();
      if (!matrix) return { x: 0, y: 0 };
      return {
        x: matrix.a * x + matrix.c * y + matrix.e,
        y: matrix.b * x + matrix.d * y + matrix.f,
      };
    },

    dispose() {
      clearTimeout(noteTimer);
      fateLayer.clear();
      resizeObserver.disconnect();
      svg.remove();
      ballNodes.clear();
    },
  };
}

/**
 * Arrows down a slope: one per ten ball radii square of it (at the centres of a grid, where
 * inside the shape), pointing along g, from 1.2 to 3 ball radii long as g grows to 200 ball
 * radii per s².
 * @param {{ polygon: number[][], g: number[] }} slope
 * @param {number} r  the ball's radius
 */
function slopeArrows({ polygon, g }, r) {
  const G = Math.hypot(g[0], g[1]);
  const xs = polygon.map((p) => p[0]);
  const ys = polygon.map((p) => p[1]);
  const step = 10 * r;
  const ux = g[0] / G;
  const uy = g[1] / G;
  const half = r * (0.6 + 0.9 * Math.min(1, G / (200 * r)));
  const parts = [];
  const x0 = Math.min(...xs);
  const y0 = Math.min(...ys);
  const nx = Math.max(1, Math.round((Math.max(...xs) - x0) / step));
  const ny = Math.max(1, Math.round((Math.max(...ys) - y0) / step));
  const cw = (Math.max(...xs) - x0) / nx;
  const ch = (Math.max(...ys) - y0) / ny;
  for (let i = 0; i < nx; i++) {
    for (let j = 0; j < ny; j++) {
      const cx = x0 + (i + 0.5) * cw;
      const cy = y0 + (j + 0.5) * ch;
      if (!pointInPolygon(cx, cy, polygon)) continue;
      const tipX = cx + ux * half;
      const tipY = cy + uy * half;
      const bx = tipX - ux * 0.6 * r;
      const by = tipY - uy * 0.6 * r;
      const sx = -uy * 0.45 * r;
      const sy = ux * 0.45 * r;
      parts.push(
        `M${cx - ux * half} ${cy - uy * half}L${tipX} ${tipY}M${bx + sx} ${by + sy}L${tipX} ${tipY}L${bx - sx} ${by - sy}`,
      );
    }
  }
  return s('path', { class: 'slope-arrow', 'data-testid': 'slope-arrow', d: parts.join('') });
}

/**
 * Arrows across each one-way wall, pointing along its way through n = (y1 - y2, x2 - x1) / L
 * (shared/physics/one-way.js): about a ball long, one per eight ball radii of wall.
 * @param {number[][]} segments
 * @param {number} r  the ball's radius
 */
function oneWayArrows(segments, r) {
  const parts = segments.flatMap(([x1, y1, x2, y2]) => {
    const len = Math.hypot(x2 - x1, y2 - y1);
    const nx = (y1 - y2) / len;
    const ny = (x2 - x1) / len;
    // One arrow per eight ball radii of wall, evenly spread, at least one.
    const count = Math.max(1, Math.floor(len / (8 * r)));
    return Array.from({ length: count }, (_, i) => {
      const f = (i + 0.5) / count;
      const mx = x1 + (x2 - x1) * f;
      const my = y1 + (y2 - y1) * f;
      const tipX = mx + nx * 1.6 * r;
      const tipY = my + ny * 1.6 * r;
      // The head: back from the tip along n, out to both sides along the wall.
      const bx = tipX - nx * 0.8 * r;
      const by = tipY - ny * 0.8 * r;
      const sx = ((x2 - x1) / len) * 0.6 * r;
      const sy = ((y2 - y1) / len) * 0.6 * r;
      return `M${mx - nx * 1.6 * r} ${my - ny * 1.6 * r}L${tipX} ${tipY}M${bx + sx} ${by + sy}L${tipX} ${tipY}L${bx - sx} ${by - sy}`;
    });
  });
  return s('path', { class: 'one-way-arrow', 'data-testid': 'one-way-arrow', d: parts.join('') });
}
