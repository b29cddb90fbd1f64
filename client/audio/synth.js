/**
 * The Web Audio graph of each sound, synthesized: no audio file is fetched. A voice is a few
 * short-lived nodes (oscillators or a shared noise buffer, a filter, a gain envelope) started
 * at an exact time of the audio clock, stopped when its envelope has died away, and
 * disconnected when its last source has ended, so the graph never grows.
 *
 * Envelopes ramp exponentially from and to SILENT (an exponential ramp cannot reach 0): the
 * attack takes a few ms, so a voice starts without a click.
 */
import { SOUND } from './sounds.js';

/** An exponential ramp's floor: −80 dB. */
const SILENT = 1e-4;
/** One second of white noise per context, shared by every noisy voice. */
const NOISE_S = 1;

/** @type {WeakMap<BaseAudioContext, AudioBuffer>} */
const noiseBuffers = new WeakMap();

/** @param {BaseAudioContext} ctx */
function noiseBuffer(ctx) {
  let buffer = noiseBuffers.get(ctx);
  if (!buffer) {
    buffer = ctx.createBuffer(1, Math.round(ctx.sampleRate * NOISE_S), ctx.sampleRate);
    const data = buffer.getChannelData(0);
    for (let i = 0; i < data.length; i++) data[i] = Math.random() * 2 - 1;
    noiseBuffers.set(ctx, buffer);
  }
  return buffer;
}

/**
 * A gain node with a percussive envelope: up to `peak` in `attackS`, down to silence by
 * `decayS` after the start.
 * @param {BaseAudioContext} ctx
 * @param {number} at  audio clock, s
 * @param {number} peak
 * @param {number} attackS
 * @param {number} decayS
 */
function envelope(ctx, at, peak, attackS, decayS) {
  const g = ctx.createGain();
  g.gain.setValueAtTime(SILENT, at);
  g.gain.exponentialRampToValueAtTime(Math.max(SILENT, peak), at + attackS);
  g.gain.exponentialRampToValueAtTime(SILENT, at + decayS);
  return g;
}

/**
 * Starts sources at `at`, stops them at `at + durS`, and disconnects every node of the voice
 * once all of them have ended.
 * @param {AudioScheduledSourceNode[]} sources
 * @param {AudioNode[]} nodes  everything else in the voice
 * @param {number} at
 * @param {number} durS
 */
function play(sources, nodes, at, durS) {
  let running = sources.length;
  for (const source of sources) {
    source.onended = () => {
      if (--running > 0) return;
      for (const node of [...sources, ...nodes]) node.disconnect();
    };
    source.start(at);
    source.stop(at + durS);
  }
}

/**
 * A tone whose pitch glides from f0 to f1 under a percussive envelope.
 * @param {BaseAudioContext} ctx
 * @param {AudioNode} out
 * @param {{ at: number, type: OscillatorType, f0: number, f1: number, peak: number,
 *   attackS: number, decayS: number }} p
 */
function tone(ctx, out, { at, type, f0, f1, peak, attackS, decayS }) {
  const osc = ctx.createOscillator();
  osc.type = type;
  osc.frequency.setValueAtTime(f0, at);
  if (f1 !== f0) osc.frequency.exponentialRampToValueAtTime(f1, at + decayS);
  const env = envelope(ctx, at, peak, attackS, decayS);
  osc.connect(env).connect(out);
  play([osc], [env], at, decayS);
}

/**
 * Filtered noise under a percussive envelope; the filter's frequency may sweep.
 * @param {BaseAudioContext} ctx
 * @param {AudioNode} out
 * @param {{ at: number, filter: BiquadFilterType, f0: number, f1: number, q: number,
 *   peak: number, attackS: number, decayS: number }} p
 */
function noise(ctx, out, { at, filter, f0, f1, q, peak, attackS, decayS }) {
  const src = ctx.createBufferSource();
  src.buffer = noiseBuffer(ctx);
  const biquad = ctx.createBiquadFilter();
  biquad.type = filter;
  biquad.Q.value = q;
  biquad.frequency.setValueAtTime(f0, at);
  if (f1 !== f0) biquad.frequency.exponentialRampToValueAtTime(f1, at + decayS);
  const env = envelope(ctx, at, peak, attackS, decayS);
  src.connect(biquad).connect(env).connect(out);
  play([src], [biquad, env], at, Math.min(decayS, NOISE_S));
}

/** The fanfare's notes: C5 E5 G5 C6, Hz, and when each starts after the first, s. */
const FANFARE_NOTES = [
  [523.25, 0],
  [659.25, 0.11],
  [783.99, 0.22],
  [1046.5, 0.33],
];

/**
 * The voices, by sound. Each takes the context, the node to play into, the audio-clock time
 * and the cue's gain (0 to 1).
 * @type {Record<string, (ctx: BaseAudioContext, out: AudioNode, at: number, gain: number) => void>}
 */
export const VOICES = {
  // A club on a ball: a high "tock" gliding down, with a click of bright noise.
  [SOUND.PUTT]: (ctx, out, at, gain) => {
    tone(ctx, out, {
      at,
      type: 'sine',
      f0: 1500,
      f1: 700,
      peak: gain * 0.8,
      attackS: 0.002,
      decayS: 0.09,
    });
    noise(ctx, out, {
      at,
      filter: 'highpass',
      f0: 2500,
      f1: 2500,
      q: 0.7,
      peak: gain * 0.4,
      attackS: 0.001,
      decayS: 0.025,
    });
  },
  // A ball on a wooden wall: a low knock, with a short band of noise.
  [SOUND.WALL]: (ctx, out, at, gain) => {
    tone(ctx, out, {
      at,
      type: 'triangle',
      f0: 220,
      f1: 110,
      peak: gain,
      attackS: 0.002,
      decayS: 0.12,
    });
    noise(ctx, out, {
      at,
      filter: 'bandpass',
      f0: 900,
      f1: 900,
      q: 1.2,
      peak: gain * 0.5,
      attackS: 0.001,
      decayS: 0.04,
    });
  },
  // Into the cup: two rattles on the rim, then the thump at the bottom.
  [SOUND.CUP]: (ctx, out, at, gain) => {
    tone(ctx, out, {
      at,
      type: 'sine',
      f0: 990,
      f1: 940,
      peak: gain * 0.5,
      attackS: 0.002,
      decayS: 0.12,
    });
    tone(ctx, out, {
      at: at + 0.07,
      type: 'sine',
      f0: 760,
      f1: 720,
      peak: gain * 0.45,
      attackS: 0.002,
      decayS: 0.12,
    });
    tone(ctx, out, {
      at: at + 0.15,
      type: 'sine',
      f0: 150,
      f1: 90,
      peak: gain,
      attackS: 0.004,
      decayS: 0.22,
    });
  },
  // Water: noise behind a low-pass falling from bright to dull.
  [SOUND.SPLASH]: (ctx, out, at, gain) => {
    noise(ctx, out, {
      at,
      filter: 'lowpass',
      f0: 3000,
      f1: 300,
      q: 0.8,
      peak: gain * 0.9,
      attackS: 0.01,
      decayS: 0.55,
    });
  },
  // Sand: a soft, short hiss.
  [SOUND.SAND]: (ctx, out, at, gain) => {
    noise(ctx, out, {
      at,
      filter: 'bandpass',
      f0: 1400,
      f1: 900,
      q: 0.7,
      peak: gain * 0.6,
      attackS: 0.02,
      decayS: 0.25,
    });
  },
  // A hole in one: a rising arpeggio, the last note held.
  [SOUND.FANFARE]: (ctx, out, at, gain) => {
    FANFARE_NOTES.forEach(([f, offset], i) => {
      const last = i === FANFARE_NOTES.length - 1;
      const decayS = last ? 0.6 : 0.16;
      tone(ctx, out, {
        at: at + offset,
        type: 'triangle',
        f0: f,
        f1: f,
        peak: gain * 0.7,
        attackS: 0.01,
        decayS,
      });
      tone(ctx, out, {
        at: at + offset,
        type: 'square',
        f0: f,
        f1: f,
        peak: gain * 0.12,
        attackS: 0.01,
        decayS,
      });
    });
  },
};

/**
 * Plays one cue's sound into `out` at audio-clock time `at`.
 * @param {BaseAudioContext} ctx
 * @param {AudioNode} out
 * @param {string} sound  SOUND
 * @param {number} gain   0 to 1
 * @param {number} at     s, ctx.currentTime or later
 */
export function playVoice(ctx, out, sound, gain, at) {
  const voice = VOICES[sound];
  if (!voice) throw new Error(`no voice for the sound "${sound}"`);
  voice(ctx, out, at, gain);
}
