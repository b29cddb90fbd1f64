/**
 * The JSON text of server messages, built from pieces of which some are already encoded.
 *
 * A hole's world is most of every `holeStart`, `welcome` and `snapshot` (about 1 MB of JSON
 * for a large uploaded level, ~15 ms to stringify). It never changes, so its text is made
 * once per hole (HoleDef) and spliced into each message: a built-in hole played in thousands
 * of rooms is encoded once per process, and a `sync` costs a copy instead of a walk.
 */
import { PROTOCOL_VERSION } from '../../shared/protocol.js';

/** A value already encoded as JSON: spliced into the text as is. */
export class JsonText {
  /** @param {string} text  valid JSON */
  constructor(text) {
    this.text = text;
  }
}

/**
 * The JSON text of an object, members in order; JsonText values are spliced as they are,
 * undefined ones left out (as JSON.stringify does).
 * @param {Record<string, unknown>} members
 */
export function objectText(members) {
  const parts = [];
  for (const [key, value] of Object.entries(members)) {
    if (value === undefined) continue;
    const text = value instanceof JsonText ? value.text : JSON.stringify(value);
    parts.push(`${JSON.stringify(key)}:${text}`);
  }
  return `{${parts.join(',')}}`;
}

/**
 * One message's text, with its protocol version first (what encodeMessage gives, for a
 * message with JsonText parts).
 * @param {string} type
 * @param {Record<string, unknown>} fields
 */
export function messageText(type, fields) {
  return objectText({ v: PROTOCOL_VERSION, type, ...fields });
}

/** @type {WeakMap<object, string>} */
const staticHoleText = new WeakMap();

/**
 * The text of a Hole object (docs/protocol.md): the fields of this playing of the hole,
 * then the level's, whose text is made once per HoleDef.
 * @param {import('./room.js').HoleDef} def
 * @param {{ index: number, count: number, startedAt: number, deadline: number | null }} now
 */
export function holeText(def, now) {
  let members = staticHoleText.get(def);
  if (members === undefined) {
    const { physics } = def;
    members = objectText({
      levelId: def.levelId,
      name: def.name,
      par: def.par,
      tee: physics.tee,
      dtS: physics.dtS,
      maxTimeS: physics.maxTimeS,
      maxShotSpeed: physics.maxShotSpeed,
      world: new JsonText(def.worldText ?? JSON.stringify(physics.world)),
    }).slice(1); // without its "{": appended to the fields below
    staticHoleText.set(def, members);
  }
  return new JsonText(`${objectText(now).slice(0, -1)},${members}`);
}
