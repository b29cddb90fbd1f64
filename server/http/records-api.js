/**
 * The records API: `GET /api/levels/:id/records`, a level's best finishes of all time, this
 * week and today (UTC), as `{ allTime, week, day }`, each a list of
 * `{ name, strokes, at, replayId }` in rank order (server/records/). Read only: records
 * come from the holes the server played, never from a request.
 */
import express from 'express';
import { API_ERROR, LEVEL_ID_PATTERN } from '../../shared/protocol.js';
import { sendApiError } from './http-status.js';

/**
 * @param {object} deps
 * @param {{ tables: (levelId: string) => Promise<any> }} deps.records
 * @param {(id: string) => Promise<boolean>} deps.levelExists
 * @param {{ error: Function }} deps.logger
 */
export function recordsApi({ records, levelExists, logger }) {
  const router = express.Router();
  router.get('/api/levels/:id/records', async (req, res) => {
    const id = req.params.id;
    let tables;
    try {
      if (!LEVEL_ID_PATTERN.test(id) || !(await levelExists(id))) {
        return sendApiError(res, API_ERROR.LEVEL_NOT_FOUND, `no level "${id.slice(0, 64)}"`);
      }
      tables = await records.tables(id);
    } catch (err) {
      logger.error({ event: 'records_read_failed', level: id, err }, 'records read failed');
      return sendApiError(res, API_ERROR.SERVER_BUSY, 'the records cannot be read now: try again');
    }
    res.setHeader('Cache-Control', 'no-cache'); // they change with every hole played
    res.json(tables);
  });
  return router;
}
