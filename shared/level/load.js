/**
 * loadLevel: one SVG file to the level object (exactly `level-check --json`,
 * plus `settings`). Never throws on bad input: every problem becomes an error
 * or a warning with a stable code (problems.js).
 *
 *   raw checks ─► injected parseXml ─► DOM walk (parse.js) ─► the display sanitizer
 *     (what it removes: warnings) ─► settings ─► tee/cup circles ─► walls and zones
 *     (shapes → path → flatten) ─► placement
 * The DOM walk's hiding checks and the sanitizer share one reading of the document's CSS
 * (styles.js), so they judge what players get; CSS nested too deep is STYLE_TOO_DEEP.
 */
import { attr } from './dom.js';
import { FLATTEN_TOLERANCE_RADII, resolveLimits } from './limits.js';
import { cleanName } from './name.js';
import { KINDS, readDocument } from './parse.js';
import { ZONE_KIND } from '../zone-kinds.js';
import { CODES, capRepeats, problem, quote } from './problems.js';
import { checkRaw } from './raw.js';
import { malformed, sanitizeDocument } from './sanitize.js';
import { circleOf, outlineOf, reportedId, wallSegments, zonePolygons } from './scene.js';
import { readSettings, readZoneMultiplier, readZoneSlope, readWallBumper } from './settings.js';
import { createStyles } from './styles.js';
import { validatePlacement } from './validate.js';
import { readTeleports } from './teleports.js';
import { checkMovers, readMovers } from './movers.js';

/** @typedef {import('./problems.js').Problem} Problem */
/** @typedef {import('./settings.js').LevelSettings} LevelSettings */
/**
 * @typedef {{ ok: boolean, name: string, viewBox: number[] | null,
 *   ball: { x: number, y: number, r: number } | null, cup: { x: number, y: number, r: number } | null,
 *   walls: { id: string, segments: number[][], restitution?: number, kick?: number,
 *     oneWay?: true }[],
 *   zones: { kind: string, id: string, polygon: number[][], decelMultiplier?: number,
 *     slope?: [number, number] }[],
 *   teleports?: { id: string, entry: { x: number, y: number, r: number },
 *     exit: { x: number, y: number }, exitId: string }[],
 *   movers?: import('./movers.js').LevelMover[],
 *   par: number | null, errors: Problem[], warnings: Problem[], settings: LevelSettings }} Level
 *   teleports: only when the level has any (teleports.js readTeleports)
 *   movers: only when the level has any (movers.js readMovers): createWorld's movers, in root
 *     user units and seconds, each with the id of its group
 *   walls[i].restitution, kick: a bumper's (settings.js readWallBumper; kick in radii / s);
 *   oneWay: a wall of the one-way layer, passable along its way (segments in drawing order)
 *   zones[i].kind: a zone kind of shared/zone-kinds.js; slope: a slope's pull, ball radii / s²
 *     (settings.js readZoneSlope)
 */

const MAX_NAME_CHARS = 60;

/** Layer names that look like a misspelt gameplay layer. */
const SUSPICIOUS = new Map([
  ['wall', 'walls'],
  ['tees', 'tee'],
  ['ball', 'tee'],
  ['start', 'tee'],
  ['cups', 'cup'],
  ['hole', 'cup'],
  ...Object.values(ZONE_KIND).flatMap((k) =>
    k.misspellings.map((m) => /** @type {[string, string]} */ ([m, k.layer])),
  ),
]);

/**
 * Levenshtein distance, capped at 2 (enough to spot a typo).
 * @param {string} a
 * @param {string} b
 */
function nearMiss(a, b) {
  if (Math.abs(a.length - b.length) > 1) return false;
  let prev = Array.from({ length: b.length + 1 }, (_, i) => i);
  for (let i = 1; i <= a.length; i += 1) {
    const cur = [i];
    for (let j = 1; j <= b.length; j += 1) {
      cur[j] = Math.min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1));
    }
    prev = cur;
  }
  return prev[b.length] === 1;
}

/**
 * @param {unknown} input  the SVG file: a string, or bytes (Buffer, Uint8Array)
 * @param {{ parseXml: (text: string) => Document, fileName?: string,
 *   limits?: Partial<typeof import('./limits.js').LIMITS>, totalBytes?: number }} options
 *   totalBytes: the whole file's size in bytes when `input` holds only its beginning (a reader
 *   that stops after limits.maxBytes + 1 bytes, as tools/level-check.js does); Infinity when it
 *   is unknown (a pipe, a device)
 * @returns {Level}
 */
export function loadLevel(input, options) {
  if (!options || typeof options.parseXml !== 'function') {
    throw new TypeError(
      'loadLevel needs options.parseXml (shared/level/xml-xmldom.js or xml-dom.js)',
    );
  }
  const { totalBytes } = options;
  if (totalBytes !== undefined && !(typeof totalBytes === 'number' && totalBytes >= 0)) {
    throw new TypeError('loadLevel: options.totalBytes must be a size in bytes, or Infinity');
  }
  const limits = resolveLimits(options.limits);
  const state = {
    name: /** @type {string | null} */ (null),
    viewBox: /** @type {number[] | null} */ (null),
    ball: /** @type {{ x: number, y: number, r: number } | null} */ (null),
    cup: /** @type {{ x: number, y: number, r: number } | null} */ (null),
    walls: /** @type {Level['walls']} */ ([]),
    zones: /** @type {Level['zones']} */ ([]),
    teleports: /** @type {NonNullable<Level['teleports']>} */ ([]),
    movers: /** @type {NonNullable<Level['movers']>} */ ([]),
    par: /** @type {number | null} */ (null),
    settings: /** @type {LevelSettings} */ ({}),
    errors: /** @type {Problem[]} */ ([]),
    warnings: /** @type {Problem[]} */ ([]),
  };
  try {
    run(input, options.parseXml, limits, state, totalBytes);
  } catch (err) {
    // A bug, not bad input: still an answer, never a crash of the caller.
    state.errors.push(
      problem(
        'INTERNAL_ERROR',
        `The loader failed: ${quote(err instanceof Error ? err.message : String(err), 120)}.`,
      ),
    );
  }
  let name = state.name;
  if (name !== null) {
    const clean = cleanName(name);
    if (clean.replaced > 0) {
      state.warnings.push(
        problem(
          'NAME_CHARACTERS_REPLACED',
          `The title holds ${clean.replaced} control or bidi-override character${clean.replaced === 1 ? '' : 's'}; ${clean.replaced === 1 ? 'it is' : 'they are'} taken out of the name.`,
        ),
      );
    }
    name = clean.name || null;
  }
  if (name === null) {
    const base = cleanName(
      (options.fileName ?? '').replace(/^.*[\\/]/, '').replace(/\.svg$/i, ''),
    ).name;
    name = base || 'Untitled hole';
    if (state.errors.length === 0 || state.viewBox) {
      state.warnings.push(
        problem('NAME_MISSING', `The hole has no title, so it is called ${quote(name)}.`),
      );
    }
  }
  const chars = Array.from(name);
  if (chars.length > MAX_NAME_CHARS) {
    state.warnings.push(
      problem(
        'NAME_TOO_LONG',
        `The title is ${chars.length} characters long; it is cut to ${MAX_NAME_CHARS}.`,
      ),
    );
    name = `${chars.slice(0, MAX_NAME_CHARS - 1).join('')}…`;
  }
  for (const p of [...state.errors, ...state.warnings]) {
    if (!CODES[p.code]) throw new Error(`unregistered problem code ${p.code}`);
  }
  return {
    ok: state.errors.length === 0,
    name,
    viewBox: state.viewBox,
    ball: state.ball,
    cup: state.cup,
    walls: state.walls,
    zones: state.zones,
    ...(state.teleports.length > 0 ? { teleports: state.teleports } : {}),
    ...(state.movers.length > 0 ? { movers: state.movers } : {}),
    par: state.par,
    errors: capRepeats(state.errors),
    warnings: capRepeats(state.warnings),
    settings: state.settings,
  };
}

/**
 * @param {unknown} input
 * @param {(text: string) => Document} parseXml
 * @param {typeof import('./limits.js').LIMITS} limits
 * @param {any} state
 * @param {number | undefined} totalBytes
 */
function run(input, parseXml, limits, state, totalBytes) {
  const { errors, warnings } = state;
  const raw = checkRaw(input, limits, totalBytes);
  if ('problem' in raw) {
    errors.push(raw.problem);
    return;
  }
  let doc;
  try {
    doc = parseXml(raw.text);
  } catch (err) {
    errors.push(malformed(err));
    return;
  }
  const styles = createStyles(limits);
  const read = readDocument(doc, limits, styles);
  state.viewBox = read.viewBox;
  state.name = read.name;
  errors.push(...read.errors);
  warnings.push(...read.warnings);
  if (
    errors.some(
      (e) => e.code === 'NOT_SVG' || e.code === 'TOO_DEEP' || e.code === 'TOO_MANY_ELEMENTS',
    )
  )
    return;
  // What the display sanitizer removes, on the same reading of the CSS as the checks above;
  // the warnings go last.
  const artwork = sanitizeDocument(doc, { styles, limits });
  errors.push(...styles.problems);

  const settings = readSettings(read.root);
  state.par = settings.par;
  state.settings = settings.settings;
  errors.push(...settings.errors);
  warnings.push(...settings.warnings);

  // Layers.
  const rootId = attr(read.root, 'id');
  for (const kind of KINDS) {
    // Sublayers that belong to a layer are part of it, not more layers of that name.
    const found = read.layers.filter((l) => l.kind === kind && l.home === l);
    if (found.length === 0 && (kind === 'walls' || kind === 'tee' || kind === 'cup')) {
      const labels = read.layers.map((l) => quote(l.label || '(unnamed)', 40));
      errors.push(
        problem(
          'LAYER_MISSING',
          `There is no layer named ${quote(kind)}. ${labels.length > 0 ? `Layers found: ${labels.slice(0, 12).join(', ')}${labels.length > 12 ? ', ...' : ''}.` : 'The file has no layers.'}`,
          rootId,
        ),
      );
    }
    if (found.length > 1) {
      warnings.push(
        problem(
          'LAYER_DUPLICATE',
          `${found.length} layers are named ${quote(kind)}; their objects are combined.`,
          found[1].id,
        ),
      );
    }
  }
  for (const layer of read.layers) {
    if (layer.kind && layer.home === layer) continue;
    const meant =
      SUSPICIOUS.get(layer.name) ?? KINDS.find((k) => k.length >= 4 && nearMiss(layer.name, k));
    // A sublayer named like the layer it is in ("wall" inside "walls") is what it meant to be.
    if (meant && !(layer.kind && (meant === layer.kind || meant === layer.home.name))) {
      const treated = layer.kind
        ? `is inside the ${layer.home.quoted} layer, so it is part of it`
        : 'is treated as decoration';
      warnings.push(
        problem(
          'LAYER_NAME_SUSPICIOUS',
          `The layer ${layer.quoted} ${treated}; did you mean ${quote(meant)}?`,
          layer.id,
        ),
      );
    }
  }

  // Tee and cup.
  /** @type {Record<string, string | null>} */
  const circleIds = { tee: null, cup: null };
  for (const kind of /** @type {const} */ (['tee', 'cup'])) {
    const objects = read.objects.filter((o) => o.kind === kind);
    const layer = read.layers.find((l) => l.kind === kind);
    if (objects.length === 0) {
      if (layer && !layer.hidden && !read.rejected.has(kind)) {
        errors.push(problem('LAYER_EMPTY', `The ${quote(kind)} layer has no circle.`, layer.id));
      }
      continue;
    }
    const circles = [];
    for (const obj of objects) {
      const c = circleOf(obj, limits);
      if ('error' in c) errors.push(c.error);
      else circles.push({ obj, circle: c.circle });
    }
    if (objects.length > 1) {
      const ids = objects.map((o) => quote(o.id ?? o.el.localName)).join(', ');
      errors.push(
        problem(
          'CIRCLE_MULTIPLE',
          `The ${quote(kind)} layer has ${objects.length} objects (${ids}); it needs exactly one circle.`,
          objects[1].id,
        ),
      );
    } else if (circles.length === 1) {
      if (kind === 'tee') state.ball = circles[0].circle;
      else state.cup = circles[0].circle;
      circleIds[kind] = circles[0].obj.id;
    }
  }

  // Teleporters: entry circles, each naming the circle of its exit (teleports.js).
  const teleports = readTeleports(
    read.objects.filter((o) => o.kind === 'teleports'),
    (obj) => circleOf(obj, limits),
  );
  state.teleports = teleports.teleports;
  errors.push(...teleports.errors);
  warnings.push(...teleports.warnings);

  const viewBox = state.viewBox;
  const tol = state.ball
    ? state.ball.r * FLATTEN_TOLERANCE_RADII
    : viewBox
      ? Math.min(viewBox[2], viewBox[3]) / 2000
      : 0.05;
  const counters = new Map();
  // Pieces flattening may make, all objects together: each outline claims its points before
  // computing them, so the work is bounded by the budget, not by the file's curves. An
  // outline has at most as many segments (or zone vertices) as it claimed.
  const budget = { left: limits.maxSegments };
  let overBudget = false;
  let wallRejected = false;
  let pathChars = 0;
  /** @type {Map<string, number>} */
  const idUses = new Map();
  // Each mover's group with the segments of its objects (movers.js readMovers).
  /** @type {Map<import('./parse.js').MoverGroup, { group: import('./parse.js').MoverGroup,
   *   segments: number[][], rejected: boolean }>} */
  const moverParts = new Map(
    read.moverGroups.map((group) => [group, { group, segments: [], rejected: group.rejected }]),
  );
  for (const group of read.moverGroups) {
    if (group.id) idUses.set(group.id, (idUses.get(group.id) ?? 0) + 1);
  }

  // Walls and zones.
  for (const obj of read.objects) {
    if (obj.kind === 'tee' || obj.kind === 'cup' || obj.kind === 'teleports' || overBudget) {
      continue;
    }
    if (obj.id) idUses.set(obj.id, (idUses.get(obj.id) ?? 0) + 1);
    const part = obj.group ? moverParts.get(obj.group) : undefined;
    if (obj.kind === 'movers' && !part) {
      errors.push(
        problem(
          'MOVER_NOT_IN_GROUP',
          `${obj.describe} is not in a group; each group of the "movers" layer is one mover, with its motion on the group.`,
          obj.id,
        ),
      );
      continue;
    }
    if (obj.el.localName === 'path') {
      pathChars += (attr(obj.el, 'd') ?? '').length;
      if (pathChars > limits.maxPathChars) {
        overBudget = true;
        errors.push(
          problem(
            'PATH_TOO_LONG',
            `The gameplay paths hold more than ${limits.maxPathChars} characters of path data together (reached at ${obj.describe}).`,
            obj.id,
          ),
        );
        continue;
      }
    }
    const outline = outlineOf(
      obj,
      tol,
      limits,
      budget,
      state.ball ? undefined : 'the tolerance used without a ball',
    );
    if ('error' in outline) {
      errors.push(outline.error);
      if (outline.error.code === 'TOO_MANY_SEGMENTS') overBudget = true;
      if (obj.kind === 'walls') wallRejected = true;
      if (part) part.rejected = true;
      continue;
    }
    if (part) {
      // A mover's lines and shapes, read as walls are.
      const segments = wallSegments(outline.polylines);
      if (segments.length === 0) {
        warnings.push(
          problem(
            'SHAPE_DEGENERATE',
            `${obj.describe} has no length (${outline.empty ?? 'all its points coincide'}), so it is not part of its mover.`,
            obj.id,
          ),
        );
      }
      for (const s of segments) part.segments.push(s);
      continue;
    }
    if (obj.kind === 'walls' || obj.kind === 'one-way') {
      const segments = wallSegments(outline.polylines);
      if (segments.length === 0) {
        warnings.push(
          problem(
            'SHAPE_DEGENERATE',
            `${obj.describe} has no length (${outline.empty ?? 'all its points coincide'}), so it is not a wall.`,
            obj.id,
          ),
        );
        continue;
      }
      const bumper = readWallBumper(obj);
      errors.push(...bumper.errors);
      state.walls.push({
        id: reportedId(obj, counters),
        segments,
        ...(bumper.restitution === null ? {} : { restitution: bumper.restitution }),
        ...(bumper.kick === null ? {} : { kick: bumper.kick }),
        // The one-way layer's walls let the ball through along their way (in drawing order).
        ...(obj.kind === 'one-way' ? { oneWay: true } : {}),
      });
    } else {
      if (outline.empty) {
        errors.push(
          problem(
            'ZONE_DEGENERATE',
            `${obj.describe} encloses no area (${outline.empty}).`,
            obj.id,
          ),
        );
        continue;
      }
      const zone = zonePolygons(obj, outline.polylines, tol / 100);
      if ('error' in zone) {
        errors.push(zone.error);
        continue;
      }
      if (zone.warning) warnings.push(zone.warning);
      const multiplier = readZoneMultiplier(obj);
      errors.push(...multiplier.errors);
      warnings.push(...multiplier.warnings);
      const slope = readZoneSlope(obj);
      errors.push(...slope.errors);
      warnings.push(...slope.warnings);
      const id = reportedId(obj, counters);
      const kind = obj.kind;
      for (const polygon of zone.polygons) {
        state.zones.push({
          kind,
          id,
          polygon,
          ...(multiplier.value === null ? {} : { decelMultiplier: multiplier.value }),
          ...(slope.value === null ? {} : { slope: slope.value }),
        });
      }
    }
  }
  if (!overBudget) {
    const movers = readMovers([...moverParts.values()], limits, counters);
    state.movers = movers.movers;
    errors.push(...movers.errors);
    warnings.push(...movers.warnings);
  }
  for (const [id, n] of idUses) {
    if (n > 1)
      warnings.push(
        problem('DUPLICATE_ID', `${n} gameplay objects share the id ${quote(id)}.`, id),
      );
  }
  const wallsLayer = read.layers.find((l) => l.kind === 'walls');
  const wallsHidden = read.layers.some((l) => l.kind === 'walls' && l.hidden);
  if (
    wallsLayer &&
    !wallsHidden &&
    !wallRejected &&
    !read.rejected.has('walls') &&
    state.walls.length === 0
  ) {
    errors.push(problem('LAYER_EMPTY', 'The "walls" layer has no walls.', wallsLayer.id));
  }

  // Placement.
  if (state.ball && state.cup && viewBox && !overBudget) {
    const placement = validatePlacement({
      viewBox,
      ball: state.ball,
      cup: state.cup,
      walls: state.walls,
      zones: state.zones,
      teeId: circleIds.tee,
      cupId: circleIds.cup,
      teleports: state.teleports,
      reachability: errors.length === 0,
    });
    errors.push(...placement.errors);
    warnings.push(...placement.warnings);
    const moving = checkMovers({
      movers: state.movers,
      ball: state.ball,
      cup: state.cup,
      zones: state.zones,
      walls: state.walls,
      teleports: state.teleports,
      teeId: circleIds.tee,
      cupId: circleIds.cup,
    });
    errors.push(...moving.errors);
    warnings.push(...moving.warnings);
  }

  warnings.push(...artwork.removed);
  // What is over the artwork's render budget (after the placement checks, which run only on
  // an otherwise valid level).
  errors.push(...artwork.refused);
}
