/**
 * Voices rendered once (client/audio/voice-cache.js), on a fake Web Audio API that counts
 * what each context makes: the first cue of a sound and gain is synthesized live and
 * rendered for later, the next ones play the rendered voice as one buffer source.
 */
import { mapShared } from './import-map.js';

mapShared('game/announcements.js');
mapShared('level/geometry.js');
const { createVoiceCache, roundedGain, GAIN_STEP_DB } =
  await import('../../../client/audio/voice-cache.js');
const { SOUND } = await import('../../../client/audio/sounds.js');
const { playVoice, VOICE_LENGTH_S } = await import('../../../client/audio/synth.js');

const param = () => ({ value: 0, setValueAtTime() {}, exponentialRampToValueAtTime() {} });

/** A context that makes inert nodes and counts them by kind. */
class FakeContext {
  constructor(_channels = 1, length = 0, sampleRate = 1000) {
    this.sampleRate = sampleRate;
    this.length = length;
    /** @type {Record<string, number>} */
    this.made = {};
    /** @type {any[]} */
    this.started = [];
    /** @type {number[]} */
    this.stopped = [];
    this.destination = this.node('destination');
  }

  /** @param {string} kind @param {object} [extra] */
  node(kind, extra = {}) {
    this.made[kind] = (this.made[kind] ?? 0) + 1;
    const ctx = this;
    return {
      kind,
      connect: (/** @type {any} */ n) => n,
      disconnect() {},
      start(/** @type {number} */ at) {
        ctx.started.push({ node: this, at });
      },
      stop(/** @type {number} */ at) {
        ctx.stopped.push(at);
      },
      ...extra,
    };
  }

  createOscillator() {
    return this.node('oscillator', { frequency: param() });
  }
  createGain() {
    return this.node('gain', { gain: param() });
  }
  createBiquadFilter() {
    return this.node('biquad', { frequency: param(), Q: param() });
  }
  createBufferSource() {
    return this.node('bufferSource', { buffer: null });
  }
  /** @param {number} channels @param {number} length */
  createBuffer(channels, length) {
    this.made.buffer = (this.made.buffer ?? 0) + 1;
    const data = new Float32Array(length);
    return {
      length,
      getChannelData: () => data,
      copyToChannel: (/** @type {Float32Array} */ from) => data.set(from),
    };
  }
}

/** An offline context whose render is a decaying click followed by silence. */
class FakeOffline extends FakeContext {
  static made = /** @type {FakeOffline[]} */ ([]);
  constructor(/** @type {number[]} */ ...args) {
    super(...args);
    FakeOffline.made.push(this);
  }
  startRendering() {
    const buffer = this.createBuffer(1, this.length);
    buffer.getChannelData().set([0.5, 0.25, 0.125]);
    return Promise.resolve(buffer);
  }
}

const settle = () => new Promise((resolve) => setTimeout(resolve, 0));

describe('roundedGain', () => {
  test('rounds a gain to the nearest step of a quarter decibel', () => {
    for (const gain of [0.12, 0.2, 0.37, 0.5, 0.9, 1]) {
      const rounded = roundedGain(gain);
      const errorDb = Math.abs(20 * Math.log10(rounded.gain / gain));
      expect(errorDb).toBeLessThanOrEqual(GAIN_STEP_DB / 2 + 1e-9);
      expect(roundedGain(rounded.gain).step).toBe(rounded.step);
    }
    expect(roundedGain(1)).toEqual({ step: 0, gain: 1 });
  });

  test('gives gains a step apart different steps', () => {
    expect(roundedGain(0.5).step).not.toBe(roundedGain(0.5 * 10 ** (GAIN_STEP_DB / 20)).step);
  });
});

describe('VOICE_LENGTH_S', () => {
  test("is when each voice's last source stops, so a render of that length holds it all", () => {
    for (const sound of Object.values(SOUND)) {
      const ctx = new FakeContext();
      playVoice(/** @type {any} */ (ctx), /** @type {any} */ (ctx.destination), sound, 1, 0);
      expect(Math.max(...ctx.stopped)).toBeCloseTo(VOICE_LENGTH_S[sound], 9);
    }
  });
});

describe('createVoiceCache', () => {
  const original = /** @type {any} */ (globalThis).OfflineAudioContext;
  beforeEach(() => {
    FakeOffline.made = [];
    /** @type {any} */ (globalThis).OfflineAudioContext = FakeOffline;
  });
  afterEach(() => {
    /** @type {any} */ (globalThis).OfflineAudioContext = original;
  });

  test('synthesizes the first cue live and renders it once, outside the call', async () => {
    const ctx = new FakeContext();
    /** @type {Array<() => void>} */
    const later = [];
    const voices = createVoiceCache(/** @type {any} */ (ctx), { later: (fn) => later.push(fn) });
    voices.play(/** @type {any} */ (ctx.destination), SOUND.WALL, 0.5, 2);
    voices.play(/** @type {any} */ (ctx.destination), SOUND.WALL, 0.5, 3);
    // Both live: a triangle knock and a band of noise each.
    expect(ctx.made.oscillator).toBe(2);
    expect(ctx.made.biquad).toBe(2);
    expect(FakeOffline.made).toHaveLength(0);
    expect(later).toHaveLength(1);
    later[0]();
    await settle();
    expect(FakeOffline.made).toHaveLength(1);
    const offline = FakeOffline.made[0];
    expect(offline.sampleRate).toBe(ctx.sampleRate);
    expect(offline.length).toBe(Math.ceil(VOICE_LENGTH_S[SOUND.WALL] * ctx.sampleRate) + 1);
    expect(offline.made.oscillator).toBe(1); // the same voice, rendered once
    expect(voices.size).toBe(1);
  });

  test('then plays the rendered voice as one buffer source at the cue time', async () => {
    const ctx = new FakeContext();
    const voices = createVoiceCache(/** @type {any} */ (ctx), { later: (fn) => fn() });
    voices.play(/** @type {any} */ (ctx.destination), SOUND.PUTT, 0.8, 1);
    await settle();
    const before = { ...ctx.made };
    ctx.started.length = 0;
    voices.play(/** @type {any} */ (ctx.destination), SOUND.PUTT, 0.8, 4.5);
    expect(ctx.made.oscillator).toBe(before.oscillator);
    expect(ctx.made.gain).toBe(before.gain);
    expect(ctx.made.bufferSource).toBe(before.bufferSource + 1);
    expect(ctx.started).toHaveLength(1);
    expect(ctx.started[0].at).toBe(4.5);
    expect(Array.from(ctx.started[0].node.buffer.getChannelData().slice(0, 4))).toEqual([
      0.5, 0.25, 0.125, 0,
    ]);
  });

  test('renders each sound and rounded gain apart', async () => {
    const ctx = new FakeContext();
    const voices = createVoiceCache(/** @type {any} */ (ctx), { later: (fn) => fn() });
    const out = /** @type {any} */ (ctx.destination);
    voices.play(out, SOUND.WALL, 0.5, 0);
    voices.play(out, SOUND.WALL, 0.5001, 0); // the same quarter decibel
    voices.play(out, SOUND.WALL, 0.9, 0);
    voices.play(out, SOUND.SAND, 0.5, 0);
    await settle();
    expect(FakeOffline.made).toHaveLength(3);
    expect(voices.size).toBe(3);
  });

  test('without OfflineAudioContext every cue is synthesized live', async () => {
    /** @type {any} */ (globalThis).OfflineAudioContext = undefined;
    const ctx = new FakeContext();
    const voices = createVoiceCache(/** @type {any} */ (ctx), { later: (fn) => fn() });
    for (let k = 0; k < 3; k++)
      voices.play(/** @type {any} */ (ctx.destination), SOUND.WALL, 0.5, k);
    await settle();
    expect(ctx.made.oscillator).toBe(3);
    expect(voices.size).toBe(0);
  });
});
