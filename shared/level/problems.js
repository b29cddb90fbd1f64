/**
 * Problems (errors and warnings) the loader reports, with stable codes.
 *
 * Every problem is `{ code, message, element }`: `code` is one of CODES (stable,
 * for programs), `message` is plain text for people, ending in "Fix: <hint>",
 * and `element` is the id of the element at fault, or null.
 *
 * Messages are PLAIN TEXT and may contain text copied from the file (layer
 * labels, ids, attribute values). They are never pre-escaped: whoever shows
 * them must insert them as text (textContent, a text node, or an escaping
 * template), never as HTML. Echoed text goes through `quote`, which only makes
 * it readable (one line, bounded length, no control or bidi-override
 * characters); it does not make it HTML and need not.
 */

import { BIDI_CHARS, CONTROL_CHARS } from '../characters.js';
import { plural } from '../plural.js';

/**
 * Every code, with the hint that tells a designer how to fix it. docs/levels.md
 * lists each one; a test keeps the two in step.
 * @type {Readonly<Record<string, { hint: string }>>}
 */
export const CODES = Object.freeze({
  // The raw file, before it is parsed.
  INPUT_NOT_TEXT: { hint: 'Pass the file as a string, a Buffer or a Uint8Array.' },
  FILE_NOT_SVG: { hint: 'Save your hole from Inkscape as SVG.' },
  FILE_TOO_LARGE: {
    hint: 'Remove large embedded images and unused definitions (File > Clean Up Document), or save as Optimized SVG.',
  },
  NOT_UTF8: {
    hint: 'Save the file again from Inkscape, which always writes UTF-8, or convert it to UTF-8 in a text editor.',
  },
  INVALID_CHARACTER: { hint: 'Delete the character in a text editor; XML does not allow it.' },
  DOCTYPE_FORBIDDEN: {
    hint: 'Delete the <!DOCTYPE ...> declaration (with any [...] block) in a text editor; SVG does not need it and Inkscape never writes one.',
  },
  PROCESSING_INSTRUCTION: {
    hint: 'Delete it in a text editor; only the <?xml ...?> declaration at the very start is allowed.',
  },
  TOO_DEEP: { hint: 'Ungroup nested groups (select them, Object > Ungroup).' },
  STYLE_TOO_DEEP: {
    hint: 'In Edit > XML Editor, flatten the CSS it names: put nested @media and @supports blocks one after the other, and remove extra brackets; Inkscape never writes CSS this deep.',
  },
  TOO_MANY_ELEMENTS: {
    hint: 'Simplify the artwork: combine shapes (Path > Combine) and delete hidden or unused objects (File > Clean Up Document).',
  },
  TOO_MANY_ATTRIBUTES: {
    hint: 'Delete the extra attributes in Edit > XML Editor, or save the file again from Inkscape.',
  },
  XML_MALFORMED: {
    hint: 'Open the file in Inkscape and save it again, or correct the reported line in a text editor.',
  },
  NOT_SVG: { hint: 'Save the hole from Inkscape as Inkscape SVG or Plain SVG.' },
  VIEWBOX_INVALID: {
    hint: 'Set the page size in File > Document Properties; Inkscape then writes a valid viewBox.',
  },
  ROOT_TRANSFORM_IGNORED: {
    hint: 'Delete the transform attribute of the root svg node in the XML editor; move the layers instead.',
  },

  // Layers.
  LAYER_MISSING: {
    hint: 'Add the layer (Layer > Add Layer...) or rename an existing one (double-click its name in Layer > Layers and Objects).',
  },
  LAYER_DUPLICATE: { hint: 'Merge the layers or rename one of them.' },
  LAYER_NAME_SUSPICIOUS: {
    hint: 'Rename the layer to exactly the gameplay layer it means (walls, tee, cup, one-way, teleports, movers, sand, water or slopes) if it holds gameplay objects.',
  },
  LAYER_HIDDEN: {
    hint: 'Show the layer (click its eye icon in Layer > Layers and Objects) or delete it; if a <style> rule or an animation hides it, delete that in Edit > XML Editor.',
  },
  OBJECT_HIDDEN: {
    hint: 'Show the object (Object > Unhide All, and set its opacity above 0) or delete it; if a <style> rule or an animation hides it, delete that in Edit > XML Editor.',
  },
  STYLE_RULE_UNCHECKED: {
    hint: 'In Edit > XML Editor, open the <style> node and delete that rule, or give it a selector made only of element names, #ids and .classes (for example #flowers or .hidden); to hide decoration, hide its own layer instead.',
  },
  LAYER_EMPTY: {
    hint: 'Draw the objects in that layer: walls with the Pen, Rectangle or Ellipse tool; the tee and the cup as circles.',
  },
  CIRCLE_REQUIRED: {
    hint: 'Draw it with the Ellipse tool while holding Ctrl, and move any other object to a decoration layer.',
  },
  CIRCLE_MULTIPLE: {
    hint: 'Keep exactly one circle in the layer: delete the others or move them to a decoration layer.',
  },
  CIRCLE_DISTORTED: {
    hint: 'Make it round again: remove the stretching transform in the XML editor, or redraw it with the Ellipse tool holding Ctrl.',
  },
  TEXT_IN_GAMEPLAY: {
    hint: 'Convert the text to paths (Path > Object to Path) or move it to a decoration layer.',
  },
  CLONE_IN_GAMEPLAY: {
    hint: 'Unlink the clone (Edit > Clone > Unlink Clone) or move it to a decoration layer.',
  },
  IMAGE_IN_GAMEPLAY: {
    hint: 'Move the image to a decoration layer; to turn it into walls, trace it first (Path > Trace Bitmap).',
  },
  UNSUPPORTED_ELEMENT: {
    hint: 'Gameplay layers may hold paths, rectangles, circles, ellipses, lines, polylines, polygons and groups of them; move it to a decoration layer.',
  },
  ZONE_NOT_CLOSED: {
    hint: 'Close the outline: with the Node tool select its two end nodes and join them (Path > Join Selected Nodes), or redraw it ending on the first node.',
  },
  ZONE_DEGENERATE: { hint: 'Redraw it as a closed shape with at least three corners.' },
  SLOPE_MISSING: {
    hint: 'Select the shape, open the XML editor (Ctrl+Shift+X) and add the attribute data-slope with its pull, e.g. "0 60" (down the page at 60 ball radii per s²).',
  },
  ZONE_MULTIPLE_OUTLINES: {
    hint: 'Inner outlines are not holes: split the shape (Path > Break Apart) and draw each area separately.',
  },
  DUPLICATE_ID: {
    hint: 'Give each object its own id (Object > Object Properties, or the XML editor).',
  },

  // Numbers, shapes and transforms.
  NUMBER_INVALID: { hint: 'Use a plain number such as 12.5 (set it in the XML editor).' },
  COORDINATE_OUT_OF_RANGE: {
    hint: 'Keep every coordinate finite and below 1000000 in size: move the object onto the page and check its transforms.',
  },
  UNIT_UNSUPPORTED: { hint: 'Use plain numbers, or the units px, mm, cm, in, pt or pc.' },
  PATH_INVALID: {
    hint: 'Open the file in Inkscape and save it again, or correct the d attribute in the XML editor.',
  },
  PATH_TOO_LONG: { hint: 'Simplify the path (Path > Simplify) or split it into several paths.' },
  POINTS_INVALID: { hint: 'Write points as pairs of numbers, e.g. points="0,0 10,0 10,10".' },
  TRANSFORM_INVALID: {
    hint: 'Correct the transform attribute in the XML editor, or remove it and place the object again.',
  },
  TRANSFORM_SINGULAR: {
    hint: 'Remove the flattening transform (such as scale(0)) in the XML editor, or give the object a visible size.',
  },
  SHAPE_DEGENERATE: { hint: 'Give the shape a size, or delete it.' },
  CURVE_TOO_FINE: {
    hint: 'The curve is too large for the ball: simplify it (Path > Simplify) or split it into smaller curves, draw it smaller, or make the ball (the tee circle) bigger.',
  },
  TOO_MANY_SEGMENTS: {
    hint: 'Use fewer nodes: simplify curves (Path > Simplify) and delete decorative detail from the gameplay layers.',
  },

  // Placement of the tee and the cup.
  OUTSIDE_VIEWBOX: {
    hint: 'Move it inside the page border; File > Document Properties > Resize to content can grow the page.',
  },
  OVERLAPS_WALL: {
    hint: 'Move it away from the wall: its edge must clear the wall line.',
  },
  CUP_TOO_SMALL: {
    hint: 'Make the cup circle larger than the tee circle; 1.5 to 2 times its radius plays well.',
  },
  TEE_ON_CUP: { hint: 'Move the tee and the cup apart so their circles do not touch.' },
  IN_WATER: { hint: 'Move it onto dry ground, outside every water shape.' },
  TELEPORT_EXIT_MISSING: {
    hint: 'Give the exit circle an id in the XML editor and set data-exit on the entry circle to that id; both circles go in the "teleports" layer.',
  },
  TELEPORT_EXIT_BLOCKED: {
    hint: 'Move the exit circle onto open green: at least a ball radius from every wall, outside every entry circle, every water shape and every area a mover sweeps.',
  },
  TELEPORT_UNPAIRED: {
    hint: "Give it data-exit naming its exit circle, name it as another entry's exit, or move it to a decoration layer.",
  },

  // Movers (shared/level/movers.js).
  MOVER_NOT_IN_GROUP: {
    hint: 'Put the shape in a group (select it, Object > Group) and give the group its motion in the XML editor; each group of the "movers" layer is one mover.',
  },
  MOVER_EMPTY: {
    hint: 'Draw the blades or the gate inside the group (enter it with a double-click), or delete the group.',
  },
  MOVER_SETTING_MISSING: {
    hint: 'Select the group, open the XML editor (Ctrl+Shift+X) and add the attribute, e.g. data-motion="rotate", data-pivot="200 100" and data-period="4" for a windmill.',
  },
  MOVER_INVALID: {
    hint: 'Check its shapes and its data-motion, data-pivot or data-offset, data-period and data-phase in the XML editor.',
  },
  MOVER_TOO_FAST: {
    hint: 'Make data-period longer (or the blades shorter, or the slide shorter), so that no part of the mover moves faster than a full-power shot.',
  },
  MOVER_SWEEPS_TEE: {
    hint: 'Move the tee, or the mover (its pivot, its blades or its offset), so that the ball on the tee is clear of every place the mover passes.',
  },
  MOVER_SWEEPS_CUP: {
    hint: 'Move the cup, or the mover (its pivot, its blades or its offset), so that the cup is clear of every place the mover passes.',
  },
  MOVER_PINCH: {
    hint: 'Keep what the mover sweeps at least a ball diameter from the walls where a ball can be: shorter blades, a shorter slide, or the walls moved away (on purpose, such as a gate sliding into a slot, it can stay).',
  },
  MOVERS_WITH_SLOPES: {
    hint: 'Use movers or slopes on this hole, not both: delete the "movers" or the "slopes" layer.',
  },
  TOO_MANY_MOVERS: {
    hint: 'Use fewer movers: put blades that turn together in one group.',
  },
  TOO_MANY_MOVER_SEGMENTS: {
    hint: 'Draw the movers with fewer nodes: straight blades and rectangles, not curves (Path > Simplify).',
  },
  COURSE_OPEN: {
    hint: 'Close the gap in the walls near that point, or leave it open on purpose (a ball that leaves the page is out of bounds).',
  },
  CUP_UNREACHABLE: {
    hint: 'Open a passage clearly wider than the ball (one ball diameter or more) between the tee and the cup, around walls and water.',
  },
  REACH_UNCHECKED: {
    hint: 'Play the hole to check it. To let the checker decide, make passages clearly wider than the ball and close gaps clearly narrower; for very long walls, simplify them (Path > Simplify).',
  },

  // The hole analysis (shared/analysis): the machine plays the hole before any person does.
  ANALYSIS_UNSOLVED: {
    hint: 'Play the hole to check that it can be finished; if the search should have found a way, make the route to the cup wider or shorter, or report the file so we can look.',
  },
  PAR_UNFAIR: {
    hint: 'Set data-par on the root svg node to the suggested par, or change the hole until it plays to the par you want.',
  },
  ACE_TOO_EASY: {
    hint: 'Guard the cup: put a wall, a bend or a hazard on the straight line, or make the green longer, unless an easy hole in one is what you want.',
  },

  // Level settings and the name.
  SETTING_INVALID: {
    hint: 'Set a plain number in the XML editor, e.g. data-par="3" on the root svg node or data-decel-multiplier="6" on a sand shape.',
  },
  SETTING_OUT_OF_RANGE: { hint: 'Use a value inside the range given in docs/levels.md.' },
  SETTING_UNKNOWN: {
    hint: 'Check the spelling and the place: data-par, data-restitution, data-roll-decel and data-wind go on the root svg node, data-decel-multiplier on a sand shape.',
  },
  NAME_MISSING: {
    hint: 'Give the hole a title: File > Document Properties > Metadata > Title, or a <title> child of the root in the XML editor.',
  },
  NAME_TOO_LONG: { hint: 'Shorten the title to at most 60 characters.' },
  NAME_CHARACTERS_REPLACED: {
    hint: 'Retype the title in File > Document Properties > Metadata > Title (or the <title> node in the XML editor) without control characters.',
  },

  // Content the display sanitizer removes (warnings: the level still loads).
  SCRIPT_REMOVED: { hint: 'Delete the script; levels cannot run code.' },
  EVENT_HANDLER_REMOVED: {
    hint: 'Delete the on... attribute in the XML editor; levels cannot run code.',
  },
  LINK_REMOVED: {
    hint: 'Delete the link (Object > Remove Link) or make it point inside the file (#id).',
  },
  EXTERNAL_REFERENCE_REMOVED: {
    hint: 'Embed the resource instead of linking it (Extensions > Images > Embed Images), or refer only to ids inside the file, like url(#gradient1).',
  },
  FOREIGN_OBJECT_REMOVED: {
    hint: 'Replace the embedded HTML with SVG shapes or text (flowed text: Text > Convert to Text).',
  },
  ANIMATION_REMOVED: {
    hint: 'Animations may change presentation attributes only: never links, filters, or which filter, mask, clip path or marker an object uses.',
  },
  STYLE_IMPORT_REMOVED: {
    hint: 'Copy the imported styles into the file, or set them with Object > Fill and Stroke.',
  },
  STYLE_RULE_REMOVED: {
    hint: 'Write each rule on its own at the top of the <style> sheet (or inside @media or @supports), with selectors of element names, #ids, .classes, attributes and simple pseudo-classes; see docs/levels.md, "Style sheets".',
  },
  ELEMENT_REMOVED: { hint: 'Replace it with plain shapes, text or images embedded in the file.' },
  ATTRIBUTE_REMOVED: {
    hint: 'Use plain colours, numbers and url(#id) references in attributes and styles.',
  },
  FILTER_SIMPLIFIED: {
    hint: 'Nothing to do: the picture is the same. To silence it, set numOctaves to 10 or less in Filters > Filter Editor.',
  },
  EFFECT_REMOVED: {
    hint: 'Apply filters, masks and clip paths to objects or groups on the page (Filters menu, Object > Mask, Object > Clip), not in a <style> rule, inside a pattern, marker, mask or clip path, or on the root; for a blur use Filters > Blurs, not a CSS blur().',
  },

  // The render budget: what the artwork may cost to paint (errors: the file is refused).
  RENDER_BUDGET_EXCEEDED: {
    hint: 'Simplify the artwork: fewer objects and nodes (Path > Simplify), smaller filtered, masked or patterned areas, fewer clones; or move detail into an embedded image (Edit > Make a Bitmap Copy).',
  },
  FILTER_TOO_COMPLEX: {
    hint: 'In Filters > Filter Editor, use fewer primitives or smaller values (blur, morphology radius, displacement scale, kernel order), or draw the object smaller.',
  },
  TOO_MANY_FILTERED_OBJECTS: {
    hint: 'Group the objects and apply the filter to the group once (Object > Group, then the filter), instead of to each object or clone.',
  },
  REFERENCE_TOO_DEEP: {
    hint: 'Flatten it: unlink clones (Edit > Clone > Unlink Clone), and use patterns, masks, clip paths, markers and gradients that do not refer to one another in long chains or to themselves.',
  },
  GRADIENT_TOO_COMPLEX: {
    hint: 'Remove stops in the gradient editor (a smooth gradient needs few), or use an embedded image.',
  },
  IMAGE_TOO_LARGE: {
    hint: 'Scale the image down before embedding it, to at most a million pixels (such as 1250 × 800) in an image editor, then embed it (Extensions > Images > Embed Images).',
  },

  INTERNAL_ERROR: {
    hint: 'This is a bug in Flagstick: please report it with the file attached.',
  },
});

/** @typedef {{ code: string, message: string, element: string | null }} Problem */

/**
 * @param {string} code  a key of CODES
 * @param {string} what  what is wrong and where, one or more sentences
 * @param {string | null} [element]  id of the element at fault
 * @param {string} [hint]  a more specific fix than the code's default
 * @returns {Problem}
 */
export function problem(code, what, element = null, hint) {
  const entry = CODES[code];
  if (!entry) throw new TypeError(`unknown problem code ${code}`);
  return { code, message: `${what} Fix: ${hint ?? entry.hint}`, element: element ?? null };
}

/** How many problems of one code are listed; the rest are counted in one more of that code. */
export const MAX_LISTED_PER_CODE = 50;

/**
 * The problems with at most MAX_LISTED_PER_CODE of each code, in order; where a code has
 * more, one problem of that code says how many were left out (a file of 19,000 broken
 * circles answers with a page of errors, not 7 MB of them).
 * @param {Problem[]} problems
 * @returns {Problem[]}
 */
export function capRepeats(problems) {
  /** @type {Map<string, number>} */
  const seen = new Map();
  /** @type {Problem[]} */
  const out = [];
  for (const p of problems) {
    const n = (seen.get(p.code) ?? 0) + 1;
    seen.set(p.code, n);
    if (n <= MAX_LISTED_PER_CODE) out.push(p);
  }
  for (const [code, n] of seen) {
    if (n > MAX_LISTED_PER_CODE) {
      const left = n - MAX_LISTED_PER_CODE;
      out.push(
        problem(
          code,
          `${plural(left, `more ${code} problem`, `more ${code} problems`)} like the ones above ${left === 1 ? 'is' : 'are'} not listed.`,
        ),
      );
    }
  }
  return out;
}

/** Characters that must not reach a one-line message: controls, separators, bidi controls. */
const UNPRINTABLE = new RegExp(`[${CONTROL_CHARS}${BIDI_CHARS}\\u2028\\u2029]+`, 'g');

/**
 * Text from the file, quoted for a plain-text message: one line, at most
 * `max` characters, control and bidi-override characters replaced by spaces.
 * @param {string} text
 * @param {number} [max]
 */
export function quote(text, max = 48) {
  let clean = String(text).replace(UNPRINTABLE, ' ').replace(/\s+/g, ' ').trim();
  const chars = Array.from(clean);
  if (chars.length > max) clean = `${chars.slice(0, max - 1).join('')}…`;
  return `"${clean}"`;
}

/**
 * "line L, column C" of a character offset, for messages about the raw text.
 * @param {string} text
 * @param {number} offset
 */
export function lineOf(text, offset) {
  let line = 1;
  let lineStart = 0;
  for (let i = text.indexOf('\n'); i !== -1 && i < offset; i = text.indexOf('\n', i + 1)) {
    line += 1;
    lineStart = i + 1;
  }
  return `line ${line}, column ${offset - lineStart + 1}`;
}
