/**
 * The page's sound: one AudioContext, created at the player's first gesture and never
 * before (browsers' autoplay rules: a context made earlier would start suspended), the mute
 * switch remembered in localStorage, and cues scheduled on the audio clock.
 *
 * Times come in on the page's clock (performance.now(), the clock the balls are drawn by)
 * and are turned into the audio clock when a cue is scheduled, a moment (the follower's
 * lookahead) before it is due: play never waits for sound, and a cue whose moment has passed
 * is dropped rather than played late.
 *
 * Each cue scheduled is also told to the page as a `flagstick-sound` event on `window`
 * (detail: { sound, gain, atMs }), which is how the end-to-end tests and a curious developer
 * hear what was played.
 */
import { playVoice } from './synth.js';

/** localStorage key of the mute switch: '1' muted, absent not. */
export const MUTE_KEY = 'flagstick.muted';
/** Everything goes through one master gain, so a mute silences what is already scheduled. */
const MASTER_GAIN = 0.6;
/** The gestures that unlock sound (the first one creates the context). */
const GESTURES = ['pointerdown', 'keydown', 'touchstart', 'pointerup', 'touchend'];

/**
 * @typedef {object} AudioOptions
 * @property {Storage | null} storage  localStorage, or null where storage is off
 * @property {Window} [win]  the page (its events and its AudioContext)
 * @property {() => number} [now]  the page's clock, ms
 */

/** @param {AudioOptions} options */
export function createAudio({ storage, win = window, now = () => performance.now() }) {
  let muted = readMuted(storage);
  let unlocked = false;
  /** @type {AudioContext | null} */
  let ctx = null;
  /** @type {GainNode | null} */
  let master = null;
  /** @type {Set<(muted: boolean) => void>} */
  const listeners = new Set();

  const Context = /** @type {typeof AudioContext | undefined} */ (
    /** @type {any} */ (win).AudioContext ?? /** @type {any} */ (win).webkitAudioContext
  );

  function ensureContext() {
    if (ctx || !Context || !unlocked || muted) return;
    try {
      ctx = new Context();
    } catch (err) {
      console.warn('Flagstick: no sound on this device', err);
      return;
    }
    master = ctx.createGain();
    master.gain.value = MASTER_GAIN;
    master.connect(ctx.destination);
  }

  function wake() {
    ensureContext();
    // Some browsers suspend a context until a gesture, or again after an interruption.
    if (ctx && ctx.state !== 'running' && !muted) ctx.resume().catch(() => {});
  }

  function onGesture() {
    unlocked = true;
    wake();
  }
  for (const type of GESTURES)
    win.addEventListener(type, onGesture, { capture: true, passive: true });

  return {
    get muted() {
      return muted;
    },

    /** @param {boolean} value */
    setMuted(value) {
      if (value === muted) return;
      muted = value;
      try {
        if (muted) storage?.setItem(MUTE_KEY, '1');
        else storage?.removeItem(MUTE_KEY);
      } catch {
        // Storage full or refused: the switch still works for this page.
      }
      if (master && ctx) master.gain.setValueAtTime(muted ? 0 : MASTER_GAIN, ctx.currentTime);
      // Unmuting is a click, whose pointerdown or keydown has unlocked sound already.
      if (!muted) wake();
      for (const listener of listeners) listener(muted);
    },

    /** @param {(muted: boolean) => void} listener  called on every change */
    onChange(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },

    /**
     * Schedules a sound at `atMs` on the page's clock; nothing while muted, before the first
     * gesture, or when its moment has passed.
     * @param {{ sound: string, gain: number }} cue
     * @param {number} atMs
     * @returns {boolean}  whether it was scheduled
     */
    play(cue, atMs) {
      if (muted || !ctx || !master || ctx.state === 'closed') return false;
      const at = ctx.currentTime + Math.max(0, (atMs - now()) / 1000);
      playVoice(ctx, master, cue.sound, cue.gain, at);
      win.dispatchEvent(
        new CustomEvent('flagstick-sound', { detail: { sound: cue.sound, gain: cue.gain, atMs } }),
      );
      return true;
    },

    dispose() {
      for (const type of GESTURES) win.removeEventListener(type, onGesture, { capture: true });
      listeners.clear();
      ctx?.close().catch(() => {});
      ctx = null;
      master = null;
    },
  };
}

/** @param {Storage | null} storage */
function readMuted(storage) {
  try {
    return storage?.getItem(MUTE_KEY) === '1';
  } catch {
    return false;
  }
}

/** @typedef {ReturnType<typeof createAudio>} Audio */
