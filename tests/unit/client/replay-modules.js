/**
 * The replay page's modules on the real physics, for the replay tests (replay-timeline,
 * replay-movers): the shared modules they import are mapped first (import-map.js), one at a
 * time, each loaded before the next is mapped: Jest links the modules of mocks loaded at once
 * concurrently, and two of them sharing a module (zone-kinds.js) race.
 */
import { mapShared } from './import-map.js';

for (const path of ['plural.js', 'game/scoring.js', 'game/replay/verify.js', 'physics/index.js']) {
  mapShared(path);
  await import(`@shared/${path}`);
}
export const { simulateShot } = await import('../../../shared/physics/index.js');
export const { buildTimeline } = await import('../../../client/replay/timeline.js');
export const { createHoleReplay } = await import('../../../client/game/replay.js');
export const { boxHole } = await import('./box-hole.js');
