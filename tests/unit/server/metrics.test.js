import { Metrics, createServerMetrics } from '../../../server/metrics.js';

describe('Metrics', () => {
  test('renders counters, labelled counters, gauges and histograms in Prometheus text', () => {
    const m = new Metrics();
    const shots = m.counter('shots_total', 'Shots.');
    const closed = m.counter('closed_total', 'Closed.', 'reason');
    let rooms = 3;
    m.gauge('rooms', 'Rooms.', () => rooms);
    const sim = m.histogram('sim_seconds', 'Sim.', [0.001, 0.01]);
    shots.inc();
    shots.inc();
    closed.inc('flooding');
    closed.inc('say "hi"\n');
    sim.observe(0.0005);
    sim.observe(0.005);
    sim.observe(1);
    rooms = 4;
    expect(m.render()).toBe(
      [
        '# HELP shots_total Shots.',
        '# TYPE shots_total counter',
        'shots_total 2',
        '# HELP closed_total Closed.',
        '# TYPE closed_total counter',
        'closed_total{reason="flooding"} 1',
        'closed_total{reason="say \\"hi\\"\\n"} 1',
        '# HELP rooms Rooms.',
        '# TYPE rooms gauge',
        'rooms 4',
        '# HELP sim_seconds Sim.',
        '# TYPE sim_seconds histogram',
        'sim_seconds_bucket{le="0.001"} 1',
        'sim_seconds_bucket{le="0.01"} 2',
        'sim_seconds_bucket{le="+Inf"} 3',
        'sim_seconds_sum 1.0055',
        'sim_seconds_count 3',
        '',
      ].join('\n'),
    );
  });

  test('the server metrics count garbage-collection pauses', async () => {
    const { registry } = createServerMetrics({
      stats: () => ({ rooms: 0, players: 0, connected: 0, spectators: 0 }),
      connections: () => 0,
    });
    const count = () =>
      Number(/^nodejs_gc_duration_seconds_count (\d+)$/m.exec(registry.render())?.[1]);
    expect(count()).toBe(0);
    // Garbage enough for several young-generation collections.
    const junk = [];
    for (let i = 0; i < 2e6; i += 1) {
      junk.push({ i });
      if (junk.length === 1000) junk.length = 0;
    }
    expect(junk.length).toBe(0);
    await new Promise((resolve) => setTimeout(resolve, 50)); // entries arrive asynchronously
    expect(count()).toBeGreaterThan(0);
  });
});
