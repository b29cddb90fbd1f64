#!/usr/bin/env node
/**
 * simulate: one shot through shared/physics, as a command.
 *
 *   node tools/simulate.js < scenario.json
 *
 * Reads one scenario (JSON) on stdin and prints one JSON object on stdout. The field names
 * are a public contract (issue 3; docs/physics.md):
 *
 * input   { solver?: "swept" | "discrete" (default "swept"), dt, radius, restitution,
 *           rollDecel, captureSpeed?, cup?: { x, y, r }, segments: [[x1, y1, x2, y2], ...],
 *           walls?: [{ segment: [x1, y1, x2, y2], restitution?, kick?, oneWay? }] (bumpers,
 *             one-way walls),
 *           zones?: [{ kind: "sand" | "water" | "slope", polygon: [[x, y], ...], decelMultiplier?,
 *                      g?: [gx, gy] }],
 *           bounds?: { minX, minY, maxX, maxY }, maxBumperSpeed?,
 *           teleports?: [{ entry: { x, y, r }, exit: { x, y } }],
 *           movers?: [{ segments: [[x1, y1, x2, y2], ...],
 *                       motion: { kind: "rotate", pivot: [x, y], periodS, phase? }
 *                             | { kind: "slide", offset: [dx, dy], periodS, phase? },
 *                       restitution? }] (issue 16: moving walls on the hole clock),
 *           startTick?: n (the hole clock's tick at the shot's start; hole time startTick dt),
 *           ball: { x, y, vx, vy } (v = 0 is valid: a mover may strike it), duration,
 *           record?: boolean }
 * output  { outcome, x, y, vx, vy, t, steps, atRest, holed, restTime, contacts: [{ t, x, y }],
 *           events: [{ t, kind: "contact" | "teleport" | "zone", x, y }],
 *           trajectory?: [[t, x, y], ...] (one row per step: the state after it),
 *           contactsOmitted?: n (only when more than MAX_CONTACTS contacts were made) }
 *
 * Exit codes: 0 success; 2 a bad scenario, with one line on stderr naming the field; 1 an
 * internal error. Unknown fields are ignored with a warning on stderr.
 */
import { pathToFileURL } from 'node:url';
import { createWorld, PhysicsDefinitionError, simulateShot } from '../shared/physics/index.js';

const USAGE = 'usage: node tools/simulate.js < scenario.json   (see docs/physics.md)';

const FIELDS = [
  'solver',
  'dt',
  'radius',
  'restitution',
  'rollDecel',
  'captureSpeed',
  'cup',
  'segments',
  'walls',
  'zones',
  'bounds',
  'maxBumperSpeed',
  'teleports',
  'movers',
  'startTick',
  'ball',
  'duration',
  'record',
];
const REQUIRED = ['dt', 'radius', 'restitution', 'rollDecel', 'segments', 'ball', 'duration'];

/** Field names of shared/physics errors, in the scenario's own terms. */
const RENAMES = [
  ['rollDecelPerS2', 'rollDecel'],
  ['shot.', 'ball.'],
  ['shot', 'ball'],
  ['options.dtS', 'dt'],
  ['options.maxTimeS', 'duration'],
  ['options.record', 'record'],
  ['options.startTick', 'startTick'],
];

/** A scenario that cannot be run; `field` is named in the one-line message. */
class ScenarioError extends Error {
  /**
   * @param {string} field
   * @param {string} message
   */
  constructor(field, message) {
    super(`${field}: ${message}`);
  }
}

/** Marks a bare NaN / Infinity / -Infinity token, so the check can name its field. */
const NON_FINITE = '\u0000non-finite:';

/**
 * JSON.parse, except that the bare tokens NaN, Infinity and -Infinity (not valid JSON, but
 * what a script that printed a broken number writes) become marked strings instead of a
 * syntax error, so that the message can name the field that holds them.
 * @param {string} text
 */
export function parseScenario(text) {
  let out = '';
  let inString = false;
  for (let i = 0; i < text.length; i++) {
    const ch = text[i];
    if (inString) {
      out += ch;
      if (ch === '\\') out += text[++i] ?? '';
      else if (ch === '"') inString = false;
      continue;
    }
    if (ch === '"') {
      inString = true;
      out += ch;
      continue;
    }
    const token = ['-Infinity', 'Infinity', 'NaN'].find((t) => text.startsWith(t, i));
    if (token) {
      out += JSON.stringify(NON_FINITE + token);
      i += token.length - 1;
      continue;
    }
    out += ch;
  }
  return JSON.parse(out);
}

/**
 * @param {unknown} value
 * @param {string} field
 */
function checkNumber(value, field) {
  if (typeof value === 'string' && value.startsWith(NON_FINITE)) {
    throw new ScenarioError(
      field,
      `must be a finite number (got ${value.slice(NON_FINITE.length)})`,
    );
  }
}

/**
 * Walks the scenario for marked non-finite tokens, so the first one is named by its path.
 * @param {unknown} value
 * @param {string} field
 */
function rejectNonFinite(value, field) {
  checkNumber(value, field);
  if (Array.isArray(value)) value.forEach((v, i) => rejectNonFinite(v, `${field}[${i}]`));
  else if (typeof value === 'object' && value !== null) {
    for (const [k, v] of Object.entries(value)) rejectNonFinite(v, field ? `${field}.${k}` : k);
  }
}

/**
 * @param {unknown} scenario
 * @param {(line: string) => void} warn
 */
export function runScenario(scenario, warn = () => {}) {
  if (typeof scenario !== 'object' || scenario === null || Array.isArray(scenario)) {
    throw new ScenarioError('scenario', 'must be a JSON object');
  }
  const sc = /** @type {Record<string, any>} */ (scenario);
  rejectNonFinite(sc, '');
  for (const key of Object.keys(sc)) {
    if (!FIELDS.includes(key)) warn(`simulate: warning: unknown field "${key}" ignored`);
  }
  if (sc.captureSpeed !== undefined && (sc.cup === undefined || sc.cup === null)) {
    warn('simulate: warning: "captureSpeed" without a "cup" has no effect');
  }
  for (const key of REQUIRED) {
    if (sc[key] === undefined) throw new ScenarioError(key, 'is required');
  }
  if (typeof sc.ball !== 'object' || sc.ball === null || Array.isArray(sc.ball)) {
    throw new ScenarioError('ball', 'must be an object { x, y, vx, vy }');
  }
  for (const key of ['x', 'y', 'vx', 'vy']) {
    if (sc.ball[key] === undefined) throw new ScenarioError(`ball.${key}`, 'is required');
  }
  try {
    const world = createWorld({
      segments: sc.segments,
      radius: sc.radius,
      restitution: sc.restitution,
      rollDecelPerS2: sc.rollDecel,
      captureSpeed: sc.captureSpeed,
      cup: sc.cup,
      walls: sc.walls,
      zones: sc.zones,
      bounds: sc.bounds,
      maxBumperSpeed: sc.maxBumperSpeed,
      teleports: sc.teleports,
      movers: sc.movers,
      solver: sc.solver,
    });
    const result = simulateShot(
      world,
      { x: sc.ball.x, y: sc.ball.y, vx: sc.ball.vx, vy: sc.ball.vy },
      {
        dtS: sc.dt,
        maxTimeS: sc.duration,
        record: sc.record,
        events: true,
        startTick: sc.startTick,
      },
    );
    /** @type {Record<string, unknown>} */
    const out = {
      outcome: result.outcome,
      x: result.x,
      y: result.y,
      vx: result.vx,
      vy: result.vy,
      t: result.t,
      steps: result.steps,
      atRest: result.atRest,
      holed: result.holed,
      restTime: result.restTime,
      contacts: result.contacts,
      events: result.events,
    };
    if (result.contactsOmitted > 0) {
      out.contactsOmitted = result.contactsOmitted;
      warn(
        `simulate: warning: ${result.contactsOmitted} contacts after the first ${result.contacts.length} are not listed ("contactsOmitted")`,
      );
    }
    if (result.trajectory) {
      // One row per step (issue 3): the state after each of the `steps` steps. The library's
      // trajectory also holds the start (step 0), which the scenario already gives as `ball`.
      const rows = [];
      const tr = result.trajectory;
      for (let i = 3; i < tr.length; i += 3) rows.push([tr[i], tr[i + 1], tr[i + 2]]);
      out.trajectory = rows;
    }
    return out;
  } catch (err) {
    if (err instanceof PhysicsDefinitionError) {
      const rename = RENAMES.find(([from]) => err.field.startsWith(from));
      const field = rename ? rename[1] + err.field.slice(rename[0].length) : err.field;
      throw new ScenarioError(field, err.detail);
    }
    throw err;
  }
}

async function main() {
  if (process.argv.includes('--help') || process.argv.includes('-h')) {
    process.stdout.write(`${USAGE}\n`);
    return 0;
  }
  const chunks = [];
  for await (const chunk of process.stdin) chunks.push(chunk);
  const text = Buffer.concat(chunks).toString('utf8');
  if (text.trim() === '') {
    process.stderr.write(`simulate: no scenario on stdin; ${USAGE}\n`);
    return 2;
  }
  let scenario;
  try {
    scenario = parseScenario(text);
  } catch (err) {
    process.stderr.write(`simulate: invalid scenario: not valid JSON (${err.message})\n`);
    return 2;
  }
  try {
    const out = runScenario(scenario, (line) => process.stderr.write(`${line}\n`));
    process.stdout.write(`${JSON.stringify(out)}\n`);
    return 0;
  } catch (err) {
    if (err instanceof ScenarioError) {
      process.stderr.write(`simulate: invalid scenario: ${err.message}\n`);
      return 2;
    }
    process.stderr.write(`simulate: internal error: ${err.stack ?? err}\n`);
    return 1;
  }
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  main().then((code) => {
    process.exitCode = code;
  });
}
