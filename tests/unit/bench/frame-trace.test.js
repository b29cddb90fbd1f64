import {
  animationFrameCallbacks,
  classifiedSamples,
  renderingWork,
  samplesWithin,
} from '../../../bench/frame-trace.js';

const fire = (id, ts, dur, tdur) => ({
  name: 'FireAnimationFrame',
  ph: 'X',
  pid: 1,
  tid: 1,
  ts,
  dur,
  tdur,
  args: { data: { id } },
});

describe('frame-trace: the tracing and profiler accounts of animation frames', () => {
  test("a callback's wall and thread time come from its FireAnimationFrame, by its rAF id", () => {
    const byId = animationFrameCallbacks([
      fire(7, 1000, 2500, 800),
      { name: 'FunctionCall', ph: 'X', ts: 1100, dur: 2000, tdur: 700, args: { data: {} } },
      { ...fire(8, 5000, 100, 90), tdur: undefined },
    ]);
    expect([...byId.keys()]).toEqual([7]);
    expect(byId.get(7)).toEqual({ tsUs: 1000, endUs: 3500, wallMs: 2.5, cpuMs: 0.8 });
  });

  test('each sample gets its time and the bucket of its stack, root first', () => {
    const profile = {
      startTime: 100,
      nodes: [
        { id: 1, callFrame: { functionName: '(root)', url: '' }, children: [2, 4] },
        { id: 2, callFrame: { functionName: 'tick', url: 'http://x/game.js' }, children: [3] },
        { id: 3, callFrame: { functionName: 'frame', url: 'http://x/ball-motion.js' } },
        { id: 4, callFrame: { functionName: '(idle)', url: '' } },
      ],
      samples: [3, 4, 2],
      timeDeltas: [10, 20, 30],
    };
    const seen = [];
    const out = classifiedSamples(profile, (stack) => {
      seen.push(stack.map((f) => f.functionName).join(' > '));
      return stack.at(-1).functionName;
    });
    expect(out).toEqual([
      { tsUs: 110, bucket: 'frame' },
      { tsUs: 130, bucket: '(idle)' },
      { tsUs: 160, bucket: 'tick' },
    ]);
    expect(seen).toContain('(root) > tick > frame');
  });

  test('only the samples inside a span are counted, by bucket', () => {
    const samples = [
      { tsUs: 5, bucket: 'a' },
      { tsUs: 10, bucket: 'a' },
      { tsUs: 15, bucket: 'b' },
      { tsUs: 25, bucket: 'a' },
      { tsUs: 40, bucket: 'b' },
    ];
    const counts = samplesWithin(samples, [
      { tsUs: 35, endUs: 45 },
      { tsUs: 10, endUs: 20 },
    ]);
    expect(Object.fromEntries(counts)).toEqual({ a: 1, b: 2 });
  });

  test('rendering work counts the outermost events of the main thread only', () => {
    const ev = (name, ts, dur, tdur, tid = 1) => ({ name, ph: 'X', pid: 1, tid, ts, dur, tdur });
    const work = renderingWork(
      [
        ev('Layerize', 100, 50, 40),
        ev('Paint', 110, 20, 15), // inside Layerize
        ev('Layout', 200, 10, 10),
        ev('Layout', 300, 10, 10, 2), // another thread
        ev('FunctionCall', 400, 10, 10),
      ],
      new Set(['Layerize', 'Paint', 'Layout']),
      { pid: 1, tid: 1 },
    );
    expect(work.map((w) => [w.tsUs, w.cpuMs])).toEqual([
      [100, 0.04],
      [200, 0.01],
    ]);
  });
});
