/**
 * Chrome's own accounts of a page's animation frames, for bench/client.js: the tracing's
 * `FireAnimationFrame` events (category devtools.timeline), which carry each
 * requestAnimationFrame callback's wall-clock duration (`dur`) and the main thread's CPU
 * time in it (`tdur`, thread time: what the thread ran, not the time it waited for a core),
 * and the V8 sampling profiler's samples, to say which functions a callback's time went to.
 * Trace timestamps and profile timestamps are both microseconds of the same monotonic clock
 * (base::TimeTicks), so a sample can be placed inside a callback by its time.
 */

/**
 * @typedef {{ tsUs: number, endUs: number, wallMs: number, cpuMs: number }} CallbackTiming
 */

/**
 * The animation-frame callbacks of a trace, by the id requestAnimationFrame returned for
 * them (the event's args.data.id).
 * @param {any[]} events  trace events (Tracing.dataCollected values)
 * @returns {Map<number, CallbackTiming>}
 */
export function animationFrameCallbacks(events) {
  /** @type {Map<number, CallbackTiming>} */
  const byId = new Map();
  for (const e of events) {
    if (e.name !== 'FireAnimationFrame' || e.ph !== 'X') continue;
    const id = e.args?.data?.id;
    if (typeof id !== 'number' || typeof e.tdur !== 'number') continue;
    byId.set(id, { tsUs: e.ts, endUs: e.ts + e.dur, wallMs: e.dur / 1000, cpuMs: e.tdur / 1000 });
  }
  return byId;
}

/**
 * Each sample of a V8 CPU profile (Profiler.stop's `profile`), with its time and the bucket
 * `classify` puts its stack in.
 * @param {{ nodes: Array<{ id: number, callFrame: { functionName: string, url: string },
 *   children?: number[] }>, startTime: number, samples: number[], timeDeltas: number[] }} profile
 * @param {(stack: Array<{ functionName: string, url: string }>) => string} classify
 *   the stack from the root (outermost call) to the sampled function
 * @returns {Array<{ tsUs: number, bucket: string }>}  in time order
 */
export function classifiedSamples(profile, classify) {
  /** @type {Map<number, number>} */
  const parent = new Map();
  for (const n of profile.nodes) for (const c of n.children ?? []) parent.set(c, n.id);
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  /** @type {Map<number, string>} */
  const bucketOf = new Map();
  const out = [];
  let t = profile.startTime;
  for (let i = 0; i < profile.samples.length; i++) {
    t += profile.timeDeltas[i] ?? 0;
    const id = profile.samples[i];
    let bucket = bucketOf.get(id);
    if (bucket === undefined) {
      const stack = [];
      for (let at = /** @type {number | undefined} */ (id); at !== undefined; at = parent.get(at))
        stack.push(byId.get(at).callFrame);
      bucket = classify(stack.reverse());
      bucketOf.set(id, bucket);
    }
    out.push({ tsUs: t, bucket });
  }
  return out;
}

/**
 * How many of the samples fall in each bucket within the given spans.
 * @param {Array<{ tsUs: number, bucket: string }>} samples  in time order
 * @param {Array<{ tsUs: number, endUs: number }>} spans
 * @returns {Map<string, number>}
 */
export function samplesWithin(samples, spans) {
  const sorted = [...spans].sort((a, b) => a.tsUs - b.tsUs);
  /** @type {Map<string, number>} */
  const counts = new Map();
  let j = 0;
  for (const s of samples) {
    while (j < sorted.length && sorted[j].endUs < s.tsUs) j += 1;
    if (j < sorted.length && sorted[j].tsUs <= s.tsUs)
      counts.set(s.bucket, (counts.get(s.bucket) ?? 0) + 1);
  }
  return counts;
}

/**
 * The main thread's rendering work (style, layout, paint recording, layerizing, commit),
 * outermost events only (an event inside another of the set is already counted in it).
 * @param {any[]} events
 * @param {ReadonlySet<string>} names
 * @param {{ pid: number, tid: number }} thread  the renderer's main thread
 * @returns {CallbackTiming[]}  in time order
 */
export function renderingWork(events, names, thread) {
  const picked = events
    .filter(
      (e) =>
        names.has(e.name) &&
        e.ph === 'X' &&
        typeof e.tdur === 'number' &&
        e.pid === thread.pid &&
        e.tid === thread.tid,
    )
    .sort((a, b) => a.ts - b.ts);
  /** @type {CallbackTiming[]} */
  const out = [];
  let endUs = -Infinity;
  for (const e of picked) {
    if (e.ts < endUs) continue;
    endUs = e.ts + e.dur;
    out.push({ tsUs: e.ts, endUs, wallMs: e.dur / 1000, cpuMs: e.tdur / 1000 });
  }
  return out;
}
