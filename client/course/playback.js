/**
 * Playing back a recorded shot: the physics module records a trajectory as a flat
 * Float64Array of [t, x, y] triples, one per fixed step, starting with step 0 at t = 0
 * (docs: contracts, simulateShot with `record`). The ball is drawn at real time, so it
 * comes to rest when the server's final state arrives, and between two recorded steps
 * its position is linearly interpolated, which at the physics step (a few ms) is
 * smooth at any display rate.
 */

/**
 * @typedef {object} Playback
 * @property {Float64Array | number[]} trajectory  [t, x, y] per step
 * @property {number} startMs   the clock time at which t = 0 is drawn
 * @property {number} durationS the trajectory's last t
 * @property {number} cursor    index of the step at or before the last sampled time (cache)
 */

/**
 * @param {Float64Array | number[]} trajectory
 * @param {number} startMs
 * @returns {Playback}
 */
export function createPlayback(trajectory, startMs) {
  if (!trajectory || trajectory.length < 3 || trajectory.length % 3 !== 0) {
    throw new TypeError('a trajectory is a non-empty array of [t, x, y] triples');
  }
  return { trajectory, startMs, durationS: trajectory[trajectory.length - 3], cursor: 0 };
}

/**
 * The position at simulation time `tS`, clamped to the trajectory's ends. Uses the
 * playback's cursor so that sampling forward in time, frame after frame, costs O(1);
 * sampling backwards searches from the start.
 * @param {Playback} playback
 * @param {number} tS
 * @returns {{ x: number, y: number, done: boolean }}
 */
export function sampleAt(playback, tS) {
  const tr = playback.trajectory;
  const steps = tr.length / 3;
  if (!(tS > 0)) {
    playback.cursor = 0;
    return { x: tr[1], y: tr[2], done: steps === 1 };
  }
  if (tS >= playback.durationS) {
    playback.cursor = steps - 1;
    const last = (steps - 1) * 3;
    return { x: tr[last + 1], y: tr[last + 2], done: true };
  }
  let i = playback.cursor;
  if (tr[i * 3] > tS) i = 0;
  while (i + 1 < steps && tr[(i + 1) * 3] <= tS) i++;
  playback.cursor = i;
  const a = i * 3;
  const b = a + 3;
  const span = tr[b] - tr[a];
  const f = span > 0 ? (tS - tr[a]) / span : 0;
  return {
    x: tr[a + 1] + (tr[b + 1] - tr[a + 1]) * f,
    y: tr[a + 2] + (tr[b + 2] - tr[a + 2]) * f,
    done: false,
  };
}

/**
 * The position at clock time `nowMs`.
 * @param {Playback} playback
 * @param {number} nowMs
 */
export function sampleClock(playback, nowMs) {
  return sampleAt(playback, (nowMs - playback.startMs) / 1000);
}

/**
 * Starts the playback of a shot that began `elapsedMs` ago on the server (for a shot
 * seen late: a reconnect or a slow message) so the ball still stops on time.
 * @param {Float64Array | number[]} trajectory
 * @param {number} nowMs
 * @param {number} elapsedMs  >= 0
 */
export function createLatePlayback(trajectory, nowMs, elapsedMs) {
  return createPlayback(trajectory, nowMs - Math.max(0, elapsedMs));
}
