/**
 * The replays API: `GET /api/replays/:id`, a replay as JSON (docs/hosting.md "Replays").
 */
import express from 'express';
import { API_ERROR, REPLAY_ID_PATTERN } from '../../shared/protocol.js';
import { sendApiError } from './http-status.js';

/**
 * @param {{ replays: { get: (id: string) => Promise<any> }, logger: { error: Function } }} deps
 */
export function replaysApi({ replays, logger }) {
  const router = express.Router();
  router.get('/api/replays/:id', async (req, res) => {
    const id = req.params.id;
    let replay;
    try {
      replay = REPLAY_ID_PATTERN.test(id) ? await replays.get(id) : null;
    } catch (err) {
      logger.error({ event: 'replay_read_failed', replay: id, err }, 'replay read failed');
      return sendApiError(res, API_ERROR.SERVER_BUSY, 'the replay cannot be read now: try again');
    }
    if (!replay)
      return sendApiError(res, API_ERROR.REPLAY_NOT_FOUND, `no replay "${id.slice(0, 64)}"`);
    res.setHeader('Cache-Control', 'public, max-age=31536000, immutable'); // a content address
    res.json(replay);
  });
  return router;
}
