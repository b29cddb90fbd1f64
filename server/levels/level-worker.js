/**
 * A level worker thread (server/levels/level-jobs.js starts them): checks uploads and builds
 * their physics worlds with the real shared/level and shared/physics, off the event loop.
 * The world is plain data (typed arrays and objects), so it moves to the main thread with
 * its buffers transferred, not copied.
 */
import { serveJobs, transferablesOf } from './worker-runtime.js';
import { engines } from './engines.js';
import { checkLevel, sanitizeLevel } from './prepare.js';

serveJobs({
  prepare({ bytes, fileName, analyse, analysisTimeLimitMs }, progress) {
    const result = checkLevel(engines, bytes, fileName, progress, { analyse, analysisTimeLimitMs });
    return { result, transfer: result.ok ? transferablesOf(result.world) : [] };
  },
  sanitize({ bytes }) {
    return { result: sanitizeLevel(engines, bytes) };
  },
});
