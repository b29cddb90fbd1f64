/**
 * level-check and the server give the same coded answer to every hostile construct nested or
 * repeated 10 to 100,000 deep (tests/fixtures/levels/nesting.js: @media, @supports and style
 * rules in a sheet, :not() in a selector, calc() in a style attribute, brackets in a
 * presentation attribute, nested groups, clone chains, transform lists, path data). The CLI
 * checks on the main thread of a fresh process, the server on a worker thread with a larger
 * stack: with every walk depth-limited or iterative, the answer is the file's, not the
 * stack's. Timings are not asserted (the machine is shared): `npm run bench:levels` measures
 * them; a hang fails on Jest's timeout.
 */
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { NESTING, NESTING_DEPTHS } from '../fixtures/levels/nesting.js';
import { startGameServer } from './helpers/game.js';
import { uploadLevel } from './helpers/http.js';

const CLI = fileURLToPath(new URL('../../tools/level-check.js', import.meta.url));
const codes = (list) => (list ?? []).map((p) => p.code);

/**
 * @param {string} file
 * @returns {Promise<{ status: number | null, stdout: string }>}
 */
function levelCheck(file) {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [CLI, file, '--json'], {
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    let stdout = '';
    child.stdout.on('data', (chunk) => (stdout += chunk));
    child.on('error', reject);
    child.on('close', (status) => resolve({ status, stdout }));
  });
}

test('every construct, nested 10 to 100,000 deep, gets the same coded answer from level-check and POST /api/levels', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'flagstick-nesting-'));
  const server = await startGameServer({ UPLOADS_PER_IP_PER_HOUR: '0', LEVEL_WORKERS: '1' });
  try {
    const answers = [];
    for (const construct of NESTING) {
      for (const n of NESTING_DEPTHS) {
        const text = construct.text(n);
        const file = join(dir, 'case.svg');
        writeFileSync(file, text);
        const cli = await levelCheck(file);
        const level = JSON.parse(cli.stdout);
        expect([construct.name, n, cli.status]).toEqual([construct.name, n, level.ok ? 0 : 1]);

        const res = await uploadLevel(server.url, text);
        const body = await res.json();
        const accepted = res.status === 201;
        const fromServer = accepted
          ? { ok: true, errors: [], warnings: codes(body.warnings) }
          : {
              ok: false,
              errors: body.errors ? codes(body.errors) : [body.error.code],
              warnings: codes(body.warnings),
            };
        const fromCli = {
          ok: level.ok,
          errors: codes(level.errors),
          warnings: codes(level.warnings),
        };
        expect([construct.name, n, fromServer]).toEqual([construct.name, n, fromCli]);
        expect([construct.name, n, res.status]).toEqual([
          construct.name,
          n,
          accepted ? 201 : level.errors[0].code === 'FILE_TOO_LARGE' ? 413 : 400,
        ]);
        // An accepted file's artwork is sanitized on a worker too, with no error.
        if (accepted) {
          const art = await fetch(`${server.url}/api/levels/${body.id}/svg`);
          expect([construct.name, n, art.status]).toEqual([construct.name, n, 200]);
        }
        answers.push(`${construct.name} ×${n}: ${fromCli.errors[0] ?? 'ok'}`);
      }
    }
    // The depths do reach the limits: both answers, and each limit's code, occur.
    const all = answers.join('\n');
    for (const code of ['STYLE_TOO_DEEP', 'TOO_DEEP', 'FILE_TOO_LARGE', 'PATH_TOO_LONG', ': ok']) {
      expect(all).toContain(code);
    }
    expect((await fetch(`${server.url}/healthz`)).status).toBe(200);
  } finally {
    await server.stop();
    rmSync(dir, { recursive: true, force: true });
  }
}, 300000);
