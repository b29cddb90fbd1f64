/**
 * The render budget: what a level's artwork may cost to paint. One accepted upload of 50
 * filtered rectangles took 52 s to paint as a lobby thumbnail (issue 10); every accepted
 * artwork must now paint at full size in Chromium within 200 ms.
 *
 * planRender walks the artwork as a browser draws it, before the sanitizer writes it: clones
 * are expanded; patterns, masks, clip paths and markers are drawn where they are used, with
 * the transforms, inherited styles and animations that apply there; and every drawn thing is
 * charged what it costs (RENDER_COSTS, measured by `npm run bench:render`): its element, the
 * area it covers, the height its edges span, its characters, its images' decoding, its
 * gradient stops, and the offscreen layers of filters, masks and group opacity, each as large
 * as its region on the page. Where the file leaves a size open (a <style> rule may set any
 * object's stroke width; text has no box before layout) the estimate takes the page.
 *
 * Refused (errors, the upload is rejected): what the designer drew too big: the artwork over
 * the budget, a filter parameter past its bound, too many filtered objects, references nested
 * too deep, too many gradient stops, an image of too many pixels. Simplified (warnings): what
 * cannot be seen or what the game does not draw: numOctaves past the visible ones, filters
 * inside patterns, markers, masks and clip paths or on the root, CSS filter functions,
 * references set by <style> rules, animations of filters. Either way the sanitizer leaves the
 * part out, so no artwork over budget is served, not even from a file stored earlier.
 *
 * The walk is iterative and stops charging past the budget: its work is bounded by the file's
 * size plus the budget over the cheapest thing it charges (RENDER_COSTS.elementMs).
 */
import { NS, attr, childElements, isSvg } from './dom.js';
import { filterCost, readFilter } from './filter-cost.js';
import { dataImageSize } from './image-size.js';
import { RENDER_COSTS } from './limits.js';
import { parseNumber, parseNumberList } from './numbers.js';
import { layerName } from './parse.js';
import { quote } from './problems.js';
import { createStyles } from './styles.js';
import { boxUnder, emptyBox, grow, isEmpty, shapeExtent, unite } from './render-geometry.js';
import { SHAPES } from './shapes.js';
import {
  EFFECT_PROPERTIES,
  INITIAL,
  dashPeriodOf,
  fontShorthandSize,
  fontSizeOf,
  inherit,
  isNone,
  lengthOf,
  ownProperties,
  referenceId,
} from './render-style.js';
import { IDENTITY, maxStretch, multiply, parseTransform } from './transform.js';

/** @typedef {typeof import('./limits.js').LIMITS} Limits */
/** @typedef {import('./transform.js').Matrix} Matrix */
/** @typedef {import('./path-extent.js').PathExtent} PathExtent */
/** @typedef {import('./render-style.js').Inherited} Inherited */
/** @typedef {(code: string, what: string, el: Element | null) => void} Report */

/**
 * @typedef {object} RenderPlan
 * @property {Set<Element>} dropped  elements the sanitizer leaves out
 * @property {(el: Element, name: string, value: string) => string | null} attribute
 *   the value to write for an attribute or style property of el (null: leave it out)
 * @property {number} costMs  the estimated paint time at full size of what is kept, ms
 */

/** Elements drawn where they stand. */
const GRAPHICS = new Set([
  'g',
  'a',
  'switch',
  'svg',
  'use',
  'path',
  'rect',
  'circle',
  'ellipse',
  'line',
  'polyline',
  'polygon',
  'text',
  'image',
]);
const SHAPE_TAGS = new Set(SHAPES);
const MARKABLE = new Set(['path', 'line', 'polyline', 'polygon']);
/** Children of text that hold text. */
const TEXT_CONTENT = new Set(['tspan', 'textPath', 'a']);
const ANIMATIONS = new Set(['animate', 'animateTransform', 'animateMotion', 'set']);
/** What a filter is made of: an animation of any of these redraws the filter every frame. */
const FILTER_PARTS =
  /^(?:filter|fe[A-Z][A-Za-z]*|feDistantLight|fePointLight|feSpotLight|feFunc[RGBA])$/;
/** A filter value the budget can cost: none, or one reference. */
const ONE_FILTER = /^\s*(?:none|url\(\s*(["']?)#[^\s()"'\\<>]+\1\s*\))\s*$/i;
/** Attributes whose animation moves what an element draws. */
const MOVES = new Set(['x', 'y', 'cx', 'cy', 'transform']);
/** Attributes whose animation resizes a basic shape (a path's d values are all measured). */
const RESIZES = new Set(['width', 'height', 'r', 'rx', 'ry', 'x1', 'y1', 'x2', 'y2']);
/**
 * Frames the walk may visit: ten times what the budget admits (renderBudgetMs over elementMs
 * is about 17,000), so that even a budget raised in a test cannot make it run away.
 */
const MAX_VISITS = 200_000;
/** @type {Map<string, string>} a frame's properties until it is entered */
const EMPTY_PROPS = new Map();
/** What the root element may not carry: it would apply to the whole page at once. */
const NOT_ON_ROOT = ['filter', 'mask', 'clip-path'];

/**
 * @typedef {object} Frame  one element being drawn, in one place
 * @property {Element} el
 * @property {Frame | null} parent
 * @property {Frame} owner  the frame of the element of the page this one is drawn for
 *   (itself when it is one): what is left out when it does not fit
 * @property {'main' | 'use' | 'pattern' | 'mask' | 'clip' | 'marker'} ctx
 * @property {Matrix} m            local user units to root user units
 * @property {number} stretch      how much animated transforms above may stretch it (≥ 1)
 * @property {boolean} moving      an animation moves it: its area is its box's, not clipped
 * @property {boolean} resized     an animation resizes it: its area is the most it may cover
 * @property {number} areaCap      the most one thing in it can cover, root units²
 * @property {number} depth        patterns, masks, clip paths and markers it is inside
 * @property {number} chain        clones it is inside
 * @property {number} mult         times it is drawn (a marker: at each vertex)
 * @property {Inherited} inh
 * @property {number[]} vp         its viewport's width and height, local units
 * @property {Element | null} sizeFrom  the <use> whose width and height size this symbol
 * @property {number} state        0 to enter, 1 children, 2 references, 3 layers
 * @property {Node | null} cursor  its next child
 * @property {Element | null} clone  a <use>'s target, still to walk
 * @property {Array<() => Frame | null> | null} pending  references walked after its children
 * @property {number[] | null} box  root-space box of what it draws (null: nothing yet)
 * @property {boolean} boxUnknown  it draws something of unknown extent (text)
 * @property {boolean} contributes its box is part of its parent's
 * @property {number} spent        ms charged within it so far
 * @property {boolean} gone        left out
 * @property {Map<string, string>} props
 */

/**
 * Plans the artwork's render budget. Problems go to `warn` (simplified) and `refuse`
 * (errors); the plan says what the sanitizer leaves out or rewrites.
 * @param {Element} root
 * @param {{ byId?: Map<string, Element>, dropLayers?: Set<string>, limits: Limits,
 *   styles?: import('./styles.js').Styles, warn?: Report, refuse?: Report }} options
 *   byId: elements by id, first in document order; styles: the document's reading of its CSS
 *   (each made when not given)
 * @returns {RenderPlan}
 */
export function planRender(root, options) {
  const { limits, dropLayers = new Set(), warn = () => {}, refuse = () => {} } = options;
  const byId = options.byId ?? idsOf(root);
  const styles = options.styles ?? createStyles(limits);
  const C = RENDER_COSTS;
  /** @type {Set<Element>} */
  const dropped = new Set();
  /** @type {Map<Element, Set<string>>} attributes and properties to leave out */
  const cut = new Map();
  /** @type {Map<Element, Map<string, string>>} attribute values to write instead */
  const rewrite = new Map();
  /** @param {Element} el @param {string} name */
  const cutAttribute = (el, name) => {
    const set = cut.get(el) ?? new Set();
    cut.set(el, set.add(name));
  };
  /** @param {Element} el */
  const name = (el) => quote(attr(el, 'id') ?? el.localName);
  /** @param {string | null | undefined} value */
  const targetOf = (value) => {
    const id = referenceId(value);
    return id === null ? null : (byId.get(id) ?? null);
  };

  // Full size: the page fitted into the reference screen.
  const vb = parseNumberList(attr(root, 'viewBox') ?? '') ?? [];
  const page =
    vb.length === 4 && vb.every(Number.isFinite) && vb[2] > 0 && vb[3] > 0
      ? vb
      : [0, 0, C.referenceWidthPx, C.referenceHeightPx];
  const scale = Math.min(C.referenceWidthPx / page[2], C.referenceHeightPx / page[3]);
  const pageArea = page[2] * page[3];
  const pxArea = scale * scale;
  const pageBox = [page[0], page[1], page[0] + page[2], page[1] + page[3]];
  const pageDiagonal = Math.hypot(page[2], page[3]) / Math.SQRT2;

  // 1. An index: animations by what they animate, filters, style sheets.
  /** @type {Map<Element, Element[]>} */
  const animationsOf = new Map();
  /** @type {Element[]} */
  const filters = [];
  /** @type {Element[]} */
  const sheets = [];
  let displayAnimated = false;
  {
    /** @type {Element[]} */
    const stack = [root];
    while (stack.length > 0) {
      const el = /** @type {Element} */ (stack.pop());
      if (!isSvg(el)) continue;
      if (ANIMATIONS.has(el.localName)) indexAnimation(el);
      else if (el.localName === 'filter') filters.push(el);
      else if (el.localName === 'style') sheets.push(el);
      for (let c = el.lastChild; c; c = c.previousSibling) {
        if (c.nodeType === 1) stack.push(/** @type {Element} */ (c));
      }
    }
  }
  /** @param {Element} a */
  function indexAnimation(a) {
    const href = (attr(a, 'href') ?? attr(a, 'href', NS.xlink))?.trim() ?? null;
    const of = href === null ? a.parentNode : href.startsWith('#') ? byId.get(href.slice(1)) : null;
    const what = attr(a, 'attributeName')?.trim() ?? '';
    if (what === 'display') displayAnimated = true;
    if (!of || of.nodeType !== 1) return;
    const el = /** @type {Element} */ (of);
    if (FILTER_PARTS.test(el.localName) || el.localName === 'feMergeNode') {
      dropped.add(a);
      warn(
        'ANIMATION_REMOVED',
        `The <${a.localName}> of the filter part <${el.localName}> ${name(el)} was removed: the filter would be redrawn in every frame.`,
        a,
      );
      return;
    }
    const type = attr(a, 'type')?.trim() ?? 'translate';
    if (
      a.localName === 'animateTransform' &&
      (type === 'scale' || type.startsWith('skew')) &&
      attr(a, 'accumulate')?.trim() === 'sum'
    ) {
      dropped.add(a);
      warn(
        'ANIMATION_REMOVED',
        `The <animateTransform> of ${name(el)} was removed: its ${type} accumulates, so the object would grow without end.`,
        a,
      );
      return;
    }
    if (EFFECT_PROPERTIES.has(what)) {
      dropped.add(a);
      warn(
        'ANIMATION_REMOVED',
        `The <${a.localName}> changing ${quote(what)} of ${name(el)} was removed: animations may not switch filters, masks, clip paths or markers.`,
        a,
      );
      return;
    }
    const list = animationsOf.get(el);
    if (list) list.push(a);
    else animationsOf.set(el, [a]);
  }
  /**
   * The values an animation of el gives a property or attribute.
   * @param {Element} el
   * @param {string} what
   * @returns {string[]}
   */
  const animated = (el, what) => {
    const list = animationsOf.get(el);
    if (!list) return [];
    const out = [];
    for (const a of list) {
      if (attr(a, 'attributeName')?.trim() !== what) continue;
      for (const key of ['from', 'to', 'by']) {
        const v = attr(a, key);
        if (v !== null) out.push(v);
      }
      const values = attr(a, 'values');
      if (values !== null) out.push(...values.split(';'));
    }
    return out;
  };

  // 2. Filters: their primitives, and the bounds that need no scale to judge.
  /** @type {Map<Element, import('./filter-cost.js').FilterInfo>} */
  const filterInfo = new Map();
  for (const el of filters) {
    const { info, tooComplex, lowered } = readFilter(el, limits);
    if (tooComplex) {
      dropped.add(el);
      refuse('FILTER_TOO_COMPLEX', `The filter ${name(el)} cannot be drawn: ${tooComplex}.`, el);
      continue;
    }
    for (const [primitive, attribute, value] of lowered) {
      const values = rewrite.get(primitive) ?? new Map();
      rewrite.set(primitive, values.set(attribute, value));
      warn(
        'FILTER_SIMPLIFIED',
        `The numOctaves ${quote(attr(primitive, attribute) ?? '')} of the filter ${name(el)} was lowered to ${value}: further octaves change less than one colour step.`,
        primitive,
      );
    }
    filterInfo.set(el, info);
  }

  // 3. Paint servers: stops and tile content, through href chains.
  /** @type {Map<Element, { stops: number, content: Element, ok: boolean }>} */
  const servers = new Map();
  /**
   * @param {Element} el  a gradient or a pattern
   * @returns {{ stops: number, content: Element, ok: boolean }}
   */
  const server = (el) => {
    const known = servers.get(el);
    if (known) return known;
    const kind = el.localName === 'pattern' ? 'pattern' : 'gradient';
    /** @type {Set<Element>} */
    const seen = new Set();
    let content = el;
    let found = false;
    let stops = -1;
    let ok = true;
    for (let at = /** @type {Element | undefined} */ (el), links = 0; at; links += 1) {
      if (seen.has(at)) {
        ok = false;
        refuse('REFERENCE_TOO_DEEP', `The ${kind} ${name(el)} inherits from itself.`, el);
        break;
      }
      if (links > limits.maxHrefChain) {
        ok = false;
        refuse(
          'REFERENCE_TOO_DEEP',
          `The ${kind} ${name(el)} inherits through more than ${limits.maxHrefChain} href links.`,
          el,
        );
        break;
      }
      seen.add(at);
      const kids = childElements(at);
      if (stops < 0) {
        const n = kids.filter((k) => isSvg(k, 'stop')).length;
        if (n > 0) stops = n;
      }
      if (!found && kids.length > 0) [content, found] = [at, true];
      const href = (attr(at, 'href') ?? attr(at, 'href', NS.xlink))?.trim() ?? '';
      const next = href.startsWith('#') ? byId.get(href.slice(1)) : undefined;
      at = next && isSvg(next) && /Gradient$|^pattern$/.test(next.localName) ? next : undefined;
    }
    if (kind === 'gradient' && stops > limits.maxGradientStops) {
      ok = false;
      refuse(
        'GRADIENT_TOO_COMPLEX',
        `The gradient ${name(el)} has ${stops} stops, more than ${limits.maxGradientStops}.`,
        el,
      );
    }
    if (!ok) dropped.add(el);
    const entry = { stops: Math.max(0, stops), content, ok };
    servers.set(el, entry);
    return entry;
  };

  // 4. Style sheets, as the sanitizer keeps them (styles.js: filters, masks, clip paths and
  // markers set by rules are already left out). A rule may set any object's style, so what
  // rules set counts for every object: their stroke widths, font sizes, dashes, layers, and
  // the gradients and patterns they paint with.
  const sheet = {
    strokeWidth: 0,
    stroke: false,
    fontSize: 0,
    miter: 0,
    dashPeriod: Infinity,
    layers: false,
    gradientStops: -1,
    /** @type {Set<Element>} */
    patterns: new Set(),
  };
  /**
   * @param {string} property
   * @param {string} value
   */
  const recordSheet = (property, value) => {
    if (property === 'stroke-width') {
      const w = lengthOf(value, pageDiagonal, 16);
      sheet.strokeWidth = Math.max(sheet.strokeWidth, Number.isFinite(w) ? Math.abs(w) : Infinity);
    } else if (property === 'stroke') sheet.stroke ||= !isNone(value);
    else if (property === 'font-size' || property === 'font') {
      // em and % in a rule are relative to what the object inherits: not known here.
      const relative = /(?:em|ex|%|larger)\b/i.test(value);
      const size = property === 'font' ? fontShorthandSize(value, 16) : fontSizeOf(value, 16);
      sheet.fontSize = Math.max(
        sheet.fontSize,
        Number.isFinite(size) && !relative ? size : Infinity,
      );
    } else if (property === 'stroke-miterlimit') {
      const v = parseNumber(value);
      sheet.miter = Math.max(sheet.miter, Number.isFinite(v) ? v : 4);
    } else if (property === 'stroke-dasharray') {
      sheet.dashPeriod = Math.min(sheet.dashPeriod, dashPeriodOf(value, pageDiagonal, 16));
    } else if (['opacity', 'mix-blend-mode', 'isolation'].includes(property)) sheet.layers = true;
    if (property === 'fill' || property === 'stroke') {
      const ref = targetOf(value);
      if (ref && isSvg(ref) && /Gradient$/.test(ref.localName)) {
        sheet.gradientStops = Math.max(sheet.gradientStops, server(ref).stops);
      } else if (ref && isSvg(ref, 'pattern')) sheet.patterns.add(ref);
    }
  };
  for (const el of sheets) {
    const read = styles.sheet(el);
    for (const rule of read.rules) {
      for (const [property, value] of rule.declarations) recordSheet(property, value);
    }
    if (read.report.effects > 0) {
      warn(
        'EFFECT_REMOVED',
        `A style sheet set filters, masks, clip paths or markers by rule (${read.report.effects} declaration(s)); they were removed.`,
        el,
      );
    }
  }

  // 5. The walk.
  /** @type {Map<Element, Map<string, string>>} */
  const propCache = new Map();
  /** @param {Element} el */
  const propsOf = (el) => {
    let props = propCache.get(el);
    if (!props) propCache.set(el, (props = ownProperties(el, styles)));
    return props;
  };
  /** @type {Map<Node, Inherited>} */
  const docInheritedCache = new Map();
  /**
   * What an element inherits from its place in the document (what the content of a pattern,
   * mask, clip path or marker inherits: not from the object it is drawn for).
   * @param {Node | null} node
   * @returns {Inherited}
   */
  const docInherited = (node) => {
    /** @type {Element[]} */
    const chain = [];
    let at = node;
    let inh = INITIAL;
    while (at && at.nodeType === 1) {
      const known = docInheritedCache.get(at);
      if (known) {
        inh = known;
        break;
      }
      chain.push(/** @type {Element} */ (at));
      at = at.parentNode;
    }
    for (let k = chain.length - 1; k >= 0; k -= 1) {
      const el = chain[k];
      inh = inherit(inh, propsOf(el), (what) => animated(el, what), pageDiagonal);
      docInheritedCache.set(el, inh);
    }
    return inh;
  };

  /** @type {Map<Element, PathExtent | null>} */
  const extents = new Map();
  /** @type {Set<string>} */
  const decoded = new Set();
  /** @type {Set<Element>} */
  const warned = new Set();
  /** @type {Map<Element, number>} elements open in the walk, for cycles */
  const open = new Map();
  /** @type {Frame[]} */
  const stack = [];
  let total = C.baseMs;
  let visits = 0;
  let filtered = 0;
  let overCount = 0;
  let overMs = 0;
  /** @type {Element | null} */
  let firstOver = null;
  /** @type {Map<string, Frame>} one-time costs (the first text, the first mask), by who paid */
  const setups = new Map();
  /**
   * Charges a cost paid once for the whole artwork, the first time something needs it.
   * @param {Frame} f
   * @param {string} what
   * @param {number} ms
   */
  const setup = (f, what, ms) => {
    const paid = setups.get(what);
    if (paid && !paid.owner.gone) return;
    setups.set(what, f);
    charge(f, ms / f.mult);
  };
  /** @type {Map<Element, number>} */
  const pathChars = new Map();
  /** @type {Map<number, Frame>} characters past Latin met so far (looked up once), by who paid */
  const rareCharacters = new Map();

  /**
   * @param {Frame} parent
   * @param {Element} el
   * @param {Partial<Frame>} [over]
   * @returns {Frame}
   */
  const frameFor = (parent, el, over = {}) => {
    /** @type {Frame} */
    const f = {
      el,
      parent,
      owner: parent.owner,
      ctx: parent.ctx,
      m: parent.m,
      stretch: parent.stretch,
      moving: parent.moving,
      resized: false,
      areaCap: parent.areaCap,
      depth: parent.depth,
      chain: parent.chain,
      mult: parent.mult,
      inh: parent.inh,
      vp: parent.vp,
      sizeFrom: null,
      state: 0,
      cursor: el.firstChild,
      clone: null,
      pending: null,
      box: null,
      boxUnknown: false,
      contributes: true,
      spent: 0,
      gone: false,
      props: EMPTY_PROPS,
      ...over,
    };
    if (f.ctx === 'main') f.owner = f;
    return f;
  };
  /** @param {Frame} f */
  const push = (f) => {
    visits += 1;
    open.set(f.el, (open.get(f.el) ?? 0) + 1);
    stack.push(f);
  };
  const pop = () => {
    const f = /** @type {Frame} */ (stack.pop());
    const n = /** @type {number} */ (open.get(f.el)) - 1;
    if (n === 0) open.delete(f.el);
    else open.set(f.el, n);
    return f;
  };
  /**
   * Leaves out the element of the page a frame is drawn for, with all charged to it.
   * @param {Frame} f
   */
  const dropOwner = (f) => {
    const owner = f.owner;
    if (owner.gone || owner.el === root) return 0;
    let removed = 0;
    while (stack.length > 0) {
      const top = pop();
      top.gone = true;
      removed += top.spent;
      if (top === owner) break;
    }
    total -= removed;
    dropped.add(owner.el);
    return removed;
  };
  /**
   * Charges ms (times the frame's multiplicity); past the budget the frame's owner is left out.
   * @param {Frame} f
   * @param {number} ms
   */
  const charge = (f, ms) => {
    if (f.owner.gone || !(ms > 0)) return;
    const cost = ms * f.mult;
    if (total + cost <= limits.renderBudgetMs && visits <= MAX_VISITS) {
      total += cost;
      f.spent += cost;
      return;
    }
    overCount += 1;
    firstOver ??= f.owner.el;
    overMs += cost + dropOwner(f);
  };

  /**
   * The area a frame draws into, px at full size: its box on the page (the page when unknown),
   * or, where its place on the page is not known (a pattern tile, a marker, a moving object),
   * its box's size; never more than the frame's cap.
   * @param {Frame} f
   * @param {number[] | null} box
   * @param {number} [reach]  how far beyond the page it reads, root units
   */
  const areaPx = (f, box, reach = 0) => {
    let area;
    if (f.resized) area = pageArea;
    else if (box === null || isEmpty(box)) area = box === null ? pageArea : 0;
    else if (f.moving || f.ctx === 'pattern' || f.ctx === 'marker') {
      area = (box[2] - box[0]) * (box[3] - box[1]);
    } else {
      const w = Math.min(box[2], pageBox[2] + reach) - Math.max(box[0], pageBox[0] - reach);
      const h = Math.min(box[3], pageBox[3] + reach) - Math.max(box[1], pageBox[1] - reach);
      area = w > 0 && h > 0 ? w * h : 0;
    }
    return Math.min(area, f.areaCap) * pxArea;
  };
  /**
   * Something to walk once f's children are: a reference that needs its box.
   * @param {Frame} f
   * @param {() => Frame | null} walk
   */
  const later = (f, walk) => {
    if (f.pending) f.pending.push(walk);
    else f.pending = [walk];
  };
  /**
   * Grows a frame's box to hold another.
   * @param {Frame} f
   * @param {number[]} box
   */
  const grown = (f, box) => {
    if (f.box) unite(f.box, box);
    else f.box = [...box];
  };
  /** @param {Frame} f  root units per local unit, at most */
  const stretchOf = (f) => maxStretch(f.m) * f.stretch;

  /**
   * Whether a reference may be walked: not inside itself, not nested too deep.
   * @param {Frame} f
   * @param {Element} ref
   */
  const mayEnter = (f, ref) => {
    const what = `<${ref.localName}> ${name(ref)}`;
    if (open.has(ref)) refuse('REFERENCE_TOO_DEEP', `The ${what} is drawn inside itself.`, ref);
    else if (f.depth + 1 > limits.maxReferenceDepth) {
      refuse(
        'REFERENCE_TOO_DEEP',
        `The ${what} is drawn inside more than ${limits.maxReferenceDepth} patterns, masks, clip paths or markers.`,
        ref,
      );
    } else return true;
    dropped.add(ref);
    return false;
  };

  /**
   * objectBoundingBox units as root units: the object's box (the page when unknown).
   * @param {number[] | null} box
   * @returns {Matrix}
   */
  const boxMatrix = (box) => {
    const b = box && !isEmpty(box) ? box : pageBox;
    return [b[2] - b[0], 0, 0, b[3] - b[1], b[0], b[1]];
  };

  /**
   * A viewport (a nested <svg>, a <symbol> drawn by a <use>, a marker): its position, size
   * and viewBox, into f.m and f.vp.
   * @param {Frame} f
   * @param {number} w  its width and height, the parent's units
   * @param {number} h
   * @param {number} [x]
   * @param {number} [y]
   */
  const viewport = (f, w, h, x = 0, y = 0) => {
    f.m = multiply(f.m, [1, 0, 0, 1, x, y]);
    const box = parseNumberList(attr(f.el, 'viewBox') ?? '');
    if (box && box.length === 4 && box.every(Number.isFinite) && box[2] > 0 && box[3] > 0) {
      const fit = attr(f.el, 'preserveAspectRatio') ?? '';
      let sx = w / box[2];
      let sy = h / box[3];
      if (!fit.trim().startsWith('none'))
        sx = sy = /slice/.test(fit) ? Math.max(sx, sy) : Math.min(sx, sy);
      f.m = multiply(f.m, [sx, 0, 0, sy, -box[0] * sx, -box[1] * sy]);
      f.vp = [box[2], box[3]];
    } else f.vp = [w, h];
  };

  /**
   * @param {Frame} f
   * @param {string[]} values  every fill and stroke it may be painted with
   * @param {number[] | null} box
   */
  const paint = (f, values, box) => {
    for (const value of values) {
      const el = targetOf(value);
      if (!el || !isSvg(el) || dropped.has(el)) continue;
      if (/Gradient$/.test(el.localName)) {
        const s = server(el);
        if (s.ok) charge(f, C.gradientMs + s.stops * C.gradientStopMs);
      } else if (el.localName === 'pattern') {
        const s = server(el);
        if (s.ok) later(f, () => patternFrame(f, el, s.content, box));
      }
    }
    if (sheet.gradientStops >= 0) charge(f, C.gradientMs + sheet.gradientStops * C.gradientStopMs);
    for (const pattern of sheet.patterns) {
      const s = server(pattern);
      if (s.ok && !dropped.has(pattern)) later(f, () => patternFrame(f, pattern, s.content, box));
    }
  };

  /**
   * A pattern's tile, drawn once for each object painted with it.
   * @param {Frame} f
   * @param {Element} pattern
   * @param {Element} content  the pattern of its href chain whose children are drawn
   * @param {number[] | null} box
   */
  const patternFrame = (f, pattern, content, box) => {
    if (!mayEnter(f, pattern)) return null;
    const t = parseTransform(attr(pattern, 'patternTransform') ?? '');
    const m = multiply(f.m, 'matrix' in t ? t.matrix : IDENTITY);
    const b = box && !isEmpty(box) ? box : pageBox;
    const inBox = attr(pattern, 'patternUnits')?.trim() !== 'userSpaceOnUse';
    const w = Math.abs(lengthOf(attr(pattern, 'width') ?? '0', inBox ? 1 : f.vp[0], 16));
    const h = Math.abs(lengthOf(attr(pattern, 'height') ?? '0', inBox ? 1 : f.vp[1], 16));
    // The tile, root units: the pattern's size, in the object's box or in its user space.
    const tile = inBox
      ? w * (b[2] - b[0]) * h * (b[3] - b[1])
      : w * h * stretchOf({ ...f, m }) ** 2;
    const frame = frameFor(f, content, {
      ctx: 'pattern',
      m,
      depth: f.depth + 1,
      areaCap: Math.min(f.areaCap, Number.isFinite(tile) ? tile : pageArea, pageArea),
      inh: docInherited(content.parentNode),
      contributes: false,
    });
    const viewBox = parseNumberList(attr(content, 'viewBox') ?? attr(pattern, 'viewBox') ?? '');
    if (viewBox && viewBox.length === 4 && viewBox[2] > 0 && viewBox[3] > 0) {
      // The viewBox maps onto the tile; content units are then ignored.
      const tw = inBox ? w * (b[2] - b[0]) : w * stretchOf({ ...f, m });
      const th = inBox ? h * (b[3] - b[1]) : h * stretchOf({ ...f, m });
      frame.m = [tw / viewBox[2], 0, 0, th / viewBox[3], b[0], b[1]];
      if (!inBox) frame.m = multiply(m, [w / viewBox[2], 0, 0, h / viewBox[3], 0, 0]);
    } else if (attr(pattern, 'patternContentUnits')?.trim() === 'objectBoundingBox') {
      frame.m = boxMatrix(box);
    }
    return frame;
  };

  /**
   * A marker, drawn at `count` vertices.
   * @param {Frame} f
   * @param {Element} marker
   * @param {number} count
   */
  const markerFrame = (f, marker, count) => {
    if (!mayEnter(f, marker)) return null;
    const user = attr(marker, 'markerUnits')?.trim() === 'userSpaceOnUse';
    const k = user ? 1 : Math.max(f.inh.strokeWidth, sheet.strokeWidth);
    const unit = Number.isFinite(k) ? k : pageDiagonal;
    const mw = lengthOf(attr(marker, 'markerWidth') ?? '3', f.vp[0], 16);
    const mh = lengthOf(attr(marker, 'markerHeight') ?? '3', f.vp[1], 16);
    const frame = frameFor(f, marker, {
      ctx: 'marker',
      m: multiply(f.m, [unit, 0, 0, unit, 0, 0]),
      depth: f.depth + 1,
      mult: f.mult * count,
      inh: docInherited(marker.parentNode),
      contributes: false,
    });
    // A marker is clipped to its viewport unless its overflow is visible.
    const side = unit * stretchOf(f);
    const clipped = (propsOf(marker).get('overflow') ?? '').trim() !== 'visible';
    const cap = Math.abs(mw * mh) * side * side;
    if (clipped && Number.isFinite(cap)) frame.areaCap = Math.min(frame.areaCap, cap);
    viewport(frame, Number.isFinite(mw) ? mw : 3, Number.isFinite(mh) ? mh : 3);
    return frame;
  };

  /** @param {Frame} f */
  const shape = (f) => {
    if (!extents.has(f.el)) {
      const what = (/** @type {string} */ a) => animated(f.el, a);
      extents.set(f.el, shapeExtent(f.el, f.vp, f.inh.fontSize, what));
    }
    const e = /** @type {PathExtent | null} */ (extents.get(f.el));
    if (!e) return;
    const m = f.m;
    // An edge's height on the page: |Δy'| = |b Δx + d Δy| ≤ |b| |Δx| + |d| |Δy|, and no more
    // than the page's rows, since the rasterizer clips every edge to them. A resized basic
    // shape may span the page with each of its edges.
    const rows = page[3] * scale;
    const spans = (Math.abs(m[1]) * e.travelX + Math.abs(m[3]) * e.travelY) * f.stretch * scale;
    const spansPx =
      f.resized && e.vertices === 0 ? e.edges * rows : Math.min(spans, e.edges * rows);
    const fills = f.inh.fill.filter((v) => !isNone(v));
    const strokes = f.inh.stroke.filter((v) => !isNone(v));
    const stroked = strokes.length > 0 || sheet.stroke;
    const width = Math.max(f.inh.strokeWidth, sheet.strokeWidth) * stretchOf(f);
    let box = grow(boxUnder(m, e.minX, e.minY, e.maxX, e.maxY), f.stretch);
    let area;
    if (stroked) {
      // A miter reaches out miterlimit × half the width at a sharp corner.
      const reach = (width * Math.max(f.inh.miter, sheet.miter, 1)) / 2;
      box = [box[0] - reach, box[1] - reach, box[2] + reach, box[3] + reach];
      area = areaPx(f, Number.isFinite(reach) ? box : null);
    } else area = areaPx(f, box);
    let ns = 0;
    if (fills.length > 0) ns += spansPx * C.fillEdgeNsPerPx + area * C.areaNsPerPx;
    if (stroked) ns += 2 * spansPx * C.strokeEdgeNsPerPx + area * C.areaNsPerPx;
    // Dashes, in the shape's own units: its outline's length (at most |Δx| + |Δy|) over the
    // dash period, an animated scale aside (dashes scale with the shape).
    const period = Math.min(f.inh.dashPeriod, sheet.dashPeriod);
    if (stroked && Number.isFinite(period)) {
      const dashes = Math.min((e.travelX + e.travelY) / period, C.maxDashesPerPath);
      ns += dashes * C.dashMs * 1e6;
    }
    let chars = pathChars.get(f.el);
    if (chars === undefined) {
      const data = f.el.localName === 'path' ? 'd' : 'points';
      chars = [attr(f.el, data) ?? '', ...animated(f.el, data)].reduce((n, t) => n + t.length, 0);
      pathChars.set(f.el, chars);
    }
    charge(f, ns * 1e-6 + chars * C.pathDataCharMs);
    if (f.gone) return;
    if (Number.isFinite(box[0] + box[1] + box[2] + box[3])) grown(f, box);
    else f.boxUnknown = true;
    paint(f, [...fills, ...strokes], box);
    if (!MARKABLE.has(f.el.localName)) return;
    f.inh.markers.forEach((value, k) => {
      const marker = targetOf(value);
      if (!marker || !isSvg(marker, 'marker') || dropped.has(marker)) return;
      const count = k === 1 ? e.vertices : e.subpaths;
      if (count > 0) later(f, () => markerFrame(f, marker, count));
    });
  };

  /** @param {Frame} f  a text element's own characters (its tspans are frames too) */
  const text = (f) => {
    f.boxUnknown = true;
    let chars = 0;
    let rare = 0;
    for (let c = f.el.firstChild; c; c = c.nextSibling) {
      if (c.nodeType !== 3 && c.nodeType !== 4) continue;
      const value = c.nodeValue ?? '';
      chars += value.length;
      for (let i = 0; i < value.length; i += 1) {
        const code = value.charCodeAt(i);
        if (code <= 0x24f) continue;
        const paid = rareCharacters.get(code);
        if (paid && !paid.owner.gone) continue;
        rareCharacters.set(code, f);
        rare += isCjk(code) ? C.cjkCharacterMs : C.fallbackCharacterMs;
      }
    }
    if (chars === 0) return;
    setup(f, 'text', C.textMs);
    if (f.gone) return;
    const sizePx = Math.max(f.inh.fontSize, sheet.fontSize) * stretchOf(f) * scale;
    const glyph = Math.min(sizePx * sizePx, Math.min(pageArea, f.areaCap) * pxArea);
    const paints = f.inh.stroke.some((v) => !isNone(v)) || sheet.stroke ? 2 : 1;
    // A glyph too large for the glyph cache is drawn as a path each time.
    const outline =
      sizePx > C.glyphCachePx ? Math.min(sizePx, page[3] * scale) * C.glyphNsPerFontPx : 0;
    charge(f, chars * (C.characterMs + paints * (glyph * C.areaNsPerPx + outline) * 1e-6));
    charge(f, rare / f.mult);
    if (f.gone) return;
    paint(
      f,
      [...f.inh.fill, ...f.inh.stroke].filter((v) => !isNone(v)),
      null,
    );
  };

  /** @param {Frame} f */
  const image = (f) => {
    const href = (attr(f.el, 'href') ?? attr(f.el, 'href', NS.xlink) ?? '').trim();
    const size = href.startsWith('data:') ? dataImageSize(href) : null;
    if (size) {
      const pixels = size.width * size.height;
      if (pixels > limits.maxImagePixels) {
        refuse(
          'IMAGE_TOO_LARGE',
          `The image ${name(f.el)} is ${size.width} × ${size.height} pixels, more than ${limits.maxImagePixels} in all.`,
          f.el,
        );
        dropped.add(f.el);
        return;
      }
      // The same image drawn again is decoded once.
      if (!decoded.has(href)) {
        decoded.add(href);
        charge(f, pixels * C.imageDecodeNsPerPx * 1e-6);
      }
    }
    const e = shapeExtent(f.el, f.vp, f.inh.fontSize, () => []);
    if (!e || f.gone) return;
    const box = grow(boxUnder(f.m, e.minX, e.minY, e.maxX, e.maxY), f.stretch);
    charge(f, areaPx(f, box) * C.areaNsPerPx * 1e-6);
    grown(f, box);
  };

  /** @param {Frame} f */
  const clone = (f) => {
    const href = (attr(f.el, 'href') ?? attr(f.el, 'href', NS.xlink))?.trim() ?? '';
    const el = href.startsWith('#') ? byId.get(href.slice(1)) : undefined;
    if (!el || !isSvg(el)) return;
    if (open.has(el)) {
      warn(
        'ELEMENT_REMOVED',
        `The clone ${name(f.el)} was removed: it draws itself, through ${quote(href, 40)}.`,
        f.el,
      );
      dropOwner(f);
      return;
    }
    if (f.chain + 1 > limits.maxCloneChain) {
      refuse(
        'REFERENCE_TOO_DEEP',
        `The clone ${name(f.owner.el)} is a clone of a clone more than ${limits.maxCloneChain} times over.`,
        f.owner.el,
      );
      dropOwner(f);
      return;
    }
    const x = lengthOf(attr(f.el, 'x') ?? '0', f.vp[0], f.inh.fontSize) || 0;
    const y = lengthOf(attr(f.el, 'y') ?? '0', f.vp[1], f.inh.fontSize) || 0;
    f.m = multiply(f.m, [1, 0, 0, 1, x, y]);
    f.clone = el;
  };

  /**
   * Whether a frame is text content inside a <text>.
   * @param {Frame} f
   */
  const inText = (f) => {
    for (let p = f.parent; p; p = p.parent) {
      if (p.el.localName === 'text') return true;
      if (!TEXT_CONTENT.has(p.el.localName)) return false;
    }
    return false;
  };

  /**
   * Enters an element: its transform, inherited styles, and what it draws itself.
   * @param {Frame} f
   * @returns {boolean}  false when it draws nothing (hidden, left out)
   */
  const enter = (f) => {
    const el = f.el;
    const tag = el.localName;
    if (dropped.has(el)) return false;
    if (f.ctx === 'main' && el !== root && dropLayers.size > 0) {
      const layer = layerName(el, root);
      if (layer !== null && dropLayers.has(layer)) return false;
    }
    // display:none in a style attribute: no rule can show it again, only an animation.
    if (
      !displayAnimated &&
      attr(el, 'style') !== null &&
      isNone(propsOf(el).get('display') ?? '')
    ) {
      return false;
    }
    // Charged first: past the budget, nothing more is worked out for it.
    let ms = C.elementMs;
    if (tag === 'marker') ms += C.markerMs;
    else if (tag === 'clipPath') ms += C.clipMs;
    else if (tag === 'pattern') ms += C.patternMs;
    charge(f, ms);
    if (f.gone) return false;
    const props = (f.props = propsOf(el));
    f.inh = inherit(
      f.inh,
      props,
      (what) => animated(el, what),
      Math.hypot(f.vp[0], f.vp[1]) / Math.SQRT2,
    );
    const transform = parseTransform(attr(el, 'transform') ?? '');
    if ('matrix' in transform) f.m = multiply(f.m, transform.matrix);
    for (const a of animationsOf.get(el) ?? []) {
      if (dropped.has(a)) continue;
      const what =
        a.localName === 'animateMotion' ? 'transform' : (attr(a, 'attributeName') ?? '').trim();
      if (MOVES.has(what)) f.moving = true;
      if (RESIZES.has(what)) f.resized = true;
      if (a.localName === 'animateTransform') f.stretch *= animatedStretch(a);
    }
    if ((tag === 'svg' && el !== root) || tag === 'symbol') {
      const size = (/** @type {string} */ a, /** @type {number} */ pct) => {
        const text = (f.sizeFrom && attr(f.sizeFrom, a)) ?? attr(el, a) ?? '100%';
        const v = lengthOf(text, pct, f.inh.fontSize);
        return Number.isFinite(v) && v > 0 ? v : pct;
      };
      const x = tag === 'svg' ? lengthOf(attr(el, 'x') ?? '0', f.vp[0], 16) || 0 : 0;
      const y = tag === 'svg' ? lengthOf(attr(el, 'y') ?? '0', f.vp[1], 16) || 0 : 0;
      viewport(f, size('width', f.vp[0]), size('height', f.vp[1]), x, y);
    }
    if (SHAPE_TAGS.has(tag)) shape(f);
    else if (tag === 'text' || (TEXT_CONTENT.has(tag) && inText(f))) text(f);
    else if (tag === 'image') image(f);
    else if (tag === 'use') clone(f);
    return !f.gone;
  };

  /**
   * The next frame inside f: a <use>'s target, or its next drawn child.
   * @param {Frame} f
   * @returns {Frame | null}
   */
  const nextChild = (f) => {
    if (f.clone) {
      const el = f.clone;
      f.clone = null;
      return frameFor(f, el, {
        ctx: f.ctx === 'main' ? 'use' : f.ctx,
        chain: f.chain + 1,
        sizeFrom: el.localName === 'symbol' || el.localName === 'svg' ? f.el : null,
      });
    }
    if (f.el.localName === 'use') return null;
    const textual = f.el.localName === 'text' || (TEXT_CONTENT.has(f.el.localName) && inText(f));
    while (f.cursor) {
      const node = f.cursor;
      f.cursor = node.nextSibling;
      if (node.nodeType !== 1 || !isSvg(/** @type {Element} */ (node))) continue;
      const el = /** @type {Element} */ (node);
      // defs, symbols, paint servers and the like are drawn only where they are used.
      if (textual ? TEXT_CONTENT.has(el.localName) : GRAPHICS.has(el.localName))
        return frameFor(f, el);
    }
    return null;
  };

  /**
   * Once its children are walked: the references that need its box, then its clip path and
   * mask contents as more frames.
   * @param {Frame} f
   */
  const references = (f) => {
    if (f.el === root) {
      for (const property of NOT_ON_ROOT) {
        if (f.props.has(property) && !isNone(/** @type {string} */ (f.props.get(property)))) {
          cutAttribute(root, property);
          warn(
            'EFFECT_REMOVED',
            `The ${property} of the root <svg> was removed: it would apply to the whole page at once.`,
            root,
          );
        }
      }
      return;
    }
    const box = f.boxUnknown || !f.box || isEmpty(f.box) ? null : f.box;
    const clip = targetOf(f.props.get('clip-path'));
    if (clip && isSvg(clip, 'clipPath') && !dropped.has(clip)) {
      later(f, () => {
        if (!mayEnter(f, clip)) return null;
        const inBox = attr(clip, 'clipPathUnits')?.trim() === 'objectBoundingBox';
        return frameFor(f, clip, {
          ctx: 'clip',
          m: inBox ? boxMatrix(box) : f.m,
          depth: f.depth + 1,
          inh: docInherited(clip.parentNode),
          contributes: false,
        });
      });
    }
    const mask = targetOf(f.props.get('mask'));
    if (mask && isSvg(mask, 'mask') && !dropped.has(mask)) {
      later(f, () => {
        if (!mayEnter(f, mask)) return null;
        setup(f, 'mask', C.maskSetupMs);
        // A mask inside another mask's content is drawn again for every raster tile.
        const perPx = f.ctx === 'mask' ? C.nestedMaskNsPerPx : C.maskNsPerPx;
        charge(f, C.maskMs + areaPx(f, regionOf(f, mask, box, 'maskUnits')) * perPx * 1e-6);
        if (f.gone) return null;
        const inBox = attr(mask, 'maskContentUnits')?.trim() === 'objectBoundingBox';
        return frameFor(f, mask, {
          ctx: 'mask',
          m: inBox ? boxMatrix(box) : f.m,
          depth: f.depth + 1,
          inh: docInherited(mask.parentNode),
          contributes: false,
        });
      });
    }
  };

  /**
   * The region of a filter or a mask on an object, root units: x, y, width and height in
   * objectBoundingBox units (the default, -10 % and 120 %) or in user units.
   * @param {Frame} f
   * @param {Element} el
   * @param {number[] | null} box
   * @param {string} unitsName
   * @returns {number[] | null}  null: unknown (the page)
   */
  const regionOf = (f, el, box, unitsName) => {
    const user = attr(el, unitsName)?.trim() === 'userSpaceOnUse';
    /** @type {[string, string, number][]} */
    const fields = [
      ['x', '-10%', f.vp[0]],
      ['y', '-10%', f.vp[1]],
      ['width', '120%', f.vp[0]],
      ['height', '120%', f.vp[1]],
    ];
    const [x, y, w, h] = fields.map(([a, fallback, pct]) => {
      const text = (attr(el, a) ?? fallback).trim();
      if (user) return lengthOf(text, pct, 16);
      const v = text.endsWith('%') ? parseNumber(text.slice(0, -1)) / 100 : parseNumber(text);
      return Number.isFinite(v) ? v : parseNumber(fallback.slice(0, -1)) / 100;
    });
    if (!Number.isFinite(x + y + w + h)) return null;
    if (!(w > 0 && h > 0)) return emptyBox();
    if (user) return grow(boxUnder(f.m, x, y, x + w, y + h), f.stretch);
    if (box === null) return null;
    const [bw, bh] = [box[2] - box[0], box[3] - box[1]];
    return [box[0] + x * bw, box[1] + y * bh, box[0] + (x + w) * bw, box[1] + (y + h) * bh];
  };

  /**
   * Once its content is known: its filter and its group layer.
   * @param {Frame} f
   */
  const layers = (f) => {
    const box = f.boxUnknown || !f.box || isEmpty(f.box) ? null : f.box;
    const value = f.props.get('filter');
    const filter = f.el === root || !value || !ONE_FILTER.test(value) ? null : targetOf(value);
    const info = filter && !dropped.has(filter) ? filterInfo.get(filter) : undefined;
    if (filter && info) {
      if (f.ctx !== 'main' && f.ctx !== 'use') {
        cutAttribute(f.el, 'filter');
        if (!warned.has(f.el)) {
          warned.add(f.el);
          const where = f.ctx === 'clip' ? 'clip path' : f.ctx;
          warn(
            'EFFECT_REMOVED',
            `The filter of ${name(f.el)} was removed: it is inside a ${where}, where it would be redrawn for every use.`,
            f.el,
          );
        }
      } else if ((filtered += f.mult) > limits.maxFilteredObjects) {
        if (filtered - f.mult <= limits.maxFilteredObjects) {
          refuse(
            'TOO_MANY_FILTERED_OBJECTS',
            `More than ${limits.maxFilteredObjects} objects are drawn with a filter (clones included), from ${name(f.owner.el)} on.`,
            f.owner.el,
          );
        }
        cutAttribute(f.el, 'filter');
      } else {
        const b = box ?? pageBox;
        const pxPerUnit = info.boxUnits
          ? Math.max(b[2] - b[0], b[3] - b[1]) * scale
          : stretchOf(f) * scale;
        const cost = filterCost(info, pxPerUnit, limits);
        if (cost.over) {
          refuse(
            'FILTER_TOO_COMPLEX',
            `The filter ${name(filter)} on ${name(f.el)} cannot be drawn: ${cost.over}.`,
            filter,
          );
          dropped.add(filter);
        } else {
          const region = regionOf(f, filter, box, 'filterUnits');
          const area = areaPx(f, region, cost.reachPx / scale);
          charge(f, C.filterMs + area * (C.filterNsPerPx + cost.nsPerPx) * 1e-6);
          if (f.gone) return;
        }
      }
    }
    const opacity = parseNumber(f.props.get('opacity') ?? null);
    const group = !SHAPE_TAGS.has(f.el.localName) && f.el.localName !== 'image';
    const fades = opacity < 1 || animated(f.el, 'opacity').length > 0;
    const blends = (f.props.get('mix-blend-mode') ?? 'normal').trim() !== 'normal';
    const isolates = (f.props.get('isolation') ?? '').trim() === 'isolate';
    if ((group && fades) || blends || isolates || sheet.layers) {
      charge(f, C.layerMs + areaPx(f, box) * C.layerNsPerPx * 1e-6);
    }
  };

  // Depth first: an element, its children, its references, then its layers.
  /** @type {Frame} */
  const top = /** @type {any} */ ({
    el: root,
    parent: null,
    ctx: 'main',
    m: [...IDENTITY],
    stretch: 1,
    moving: false,
    resized: false,
    areaCap: pageArea,
    depth: 0,
    chain: 0,
    mult: 1,
    inh: INITIAL,
    vp: [page[2], page[3]],
    sizeFrom: null,
    state: 0,
    cursor: root.firstChild,
    clone: null,
    pending: null,
    box: null,
    boxUnknown: false,
    contributes: false,
    spent: 0,
    gone: false,
    props: propsOf(root),
  });
  top.owner = top;
  push(top);
  while (stack.length > 0) {
    const f = stack[stack.length - 1];
    if (f.state === 0) {
      f.state = 1;
      if (!enter(f)) {
        if (!f.gone) pop();
        continue;
      }
    }
    if (f.state === 1) {
      const child = nextChild(f);
      if (child) {
        push(child);
        continue;
      }
      f.state = 2;
      references(f);
    }
    if (f.state === 2) {
      const next = f.pending?.shift();
      if (next) {
        const frame = next();
        if (frame && !f.gone) push(frame);
        continue;
      }
      f.state = 3;
      layers(f);
      if (f.gone) continue;
    }
    pop();
    const parent = f.parent;
    if (parent && !parent.gone) {
      parent.spent += f.spent;
      if (f.contributes) {
        if (f.box) grown(parent, f.box);
        parent.boxUnknown ||= f.boxUnknown;
      }
    }
  }

  if (firstOver !== null) {
    refuse(
      'RENDER_BUDGET_EXCEEDED',
      `The artwork would take more than ${limits.renderBudgetMs} ms to paint at full size (${C.referenceWidthPx} × ${C.referenceHeightPx}): ${overCount} object(s) do not fit (at least ${Math.round(overMs)} ms more), the first ${name(firstOver)}.`,
      firstOver,
    );
  }

  return {
    dropped,
    costMs: total,
    attribute(el, property, value) {
      if (cut.get(el)?.has(property)) return null;
      if (property === 'filter' && !isNone(value)) {
        const ref = targetOf(value);
        if (!ONE_FILTER.test(value)) {
          if (!warned.has(el)) {
            warned.add(el);
            warn(
              'EFFECT_REMOVED',
              `The filter ${quote(value, 40)} of ${name(el)} was removed: only one url(#id) of a <filter> is drawn, not CSS filter functions.`,
              el,
            );
          }
          return null;
        }
        if (!ref || dropped.has(ref)) return null;
      }
      return rewrite.get(el)?.get(property) ?? value;
    },
  };
}

/**
 * CJK ideographs (and extension A), kana, CJK punctuation, Hangul syllables and full-width
 * forms: each script one font.
 * @param {number} code  a UTF-16 code unit
 */
function isCjk(code) {
  return (
    (code >= 0x3000 && code <= 0x30ff) ||
    (code >= 0x3400 && code <= 0x9fff) ||
    (code >= 0xac00 && code <= 0xd7af) ||
    (code >= 0xff00 && code <= 0xffef)
  );
}

/**
 * Elements by id, the first in document order winning (as getElementById).
 * @param {Element} root
 */
export function idsOf(root) {
  /** @type {Map<string, Element>} */
  const byId = new Map();
  /** @type {Element[]} */
  const stack = [root];
  while (stack.length > 0) {
    const el = /** @type {Element} */ (stack.pop());
    const id = attr(el, 'id');
    if (id !== null && !byId.has(id)) byId.set(id, el);
    for (let c = el.lastChild; c; c = c.previousSibling) {
      if (c.nodeType === 1) stack.push(/** @type {Element} */ (c));
    }
  }
  return byId;
}

/**
 * The most an <animateTransform> may stretch what it moves, over its values (≥ 1).
 * @param {Element} a
 */
function animatedStretch(a) {
  const type = (attr(a, 'type') ?? 'translate').trim();
  if (type === 'translate' || type === 'rotate') return 1;
  let most = 1;
  const values = [
    attr(a, 'from'),
    attr(a, 'to'),
    attr(a, 'by'),
    ...(attr(a, 'values') ?? '').split(';'),
  ];
  for (const v of values) {
    if (v === null || v.trim() === '') continue;
    const t = parseTransform(`${type}(${v.trim()})`);
    // A value that does not read: the element may take any size, so the page.
    most = Math.max(most, 'matrix' in t ? maxStretch(t.matrix) : 1e6);
  }
  return most;
}
