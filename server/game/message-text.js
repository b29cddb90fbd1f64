/**
 * The JSON text of server messages, built from pieces of which some are already encoded.
 *
 * A hole's world is most of every `holeStart`, `welcome` and `snapshot` (about 1 MB of JSON
 * for a large uploaded level, ~15 ms to stringify). It never changes, so its text is made
 * once per hole (HoleDef) and spliced into each message: a built-in hole played in thousands
 * of rooms is encoded once per process, and a `sync` costs a copy instead of a walk.
 */
import { PROTOCOL_VERSION, SERVER, encodeMessage } from '../../shared/protocol.js';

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

/** @type {WeakMap<object, JsonText>} */
const worldTexts = new WeakMap();

/**
 * The text of a Hole object (docs/protocol.md): the match's view of this playing of the
 * hole, with the level's world spliced in, whose text is made once per HoleDef.
 * @param {import('./room.js').HoleDef} def
 * @param {Record<string, unknown>} view  shared/game/match holeView (no world)
 */
export function holeText(def, view) {
  let world = worldTexts.get(def);
  if (world === undefined) {
    world = new JsonText(def.worldText ?? JSON.stringify(def.physics.world));
    worldTexts.set(def, world);
  }
  return new JsonText(objectText({ ...view, world }));
}

/**
 * @typedef {(levelId: string) => import('./course-info.js').HoleDef | undefined} DefOf
 *   the HoleDef of a level the room was given
 */

/**
 * A hole view of the Match (no world) as the Hole object's text, its world spliced in.
 * @param {Record<string, any> | null} hole
 * @param {DefOf} defOf
 */
function holeViewText(hole, defOf) {
  if (!hole) return null;
  const def = defOf(hole.levelId);
  return def ? holeText(def, hole) : hole;
}

/**
 * A room snapshot of the Match as text, its hole's world spliced in.
 * @param {Record<string, any>} snapshot  shared/game/match snapshotView
 * @param {DefOf} defOf
 */
export function roomText(snapshot, defOf) {
  return new JsonText(objectText({ ...snapshot, hole: holeViewText(snapshot.hole, defOf) }));
}

/**
 * One message of the Match's `out` as the text of a frame: the messages that carry a hole
 * (holeStart, welcome, snapshot) get its world spliced in; the rest are encoded as they are.
 * @param {Record<string, any>} message
 * @param {DefOf} defOf
 */
export function serverMessageText(message, defOf) {
  const { type, ...fields } = message;
  switch (type) {
    case SERVER.HOLE_START:
      return messageText(type, { ...fields, hole: holeViewText(fields.hole, defOf) });
    case SERVER.WELCOME:
    case SERVER.SNAPSHOT:
      return messageText(type, { ...fields, room: roomText(fields.room, defOf) });
    default:
      return encodeMessage(/** @type {any} */ (message));
  }
}
