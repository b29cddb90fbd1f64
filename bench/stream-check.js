/**
 * What bench/cluster.js checks in one room's event log (its Redis stream, read back after a
 * node was killed): pure, data in and data out.
 *
 *  - lost: a shot its shooter saw broadcast as `shot` (the server accepted it) that is not
 *    in the log;
 *  - twice: a shot that is in the log more than once (the same player, the same vector:
 *    the bots aim with random doubles, so two shots never share one);
 *  - strokes: for each player that resumed, the strokes its `welcome` gave against the
 *    strokes the log holds at that player's `resume` event.
 *
 * The strokes are counted from the log by the rules of docs/protocol.md ("Game rules"),
 * kept apart from the Match that the server replays the same log with: a hole starts at
 * `start` (hole 0) or at the `nextHole` that follows the current one, each `shot` counts 1
 * when accepted, and its `shotEnd` adds its penalty (shared/game/scoring.js `scoreShot`,
 * which also caps at maxStrokes). A player the time limit stopped (`timeout`), or who was
 * away when the hole ended (`absent`) or joined after it (`missed`) scores maxStrokes.
 */
import { scoreShot } from '../shared/game/scoring.js';

/** Hole statuses whose strokes are the cap whatever was shot. */
const CAP_STATUSES = new Set(['timeout', 'absent', 'missed']);

/**
 * @typedef {object} PlayerRecord  what a bot knows of itself
 * @property {string} id  its player id
 * @property {Array<[number, number]>} accepted  vectors of its shots it saw broadcast
 * @property {{ tokenHash: string, strokes: number, holeStatus: string | null } | null} resumed
 *   what its last welcome after a resume said of it, if it resumed
 */

/**
 * @param {Array<Record<string, any>>} events  the room's log, in order
 * @param {PlayerRecord[]} players
 * @param {number} maxStrokes  the room's options.maxStrokes
 */
export function checkRoomLog(events, players, maxStrokes) {
  const key = (/** @type {string} */ id, /** @type {number} */ vx, /** @type {number} */ vy) =>
    `${id}|${vx}|${vy}`;
  /** @type {Map<string, number>} */
  const logged = new Map();
  // Strokes by player as the log has them so far, and at each token's last resume.
  /** @type {Map<string, { strokes: number, inflight: { id: number, outcome: string } | null }>} */
  const tally = new Map();
  /** @type {Map<string, number>} a player's strokes in the log at its last resume, by token hash */
  const atResume = new Map();
  const wanted = new Map(players.filter((p) => p.resumed).map((p) => [p.resumed?.tokenHash, p]));
  let hole = -1;
  let shotSeq = 0;
  let shots = 0;
  const tallyOf = (/** @type {string} */ id) => {
    let t = tally.get(id);
    if (!t) tally.set(id, (t = { strokes: 0, inflight: null }));
    return t;
  };
  for (const e of events) {
    if (e.type === 'start' || (e.type === 'nextHole' && e.index === hole + 1)) {
      hole = e.type === 'start' ? 0 : e.index;
      tally.clear();
    } else if (e.type === 'shot') {
      shots += 1;
      shotSeq += 1;
      const k = key(e.playerId, e.vx, e.vy);
      logged.set(k, (logged.get(k) ?? 0) + 1);
      const t = tallyOf(e.playerId);
      t.strokes += 1;
      t.inflight = { id: shotSeq, outcome: e.result?.outcome };
    } else if (e.type === 'shotEnd') {
      const t = tallyOf(e.playerId);
      if (t.inflight?.id === e.shotId) {
        const { outcome } = t.inflight;
        t.strokes = scoreShot({ strokes: t.strokes, maxStrokes, outcome }).strokes;
        t.inflight = null;
      }
    } else if (e.type === 'resume' && wanted.has(e.tokenHash)) {
      const p = /** @type {PlayerRecord} */ (wanted.get(e.tokenHash));
      atResume.set(e.tokenHash, tallyOf(p.id).strokes);
    }
  }

  /** @type {Array<{ playerId: string, vx: number, vy: number }>} */
  const lost = [];
  for (const p of players) {
    for (const [vx, vy] of p.accepted) {
      if (!logged.has(key(p.id, vx, vy))) lost.push({ playerId: p.id, vx, vy });
    }
  }
  /** @type {Array<{ shot: string, times: number }>} */
  const twice = [];
  for (const [shot, times] of logged) if (times > 1) twice.push({ shot, times });

  /** @type {Array<{ playerId: string, welcome: number, log: number | null, holeStatus: string | null }>} */
  const strokeMismatches = [];
  let strokesChecked = 0;
  for (const p of players) {
    const r = p.resumed;
    if (!r) continue;
    strokesChecked += 1;
    const fromLog = atResume.has(r.tokenHash)
      ? /** @type {number} */ (atResume.get(r.tokenHash))
      : null;
    const expected = CAP_STATUSES.has(/** @type {string} */ (r.holeStatus)) ? maxStrokes : fromLog;
    if (expected !== r.strokes) {
      strokeMismatches.push({
        playerId: p.id,
        welcome: r.strokes,
        log: fromLog,
        holeStatus: r.holeStatus,
      });
    }
  }
  return {
    shots,
    accepted: players.reduce((n, p) => n + p.accepted.length, 0),
    lost,
    twice,
    strokesChecked,
    strokeMismatches,
  };
}
