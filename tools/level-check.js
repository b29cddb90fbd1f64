#!/usr/bin/env node
/**
 * level-check: validates one hole (an Inkscape SVG file) the way the server
 * will, and prints what the loader found.
 *
 *   node tools/level-check.js FILE.svg [--json] [--no-analysis] [--heatmap OUT.svg]
 *
 * Exit codes: 0 valid, 1 invalid, 2 usage (bad arguments, unreadable file, unwritable heatmap).
 * Without --json: a readable summary, the hole analysis, then every error and warning.
 * With --json: one object on stdout,
 *   { ok, name, viewBox, ball, cup, walls, zones, teleports?, movers?, par, errors, warnings,
 *     analysis }
 * (teleports and movers only when the hole has any; analysis unless --no-analysis, null when the hole is
 * too broken to play) with coordinates in root user units after all transforms
 * (docs/levels.md). The analysis (shared/analysis) plays the hole with the game's physics;
 * its warnings join the loader's.
 */
import { closeSync, fstatSync, openSync, readSync, realpathSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { LIMITS, loadLevel } from '../shared/level/index.js';
import { printable } from '../shared/characters.js';
import { plural } from '../shared/plural.js';
import { parseXml } from '../shared/level/xml-xmldom.js';
import { ZONE_KINDS } from '../shared/zone-kinds.js';
import { analyzeHole } from '../shared/analysis/index.js';
import { heatmapSvg } from '../shared/analysis/heatmap.js';
import { writeFileSync } from 'node:fs';

const USAGE = `Usage: node tools/level-check.js FILE.svg [--json] [--no-analysis] [--heatmap OUT.svg]

Checks one hole drawn in Inkscape and prints what the game will see, then plays it with the
game's physics: hole in one, fewest strokes, solvable, expected strokes, par and difficulty.
  --json             print one JSON object instead of the readable report
  --no-analysis      skip the analysis (only the checks)
  --heatmap OUT.svg  also draw where shots from the tee end, by direction and power
  -h, --help         show this help

Exit codes: 0 the hole is valid, 1 it is invalid, 2 usage error.
The level format is described in docs/levels.md.
`;

/** The keys of the --json object, in order (the CLI contract). */
const JSON_KEYS = [
  'ok',
  'name',
  'viewBox',
  'ball',
  'cup',
  'walls',
  'zones',
  'par',
  'errors',
  'warnings',
  'analysis',
];

/**
 * @param {string[]} argv
 * @returns {{ file: string, json: boolean, analysis: boolean, heatmap: string | null }
 *   | { help: true } | { usage: string }}
 */
export function parseArgs(argv) {
  let json = false;
  let analysis = true;
  /** @type {string | null} */
  let heatmap = null;
  const files = [];
  for (let i = 0; i < argv.length; i += 1) {
    const arg = argv[i];
    if (arg === '--json') json = true;
    else if (arg === '--no-analysis') analysis = false;
    else if (arg === '--heatmap') {
      if (i + 1 >= argv.length) return { usage: '--heatmap needs a file name (OUT.svg)' };
      heatmap = argv[++i];
    } else if (arg === '-h' || arg === '--help') return { help: true };
    else if (arg.startsWith('-') && arg !== '-') return { usage: `unknown option ${arg}` };
    else files.push(arg);
  }
  if (files.length === 0) return { usage: 'no file given' };
  if (files.length > 1) return { usage: `one file at a time (got ${files.length})` };
  if (heatmap !== null && !analysis)
    return { usage: '--heatmap needs the analysis: drop --no-analysis' };
  return { file: files[0], json, analysis, heatmap };
}

/**
 * The analysis, as lines of the readable report.
 * @param {import('../shared/analysis/index.js').Analysis} a
 * @returns {string[]}
 */
export function analysisLines(a) {
  const v = (/** @type {{ vx: number, vy: number }} */ s) =>
    `(${s.vx.toFixed(3)}, ${s.vy.toFixed(3)})`;
  const ace = a.holeInOne;
  const lines = [
    `  analysis ${plural(a.budget.shotsSimulated, 'shot')} simulated in ${a.budget.ms} ms`,
    `    hole in one  ${
      ace.possible === true
        ? `yes, from ${(100 * ace.fraction).toFixed(2)} % of the aim space, e.g. ${v(/** @type {any} */ (ace.shot))}`
        : ace.possible === false
          ? 'impossible (proved)'
          : 'none found'
    }`,
    `    fewest       ${
      a.minStrokes.strokes === null
        ? 'none found'
        : `${a.minStrokes.strokes} (${a.minStrokes.shots.map(v).join(', ')})`
    }`,
    `    solvable     ${a.solvable}`,
  ];
  const e = a.expectedStrokes;
  if (e.mean !== null && e.low !== null && e.high !== null) {
    lines.push(
      `    expected     ${e.mean.toFixed(2)} strokes on average (95 % interval ${e.low.toFixed(2)} to ${e.high.toFixed(2)})`,
    );
  }
  if (a.suggestedPar !== null) lines.push(`    par          ${a.suggestedPar} suggested`);
  if (a.difficulty !== null) lines.push(`    difficulty   ${a.difficulty} of 5`);
  return lines;
}

/**
 * @param {import('../shared/level/load.js').Level} level
 * @param {string} file
 * @param {import('../shared/analysis/index.js').Analysis | null} [analysis]
 */
export function report(level, file, analysis = null) {
  const lines = [];
  const n = plural;
  if (level.ok) {
    lines.push(
      `${printable(file)}: valid: "${printable(level.name)}"${level.par === null ? '' : `, par ${level.par}`}`,
    );
    const segments = level.walls.reduce((sum, w) => sum + w.segments.length, 0);
    const zoneCounts = ZONE_KINDS.map(
      (kind) => `${level.zones.filter((z) => z.kind === kind).length} ${kind}`,
    ).join(', ');
    lines.push(`  page    viewBox ${level.viewBox?.join(' ')}`);
    lines.push(`  tee     (${level.ball?.x}, ${level.ball?.y}), ball radius ${level.ball?.r}`);
    lines.push(`  cup     (${level.cup?.x}, ${level.cup?.y}), radius ${level.cup?.r}`);
    lines.push(`  walls   ${n(level.walls.length, 'wall')}, ${n(segments, 'segment')}`);
    lines.push(`  zones   ${zoneCounts}`);
    if (level.teleports) lines.push(`  teleports ${n(level.teleports.length, 'teleporter')}`);
    if (level.movers) {
      const pieces = level.movers.reduce((sum, m) => sum + m.segments.length, 0);
      const kinds = ['rotate', 'slide'].map(
        (kind) => `${level.movers?.filter((m) => m.motion.kind === kind).length} ${kind}`,
      );
      lines.push(
        `  movers  ${n(level.movers.length, 'mover')} (${kinds.join(', ')}), ${n(pieces, 'segment')}`,
      );
    }
    const s = level.settings;
    const parts = [];
    if (s.restitution !== undefined) parts.push(`restitution ${s.restitution}`);
    if (s.rollDecel !== undefined) parts.push(`roll deceleration ${s.rollDecel} ball radii/s²`);
    if (s.wind) parts.push(`wind ${s.wind.speedMps} m/s towards ${s.wind.directionDeg}°`);
    lines.push(`  settings ${parts.length > 0 ? parts.join(', ') : 'game defaults'}`);
    if (analysis) lines.push(...analysisLines(analysis));
  } else {
    lines.push(
      `${printable(file)}: INVALID: ${n(level.errors.length, 'error')}, ${n(level.warnings.length, 'warning')}`,
    );
  }
  const item = (kind, p) =>
    `  ${kind} ${p.code}${p.element === null ? '' : ` [${printable(p.element)}]`}: ${printable(p.message)}`;
  for (const p of level.errors) lines.push(item('error', p));
  for (const p of level.warnings) lines.push(item('warning', p));
  return `${lines.join('\n')}\n`;
}

/**
 * The first `maxBytes + 1` bytes of a file at most, and its size: enough to tell that a file is
 * over the limit without reading the rest. Works the same on regular files, pipes and devices
 * (`/dev/zero` never ends; a pipe has no size), where reading the whole file could exhaust
 * memory. `totalBytes` is the file's size when the file is larger than what was read: the size
 * on disk for a regular file, Infinity when it is unknown.
 * @param {string} file
 * @param {number} maxBytes
 * @returns {{ bytes: Buffer, totalBytes: number }}
 */
export function readAtMost(file, maxBytes) {
  const fd = openSync(file, 'r');
  try {
    const stat = fstatSync(fd);
    const buffer = Buffer.allocUnsafe(maxBytes + 1);
    let length = 0;
    while (length < buffer.length) {
      const n = readSync(fd, buffer, length, buffer.length - length, null);
      if (n === 0) break;
      length += n;
    }
    const more = length > maxBytes;
    const totalBytes = !more ? length : stat.isFile() ? Math.max(stat.size, length) : Infinity;
    return { bytes: buffer.subarray(0, length), totalBytes };
  } finally {
    closeSync(fd);
  }
}

/**
 * @param {string[]} argv
 * @param {{ stdout: (s: string) => void, stderr: (s: string) => void }} io
 * @returns {number} exit code
 */
export function main(argv, io) {
  const args = parseArgs(argv);
  if ('help' in args) {
    io.stdout(USAGE);
    return 0;
  }
  if ('usage' in args) {
    io.stderr(`level-check: ${args.usage}\n\n${USAGE}`);
    return 2;
  }
  let read;
  try {
    read = readAtMost(args.file, LIMITS.maxBytes);
  } catch (err) {
    io.stderr(`level-check: cannot read ${printable(args.file)}: ${printable(err.message)}\n`);
    return 2;
  }
  const loaded = loadLevel(read.bytes, {
    parseXml,
    fileName: args.file,
    totalBytes: read.totalBytes,
  });
  const analysed = args.analysis ? analyzeHole(loaded) : null;
  const level = analysed
    ? { ...loaded, warnings: [...loaded.warnings, ...analysed.problems] }
    : loaded;
  if (args.heatmap !== null) {
    if (!analysed?.scan || !analysed.distance) {
      io.stderr(`level-check: no heatmap: the hole is not valid, so no shot was played\n`);
    } else {
      try {
        writeFileSync(args.heatmap, heatmapSvg(analysed.scan, loaded, analysed.distance));
      } catch (err) {
        io.stderr(
          `level-check: cannot write ${printable(args.heatmap)}: ${printable(/** @type {Error} */ (err).message)}\n`,
        );
        return 2;
      }
    }
  }
  if (args.json) {
    const out = Object.fromEntries(
      JSON_KEYS.flatMap((key) => {
        if (key === 'analysis') return args.analysis ? [[key, analysed?.analysis ?? null]] : [];
        if (key !== 'zones') return [[key, level[key]]];
        // The optional elements follow the zones, each only when the hole has some.
        return [
          ['zones', level.zones],
          ...(level.teleports ? [['teleports', level.teleports]] : []),
          ...(level.movers ? [['movers', level.movers]] : []),
        ];
      }),
    );
    io.stdout(`${JSON.stringify(out)}\n`);
  } else io.stdout(report(level, args.file, analysed?.analysis ?? null));
  return level.ok ? 0 : 1;
}

const invoked = process.argv[1] ? realpathSync(process.argv[1]) : '';
if (invoked === fileURLToPath(import.meta.url)) {
  process.exitCode = main(process.argv.slice(2), {
    stdout: (s) => process.stdout.write(s),
    stderr: (s) => process.stderr.write(s),
  });
}
