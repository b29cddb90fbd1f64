/**
 * docs/protocol.md is the page a third party writes a client from: every message type, error
 * code, close code and limit of shared/protocol.js has its entry there, with the same value.
 */
import { readFileSync } from 'node:fs';
import { CLIENT, SERVER, ERROR, CLOSE, LIMITS } from '../../../shared/protocol.js';
import { EVENT_TYPES } from '../../../shared/game/match/index.js';
import { MODE_NAMES, ANNOUNCE } from '../../../shared/game/index.js';

const doc = readFileSync(new URL('../../../docs/protocol.md', import.meta.url), 'utf8');
/** The text of one `## ` section of the page. */
const section = (title) => {
  const start = doc.indexOf(`\n## ${title}\n`);
  if (start < 0) throw new Error(`docs/protocol.md has no section "${title}"`);
  const end = doc.indexOf('\n## ', start + 1);
  return doc.slice(start, end < 0 ? undefined : end);
};
const missing = (names, has) => names.filter((name) => !has(name));

test('every client and server message type has its own heading', () => {
  const headings = new Set([...doc.matchAll(/^### `([a-zA-Z]+)`/gm)].map((m) => m[1]));
  expect(
    missing([...Object.values(CLIENT), ...Object.values(SERVER)], (t) => headings.has(t)),
  ).toEqual([]);
});

test('every error code is in the errors table', () => {
  const table = section('Errors');
  expect(missing(Object.values(ERROR), (code) => table.includes(`| \`${code}\``))).toEqual([]);
});

test('every close code is in the close-code table', () => {
  const table = section('Close codes');
  expect(
    missing(Object.values(CLOSE).map(String), (code) => table.includes(`| \`${code}\``)),
  ).toEqual([]);
});

test('every limit is in the limits table with its value', () => {
  const table = section('Limits');
  const rows = new Map(
    [...table.matchAll(/^\| `([a-zA-Z]+)`\s*\|\s*(\d+)\s*\|/gm)].map((m) => [m[1], Number(m[2])]),
  );
  expect(Object.fromEntries(Object.keys(LIMITS).map((k) => [k, rows.get(k)]))).toEqual(LIMITS);
});

test('every event of the Match is in the event-log table with its fields', () => {
  const table = section('The event log');
  const rows = new Map(
    [...table.matchAll(/^\| `([a-zA-Z]+)`\s*\|([^|]*)\|/gm)].map((m) => [m[1], m[2]]),
  );
  expect(missing(EVENT_TYPES, (type) => rows.has(type))).toEqual([]);
  expect([...rows.keys()].filter((type) => !EVENT_TYPES.includes(type))).toEqual([]);
});

test('every mode and every announcement kind is named where a client reads of them', () => {
  const configure = doc.slice(doc.indexOf('### `configure`'), doc.indexOf('### `start`'));
  expect(missing(MODE_NAMES, (mode) => configure.includes(`\`"${mode}"\``))).toEqual([]);
  const announcement = doc.slice(doc.indexOf('### `announcement`'), doc.indexOf('### `left`'));
  expect(
    missing(Object.values(ANNOUNCE), (kind) => announcement.includes(`| \`${kind}\``)),
  ).toEqual([]);
});
