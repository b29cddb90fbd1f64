/**
 * Path data (the `d` attribute) to absolute drawing primitives, per subpath.
 *
 * svg-path-parser tokenizes (it expands implicit repeats: "m0 0 10 0" is
 * moveto + lineto), and this module absolutizes: the package's makeAbsolute
 * mutates its input and leaves S and T without the control points they
 * reflect, so every rule lives here, in one place. Rules are SVG 2 §9.3:
 *  - relative coordinates are relative to the current point at the start of the command;
 *  - after Z the current point is the subpath's start, and a command other than
 *    M starts a new subpath there;
 *  - S and T reflect the previous command's last control point about the current
 *    point when the previous command was C/S (resp. Q/T), else use the current point.
 */
import pathParser from 'svg-path-parser';

/** @typedef {[number, number]} Point */
/**
 * @typedef {{ kind: 'L', to: Point }
 *   | { kind: 'C', c1: Point, c2: Point, to: Point }
 *   | { kind: 'Q', c: Point, to: Point }
 *   | { kind: 'A', rx: number, ry: number, rotationDeg: number, largeArc: boolean, sweep: boolean, to: Point }
 * } Primitive
 * @typedef {{ start: Point, items: Primitive[], closed: boolean }} Subpath
 */

const COMMAND = /[MmZzLlHhVvCcSsQqTtAa][^MmZzLlHhVvCcSsQqTtAa]*/g;

/** Commands per call into the parser: its cost grows faster than linearly with the count. */
const BATCH = 256;

/**
 * @param {string} d
 * @returns {{ commands: any[] } | { error: string, offset: number }}
 */
function tokenize(d) {
  const lead = /^[^MmZzLlHhVvCcSsQqTtAa]*/.exec(d)?.[0] ?? '';
  if (lead.trim() !== '') return { error: 'it must start with a moveto (M or m)', offset: 0 };
  /** @type {{ text: string, offset: number }[]} */
  const chunks = [];
  COMMAND.lastIndex = 0;
  for (let m = COMMAND.exec(d); m; m = COMMAND.exec(d))
    chunks.push({ text: m[0], offset: m.index });
  if (chunks.length > 0 && !/^[Mm]/.test(chunks[0].text)) {
    return { error: 'it must start with a moveto (M or m)', offset: chunks[0].offset };
  }
  const commands = [];
  for (let b = 0; b < chunks.length; b += BATCH) {
    const batch = chunks.slice(b, b + BATCH);
    // Later batches get a dummy absolute moveto so that the parser, which makes
    // the first moveto of its input absolute, leaves a relative "m" relative.
    const prefix = b === 0 ? '' : 'M0 0 ';
    const text = prefix + batch.map((c) => c.text).join('');
    let parsed;
    try {
      parsed = /** @type {any} */ (pathParser).parseSVG(text);
    } catch (err) {
      const at = /** @type {any} */ (err)?.location?.start?.offset;
      const local = typeof at === 'number' ? Math.max(0, at - prefix.length) : 0;
      let offset = batch[0].offset + local;
      // Map the offset in the joined text back to d, chunk by chunk.
      let used = 0;
      for (const c of batch) {
        if (local < used + c.text.length) {
          offset = c.offset + (local - used);
          break;
        }
        used += c.text.length;
      }
      return { error: 'it is not valid path data', offset };
    }
    for (let k = b === 0 ? 0 : 1; k < parsed.length; k += 1) commands.push(parsed[k]);
  }
  return { commands };
}

/**
 * @param {string} d
 * @returns {{ subpaths: Subpath[] } | { error: string, offset: number }}
 */
export function parsePathData(d) {
  const tokens = tokenize(d);
  if ('error' in tokens) return tokens;
  /** @type {Subpath[]} */
  const subpaths = [];
  /** @type {Subpath | null} */
  let sub = null;
  let [x, y] = [0, 0];
  let [sx, sy] = [0, 0];
  /** Last control point of the previous command, for S (after C/S) and T (after Q/T). */
  let cubicCtrl = /** @type {Point | null} */ (null);
  let quadCtrl = /** @type {Point | null} */ (null);

  /** @returns {Subpath} */
  const current = () => {
    if (!sub) {
      sub = { start: [sx, sy], items: [], closed: false };
      subpaths.push(sub);
    }
    return sub;
  };

  for (const cmd of tokens.commands) {
    const rel = cmd.relative === true;
    const ox = rel ? x : 0;
    const oy = rel ? y : 0;
    /** @type {Point | null} */
    let nextCubic = null;
    /** @type {Point | null} */
    let nextQuad = null;
    switch (cmd.code.toUpperCase()) {
      case 'M':
        x = ox + cmd.x;
        y = oy + cmd.y;
        [sx, sy] = [x, y];
        sub = { start: [x, y], items: [], closed: false };
        subpaths.push(sub);
        break;
      case 'Z':
        if (sub) sub.closed = true;
        else current().closed = true;
        [x, y] = [sx, sy];
        sub = null;
        break;
      case 'L':
        x = ox + cmd.x;
        y = oy + cmd.y;
        current().items.push({ kind: 'L', to: [x, y] });
        break;
      case 'H':
        x = ox + cmd.x;
        current().items.push({ kind: 'L', to: [x, y] });
        break;
      case 'V':
        y = oy + cmd.y;
        current().items.push({ kind: 'L', to: [x, y] });
        break;
      case 'C': {
        /** @type {Point} */
        const c2 = [ox + cmd.x2, oy + cmd.y2];
        current().items.push({
          kind: 'C',
          c1: [ox + cmd.x1, oy + cmd.y1],
          c2,
          to: [ox + cmd.x, oy + cmd.y],
        });
        nextCubic = c2;
        [x, y] = [ox + cmd.x, oy + cmd.y];
        break;
      }
      case 'S': {
        /** @type {Point} */
        const c1 = cubicCtrl ? [2 * x - cubicCtrl[0], 2 * y - cubicCtrl[1]] : [x, y];
        /** @type {Point} */
        const c2 = [ox + cmd.x2, oy + cmd.y2];
        current().items.push({ kind: 'C', c1, c2, to: [ox + cmd.x, oy + cmd.y] });
        nextCubic = c2;
        [x, y] = [ox + cmd.x, oy + cmd.y];
        break;
      }
      case 'Q': {
        /** @type {Point} */
        const c = [ox + cmd.x1, oy + cmd.y1];
        current().items.push({ kind: 'Q', c, to: [ox + cmd.x, oy + cmd.y] });
        nextQuad = c;
        [x, y] = [ox + cmd.x, oy + cmd.y];
        break;
      }
      case 'T': {
        /** @type {Point} */
        const c = quadCtrl ? [2 * x - quadCtrl[0], 2 * y - quadCtrl[1]] : [x, y];
        current().items.push({ kind: 'Q', c, to: [ox + cmd.x, oy + cmd.y] });
        nextQuad = c;
        [x, y] = [ox + cmd.x, oy + cmd.y];
        break;
      }
      default: // 'A'
        current().items.push({
          kind: 'A',
          rx: cmd.rx,
          ry: cmd.ry,
          rotationDeg: cmd.xAxisRotation,
          largeArc: cmd.largeArc,
          sweep: cmd.sweep,
          to: [ox + cmd.x, oy + cmd.y],
        });
        [x, y] = [ox + cmd.x, oy + cmd.y];
    }
    cubicCtrl = nextCubic;
    quadCtrl = nextQuad;
  }
  return { subpaths };
}
