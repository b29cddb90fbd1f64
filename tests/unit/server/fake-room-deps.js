/**
 * In-memory stand-ins for a room's surroundings: connections that record what they are
 * sent, a two-hole course, and a scripted simulation.
 */
import { holePhysics } from '../../../shared/game/world.js';
import { createManualClock } from './manual-clock.js';
import { Room } from '../../../server/game/room.js';

export function fakeConnection(label = 'conn') {
  const conn = {
    label,
    /** @type {any[]} */
    messages: [],
    /** @type {{ code: number, reason: string } | null} */
    closed: null,
    send(text) {
      conn.messages.push(JSON.parse(text));
    },
    close(code, reason) {
      conn.closed = { code, reason };
    },
    /** @param {string} type */
    of(type) {
      return conn.messages.filter((m) => m.type === type);
    },
    /** @param {string} type */
    last(type) {
      return conn.of(type).at(-1);
    },
    clear() {
      conn.messages.length = 0;
    },
  };
  return conn;
}

const level = (name, teeX) => ({
  name,
  par: 3,
  viewBox: [0, 0, 400, 200],
  ball: { x: teeX, y: 100, r: 5 },
  cup: { x: 350, y: 100, r: 8 },
  walls: [{ id: 'w', segments: [[0, 0, 400, 0]] }],
  zones: [],
  settings: {},
});

export function holeDef(levelId, name, teeX = 50) {
  const lvl = level(name, teeX);
  const physics = holePhysics(lvl);
  return { levelId, name, par: lvl.par, physics, world: { fake: levelId } };
}

export const twoHoleCourse = () => ({
  id: 'test',
  name: 'Test course',
  holes: [holeDef('test-1', 'One', 50), holeDef('test-2', 'Two', 60)],
});

/**
 * The scripted physics: a shot whose vector x is 1 holes out after 2 s; y = 0.5 ends in
 * water; otherwise the ball rests 100 units further along x after 1 s.
 */
export function scriptedSimulate(world, state) {
  const speed = Math.sqrt(state.vx * state.vx + state.vy * state.vy);
  const full = 150 * 5; // GAME_DEFAULTS.maxShotSpeedRadiiPerS × r
  if (Math.abs(state.vx - full) < 1e-9) {
    return { x: 350, y: 100, vx: 0, vy: 0, t: 2, outcome: 'holed', hash: 'h-holed' };
  }
  if (Math.abs(state.vy - 0.5 * full) < 1e-9) {
    return { x: state.x, y: 190, vx: 0, vy: 0, t: 1.5, outcome: 'water', hash: 'h-water' };
  }
  return {
    x: state.x + 100,
    y: state.y,
    vx: 0,
    vy: 0,
    t: 1,
    outcome: 'rest',
    hash: `h-${Math.round(state.x + speed)}`,
  };
}

export const limits = {
  maxPlayers: 8,
  maxSpectators: 4,
  reconnectGraceMs: 120_000,
  emptyTtlMs: 300_000,
  hostHandoverMs: 10_000,
  betweenHolesMs: 4_000,
  resumeGraceMs: 10_000,
};

export function makeRoom(overrides = {}) {
  const clock = createManualClock(undefined, { earlyMs: overrides.earlyMs ?? 0 });
  const counts = {
    accepted: 0,
    rejected: /** @type {string[]} */ ([]),
    simulated: 0,
    mismatches: 0,
  };
  let secret = 0;
  const disposed = [];
  const room = new Room({
    code: 'ABC234',
    clock,
    limits: { ...limits, ...(overrides.limits ?? {}) },
    course: overrides.course === undefined ? twoHoleCourse() : overrides.course,
    simulate: (...args) => {
      counts.simulated += 1;
      return (overrides.simulate ?? scriptedSimulate)(...args);
    },
    eventLog: overrides.eventLog ?? null,
    newSecret: () => `secret${++secret}`,
    onDispose: (r) => disposed.push(r),
    onReplay: overrides.onReplay,
    metrics: {
      shotAccepted: () => (counts.accepted += 1),
      shotRejected: (code) => counts.rejected.push(code),
      replayMismatch: () => (counts.mismatches += 1),
    },
  });
  return { room, clock, counts, disposed };
}
