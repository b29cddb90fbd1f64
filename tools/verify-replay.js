#!/usr/bin/env node
/**
 * verify-replay: simulate a replay again and say whether it is what the server played
 * (shared/game/replay, docs/protocol.md "Replays").
 *
 *   node tools/verify-replay.js REPLAY.json [--level LEVEL.svg] [--json]
 *
 * Loads the level (the Inkscape file the hole was played on): the replay's level id looked up
 * as the server would, among the built-in courses of LEVELS_DIR and the uploads in DATA_DIR
 * (the same variables and defaults as the server: docs/hosting.md), or the file given with
 * --level. Checks that its content hash is the replay's, simulates every shot again with the
 * game's physics, and prints each
 * shot's end position, outcome and state hash, then the final scores: as lines for people,
 * or one JSON object with --json:
 *
 *   { ok, levelId, levelHash, shots: [{ index, playerId, start, end, outcome, hash, ok }],
 *     firstMismatch, scores: [{ playerId, name, strokes, status, stored, ok }] }
 *
 * Exit codes: 0 the replay is what was played; 1 it is not (a shot whose outcome or hash
 * differs, which the output names, or scores that do not follow from the shots), or its
 * level is missing, invalid or not the one it was played on (another content hash), or the
 * replay is not a valid replay (the field named); 2 a usage error or an unreadable file.
 */
import { existsSync, readFileSync, realpathSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadLevel, LIMITS } from '../shared/level/index.js';
import { parseXml } from '../shared/level/xml-xmldom.js';
import { holePhysics } from '../shared/game/world.js';
import { createWorld, simulateShot } from '../shared/physics/index.js';
import { replayProblem } from '../shared/game/replay/replay.js';
import { verifyReplay } from '../shared/game/replay/verify.js';
import { levelHash } from '../shared/game/replay/level-hash.js';
import { printable } from '../shared/characters.js';
import { LEVEL_ID_PATTERN } from '../shared/protocol.js';
import { loadConfig } from '../server/config.js';
import { builtinCourses } from '../server/levels/builtin-courses.js';
import { uploadedLevelFile } from '../server/store/file-level-store.js';
import { plural } from '../shared/plural.js';

const USAGE = 'usage: node tools/verify-replay.js REPLAY.json [--level LEVEL.svg] [--json]';

/** @param {string[]} argv */
function parseArgs(argv) {
  /** @type {{ file?: string, level?: string, json: boolean, usage?: string }} */
  const args = { json: false };
  for (let i = 0; i < argv.length; i += 1) {
    const a = argv[i];
    if (a === '--json') args.json = true;
    else if (a === '--level') {
      if (argv[i + 1] === undefined) return { ...args, usage: '--level needs a file' };
      args.level = argv[(i += 1)];
    } else if (a.startsWith('--')) return { ...args, usage: `unknown option ${a}` };
    else if (args.file) return { ...args, usage: `one replay at a time (also got ${a})` };
    else args.file = a;
  }
  if (!args.file) return { ...args, usage: 'no replay file given' };
  return args;
}

/**
 * The file of a level, by its id, where the server keeps it: a built-in course's hole in
 * LEVELS_DIR, or an upload in DATA_DIR (a cluster keeps uploads in Redis: pass --level).
 * @param {string} levelId
 * @param {NodeJS.ProcessEnv} env
 * @returns {Promise<{ path: string } | { missing: string }>}
 */
async function findLevel(levelId, env) {
  const { levelsDir, dataDir } = loadConfig(env);
  for (const course of await builtinCourses(levelsDir)) {
    const hole = course.holes.find((h) => h.id === levelId);
    if (hole) return { path: hole.path };
  }
  const upload = uploadedLevelFile(dataDir, levelId);
  if (LEVEL_ID_PATTERN.test(levelId) && existsSync(upload)) return { path: upload };
  return {
    missing: `it is no built-in level of ${levelsDir} (LEVELS_DIR) and no upload in ${join(dataDir, 'levels')} (DATA_DIR); give its file with --level`,
  };
}

/**
 * @param {string[]} argv
 * @param {{ stdout: (s: string) => void, stderr: (s: string) => void }} io
 * @param {NodeJS.ProcessEnv} [env]  LEVELS_DIR and DATA_DIR, where levels are looked up
 * @returns {Promise<number>}  the exit code
 */
export async function main(argv, io, env = process.env) {
  const args = parseArgs(argv);
  if (args.usage) {
    io.stderr(`verify-replay: ${args.usage}\n\n${USAGE}\n`);
    return 2;
  }
  const file = /** @type {string} */ (args.file);
  let replay;
  try {
    replay = JSON.parse(readFileSync(file, 'utf8'));
  } catch (err) {
    const why =
      err instanceof SyntaxError ? `not JSON: ${err.message}` : /** @type {Error} */ (err).message;
    io.stderr(`verify-replay: cannot read ${printable(file)}: ${printable(why)}\n`);
    return 2;
  }
  const problem = replayProblem(replay);
  if (problem) {
    io.stderr(`verify-replay: ${printable(file)} is not a replay: ${printable(problem)}\n`);
    return 1;
  }
  let levelFile = args.level;
  if (levelFile === undefined) {
    const found = await findLevel(replay.levelId, env);
    if ('missing' in found) {
      io.stderr(
        `verify-replay: the replay's level ${printable(replay.levelId)} is missing: ${printable(found.missing)}\n`,
      );
      return 1;
    }
    levelFile = found.path;
  }
  let bytes;
  try {
    bytes = readFileSync(levelFile);
  } catch (err) {
    io.stderr(
      `verify-replay: the replay's level ${printable(replay.levelId)} is missing: cannot read ${printable(levelFile)} (${printable(/** @type {Error} */ (err).message)})\n`,
    );
    return 1;
  }
  const level = loadLevel(bytes.subarray(0, LIMITS.maxBytes + 1), {
    parseXml,
    fileName: levelFile,
  });
  if (!level.ok) {
    const first = level.errors[0];
    io.stderr(
      `verify-replay: ${printable(levelFile)} is not a valid level: ${first.code}: ${printable(first.message)}\n`,
    );
    return 1;
  }
  const physics = holePhysics(level);
  const hash = await levelHash(physics);
  if (replay.levelHash !== undefined && replay.levelHash !== hash) {
    io.stderr(
      `verify-replay: ${printable(levelFile)} is not the level this replay was played on: its content hash is ${hash}, the replay's ${printable(String(replay.levelHash))}\n`,
    );
    return 1;
  }
  for (const key of /** @type {const} */ (['dtS', 'maxTimeS', 'maxShotSpeed'])) {
    if (physics[key] !== replay.hole[key]) {
      io.stderr(
        `verify-replay: ${printable(levelFile)} is not the level this replay was played on: hole.${key} is ${physics[key]} there, ${replay.hole[key]} in the replay\n`,
      );
      return 1;
    }
  }
  const checked = verifyReplay(replay, createWorld(physics.world), simulateShot);
  const names = new Map(replay.players.map((/** @type {any} */ p) => [p.id, p.name]));
  const scores = checked.scores.map((s) => ({ ...s, name: names.get(s.playerId) }));
  if (args.json) {
    io.stdout(
      `${JSON.stringify({
        ok: checked.ok,
        levelId: replay.levelId,
        levelHash: hash,
        shots: checked.shots,
        firstMismatch: checked.firstMismatch,
        scores,
      })}\n`,
    );
  } else io.stdout(report(replay, checked, scores));
  if (!checked.ok) {
    const why =
      checked.firstMismatch !== null
        ? `shot ${checked.firstMismatch + 1} (of ${replay.shots.length}) does not replay as stored: the replay was changed, or played with other physics`
        : 'the scores do not follow from the shots';
    io.stderr(`verify-replay: ${why}\n`);
  }
  return checked.ok ? 0 : 1;
}

/**
 * @param {any} replay
 * @param {ReturnType<typeof verifyReplay>} checked
 * @param {Array<any>} scores
 */
function report(replay, checked, scores) {
  const lines = [
    `${printable(replay.levelName ?? replay.levelId)} (${replay.levelId}), ${plural(replay.shots.length, 'shot')}`,
  ];
  for (const s of checked.shots) {
    const at = `(${s.end.x.toFixed(3)}, ${s.end.y.toFixed(3)})`;
    lines.push(
      `  shot ${s.index + 1}  ${s.playerId}  ${s.outcome.padEnd(7)} at ${at}  hash ${s.hash ?? '-'}${s.ok ? '' : '  DIFFERS from the replay'}`,
    );
  }
  lines.push('scores:');
  for (const s of scores) {
    const stored = s.stored ? `${s.stored.strokes} ${s.stored.status}` : 'none';
    lines.push(
      `  ${printable(s.name ?? s.playerId)}: ${plural(s.strokes, 'stroke')} (stored: ${stored})${s.ok ? '' : '  DIFFERS'}`,
    );
  }
  lines.push(checked.ok ? 'OK: the replay is what was played' : 'NOT OK');
  return `${lines.join('\n')}\n`;
}

const invoked = process.argv[1] ? realpathSync(process.argv[1]) : '';
if (invoked === fileURLToPath(import.meta.url)) {
  const code = await main(process.argv.slice(2), {
    stdout: (s) => process.stdout.write(s),
    stderr: (s) => process.stderr.write(s),
  });
  process.exitCode = code;
}
