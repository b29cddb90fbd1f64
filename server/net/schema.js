/**
 * Checks a decoded client message against its schema (CLIENT_SCHEMAS in
 * shared/protocol.js): the version, the type, every field's type and range, and no field
 * the schema does not know. The first problem found is reported, with the field's path.
 */
import {
  PROTOCOL_VERSION,
  CLIENT_SCHEMAS,
  ERROR,
  LIMITS,
  parseJoinCode,
} from '../../shared/protocol.js';
import { checkPlayerName } from '../../shared/game/player-name.js';

/**
 * The shared rules a `format` names: each checks a string and gives its normal form.
 * @type {Record<string, (text: string) => { value: string } | { problem: string }>}
 */
const FORMATS = {
  playerName(text) {
    const checked = checkPlayerName(text);
    return checked.ok ? { value: checked.name } : { problem: checked.message };
  },
  joinCode(text) {
    const code = parseJoinCode(text);
    return code ? { value: code } : { problem: 'not a room code (6 letters and digits)' };
  },
};

/**
 * @typedef {{ ok: true, message: Record<string, any> } |
 *   { ok: false, code: string, message: string, field?: string, ref?: unknown }} Checked
 */

/**
 * @param {unknown} value  the JSON.parse result of one frame
 * @returns {Checked}
 */
export function checkClientMessage(value) {
  if (value === null || typeof value !== 'object' || Array.isArray(value)) {
    return { ok: false, code: ERROR.BAD_JSON, message: 'a message must be a JSON object' };
  }
  const input = /** @type {Record<string, unknown>} */ (value);
  const refProblem = checkRef(input.ref);
  if (refProblem) return { ok: false, code: ERROR.BAD_MESSAGE, message: refProblem, field: 'ref' };
  const ref = input.ref;
  const fail = (code, message, field) => ({
    ok: /** @type {false} */ (false),
    code,
    message,
    ...(field ? { field } : {}),
    ...(ref === undefined ? {} : { ref }),
  });
  if (input.v !== PROTOCOL_VERSION) {
    return fail(
      ERROR.UNSUPPORTED_VERSION,
      `v: this server speaks protocol version ${PROTOCOL_VERSION}, got ${JSON.stringify(input.v) ?? 'none'}`,
      'v',
    );
  }
  if (typeof input.type !== 'string')
    return fail(ERROR.BAD_MESSAGE, 'type: expected a string', 'type');
  if (!Object.hasOwn(CLIENT_SCHEMAS, input.type)) {
    return fail(
      ERROR.UNKNOWN_TYPE,
      `type: "${input.type.slice(0, 40)}" is not a client message`,
      'type',
    );
  }
  const schema = /** @type {Record<string, FieldSpec>} */ (CLIENT_SCHEMAS[input.type]);
  /** @type {Record<string, any>} */
  const message = { type: input.type };
  if (ref !== undefined) message.ref = ref;
  for (const key of Object.keys(input)) {
    if (key === 'v' || key === 'type' || key === 'ref') continue;
    if (!Object.hasOwn(schema, key)) return fail(ERROR.BAD_MESSAGE, `${key}: unknown field`, key);
  }
  for (const [key, spec] of Object.entries(schema)) {
    const checked = checkField(input[key], spec, key);
    if (checked.problem) return fail(ERROR.BAD_MESSAGE, checked.problem, checked.path);
    if (checked.value !== undefined) message[key] = checked.value;
  }
  return { ok: true, message };
}

/** @param {unknown} ref */
function checkRef(ref) {
  if (ref === undefined) return null;
  if (typeof ref === 'string' && ref.length <= LIMITS.refMaxChars) return null;
  if (Number.isSafeInteger(ref)) return null;
  return `ref: expected a string of at most ${LIMITS.refMaxChars} characters or an integer`;
}

/**
 * @typedef {object} FieldSpec
 * @property {'string' | 'number' | 'integer' | 'boolean' | 'object' | 'array'} type
 * @property {boolean} [required]
 * @property {number} [maxLength]
 * @property {number} [min]
 * @property {number} [max]
 * @property {boolean} [finite]
 * @property {RegExp} [pattern]
 * @property {'playerName' | 'joinCode'} [format]
 * @property {FieldSpec} [items]
 * @property {Record<string, FieldSpec>} [fields]
 */

/**
 * @param {unknown} value
 * @param {FieldSpec} spec
 * @param {string} path
 * @returns {{ value?: unknown, problem?: string, path?: string }}
 */
function checkField(value, spec, path) {
  const bad = (problem) => ({ problem: `${path}: ${problem}`, path });
  if (value === undefined) return spec.required ? bad('required') : {};
  switch (spec.type) {
    case 'string': {
      if (typeof value !== 'string') return bad('expected a string');
      if (spec.maxLength !== undefined && value.length > spec.maxLength) {
        return bad(`at most ${spec.maxLength} characters`);
      }
      if (spec.pattern && !spec.pattern.test(value)) {
        return bad('has characters that are not allowed');
      }
      if (!spec.format) return { value };
      const formatted = FORMATS[spec.format](value);
      return 'problem' in formatted ? bad(formatted.problem) : { value: formatted.value };
    }
    case 'number':
      // Any JSON number, Infinity (from 1e999) included, unless `finite`: shot vectors are
      // checked by the game, which names the problem precisely.
      if (typeof value !== 'number') return bad('expected a number');
      if (spec.finite && !Number.isFinite(value)) return bad('expected a finite number');
      return { value };
    case 'integer': {
      if (typeof value !== 'number' || !Number.isInteger(value)) return bad('expected an integer');
      if (spec.min !== undefined && value < spec.min) return bad(`at least ${spec.min}`);
      if (spec.max !== undefined && value > spec.max) return bad(`at most ${spec.max}`);
      return { value };
    }
    case 'boolean':
      return typeof value === 'boolean' ? { value } : bad('expected true or false');
    case 'array': {
      if (!Array.isArray(value)) return bad('expected an array');
      if (spec.maxLength !== undefined && value.length > spec.maxLength) {
        return bad(`at most ${spec.maxLength} items`);
      }
      const items = [];
      for (let i = 0; i < value.length; i += 1) {
        const item = checkField(value[i], /** @type {FieldSpec} */ (spec.items), `${path}[${i}]`);
        if (item.problem) return item;
        items.push(item.value);
      }
      return { value: items };
    }
    case 'object': {
      if (value === null || typeof value !== 'object' || Array.isArray(value)) {
        return bad('expected an object');
      }
      const fields = spec.fields ?? {};
      const input = /** @type {Record<string, unknown>} */ (value);
      for (const key of Object.keys(input)) {
        if (!Object.hasOwn(fields, key)) {
          return { problem: `${path}.${key}: unknown field`, path: `${path}.${key}` };
        }
      }
      /** @type {Record<string, unknown>} */
      const out = {};
      for (const [key, sub] of Object.entries(fields)) {
        const checked = checkField(input[key], sub, `${path}.${key}`);
        if (checked.problem) return checked;
        if (checked.value !== undefined) out[key] = checked.value;
      }
      return { value: out };
    }
    default:
      return bad('unsupported schema');
  }
}
