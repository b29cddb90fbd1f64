#!/usr/bin/env node
/**
 * replay-room: rebuild a room from its event log (docs/protocol.md, "The event log").
 *
 *   node tools/replay-room.js LOG.jsonl [--json]
 *
 * Applies the log's events, one JSON object a line, in order from its `create`, with the
 * same Match the server runs (shared/game/match), and prints what the room became:
 *
 *   { events, phase, holeIndex, stateHash, scoreboard }
 *
 * as one JSON object with --json, else as lines for people. `stateHash` is the server's
 * Room.stateHash() after the same events, so a rebuild can be checked against the live
 * room. `holeIndex` is null before the first hole.
 *
 * Exit codes: 0 rebuilt; 1 the log does not apply (a line that is not a JSON event, or an
 * event the match refuses), with one line on stderr naming the line and why; 2 unreadable
 * input (no such file, not UTF-8, a usage error).
 */
import { readFile } from 'node:fs/promises';
import { pathToFileURL } from 'node:url';
import { scoreboardView, stateHash } from '../shared/game/match/index.js';
import { RebuildError, rebuild as rebuildMatch } from '../shared/game/match/rebuild.js';

const USAGE = 'usage: node tools/replay-room.js LOG.jsonl [--json]';

/** A log that does not apply: `line` is 1-based. */
export class LogError extends Error {
  /**
   * @param {number} line
   * @param {string} message
   */
  constructor(line, message) {
    super(`line ${line}: ${message}`);
    this.line = line;
  }
}

/**
 * The events of a log's text: one JSON object a line; blank lines (a final newline) are
 * skipped. A line cut short (a log truncated mid-write) is named as such.
 * @param {string} text
 * @returns {Array<{ line: number, event: Record<string, any> }>}
 */
export function parseLog(text) {
  const events = [];
  const lines = text.split('\n');
  for (let i = 0; i < lines.length; i += 1) {
    const raw = lines[i].replace(/\r$/, '');
    if (raw.trim() === '') continue;
    let event;
    try {
      event = JSON.parse(raw);
    } catch (err) {
      const last = lines.slice(i + 1).every((l) => l.trim() === '');
      const why = last && !text.endsWith('\n') ? ' (the log ends mid-line: truncated?)' : '';
      throw new LogError(i + 1, `not a JSON event${why}: ${/** @type {Error} */ (err).message}`);
    }
    events.push({ line: i + 1, event });
  }
  return events;
}

/**
 * Applies a log's events in order (shared/game/match/rebuild.js), naming the line of one
 * that does not apply.
 * @param {Array<{ line: number, event: Record<string, any> }>} events
 * @param {(state: import('../shared/game/match/state.js').MatchState, index: number) => void} [after]
 *   called after each event, with the state it made
 */
export function rebuild(events, after) {
  try {
    return rebuildMatch(
      events.map((e) => e.event),
      after,
    );
  } catch (err) {
    if (!(err instanceof RebuildError)) throw err;
    throw new LogError(events[err.index]?.line ?? 1, err.message);
  }
}

/**
 * What the tool prints for a rebuilt room.
 * @param {import('../shared/game/match/state.js').MatchState} state
 * @param {number} events
 */
export function summary(state, events) {
  return {
    events,
    phase: state.phase,
    holeIndex: state.hole ? state.hole.index : null,
    stateHash: stateHash(state),
    scoreboard: state.hole ? scoreboardView(state) : null,
  };
}

/** @param {ReturnType<typeof summary>} s */
function forPeople(s) {
  const lines = [
    `${s.events} events; phase ${s.phase}${s.holeIndex === null ? '' : `, hole ${s.holeIndex + 1}`}`,
    `state hash ${s.stateHash}`,
  ];
  for (const row of s.scoreboard?.rows ?? []) {
    const scores = row.scores.map((x) => (x === null ? '-' : String(x))).join(' ');
    lines.push(`${row.rank}. ${row.name}${row.left ? ' (left)' : ''}: ${row.total}  [${scores}]`);
  }
  return `${lines.join('\n')}\n`;
}

async function main() {
  const args = process.argv.slice(2);
  if (args.includes('--help') || args.includes('-h')) {
    process.stdout.write(`${USAGE}\n`);
    return 0;
  }
  const json = args.includes('--json');
  const files = args.filter((a) => a !== '--json');
  if (files.length !== 1 || files[0].startsWith('-')) {
    process.stderr.write(`replay-room: ${USAGE}\n`);
    return 2;
  }
  let text;
  try {
    const bytes = await readFile(files[0]);
    text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch (err) {
    const e = /** @type {any} */ (err);
    const why =
      e?.code === 'ERR_ENCODING_INVALID_ENCODED_DATA' ? 'not UTF-8 text' : `${e.code} ${e.message}`;
    process.stderr.write(`replay-room: cannot read ${files[0]}: ${why}\n`);
    return 2;
  }
  try {
    const events = parseLog(text);
    const state = rebuild(events);
    const s = summary(state, events.length);
    process.stdout.write(json ? `${JSON.stringify(s)}\n` : forPeople(s));
    return 0;
  } catch (err) {
    if (err instanceof LogError) {
      process.stderr.write(`replay-room: ${files[0]}: ${err.message}\n`);
      return 1;
    }
    process.stderr.write(`replay-room: internal error: ${/** @type {Error} */ (err).stack}\n`);
    return 3;
  }
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  main().then((code) => {
    process.exitCode = code;
  });
}
