/**
 * The replay page (`/replay/ID`, client/replay.html): one hole as it was played, every ball
 * at once, simulated again here with the game's physics.
 *
 * It fetches the replay and its level and checks them (replay-source.js: the physics version,
 * the level's content hash), builds the hole's timeline (timeline.js: every shot simulated
 * again, each end's state hash compared with the server's) and plays it back on the game's
 * own course view, driven by a clock it gives the time to (playback-clock.js).
 *
 * Playback starts paused at 0 and never by itself: a person presses Play (Space or Enter on
 * the button), drags the scrubber or moves it with the arrow keys (a tenth of a second a
 * step; Home and End for the ends). With prefers-reduced-motion nothing moves but on that
 * request, and the page's CSS transitions are off (base.css).
 *
 * For tests: the main element's `data-state` is loading, ready (at 0, not played yet),
 * playing, paused, ended or error; the course's `data-moving` says whether a ball rolls.
 */
import { createCourseView } from '../course/course-view.js';
import { courseGeometry } from '../course/course-geometry.js';
import { createHoleReplay } from '../game/replay.js';
import { resultName } from '../game/results.js';
import { artworkUrl, getRecords } from '../net/api.js';
import { renderRecordTables } from '../ui/record-tables.js';
import { h, clear } from '../ui/dom.js';
import { buildTimeline } from './timeline.js';
import { createPlaybackClock } from './playback-clock.js';
import { loadReplay, replayIdFromPath, REPLAY_ERROR } from './replay-source.js';

/**
 * The longest a playback shows nothing moving, in seconds: a hole may wait minutes (hours)
 * between shots; the viewer sees a pause, not the wait (timeline.js `maxIdleS`).
 */
const MAX_IDLE_S = 2;

/** Scrubber steps per second of the hole: an arrow key moves it a tenth of a second. */
const SCRUB_STEPS_PER_S = 10;

const byId = (/** @type {string} */ id) => /** @type {HTMLElement} */ (document.getElementById(id));
const root = byId('replay');
const ui = {
  title: byId('replay-title'),
  meta: byId('replay-meta'),
  error: byId('replay-error'),
  body: byId('replay-body'),
  stage: byId('course-stage'),
  play: /** @type {HTMLButtonElement} */ (byId('replay-play')),
  scrubber: /** @type {HTMLInputElement} */ (byId('replay-scrubber')),
  time: byId('replay-time'),
  speed: /** @type {HTMLSelectElement} */ (byId('replay-speed')),
  strokes: byId('replay-strokes'),
  status: byId('replay-status'),
  shots: byId('replay-shot-list'),
};

start().catch((err) => {
  console.error(err);
  showError({
    code: 'INTERNAL',
    message: `The replay cannot be shown: ${err instanceof Error ? err.message : err}`,
  });
});

async function start() {
  const id = replayIdFromPath(location.pathname);
  if (!id) {
    showError({
      code: REPLAY_ERROR.REPLAY_NOT_FOUND,
      message: 'This address names no replay: a replay’s address is /replay/ and its id.',
    });
    return;
  }
  const loaded = await loadReplay(id);
  if (!loaded.ok) {
    if (loaded.replay) showHeading(loaded.replay);
    showError(loaded.error);
    return;
  }
  const { replay, level } = loaded;
  showHeading(replay);
  getRecords(replay.levelId).then((tables) =>
    renderRecordTables(byId('replay-records'), tables, { current: id }),
  );
  const simulate = await createHoleReplay(level.physics);
  let timeline;
  try {
    timeline = buildTimeline(replay, simulate, { maxIdleS: MAX_IDLE_S });
  } catch (err) {
    // A shot the physics refuses (a ball placed in a wall): the replay was made up.
    showError({
      code: REPLAY_ERROR.REPLAY_INVALID,
      message: `This replay cannot be simulated: ${err instanceof Error ? err.message : err}`,
    });
    return;
  }
  mountPlayer(replay, level, timeline, simulate.movers);
}

/** @param {import('@shared/game/replay/replay.js').HoleReplay} replay */
function showHeading(replay) {
  const name = replay.levelName || replay.levelId;
  document.title = `Replay: ${name} · Flagstick`;
  ui.title.textContent = name;
  const played = new Date(replay.startedAt);
  const count = replay.players.length;
  clear(ui.meta).append(
    typeof replay.par === 'number' ? `Par ${replay.par} · ` : '',
    'played ',
    h(
      'time',
      { datetime: played.toISOString() },
      played.toLocaleString(undefined, { dateStyle: 'medium', timeStyle: 'short' }),
    ),
    ` · ${count} ${count === 1 ? 'player' : 'players'}`,
  );
}

/** @param {{ code: string, message: string }} error */
function showError(error) {
  ui.body.hidden = true;
  clear(ui.error).append(
    h('p', { class: 'error-code' }, h('code', {}, error.code)),
    h('p', {}, error.message),
    h('p', {}, h('a', { href: '/' }, 'Back to the game')),
  );
  ui.error.dataset.code = error.code;
  ui.error.hidden = false;
  if (ui.title.textContent === 'Loading the replay…') ui.title.textContent = 'Replay';
  setState('error');
}

/** @param {string} state */
function setState(state) {
  root.dataset.state = state;
  root.setAttribute('aria-busy', String(state === 'loading'));
}

/**
 * @param {import('@shared/game/replay/replay.js').HoleReplay} replay
 * @param {any} level  GET /api/levels/:id
 * @param {import('./timeline.js').Timeline} timeline
 * @param {import('../game/replay.js').MoverPoses | null} movers  posed on the hole clock
 */
function mountPlayer(replay, level, timeline, movers) {
  ui.error.hidden = true;
  ui.body.hidden = false; // before the view: it fits the course to the stage's size
  const { durationS } = timeline;
  const tee = replay.hole.tee;
  const geometry = courseGeometry(
    { name: replay.levelName, tee, world: level.physics.world },
    level.viewBox,
  );
  const [, , width, height] = geometry.viewBox;
  ui.stage.style.setProperty('--course-aspect', String(width / height));
  const view = createCourseView(ui.stage, {
    level: geometry,
    artworkUrl: artworkUrl(replay.levelId),
    label: `${replay.levelName}, as it was played`,
  });
  // A picture here, not the game's aiming surface.
  view.svg.setAttribute('role', 'img');
  view.svg.removeAttribute('tabindex');
  view.svg.classList.add('cannot-shoot');

  const views = timeline.balls.map((b) => ({
    id: b.playerId,
    name: b.name,
    color: b.color,
    x: tee.x,
    y: tee.y,
    holed: false,
  }));
  view.setBalls(views);
  let holedKey = '';

  const rows = new Map(timeline.balls.map((b) => [b.playerId, strokesRow(b)]));
  clear(ui.strokes).append(...rows.values());
  const clock = createPlaybackClock({ durationS });
  const maxStep = Math.ceil(durationS * SCRUB_STEPS_PER_S - 1e-9);
  ui.scrubber.max = String(maxStep);
  ui.scrubber.disabled = durationS === 0;
  ui.play.disabled = durationS === 0;
  let touched = false; // played or moved: no longer "ready"
  let dragging = false;
  let frame = 0;

  /** @param {number} tS */
  function render(tS) {
    const positions = timeline.positionsAt(tS);
    const key = positions.map((p) => (p.holed ? 1 : 0)).join('');
    if (key !== holedKey) {
      holedKey = key;
      view.setBalls(views.map((v, i) => ({ ...v, holed: positions[i].holed })));
    }
    for (const p of positions) view.setBallPosition(p.playerId, p.x, p.y);
    // The blades where they were at that moment of the hole (the shots were hit on its clock).
    if (movers) view.setMoverPoses(movers.posesAt(timeline.holeTimeAt(tS)), movers.stride);
    view.layoutLabels();
    view.svg.dataset.moving = String(positions.some((p) => p.moving));
    if (!dragging) {
      ui.scrubber.value = String(
        tS >= durationS ? maxStep : Math.floor(tS * SCRUB_STEPS_PER_S + 1e-9),
      );
    }
    const text = `${clockText(tS)} / ${clockText(durationS)}`;
    if (ui.time.textContent !== text) ui.time.textContent = text;
    ui.scrubber.setAttribute('aria-valuetext', `${clockText(tS)} of ${clockText(durationS)}`);
    root.dataset.timeS = String(tS);
    for (const [playerId, score] of timeline.scoresAt(tS)) {
      updateStrokesRow(/** @type {HTMLElement} */ (rows.get(playerId)), score, replay.par);
    }
  }

  /** The state, the button and the picture for now. */
  function refresh() {
    const now = performance.now();
    const tS = clock.timeAt(now);
    render(tS);
    const playing = clock.isPlaying(now);
    ui.play.textContent = playing ? 'Pause' : 'Play';
    ui.play.setAttribute('aria-label', playing ? 'Pause the replay' : 'Play the replay');
    if (playing) setState('playing');
    else if (clock.isEnded(now)) setState('ended');
    else setState(touched ? 'paused' : 'ready');
  }

  function tick() {
    const now = performance.now();
    if (clock.isPlaying(now)) {
      render(clock.timeAt(now));
      frame = requestAnimationFrame(tick);
      return;
    }
    // The end (or paused meanwhile): the last frame shows it exactly.
    clock.pause(now);
    frame = 0;
    refresh();
  }

  ui.play.addEventListener('click', () => {
    const now = performance.now();
    touched = true;
    if (clock.isPlaying(now)) {
      clock.pause(now);
      cancelAnimationFrame(frame);
      frame = 0;
    } else {
      clock.play(now);
      if (!frame) frame = requestAnimationFrame(tick);
    }
    refresh();
  });

  ui.scrubber.addEventListener('input', () => {
    touched = true;
    const step = Number(ui.scrubber.value);
    clock.seek(step >= maxStep ? durationS : step / SCRUB_STEPS_PER_S, performance.now());
    refresh();
  });
  ui.scrubber.addEventListener('pointerdown', () => (dragging = true));
  window.addEventListener('pointerup', () => (dragging = false));
  window.addEventListener('pointercancel', () => (dragging = false));

  showVerification(timeline, replay);
  showShots(timeline, replay, (tS) => {
    touched = true;
    clock.seek(tS, performance.now());
    refresh();
  });

  ui.speed.addEventListener('change', () => {
    clock.setSpeed(Number(ui.speed.value), performance.now());
    refresh();
  });
  clock.setSpeed(Number(ui.speed.value), performance.now()); // a value the browser kept

  refresh();
}

/** @param {{ playerId: string, name: string, color: string }} ball */
function strokesRow(ball) {
  const swatch = h('span', { class: 'swatch', 'aria-hidden': 'true' });
  if (/^#[0-9a-f]{6}$/i.test(ball.color)) swatch.style.setProperty('--swatch', ball.color);
  return h(
    'li',
    { 'data-player': ball.name, 'data-player-id': ball.playerId },
    swatch,
    h('span', { class: 'player-name' }, ball.name),
    h(
      'span',
      { class: 'replay-score' },
      h('strong', { class: 'replay-stroke-count' }, '0'),
      ' ',
      h('span', { class: 'replay-result' }, 'strokes'),
    ),
  );
}

/**
 * @param {HTMLElement} row
 * @param {{ strokes: number, status: string | null }} score
 * @param {number | null} par
 */
function updateStrokesRow(row, { strokes, status }, par) {
  const key = `${strokes}/${status}`;
  if (row.dataset.key === key) return;
  row.dataset.key = key;
  row.dataset.strokes = String(strokes);
  row.dataset.status = status ?? '';
  /** @type {HTMLElement} */ (row.querySelector('.replay-stroke-count')).textContent =
    String(strokes);
  /** @type {HTMLElement} */ (row.querySelector('.replay-result')).textContent = status
    ? resultName(strokes, par, status)
    : strokes === 1
      ? 'stroke'
      : 'strokes';
}

/**
 * The verdict: every shot simulated here ends with the outcome and state hash the server
 * stored, and the stored scores follow from them; or the first shot that does not.
 * @param {import('./timeline.js').Timeline} timeline
 * @param {import('@shared/game/replay/replay.js').HoleReplay} replay
 */
function showVerification(timeline, replay) {
  const { ok, firstMismatch } = timeline.verified;
  ui.status.dataset.verified = String(ok);
  ui.status.classList.toggle('verified', ok);
  if (ok) {
    const n = timeline.shots.length;
    ui.status.replaceChildren(
      h('strong', {}, 'Verified: every shot ends where the server ended it.'),
      ' ',
      h(
        'span',
        { class: 'muted' },
        n === 0
          ? 'No shot was played on this hole.'
          : `All ${n} ${n === 1 ? 'shot' : 'shots'}, simulated again here, end with the state hash the server stored.`,
      ),
    );
    return;
  }
  if (firstMismatch === null) {
    ui.status.replaceChildren(
      h('strong', {}, 'Not verified: '),
      'every shot ends as stored, but the stored scores do not follow from the shots.',
    );
    return;
  }
  const shot = timeline.shots[firstMismatch];
  const name = nameOf(replay, shot.playerId);
  const nth = timeline.shots.filter((s, i) => i <= firstMismatch && s.playerId === shot.playerId);
  const differs =
    shot.outcome === shot.stored.outcome
      ? `with another state hash (${shot.hash ?? 'none'} here, ${shot.stored.hash ?? 'none'} stored)`
      : `in ${shot.outcome} here where the server says ${shot.stored.outcome}`;
  ui.status.dataset.firstMismatch = String(firstMismatch);
  ui.status.replaceChildren(
    h('strong', {}, `Not verified: shot ${firstMismatch + 1}`),
    ` (${name}’s ${ordinal(nth.length)}) ends ${differs}: the replay was changed, or this server’s physics differs from the one it was played with.`,
  );
}

/**
 * @param {import('./timeline.js').Timeline} timeline
 * @param {import('@shared/game/replay/replay.js').HoleReplay} replay
 * @param {(tS: number) => void} seek
 */
function showShots(timeline, replay, seek) {
  clear(ui.shots).append(
    ...timeline.shots.map((shot) =>
      h(
        'li',
        { 'data-ok': String(shot.ok), 'data-shot': String(shot.index) },
        h(
          'button',
          {
            type: 'button',
            class: 'quiet replay-jump',
            'aria-label': `Go to shot ${shot.index + 1}, at ${clockText(shot.startS)}`,
            onclick: () => seek(shot.startS),
          },
          clockText(shot.startS),
        ),
        h('span', { class: 'replay-shot-who' }, nameOf(replay, shot.playerId)),
        h('span', { class: 'replay-shot-outcome' }, shot.outcome),
        h(
          'code',
          { class: 'replay-hash', title: `state hash ${shot.hash ?? 'none'}` },
          shot.hash ?? '–',
        ),
        shot.ok
          ? h(
              'span',
              { class: 'replay-ok', title: 'as the server stored it' },
              '✓',
              h('span', { class: 'visually-hidden' }, ' as stored'),
            )
          : h(
              'span',
              { class: 'replay-bad' },
              `✗ the server stored ${shot.stored.outcome}, ${shot.stored.hash ?? '–'}`,
            ),
      ),
    ),
  );
}

/**
 * @param {import('@shared/game/replay/replay.js').HoleReplay} replay
 * @param {string} playerId
 */
function nameOf(replay, playerId) {
  return replay.players.find((p) => p.id === playerId)?.name ?? playerId;
}

/** @param {number} n  1, 2, 3 … → 1st, 2nd, 3rd … */
function ordinal(n) {
  const tens = n % 100;
  const suffix = tens >= 11 && tens <= 13 ? 'th' : (['th', 'st', 'nd', 'rd'][n % 10] ?? 'th');
  return `${n}${suffix}`;
}

/**
 * Hole time as minutes, seconds and tenths (0:07.3), the tenth rounded down.
 * @param {number} tS
 */
function clockText(tS) {
  const tenths = Math.floor(tS * 10 + 1e-9);
  const minutes = Math.floor(tenths / 600);
  const seconds = (tenths % 600) / 10;
  return `${minutes}:${seconds.toFixed(1).padStart(4, '0')}`;
}
