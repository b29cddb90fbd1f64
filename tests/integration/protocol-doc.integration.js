/**
 * docs/protocol.md promises that a third party can write a working client from that page
 * alone. Its "A minimal client" is run here, unchanged but for the server's address, against
 * the real server: it must create a room, play the whole course and leave.
 */
import { readFileSync } from 'node:fs';
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';
import { startGameServer } from './helpers/game.js';

const doc = readFileSync(new URL('../../docs/protocol.md', import.meta.url), 'utf8');

/** The first ```js block after the "A minimal client" heading. */
function minimalClient() {
  const section = doc.slice(doc.indexOf('## A minimal client'));
  const block = /```js\n([\s\S]*?)```/.exec(section);
  if (!block) throw new Error('docs/protocol.md: no js block under "A minimal client"');
  return block[1];
}

test('the minimal client of docs/protocol.md plays the course to the end against the real server', async () => {
  const server = await startGameServer();
  try {
    const source = minimalClient();
    expect(source).toContain("new WebSocket('ws://localhost:3000/ws')");
    // Run from a data: URL, so `ws` is imported by its path in this install.
    const wsPath = pathToFileURL(createRequire(import.meta.url).resolve('ws')).href;
    const program = source
      .replace("from 'ws'", `from '${wsPath}'`)
      .replace('ws://localhost:3000/ws', `${server.url.replace('http', 'ws')}/ws`);
    const child = spawn(process.execPath, ['--input-type=module', '-e', program], {
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    let stdout = '';
    let stderr = '';
    child.stdout.on('data', (d) => (stdout += d));
    child.stderr.on('data', (d) => (stderr += d));
    const code = await new Promise((resolve) => child.once('close', resolve));
    expect({ code, stderr }).toEqual({ code: 0, stderr: '' });
    expect(stdout).toMatch(/^share http:\/\/127\.0\.0\.1:\d+\/join\/[0-9A-Z]{6}$/m);
    // The final scoreboard: one row, the bot's, with a score for each of the 2 holes.
    expect(stdout).toMatch(/name: 'Bot'/);
    expect(stdout).toMatch(/scores: \[ \d+, \d+ \]/);
    expect(stdout).toMatch(/statuses: \[ '(holed|capped)', '(holed|capped)' \]/);
  } finally {
    await server.stop();
  }
}, 60000);
