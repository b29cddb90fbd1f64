/**
 * Voices rendered once and played back as one buffer source each. Synthesizing a voice live
 * (synth.js) makes five to eleven nodes and a dozen automation events on the main thread,
 * some 0.2 ms a wall hit in Chromium, and a frame in which eight balls are putted, or bounce
 * off the walls together, schedules many at once. A voice is a deterministic function of
 * its sound and gain (a context's noise buffer is shared and always starts at its
 * beginning), so this renders it once in an OfflineAudioContext, the same graph at the same
 * sample rate with the page context's own noise buffer, and plays the result with a single
 * AudioBufferSourceNode: some 0.03 ms.
 *
 * The gain is part of the voice, not a factor on it: its envelopes ramp exponentially from
 * and to SILENT, so a quieter voice also decays differently. A voice is therefore rendered
 * per sound and gain, the gain rounded to GAIN_STEP_DB (a quarter of a decibel, well under
 * the smallest change of loudness an ear tells apart, about 1 dB). Until a sound and gain
 * has been rendered (the render is set up in a task of its own, after the frame, and runs on
 * the audio rendering thread), it is synthesized live, exactly as before.
 */
import { playVoice, shareNoise, VOICE_LENGTH_S } from './synth.js';

/** The step the gains of cached voices are rounded to [dB]. */
export const GAIN_STEP_DB = 0.25;
/** Voices kept per context at most; past it, a new sound and gain is synthesized live. */
const MAX_VOICES = 600;
/** Gains below this (-40 dB; no cue is so quiet) are always synthesized live. */
const MIN_GAIN = 0.01;

/**
 * The gain a cached voice is rendered at: `gain` rounded to GAIN_STEP_DB, and the step's
 * index, which names it.
 * @param {number} gain  0 to 1
 * @returns {{ step: number, gain: number }}
 */
export function roundedGain(gain) {
  const step = Math.round((20 * Math.log10(gain)) / GAIN_STEP_DB);
  return { step, gain: 10 ** ((step * GAIN_STEP_DB) / 20) };
}

/**
 * @param {BaseAudioContext} ctx  the page's context
 * @param {object} [options]
 * @param {(render: () => void) => void} [options.later]  runs a render outside the frame
 */
export function createVoiceCache(ctx, { later = (render) => setTimeout(render, 0) } = {}) {
  const Offline = /** @type {typeof OfflineAudioContext | undefined} */ (
    /** @type {any} */ (globalThis).OfflineAudioContext
  );
  /** Rendered voices by `${sound} ${step}`; null while a render is under way or failed. */
  /** @type {Map<string, AudioBuffer | null>} */
  const voices = new Map();
  /** @type {Array<{ key: string, sound: string, gain: number }>} */
  const queue = [];
  let draining = false;

  function drain() {
    draining = false;
    for (const { key, sound, gain } of queue.splice(0)) render(key, sound, gain);
  }

  /** @param {string} key @param {string} sound @param {number} gain */
  function render(key, sound, gain) {
    const lengthS = VOICE_LENGTH_S[sound];
    if (!Offline || !lengthS) return;
    let offline;
    try {
      // One sample more than the voice, for its last source's stop to fall inside.
      offline = new Offline(1, Math.ceil(lengthS * ctx.sampleRate) + 1, ctx.sampleRate);
      shareNoise(ctx, offline);
      playVoice(offline, offline.destination, sound, gain, 0);
    } catch {
      return; // stays null: this sound and gain is synthesized live
    }
    // An AudioBuffer plays in any context of its sample rate.
    offline.startRendering().then(
      (buffer) => voices.set(key, buffer),
      () => {},
    );
  }

  return {
    /**
     * Plays `sound` at `gain` into `out` at audio-clock time `at`: the rendered voice when
     * there is one, else synthesized live (and rendered for the next time).
     * @param {AudioNode} out
     * @param {string} sound  SOUND
     * @param {number} gain   0 to 1
     * @param {number} at     s
     */
    play(out, sound, gain, at) {
      if (!(gain >= MIN_GAIN) || gain > 1) {
        playVoice(ctx, out, sound, gain, at);
        return;
      }
      const rounded = roundedGain(gain);
      const key = `${sound} ${rounded.step}`;
      const buffer = voices.get(key);
      if (buffer) {
        const source = ctx.createBufferSource();
        source.buffer = buffer;
        source.connect(out);
        source.onended = () => source.disconnect();
        source.start(at);
        return;
      }
      playVoice(ctx, out, sound, gain, at);
      if (buffer === undefined && voices.size < MAX_VOICES) {
        voices.set(key, null);
        queue.push({ key, sound, gain: rounded.gain });
        if (!draining) {
          draining = true;
          later(drain);
        }
      }
    },

    /** How many voices are rendered (for tests). */
    get size() {
      let n = 0;
      for (const v of voices.values()) if (v) n += 1;
      return n;
    },
  };
}
