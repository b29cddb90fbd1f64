/**
 * ROOM_LOGS=1 on the real server: each room's events are written to DATA_DIR/rooms/, one JSON
 * object a line, and tools/replay-room.js rebuilds the room from that file alone, to the
 * final scoreboard the players were sent. The file holds no reconnect token.
 */
import { spawnSync } from 'node:child_process';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { connect, ask } from './helpers/ws-client.js';
import { startGameServer, aimAt, SHORT } from './helpers/game.js';

const TOOL = fileURLToPath(new URL('../../tools/replay-room.js', import.meta.url));

let server;
beforeAll(async () => {
  server = await startGameServer({ ROOM_LOGS: '1' });
});
afterAll(() => server.stop());

/** Shoots and waits for this shot's result. */
async function shoot(client, me, vector) {
  client.send({ type: 'shot', ...vector });
  const shot = await client.next('shot', (m) => m.shot.playerId === me.id);
  return client.next('shotResult', (m) => m.shotId === shot.shot.shotId);
}

test('a room played to its end is rebuilt from its log file to the scoreboard the players saw', async () => {
  const ada = await connect(server.url);
  const welcome = await ask(ada, { type: 'create', name: 'Ada' }, 'welcome');
  const grace = await connect(server.url);
  const joined = await ask(
    grace,
    { type: 'join', code: welcome.room.code, name: 'Grace' },
    'welcome',
  );
  await ask(ada, { type: 'configure', maxStrokes: 4 }, 'options');
  ada.send({ type: 'start' });
  for (let hole = 0; hole < 2; hole += 1) {
    const { hole: h } = await ada.next('holeStart');
    await grace.next('holeStart');
    const short = await shoot(grace, joined.you, SHORT);
    await Promise.all([
      shoot(ada, welcome.you, aimAt(h.tee, h)),
      shoot(grace, joined.you, aimAt(short.ball, h)),
    ]);
  }
  const { scoreboard } = await ada.next('courseEnd');
  await Promise.all([ada.close(), grace.close()]);

  const dir = join(server.dataDir, 'rooms');
  const file = readdirSync(dir).find((name) => name.startsWith(`${welcome.room.code}-`));
  expect(file).toMatch(/^[A-Z0-9]{6}-\d+\.jsonl$/);
  const path = join(dir, file);
  // The stream is written as the game goes; the last events are the two players dropping.
  const drops = () => readFileSync(path, 'utf8').split('"type":"disconnect"').length - 1;
  for (let i = 0; i < 50 && drops() < 2; i += 1) {
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  const text = readFileSync(path, 'utf8');
  expect(text).not.toContain(welcome.you.token);
  expect(text).not.toContain(joined.you.token);

  const run = spawnSync(process.execPath, [TOOL, path, '--json'], { encoding: 'utf8' });
  expect(run.stderr).toBe('');
  expect(run.status).toBe(0);
  const rebuilt = JSON.parse(run.stdout);
  expect(rebuilt).toMatchObject({ phase: 'finished', holeIndex: 1 });
  expect(rebuilt.events).toBe(text.trim().split('\n').length);
  expect(rebuilt.scoreboard).toEqual(scoreboard);
});
