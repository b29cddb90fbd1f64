/**
 * The server runs with one list of node flags (server/node-flags.js): `npm start` and the
 * Docker image's command carry exactly that list, and node accepts every flag in it.
 */
import { readFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { SERVER_NODE_FLAGS } from '../../../server/node-flags.js';

const root = new URL('../../../', import.meta.url);
const read = (path) => readFileSync(new URL(path, root), 'utf8');

test('npm start runs server/index.js with the server flags', () => {
  const { scripts } = JSON.parse(read('package.json'));
  expect(scripts.start).toBe(['node', ...SERVER_NODE_FLAGS, 'server/index.js'].join(' '));
});

test("the Docker image's command runs server/index.js with the server flags", () => {
  const commands = [...read('Dockerfile').matchAll(/^CMD\s+(.+)$/gm)].map((m) => m[1]);
  expect(commands).toHaveLength(1);
  expect(JSON.parse(commands[0])).toEqual(['node', ...SERVER_NODE_FLAGS, 'server/index.js']);
});

test('node accepts every server flag, and V8 gets one background thread', () => {
  // A flag node does not know ends the process with "bad option" before any code runs.
  const threads = (/** @type {string[]} */ flags) =>
    Number(
      execFileSync(
        process.execPath,
        [...flags, '-p', "require('node:fs').readdirSync('/proc/self/task').length"],
        { encoding: 'utf8' },
      ),
    );
  const ours = threads([...SERVER_NODE_FLAGS]);
  // V8's pool threads start with the process: node's default of four has three more.
  expect(threads([...SERVER_NODE_FLAGS, '--v8-pool-size=4']) - ours).toBe(3);
});
