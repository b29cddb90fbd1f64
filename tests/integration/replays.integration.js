/**
 * Replays end to end (issue 17), on the real server: two players play a hole of the Classic
 * course to its end, the `holeEnd` names its replay, `GET /api/replays/:id` answers it (after
 * a restart too), and tools/verify-replay.js, run on it, finds every shot as the server
 * played it, the shot a hand changed, and a replay whose level is not there (orphaned).
 */
import { jest } from '@jest/globals';
import { execFile } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { connect, ask } from './helpers/ws-client.js';
import { spawnServer } from '../helpers/spawn-server.js';
import { PHYSICS_VERSION } from '../../shared/game/replay/replay.js';

jest.setTimeout(60_000);
const root = fileURLToPath(new URL('../../', import.meta.url));
const run = promisify(execFile);

test('a hole played to its end is a replay: named by holeEnd, served, kept, and verified by the tool', async () => {
  const dataDir = mkdtempSync(join(tmpdir(), 'flagstick-replays-'));
  let server = await spawnServer({ DATA_DIR: dataDir, BETWEEN_HOLES_MS: '600000' });
  try {
    const ada = await connect(server.url);
    const code = (await ask(ada, { type: 'create', name: 'Ada' }, 'welcome')).room.code;
    const bob = await connect(server.url);
    await ask(bob, { type: 'join', code, name: 'Bob' }, 'welcome');
    await ask(ada, { type: 'configure', maxStrokes: 2 }, 'options');
    const start = await ask(ada, { type: 'start' }, 'holeStart');
    for (const [who, vx, vy] of [
      [ada, 0.5, -0.2],
      [bob, 0.3, 0.4],
      [ada, -0.4, 0.1],
      [bob, 0.6, 0.05],
    ]) {
      if (ada.all('holeEnd').length > 0) break; // both done early
      const shot = await ask(who, { type: 'shot', vx, vy }, 'shot');
      await who.next('shotResult', (m) => m.shotId === shot.shot.shotId, 15_000);
    }
    const end = await ada.next('holeEnd', () => true, 30_000);
    expect(end.replayId).toMatch(/^r-[0-9a-f]{16}$/);
    expect((await bob.next('holeEnd')).replayId).toBe(end.replayId);

    const res = await fetch(`${server.url}/api/replays/${end.replayId}`);
    expect(res.status).toBe(200);
    expect(res.headers.get('cache-control')).toMatch(/immutable/);
    const replay = await res.json();
    expect(replay).toMatchObject({
      id: end.replayId,
      levelId: start.hole.levelId,
      levelHash: expect.stringMatching(/^[0-9a-f]{64}$/),
      physics: PHYSICS_VERSION,
      players: [
        { id: 'p1', name: 'Ada' },
        { id: 'p2', name: 'Bob' },
      ],
      results: end.results,
    });
    expect(replay.shots.map((s) => s.playerId)).toEqual(
      ['p1', 'p2', 'p1', 'p2'].slice(0, replay.shots.length),
    );

    // The tool, from the replay as served: it finds the level by its id as the server does
    // (here a built-in hole), or takes its file.
    const file = join(dataDir, 'replay.json');
    writeFileSync(file, JSON.stringify(replay));
    const tool = join(root, 'tools/verify-replay.js');
    const level = join(root, 'levels/classic/01-first-putt.svg');
    for (const args of [
      [file, '--json'],
      [file, '--level', level, '--json'],
    ]) {
      const { stdout } = await run(process.execPath, [tool, ...args]);
      const report = JSON.parse(stdout);
      expect([report.ok, report.firstMismatch, report.levelHash]).toEqual([
        true,
        null,
        replay.levelHash,
      ]);
    }
    // Edited by hand: exit 1, naming the shot.
    const edited = join(dataDir, 'edited.json');
    const changed = structuredClone(replay);
    changed.shots[0].vx *= 0.9;
    writeFileSync(edited, JSON.stringify(changed));
    const refused = await run(process.execPath, [tool, edited]).catch((err) => err);
    expect([refused.code, refused.stderr]).toEqual([
      1,
      expect.stringMatching(/shot 1 \(of \d+\) does not replay as stored/),
    ]);
    // Orphaned: its level is not on this machine (another LEVELS_DIR): exit 1, saying so.
    const orphan = await run(process.execPath, [tool, file], {
      env: { ...process.env, LEVELS_DIR: dataDir, DATA_DIR: dataDir },
    }).catch((err) => err);
    expect([orphan.code, orphan.stderr]).toEqual([
      1,
      expect.stringMatching(new RegExp(`level ${start.hole.levelId} is missing`)),
    ]);

    for (const bad of ['r-0000000000000000', 'not-a-replay']) {
      const missing = await fetch(`${server.url}/api/replays/${bad}`);
      expect(missing.status).toBe(404);
      expect((await missing.json()).error.code).toBe('REPLAY_NOT_FOUND');
    }
    ada.close();
    bob.close();
    await server.stop();
    server = await spawnServer({ DATA_DIR: dataDir });
    const again = await fetch(`${server.url}/api/replays/${end.replayId}`);
    expect(await again.json()).toEqual(replay);
  } finally {
    await server.stop();
    rmSync(dataDir, { recursive: true, force: true });
  }
});
