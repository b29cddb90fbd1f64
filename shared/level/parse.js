/**
 * The DOM walk: from a parsed Document to the root's viewBox and name, the
 * layers, and the gameplay objects with their transforms to root user units.
 *
 * A layer is a <g> with inkscape:groupmode="layer" at any depth, or any <g>
 * directly under the root (Plain SVG drops Inkscape's attributes). Its name is
 * its inkscape:label (read through the Inkscape namespace URI, whatever the
 * prefix), else its id; trimmed and compared case-insensitively. A layer named
 * for a role (walls, tee, sand...) holds objects of that role. A sublayer of such
 * a layer belongs to it: "outer" and "inner" inside "walls" hold walls, however
 * deep, unless the sublayer is itself named for another role ("water" inside
 * "walls" holds water). Any other layer is decoration, and so is what it holds,
 * except sublayers named for a role.
 */
import { NS, attr, childElements, isSvg, textOf } from './dom.js';
import { parseNumberList } from './numbers.js';
import { problem, quote } from './problems.js';
import { SHAPES } from './shapes.js';
import { hiddenBy, visibilityOf } from './style.js';
import { readAnimatedHiding } from './animated-hiding.js';
import { readStyleSheets } from './style-sheet.js';
import { createStyles } from './styles.js';
import { IDENTITY, determinant, multiply, parseTransform } from './transform.js';
import { ZONE_KIND } from '../zone-kinds.js';

/** @typedef {import('./problems.js').Problem} Problem */
/** @typedef {import('./transform.js').Matrix} Matrix */
/**
 * @typedef {string} Kind  'walls', 'tee', 'cup', 'one-way', 'teleports', 'movers', or a zone
 *   kind (shared/zone-kinds.js)
 */
/**
 * @typedef {{ kind: Kind | null, name: string, label: string, id: string | null,
 *   el: Element, hidden: boolean, quoted: string, home: Layer }} Layer
 *   quoted: the label quoted for messages (problems.js quote), once per layer
 *   home: the layer named for this one's kind: itself, or for a sublayer that takes its kind
 *     from the gameplay layer it is in, that layer (the settings a layer carries, such as
 *     data-restitution, reach the objects of its sublayers through it)
 * @typedef {{ kind: Kind, el: Element, ctm: Matrix, layer: Layer, describe: string,
 *   id: string | null, index: number, group: MoverGroup | null }} GameplayObject
 *   group: the mover an object of the movers layer belongs to (null elsewhere, and for an
 *     object of the movers layer outside every group)
 * @typedef {{ el: Element, ctm: Matrix, layer: Layer, id: string | null, describe: string,
 *   elements: number, rejected: boolean }} MoverGroup  a group directly in the movers layer (or in a sublayer of
 *   it): one mover (shared/level/movers.js). ctm: the group's own, its transform included, to
 *   root user units; elements: how many gameplay elements it holds (rejected ones included);
 *   rejected: one of them was refused here (an error already says so)
 */

/**
 * The gameplay layers, by their names: the three every hole has, the teleporters, the movers,
 * then one per zone kind.
 */
const LAYER_KINDS = new Map([
  ['walls', 'walls'],
  ['tee', 'tee'],
  ['cup', 'cup'],
  ['one-way', 'one-way'],
  ['teleports', 'teleports'],
  ['movers', 'movers'],
  ...Object.values(ZONE_KIND).map((k) => /** @type {[string, string]} */ ([k.layer, k.name])),
]);

export const KINDS = /** @type {readonly Kind[]} */ (Object.freeze([...LAYER_KINDS.values()]));

/**
 * The layers the game draws itself, moving on the hole clock, and so leaves out of a hole's
 * artwork (server/levels/prepare.js sanitizeLevel): drawn there too, a blade would stand
 * still at its pose of u = 0 under the one that turns.
 */
export const ANIMATED_LAYERS = /** @type {readonly string[]} */ (Object.freeze(['movers']));

/** Elements that draw nothing by themselves: never walked for gameplay. */
const NOT_RENDERED = new Set([
  'defs',
  'symbol',
  'clipPath',
  'mask',
  'marker',
  'pattern',
  'linearGradient',
  'radialGradient',
  'filter',
  'style',
  'script',
  'title',
  'desc',
  'metadata',
  'animate',
  'animateMotion',
  'animateTransform',
  'set',
]);

const ORDINAL = ['1st', '2nd', '3rd'];
/** @param {number} n */
const ordinal = (n) => ORDINAL[n - 1] ?? `${n}th`;

/**
 * @typedef {{ ctm: Matrix, layer: Layer | null, group: MoverGroup | null, depth: number,
 *   hidden: { reason: string, el: Element } | null,
 *   visibility: { value: string, why: string | null },
 *   badTransform: Element | null, transformError?: string, singularAt: Element | null }} Context
 */

/**
 * @param {Document} doc
 * @param {{ maxDepth: number, maxElements: number, maxCssDepth: number }} limits
 * @param {import('./styles.js').Styles} [styles]  the document's CSS as the sanitizer reads it;
 *   pass the sanitizer's own (loadLevel does) so both read each piece once
 */
export function readDocument(doc, limits, styles = createStyles(limits)) {
  /** @type {Problem[]} */
  const errors = [];
  /** @type {Problem[]} */
  const warnings = [];
  const root = doc.documentElement;
  /** @type {Layer[]} */
  const layers = [];
  /** @type {GameplayObject[]} */
  const objects = [];
  /** @type {MoverGroup[]} */
  const moverGroups = [];
  /** Gameplay kinds with an object that was rejected by an error (so the layer is not "empty"). */
  const rejected = new Set();
  const result = {
    rejected,
    root,
    errors,
    warnings,
    layers,
    objects,
    moverGroups,
    viewBox: /** @type {number[] | null} */ (null),
    name: /** @type {string | null} */ (null),
  };

  if (!root || !isSvg(root, 'svg')) {
    const what = root
      ? `<${root.localName}>${root.namespaceURI ? ` in namespace ${quote(root.namespaceURI, 60)}` : ' without the SVG namespace'}`
      : 'missing';
    errors.push(
      problem(
        'NOT_SVG',
        `The root element is ${what}; it must be <svg xmlns="http://www.w3.org/2000/svg">.`,
        null,
        root && root.localName === 'svg'
          ? 'Add xmlns="http://www.w3.org/2000/svg" to the root svg node, or save the file from Inkscape.'
          : undefined,
      ),
    );
    return result;
  }

  result.viewBox = readViewBox(root, errors);
  result.name = readName(root);
  const sheets = readStyleSheets(root, styles);
  const animated = readAnimatedHiding(root, styles);
  for (const rule of sheets.unchecked) {
    errors.push(
      problem(
        'STYLE_RULE_UNCHECKED',
        `The style rule ${quote(rule.selector, 60)} sets ${rule.declaration}, and its selector is too complex to check that it hides no gameplay object.`,
        attr(rule.styleEl, 'id'),
      ),
    );
  }
  if (attr(root, 'transform') !== null) {
    warnings.push(
      problem(
        'ROOT_TRANSFORM_IGNORED',
        'The root svg node has a transform; it is ignored.',
        attr(root, 'id'),
      ),
    );
  }

  /** @type {Map<string, number>} per layer kind and element name: how many seen, for descriptions */
  const seen = new Map();
  let elementCount = 0;
  let stopped = false;
  /** Elements whose transform flattened something, reported once each. */
  const reportedSingular = new Set();

  /**
   * @param {Element} el
   * @param {Layer} layer
   */
  const describe = (el, layer) => {
    const id = attr(el, 'id');
    if (id) return `${el.localName} ${quote(id)}`;
    const key = `${layer.name}/${el.localName}`;
    const n = (seen.get(key) ?? 0) + 1;
    seen.set(key, n);
    return `the ${ordinal(n)} ${el.localName} without an id`;
  };

  /**
   * @param {Element} el
   * @param {Context} ctx
   */
  const visit = (el, ctx) => {
    if (stopped) return;
    elementCount += 1;
    if (ctx.depth > limits.maxDepth || elementCount > limits.maxElements) {
      stopped = true;
      errors.push(
        ctx.depth > limits.maxDepth
          ? problem(
              'TOO_DEEP',
              `Elements are nested more than ${limits.maxDepth} deep.`,
              attr(el, 'id'),
            )
          : problem('TOO_MANY_ELEMENTS', `The file has more than ${limits.maxElements} elements.`),
      );
      return;
    }
    if (!isSvg(el) || NOT_RENDERED.has(el.localName)) return;
    const name = el.localName;
    const id = attr(el, 'id');

    // This element's context: transform, hiding, layer.
    /** @type {Context} */
    const here = { ...ctx, depth: ctx.depth + 1 };
    const transform = attr(el, 'transform');
    let ownTransformBad = false;
    if (transform !== null) {
      const t = parseTransform(transform);
      if ('error' in t) {
        ownTransformBad = true;
        here.badTransform ??= el;
        here.transformError = t.error;
      } else {
        here.ctm = multiply(ctx.ctm, t.matrix);
        if (!here.singularAt && Math.abs(determinant(here.ctm)) < 1e-12) here.singularAt = el;
      }
    }
    const hides = hiddenBy(el, sheets) ?? animated.get(el) ?? null;
    if (hides && !here.hidden) here.hidden = { reason: hides, el };
    const visibility = visibilityOf(el, ctx.visibility, sheets);
    here.visibility = visibility;

    if (name === 'g' && isLayerCandidate(el, root)) {
      const label = (attr(el, 'label', NS.inkscape) ?? id ?? '').trim();
      const layerName = label.toLowerCase();
      const isLayer = attr(el, 'groupmode', NS.inkscape) === 'layer' || el.parentNode === root;
      if (isLayer) {
        const hidden = Boolean(here.hidden) || here.visibility.value !== 'visible';
        const own = LAYER_KINDS.get(layerName) ?? null;
        // A sublayer of a gameplay layer is part of it, unless named for another role.
        const outer = ctx.layer?.kind ? ctx.layer : null;
        const inherits = outer !== null && (own === null || own === outer.kind);
        const kind = inherits ? outer.kind : own;
        const layer = /** @type {Layer} */ ({ kind, name: layerName, label, id, el, hidden });
        layer.quoted = quote(label);
        layer.home = inherits ? outer.home : layer;
        layers.push(layer);
        here.layer = layer;
        // A layer of another role inside a mover is not part of that mover.
        if (kind !== 'movers') here.group = null;
        if (kind && hidden) {
          rejected.add(kind);
          const why = here.hidden
            ? here.hidden.el === el
              ? here.hidden.reason
              : `${here.hidden.reason} on ${quote(attr(here.hidden.el, 'id') ?? here.hidden.el.localName)}`
            : (here.visibility.why ?? `visibility:${here.visibility.value}`);
          const which =
            layer.home === layer
              ? `The ${layer.quoted} layer`
              : `The ${layer.quoted} sublayer of ${layer.home.quoted}`;
          errors.push(
            problem(
              'LAYER_HIDDEN',
              `${which} is hidden (${why}); gameplay objects must be visible.`,
              id,
            ),
          );
        }
        // A bad transform above a gameplay layer is reported once, by the outermost one.
        if (kind && here.badTransform && (ownTransformBad || !outer)) {
          reportBadTransform(here, errors, id);
        }
      }
    }

    const layer = here.layer;
    if (!layer || !layer.kind) {
      // Decoration: only groups can hold (sub)layers.
      if (name === 'g' || name === 'a') for (const child of childElements(el)) visit(child, here);
      return;
    }
    if (layer.hidden) return; // reported once, for the layer
    const kind = layer.kind;
    if (here.group && name !== 'g' && name !== 'a') here.group.elements += 1;
    /** @param {Problem} p */
    const reject = (p) => {
      rejected.add(kind);
      if (here.group) here.group.rejected = true;
      errors.push(p);
    };

    if (layer.el !== el) {
      if (here.hidden && here.hidden.el === el) {
        reject(
          problem(
            'OBJECT_HIDDEN',
            `${capital(describe(el, layer))} in layer ${layer.quoted} is hidden (${here.hidden.reason}).`,
            id,
          ),
        );
        return;
      }
      if (ownTransformBad) {
        reportBadTransform(here, errors, id);
        rejected.add(kind);
        if (here.group) here.group.rejected = true;
        return;
      }
    }
    if (name === 'g' || name === 'a') {
      // A group directly in the movers layer (or a sublayer of it) is one mover; groups inside
      // it are part of it.
      if (name === 'g' && kind === 'movers' && !here.group && layer.el !== el) {
        here.group = {
          el,
          ctm: here.ctm,
          layer,
          id,
          // "the group "mill" in layer "movers"", or "the 2nd group without an id ...".
          describe: `${describe(el, layer)
            .replace(/^g /, 'the group ')
            .replace(/ g without/, ' group without')} in layer ${layer.quoted}`,
          elements: 0,
          rejected: false,
        };
        moverGroups.push(here.group);
      }
      for (const child of childElements(el)) visit(child, here);
      return;
    }
    if (here.visibility.value !== 'visible') {
      reject(
        problem(
          'OBJECT_HIDDEN',
          `${capital(describe(el, layer))} in layer ${layer.quoted} is hidden (${here.visibility.why ?? `visibility:${here.visibility.value}`}).`,
          id,
        ),
      );
      return;
    }
    const where = `${capital(describe(el, layer))} in layer ${layer.quoted}`;
    if (name === 'text' || name === 'flowRoot') {
      reject(
        problem('TEXT_IN_GAMEPLAY', `${where} is text; text cannot be a gameplay object.`, id),
      );
      return;
    }
    if (name === 'use') {
      reject(
        problem(
          'CLONE_IN_GAMEPLAY',
          `${where} is a clone (<use>); clones cannot be gameplay objects.`,
          id,
        ),
      );
      return;
    }
    if (name === 'image') {
      reject(
        problem(
          'IMAGE_IN_GAMEPLAY',
          `${where} is an image; images cannot be gameplay objects.`,
          id,
        ),
      );
      return;
    }
    if (!SHAPES.includes(name)) {
      reject(
        problem(
          'UNSUPPORTED_ELEMENT',
          `${where} is a <${name}>, which cannot be a gameplay object.`,
          id,
        ),
      );
      return;
    }
    if (here.singularAt) {
      const at = here.singularAt;
      if (reportedSingular.has(at)) return;
      reportedSingular.add(at);
      reject(
        problem(
          'TRANSFORM_SINGULAR',
          `${where} is squashed flat by the transform ${quote(attr(at, 'transform') ?? '', 40)}${at === el ? '' : ` of ${quote(attr(at, 'id') ?? at.localName)}`}.`,
          attr(at, 'id') ?? id,
        ),
      );
      return;
    }
    objects.push({
      kind: layer.kind,
      el,
      ctm: here.ctm,
      layer,
      describe: where,
      id,
      index: objects.length,
      group: here.group,
    });
  };

  // The root svg itself, hidden by a style sheet or an animation (its own display and opacity
  // are otherwise Inkscape's, always visible), hides every layer.
  const rootHides = hiddenBy(root, sheets) ?? animated.get(root) ?? null;
  /** @type {Context} */
  const top = {
    ctm: /** @type {Matrix} */ ([...IDENTITY]),
    layer: null,
    group: null,
    depth: 2,
    hidden: rootHides ? { reason: rootHides, el: root } : null,
    visibility: visibilityOf(root, { value: 'visible', why: null }, sheets),
    badTransform: null,
    singularAt: null,
  };
  elementCount = 1;
  for (const child of childElements(root)) visit(child, top);
  return result;
}

/** @param {string} s */
const capital = (s) => s.charAt(0).toUpperCase() + s.slice(1);

/**
 * @param {Context & { transformError?: string }} ctx
 * @param {Problem[]} errors
 * @param {string | null} fallbackId
 */
function reportBadTransform(ctx, errors, fallbackId) {
  const at = /** @type {Element} */ (ctx.badTransform);
  errors.push(
    problem(
      'TRANSFORM_INVALID',
      `The transform ${quote(attr(at, 'transform') ?? '', 60)} of ${at.localName} ${quote(attr(at, 'id') ?? '(no id)')} is not valid${ctx.transformError ? `: ${ctx.transformError}` : ''}.`,
      attr(at, 'id') ?? fallbackId,
    ),
  );
}

/**
 * The lower-case name of a layer, or null when the element is not a layer.
 * @param {Element} el
 * @param {Element} root
 */
export function layerName(el, root) {
  if (!isSvg(el, 'g') || !isLayerCandidate(el, root)) return null;
  return (attr(el, 'label', NS.inkscape) ?? attr(el, 'id') ?? '').trim().toLowerCase();
}

/**
 * @param {Element} el  a <g>
 * @param {Element} root
 */
function isLayerCandidate(el, root) {
  return el.parentNode === root || attr(el, 'groupmode', NS.inkscape) === 'layer';
}

/**
 * [x, y, width, height] from viewBox, else from width and height in px.
 * @param {Element} root
 * @param {Problem[]} errors
 */
function readViewBox(root, errors) {
  const rootId = attr(root, 'id');
  const text = attr(root, 'viewBox');
  if (text !== null) {
    const v = parseNumberList(text);
    if (v && v.length === 4 && v.every(Number.isFinite) && v[2] > 0 && v[3] > 0) {
      if (v.some((n) => Math.abs(n) >= 1e6)) {
        errors.push(
          problem(
            'VIEWBOX_INVALID',
            `The viewBox ${quote(text)} is larger than 1000000 units.`,
            rootId,
          ),
        );
        return null;
      }
      return v;
    }
    errors.push(
      problem(
        'VIEWBOX_INVALID',
        `The viewBox ${quote(text)} is not four numbers with a positive width and height.`,
        rootId,
      ),
    );
    return null;
  }
  // No viewBox: user units are px and the page is width × height.
  const w = pxLength(attr(root, 'width'));
  const h = pxLength(attr(root, 'height'));
  if (w !== null && h !== null && w > 0 && h > 0 && w < 1e6 && h < 1e6) return [0, 0, w, h];
  errors.push(
    problem(
      'VIEWBOX_INVALID',
      'The root svg node has neither a viewBox nor a width and height in absolute units.',
      rootId,
    ),
  );
  return null;
}

/** @param {string | null} text */
function pxLength(text) {
  if (text === null) return null;
  const m = /^\s*([+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?)\s*(px|mm|cm|in|pt|pc)?\s*$/i.exec(
    text,
  );
  if (!m) return null;
  const scale = { px: 1, mm: 96 / 25.4, cm: 96 / 2.54, in: 96, pt: 96 / 72, pc: 16 }[
    (m[2] ?? 'px').toLowerCase()
  ];
  return Number(m[1]) * /** @type {number} */ (scale);
}

/**
 * The <title> child of the root, else the Dublin Core title Inkscape writes
 * from Document Properties > Metadata; whitespace collapsed.
 * @param {Element} root
 * @returns {string | null}
 */
function readName(root) {
  for (const child of childElements(root)) {
    if (isSvg(child, 'title')) {
      const t = textOf(child).replace(/\s+/g, ' ').trim();
      if (t) return t;
    }
  }
  for (const meta of childElements(root)) {
    if (!isSvg(meta, 'metadata')) continue;
    const titles = meta.getElementsByTagNameNS(NS.dc, 'title');
    for (let i = 0; i < titles.length; i += 1) {
      const t = textOf(/** @type {Element} */ (titles.item(i)))
        .replace(/\s+/g, ' ')
        .trim();
      if (t) return t;
    }
  }
  return null;
}
