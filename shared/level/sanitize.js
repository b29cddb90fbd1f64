/**
 * The display sanitizer: rebuilds a level's artwork from the parsed tree
 * through allowlists, and serializes it itself. Nothing from the input is
 * copied through unchecked: element and attribute names come from the lists
 * below, values are checked and escaped, text is escaped.
 *
 * Kept: known SVG elements (shapes, text, containers, gradients, patterns,
 * clip paths, masks, markers, filters, embedded raster images, presentation
 * animations), presentation attributes and styles, local references (#id,
 * url(#id)). Removed: scripts, event handlers, links, foreignObject, external
 * references of any kind (images, url(), CSS imports), animation of links or of
 * anything but presentation and geometry, Inkscape's editor data, comments.
 * What it keeps stays within the render budget (render-budget.js): filters, clones,
 * patterns, masks and everything else drawn cost at most LIMITS.renderBudgetMs to paint.
 *
 * CSS (<style> sheets, style attributes, presentation attributes, animated values of
 * properties) is parsed as browsers parse it and written out from the parse by css.js,
 * through the document's one reading of it (styles.js), which the loader's hiding checks
 * share.
 */
import { PROPERTIES, checkValue, serializeDeclarations } from './css.js';
import { NS, attr, attributes, isSvg } from './dom.js';
import { layerName } from './parse.js';
import { problem, quote } from './problems.js';
import { LIMITS, resolveLimits } from './limits.js';
import { checkRaw } from './raw.js';
import { planRender } from './render-budget.js';
import { createStyles } from './styles.js';
import { parseTransform } from './transform.js';

/** @typedef {import('./problems.js').Problem} Problem */
/** @typedef {import('./styles.js').Styles} Styles */

/** SVG elements rebuilt as themselves. */
const ELEMENTS = new Set([
  'svg',
  'g',
  'defs',
  'symbol',
  'use',
  'switch',
  'title',
  'desc',
  'path',
  'rect',
  'circle',
  'ellipse',
  'line',
  'polyline',
  'polygon',
  'text',
  'tspan',
  'textPath',
  'image',
  'style',
  'linearGradient',
  'radialGradient',
  'stop',
  'pattern',
  'clipPath',
  'mask',
  'marker',
  'filter',
  'feBlend',
  'feColorMatrix',
  'feComponentTransfer',
  'feComposite',
  'feConvolveMatrix',
  'feDiffuseLighting',
  'feDisplacementMap',
  'feDistantLight',
  'feDropShadow',
  'feFlood',
  'feFuncA',
  'feFuncB',
  'feFuncG',
  'feFuncR',
  'feGaussianBlur',
  'feMerge',
  'feMergeNode',
  'feMorphology',
  'feOffset',
  'fePointLight',
  'feSpecularLighting',
  'feSpotLight',
  'feTile',
  'feTurbulence',
  'animate',
  'animateTransform',
  'animateMotion',
  'mpath',
  'set',
]);

/** Elements whose text content is kept. */
const TEXT_ELEMENTS = new Set(['title', 'desc', 'text', 'tspan', 'textPath']);

/** Non-presentation attributes allowed on any kept element (values are still checked). */
const ATTRIBUTES = new Set([
  'id',
  'class',
  'lang',
  'systemLanguage',
  'x',
  'y',
  'width',
  'height',
  'cx',
  'cy',
  'r',
  'rx',
  'ry',
  'fx',
  'fy',
  'fr',
  'x1',
  'y1',
  'x2',
  'y2',
  'points',
  'pathLength',
  'viewBox',
  'preserveAspectRatio',
  'offset',
  'gradientUnits',
  'spreadMethod',
  'patternUnits',
  'patternContentUnits',
  'clipPathUnits',
  'maskUnits',
  'maskContentUnits',
  'markerWidth',
  'markerHeight',
  'markerUnits',
  'orient',
  'refX',
  'refY',
  'filterUnits',
  'primitiveUnits',
  'in',
  'in2',
  'result',
  'stdDeviation',
  'dx',
  'dy',
  'mode',
  'type',
  'values',
  'operator',
  'k1',
  'k2',
  'k3',
  'k4',
  'scale',
  'xChannelSelector',
  'yChannelSelector',
  'baseFrequency',
  'numOctaves',
  'seed',
  'stitchTiles',
  'radius',
  'tableValues',
  'slope',
  'intercept',
  'amplitude',
  'exponent',
  'edgeMode',
  'kernelMatrix',
  'order',
  'divisor',
  'bias',
  'targetX',
  'targetY',
  'preserveAlpha',
  'surfaceScale',
  'diffuseConstant',
  'specularConstant',
  'specularExponent',
  'azimuth',
  'elevation',
  'z',
  'pointsAtX',
  'pointsAtY',
  'pointsAtZ',
  'limitingConeAngle',
  'kernelUnitLength',
  'rotate',
  'textLength',
  'lengthAdjust',
  'startOffset',
  'method',
  'spacing',
  'side',
  'attributeName',
  'attributeType',
  'begin',
  'dur',
  'end',
  'min',
  'max',
  'restart',
  'repeatCount',
  'repeatDur',
  'calcMode',
  'keyTimes',
  'keySplines',
  'from',
  'to',
  'by',
  'additive',
  'accumulate',
  'keyPoints',
  'origin',
]);

/** Attributes holding transform lists: kept only when they parse. */
const TRANSFORMS = new Set(['transform', 'gradientTransform', 'patternTransform']);
/** Path data characters (d, and animateMotion's path). */
const PATH_DATA = /^[\sMmZzLlHhVvCcSsQqTtAa0-9eE.,+-]*$/;
/** What an animation may change: presentation and geometry, never links, styles or timing. */
const ANIMATABLE = new Set([
  ...PROPERTIES,
  ...['x', 'y', 'width', 'height', 'cx', 'cy', 'r', 'rx', 'ry', 'fx', 'fy', 'x1', 'y1', 'x2', 'y2'],
  ...[
    'd',
    'points',
    'offset',
    'stdDeviation',
    'dx',
    'dy',
    'baseFrequency',
    'scale',
    'startOffset',
    'transform',
  ],
]);
const ANIMATIONS = new Set(['animate', 'animateTransform', 'animateMotion', 'set']);
/** Elements whose href may point to an element of this file. */
const LOCAL_HREF = new Set([
  'use',
  'textPath',
  'mpath',
  'linearGradient',
  'radialGradient',
  'pattern',
  'filter',
  'animate',
  'animateTransform',
  'animateMotion',
  'set',
]);
const LOCAL_REF = /^#[^\s()"'\\<>]+$/;
/** Embedded raster images only: an SVG image could nest anything. */
const DATA_IMAGE = /^data:image\/(?:png|jpe?g|gif|webp);base64,[A-Za-z0-9+/=\s]*$/i;
/** At most this many warnings per code; one more line says how many were left out. */
const MAX_REPORTS_PER_CODE = 10;

/** @param {string} s */
export function escapeText(s) {
  if (!/[&<>]/.test(s)) return s;
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

/** @param {string} s */
export function escapeAttribute(s) {
  if (!/[&<>"\t\n\r]/.test(s)) return s;
  return escapeText(s)
    .replace(/"/g, '&quot;')
    .replace(/\t/g, '&#9;')
    .replace(/\n/g, '&#10;')
    .replace(/\r/g, '&#13;');
}

/**
 * @param {Element} el
 * @returns {string | null}
 */
function hrefOf(el) {
  return (attr(el, 'href') ?? attr(el, 'href', NS.xlink))?.trim() ?? null;
}

/**
 * @param {Document} doc  parsed by a shared/level XML adapter, after the raw checks
 * @param {{ dropLayers?: string[], styles?: Styles, limits?: typeof LIMITS }} [options]
 *   dropLayers: layer names (walls, tee, ...) to leave out; styles: the document's CSS reading,
 *   to share with the loader (CSS nested too deep is in its `problems`, and left out of the
 *   artwork); limits: the render budget's among them
 * @returns {{ svg: string, removed: Problem[], refused: Problem[] }}  removed: what was left
 *   out or simplified (warnings); refused: what makes the file unacceptable, though it was left
 *   out here too (errors: over the render budget)
 */
export function sanitizeDocument(doc, options = {}) {
  const limits = options.limits ?? LIMITS;
  const styles = options.styles ?? createStyles(limits);
  const root = doc.documentElement;
  const drop = new Set((options.dropLayers ?? []).map((n) => n.trim().toLowerCase()));
  /** @type {Problem[]} */
  const removed = [];
  /** @type {Problem[]} */
  const refused = [];
  /** @type {Map<string, number>} */
  const counts = new Map();
  /**
   * @param {Problem[]} list
   * @returns {(code: string, what: string, el: Element | null) => void}
   */
  const reporter = (list) => (code, what, el) => {
    const n = (counts.get(code) ?? 0) + 1;
    counts.set(code, n);
    if (n <= MAX_REPORTS_PER_CODE) list.push(problem(code, what, el ? idOf(el) : null));
  };
  const report = reporter(removed);

  const plan = planRender(root, {
    dropLayers: drop,
    limits,
    styles,
    warn: report,
    refuse: reporter(refused),
  });

  /**
   * @param {Element} el
   * @param {boolean} inText
   * @returns {string}
   */
  const element = (el, inText) => {
    if (!isSvg(el)) {
      if (el.namespaceURI === 'http://www.w3.org/1999/xhtml') {
        const script = el.localName === 'script';
        report(
          script ? 'SCRIPT_REMOVED' : 'ELEMENT_REMOVED',
          `The HTML element <${quote(el.localName, 24).slice(1, -1)}> was removed from the artwork.`,
          el,
        );
      }
      return ''; // Inkscape and Sodipodi editor data, RDF metadata: not artwork
    }
    const name = el.localName;
    if (name === 'script' || name === 'handler' || name === 'listener') {
      report('SCRIPT_REMOVED', `A <${name}> element was removed from the artwork.`, el);
      return '';
    }
    if (name === 'foreignObject') {
      report(
        'FOREIGN_OBJECT_REMOVED',
        'A <foreignObject> (embedded HTML) was removed from the artwork.',
        el,
      );
      return '';
    }
    if (name === 'metadata') return '';
    if (name === 'a') return link(el, inText);
    if (!ELEMENTS.has(name)) {
      report(
        'ELEMENT_REMOVED',
        `The element <${name}> is not shown and was removed from the artwork.`,
        el,
      );
      return '';
    }
    if (el !== root && drop.size > 0) {
      const layer = layerName(el, root);
      if (layer !== null && drop.has(layer)) return '';
    }
    if (plan.dropped.has(el)) return ''; // over the render budget: reported by the plan
    const href = hrefOf(el);
    /** @type {string[]} */
    const out = [];
    if (name === 'image') {
      if (!href || !DATA_IMAGE.test(href)) {
        report(
          'EXTERNAL_REFERENCE_REMOVED',
          `The image ${quote(idOf(el) ?? '(no id)')} links to ${href ? quote(href, 40) : 'nothing'}; only embedded PNG, JPEG, GIF or WebP images are shown.`,
          el,
        );
        return '';
      }
      out.push(` href="${escapeAttribute(href.replace(/\s+/g, ''))}"`);
    } else if (href !== null) {
      if (LOCAL_HREF.has(name) && LOCAL_REF.test(href))
        out.push(` href="${escapeAttribute(href)}"`);
      else if (LOCAL_HREF.has(name)) {
        report(
          /^\s*javascript:/i.test(href) ? 'LINK_REMOVED' : 'EXTERNAL_REFERENCE_REMOVED',
          `The <${name}> ${quote(idOf(el) ?? '(no id)')} refers to ${quote(href, 40)}, outside the file; it was removed.`,
          el,
        );
        if (name === 'use' || ANIMATIONS.has(name)) return '';
      }
    }
    if (ANIMATIONS.has(name) && !animationAllowed(el, report, styles)) return '';

    attributeList(el, out, report, styles, plan.attribute);
    const open = el === root ? `<svg xmlns="${NS.svg}"${out.join('')}` : `<${name}${out.join('')}`;

    if (name === 'style') {
      const sheet = styles.sheet(el);
      if (sheet.report.imports > 0) {
        report(
          'STYLE_IMPORT_REMOVED',
          `A style sheet had ${sheet.report.imports} @import rule(s); they were removed.`,
          el,
        );
      }
      if (sheet.report.external > 0) {
        report(
          'EXTERNAL_REFERENCE_REMOVED',
          'A style sheet referred to files outside the level; those declarations were removed.',
          el,
        );
      }
      if (sheet.report.unsafe > 0) {
        report(
          'ATTRIBUTE_REMOVED',
          `A style sheet had ${sheet.report.unsafe} declaration(s) with values that are not allowed; they were removed.`,
          el,
        );
      }
      if (sheet.report.rules > 0) {
        report(
          'STYLE_RULE_REMOVED',
          `A style sheet had ${sheet.report.rules} rule(s) that are not kept (rules nested in rules, at-rules other than @media, @supports and @keyframes, selectors or conditions that are not allowed); they were removed.`,
          el,
        );
      }
      return sheet.css ? `${open}>${escapeText(sheet.css)}</style>` : '';
    }
    const textHere = TEXT_ELEMENTS.has(name);
    let inner = '';
    for (let child = el.firstChild; child; child = child.nextSibling) {
      if (child.nodeType === 1)
        inner += element(/** @type {Element} */ (child), inText || name === 'text');
      else if ((child.nodeType === 3 || child.nodeType === 4) && textHere)
        inner += escapeText(child.nodeValue ?? '');
    }
    return inner ? `${open}>${inner}</${name}>` : `${open}/>`;
  };

  /**
   * A link becomes a plain group (a tspan inside text): the artwork stays, the link goes.
   * @param {Element} el
   * @param {boolean} inText
   */
  const link = (el, inText) => {
    const href = hrefOf(el);
    if (href && !LOCAL_REF.test(href)) {
      report(
        'LINK_REMOVED',
        `The link to ${quote(href, 40)} was removed; its content is kept.`,
        el,
      );
    }
    const tag = inText ? 'tspan' : 'g';
    /** @type {string[]} */
    const out = [];
    attributeList(el, out, report, styles, plan.attribute);
    let inner = '';
    for (let child = el.firstChild; child; child = child.nextSibling) {
      if (child.nodeType === 1) inner += element(/** @type {Element} */ (child), inText);
      else if ((child.nodeType === 3 || child.nodeType === 4) && inText)
        inner += escapeText(child.nodeValue ?? '');
    }
    return inner ? `<${tag}${out.join('')}>${inner}</${tag}>` : '';
  };

  const svg = element(root, false);
  for (const [code, n] of counts) {
    if (n > MAX_REPORTS_PER_CODE) {
      removed.push(
        problem(
          code,
          `${n - MAX_REPORTS_PER_CODE} more removals of this kind are not listed.`,
          null,
        ),
      );
    }
  }
  return { svg, removed, refused };
}

/**
 * @param {Element} el
 * @returns {string | null}
 */
function idOf(el) {
  return attr(el, 'id');
}

/**
 * The allowed attributes of an element, checked and escaped, into `out`.
 * @param {Element} el
 * @param {string[]} out
 * @param {(code: string, what: string, el: Element | null) => void} report
 * @param {Styles} styles
 * @param {import('./render-budget.js').RenderPlan['attribute']} budget  the render budget's
 *   value for an attribute or style property (null: leave it out)
 */
function attributeList(el, out, report, styles, budget) {
  const list = el.attributes;
  for (let k = 0; k < list.length; k += 1) {
    const item = /** @type {Attr} */ (list.item(k));
    // Read straight from the DOM, not through dom.js attributes(): no object per attribute.
    const ns = item.namespaceURI || null;
    const { localName, value } = item;
    if (ns === NS.xml && (localName === 'space' || localName === 'lang')) {
      if (/^[\w-]*$/.test(value)) out.push(` xml:${localName}="${escapeAttribute(value)}"`);
      continue;
    }
    if (ns !== null) continue; // xlink:href is handled by the caller; editor data is dropped
    const name = localName;
    if (/^on/i.test(name)) {
      report(
        'EVENT_HANDLER_REMOVED',
        `The event handler ${name}=${quote(value, 32)} was removed.`,
        el,
      );
      continue;
    }
    if (name === 'href') continue;
    if (name === 'style') {
      const kept = styles.styleAttribute(el);
      for (const { kind, property } of kept.dropped) {
        report(
          kind === 'external' ? 'EXTERNAL_REFERENCE_REMOVED' : 'ATTRIBUTE_REMOVED',
          `The style property ${property} of ${quote(idOf(el) ?? el.localName)} was removed: ${kind === 'external' ? 'it refers to something outside the file' : 'its value is not allowed'}.`,
          el,
        );
      }
      if (kept.rules > 0) {
        report(
          'STYLE_RULE_REMOVED',
          `The style attribute of ${quote(idOf(el) ?? el.localName)} held ${kept.rules} rule(s), which a style attribute cannot hold; they were removed.`,
          el,
        );
      }
      /** @type {[string, string][]} */
      const within = [];
      for (const [property, v] of kept.declarations) {
        const value = budget(el, property, v);
        if (value !== null) within.push([property, value]);
      }
      if (within.length > 0) {
        out.push(` style="${escapeAttribute(serializeDeclarations(within))}"`);
      }
      continue;
    }
    if (TRANSFORMS.has(name)) {
      if (!('error' in parseTransform(value))) out.push(` ${name}="${escapeAttribute(value)}"`);
      continue;
    }
    if (name === 'd' || (name === 'path' && el.localName === 'animateMotion')) {
      if (PATH_DATA.test(value)) out.push(` ${name}="${escapeAttribute(value)}"`);
      continue;
    }
    if (name === 'class') {
      if (/^[\w\s-]*$/.test(value)) out.push(` class="${escapeAttribute(value)}"`);
      continue;
    }
    if (name === 'id') {
      out.push(` id="${escapeAttribute(value)}"`);
      continue;
    }
    if (PROPERTIES.has(name)) {
      // A presentation attribute is a CSS value: written out from its parse, like a style.
      const kept = styles.value(el, name, value);
      if (kept === null) continue;
      if ('value' in kept) {
        const within = budget(el, name, kept.value);
        if (within !== null) out.push(` ${name}="${escapeAttribute(within)}"`);
      } else {
        report(
          kept.drop === 'external' ? 'EXTERNAL_REFERENCE_REMOVED' : 'ATTRIBUTE_REMOVED',
          `The attribute ${name}=${quote(value, 40)} of ${quote(idOf(el) ?? el.localName)} was removed.`,
          el,
        );
      }
      continue;
    }
    if (!ATTRIBUTES.has(name)) continue;
    const within = budget(el, name, value);
    if (within === null) continue;
    const verdict = checkValue(within);
    if (verdict === 'ok') out.push(` ${name}="${escapeAttribute(within)}"`);
    else {
      report(
        verdict === 'external' ? 'EXTERNAL_REFERENCE_REMOVED' : 'ATTRIBUTE_REMOVED',
        `The attribute ${name}=${quote(value, 40)} of ${quote(idOf(el) ?? el.localName)} was removed.`,
        el,
      );
    }
  }
}

/**
 * Animations may change presentation and geometry only, to safe values: each value of a
 * property as the property would be kept (styles.js), any other value by checkValue.
 * @param {Element} el
 * @param {(code: string, what: string, el: Element | null) => void} report
 * @param {Styles} styles
 */
function animationAllowed(el, report, styles) {
  let target = null;
  /** @type {string[]} */
  const values = [];
  for (const a of attributes(el)) {
    if (a.ns !== null) continue;
    if (a.localName === 'attributeName') target = a.value.trim();
    if (['from', 'to', 'by'].includes(a.localName)) values.push(a.value);
    // SMIL splits values at every ";", then reads each as a value of the attribute.
    if (a.localName === 'values') values.push(...a.value.split(';'));
  }
  const name = el.localName;
  if (name === 'animateMotion') target = 'transform';
  if (
    target === null ||
    !ANIMATABLE.has(target) ||
    (target === 'transform' && name === 'animate')
  ) {
    report(
      'ANIMATION_REMOVED',
      `The <${name}> changing ${target === null ? 'nothing' : quote(target, 32)} was removed: animations may change presentation only.`,
      el,
    );
    return false;
  }
  const property = PROPERTIES.has(target);
  const allowed = (/** @type {string} */ v) => {
    if (!property) return checkValue(v) === 'ok';
    if (v.trim() === '') return true;
    const kept = styles.value(el, /** @type {string} */ (target), v);
    return kept !== null && 'value' in kept;
  };
  if (!values.every(allowed)) {
    report(
      'ANIMATION_REMOVED',
      `The <${name}> of ${quote(target, 32)} was removed: its values are not allowed.`,
      el,
    );
    return false;
  }
  return true;
}

/** Thrown by sanitizeSvg when the input cannot be read at all. */
export class LevelSanitizeError extends Error {
  /**
   * @param {Problem} cause
   */
  constructor(cause) {
    super(cause.message);
    this.name = 'LevelSanitizeError';
    /** @type {string} */
    this.code = cause.code;
    this.problem = cause;
  }
}

/**
 * The level's artwork as a safe SVG string: the raw checks, the injected
 * parser, then the allowlist rebuild. Throws LevelSanitizeError (with a
 * stable `code`) when the file cannot be read or is over a limit (STYLE_TOO_DEEP too), and
 * nothing else but the TypeError of a call without parseXml; run loadLevel first to get
 * every problem at once.
 * @param {unknown} input  string or bytes
 * @param {{ parseXml: (text: string) => Document, limits?: Partial<typeof import('./limits.js').LIMITS>,
 *   dropLayers?: string[] }} options
 * @returns {string}
 */
export function sanitizeSvg(input, options) {
  if (!options || typeof options.parseXml !== 'function') {
    throw new TypeError(
      'sanitizeSvg needs options.parseXml (shared/level/xml-xmldom.js or xml-dom.js)',
    );
  }
  const limits = resolveLimits(options.limits);
  try {
    const raw = checkRaw(input, limits);
    if ('problem' in raw) throw new LevelSanitizeError(raw.problem);
    let doc;
    try {
      doc = options.parseXml(raw.text);
    } catch (err) {
      throw new LevelSanitizeError(malformed(err));
    }
    if (!doc.documentElement || !isSvg(doc.documentElement, 'svg')) {
      throw new LevelSanitizeError(
        problem('NOT_SVG', 'The root element is not an SVG <svg> element.'),
      );
    }
    const styles = createStyles(limits);
    const { svg } = sanitizeDocument(doc, { dropLayers: options.dropLayers, styles, limits });
    if (styles.problems.length > 0) throw new LevelSanitizeError(styles.problems[0]);
    return svg;
  } catch (err) {
    if (err instanceof LevelSanitizeError) throw err;
    // A bug, not bad input: still a coded answer, never a bare error (a RangeError) for callers.
    throw new LevelSanitizeError(
      problem(
        'INTERNAL_ERROR',
        `The sanitizer failed: ${quote(err instanceof Error ? err.message : String(err), 120)}.`,
      ),
    );
  }
}

/**
 * The XML_MALFORMED problem for a parser's error.
 * @param {unknown} err
 */
export function malformed(err) {
  const message = err instanceof Error ? err.message : String(err);
  return problem('XML_MALFORMED', `The file is not well-formed XML: ${quote(message, 200)}.`);
}
