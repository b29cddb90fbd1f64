/**
 * The replay page's clock, as a pure state machine: where in the hole (seconds from its
 * start) the playback is at a given wall-clock time, while it plays at a speed, pauses, is
 * moved by the scrubber or changes speed. It reads no clock: every call is given `nowMs`
 * (performance.now() on the page, any number in a test).
 *
 * Playing, the hole time is `fromS + (nowMs - sinceMs) / 1000 * speed`, clamped to the
 * duration; each change (play, pause, seek, speed) starts a new such segment where the last
 * one stood, so changing speed never makes the playback jump.
 */

/** The speeds the page offers, as multiples of real time. */
export const SPEEDS = Object.freeze([0.5, 1, 2, 4]);

/**
 * @param {{ durationS: number, speed?: number }} options  speed: one of SPEEDS (default 1)
 */
export function createPlaybackClock({ durationS, speed = 1 }) {
  if (!(durationS >= 0) || !Number.isFinite(durationS)) {
    throw new RangeError(`durationS must be a finite number >= 0, got ${durationS}`);
  }
  const clamp = (/** @type {number} */ tS) => Math.min(durationS, Math.max(0, tS));
  let playing = false;
  let fromS = 0;
  let sinceMs = 0;
  let rate = checkedSpeed(speed);

  /** @param {number} nowMs */
  const timeAt = (nowMs) => (playing ? clamp(fromS + ((nowMs - sinceMs) / 1000) * rate) : fromS);

  return {
    durationS,
    timeAt,
    /** @param {number} nowMs */
    isPlaying: (nowMs) => playing && timeAt(nowMs) < durationS,
    /** @param {number} nowMs */
    isEnded: (nowMs) => timeAt(nowMs) >= durationS,
    get speed() {
      return rate;
    },
    /**
     * Plays from where it stands; from the start again once it has ended.
     * @param {number} nowMs
     */
    play(nowMs) {
      const t = timeAt(nowMs);
      fromS = t >= durationS ? 0 : t;
      sinceMs = nowMs;
      playing = durationS > 0;
    },
    /** @param {number} nowMs */
    pause(nowMs) {
      fromS = timeAt(nowMs);
      playing = false;
    },
    /**
     * @param {number} tS  hole time, clamped to [0, durationS]
     * @param {number} nowMs
     */
    seek(tS, nowMs) {
      fromS = clamp(tS);
      sinceMs = nowMs;
    },
    /**
     * @param {number} speed  one of SPEEDS
     * @param {number} nowMs
     */
    setSpeed(speed, nowMs) {
      fromS = timeAt(nowMs);
      sinceMs = nowMs;
      rate = checkedSpeed(speed);
    },
  };
}

/** @param {number} speed */
function checkedSpeed(speed) {
  if (!SPEEDS.includes(speed)) {
    throw new RangeError(`speed must be one of ${SPEEDS.join(', ')}, got ${speed}`);
  }
  return speed;
}
