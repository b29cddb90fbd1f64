/**
 * The game screen: the flag banner, the HUD (hole, strokes, whose turn, timers), the
 * news row off the course (announcements of who came, went and holed out, and the toasts),
 * the course with every ball, aiming, and the scoreboard with the final results
 * and the leave button (which asks first while a course is running).
 *
 * Messages are handled strictly in order through one promise chain, because setting up a
 * hole waits for the physics module: a `shot` that arrives while a hole is being set up
 * is replayed once it is ready, never dropped or reordered.
 */
import { h, clear, byId } from '../ui/dom.js';
import { showToast, clearToasts } from '../ui/toast.js';
import { createAnnouncer } from '../ui/announcer.js';
import { createConfirm } from '../ui/confirm.js';
import { renderScoreboard } from '../ui/scoreboard.js';
import { createHoleReplays } from '../ui/hole-replays.js';
import { createCourseView } from '../course/course-view.js';
import { mountFlagstick } from '../course/flagstick.js';
import { courseGeometry } from '../course/course-geometry.js';
import { attachAimController } from '../input/aim-controller.js';
import { createBallMotion } from '../game/ball-motion.js';
import { createHoleReplay } from '../game/replay.js';
import { localHoleClock } from '../game/hole-time.js';
import { loadGhost } from '../game/ghost.js';
import { loadReplay } from '../replay/replay-source.js';
import { createFlagSlot } from '../game/flag-slot.js';
import { shotCues, shotPower, fanfareCue } from '../audio/sounds.js';
import { shotMoments, createMomentFollower, MOMENT } from '../game/shot-moments.js';
import { bindMuteButton } from '../ui/mute-button.js';
import { createZoomToggle } from '../ui/zoom-toggle.js';
import { followedBall } from '../game/followed-ball.js';
import { shownScoreboard } from '../game/scoreboard-model.js';
import {
  holeToastLines,
  shotOutcomeText,
  formatToPar,
  totalText,
  isBigScore,
} from '../game/results.js';
import { shownAnnouncement } from '../game/announcements.js';
import {
  me,
  findPlayer,
  shootability,
  refusalNow,
  serverNow,
  leaveNeedsConfirm,
  keptHoles,
} from '../game/room-state.js';
import { secondsLeft, formatCountdown } from '../net/clock.js';
import { getLevel, artworkUrl, getRecords } from '../net/api.js';
import { CLIENT, SERVER, PHASE, HOLE_STATUS } from '@shared/protocol.js';
import { buildScoreboard, shotVelocity } from '@shared/game/index.js';
import { plural } from '@shared/plural.js';
import { scoreName } from '@shared/game/announcements.js';

/**
 * Sets an element's text only when it changed (the HUD refreshes four times a second).
 * @param {HTMLElement} el
 * @param {string} text
 */
function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}

/** The ghost ball's id in the course view (player ids are p1, p2, …). */
const GHOST_ID = 'ghost';

/** How often the HUD's text (timers, turn) is refreshed, in ms. */
const HUD_REFRESH_MS = 250;

/**
 * Sounds are scheduled on the audio clock this long before their moment (a few frames, so
 * a slow frame does not make one late) and dropped when seen this long after it.
 */
const SOUND_LOOKAHEAD_MS = 120;
const SOUND_LATE_MS = 80;

/**
 * The ball's fate effects are handed to the course a little before their moment (they wait
 * for it there) and dropped when seen more than this after it (a shot seen halfway).
 */
const FATE_LOOKAHEAD_MS = 50;
const FATE_LATE_MS = 250;
/** A big score's burst follows the cup drop by this much. */
const BURST_DELAY_MS = 120;

/** Whether the player asked for less motion: the fate effects are not drawn then. */
const reducedMotion = () =>
  typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;

/**
 * @param {object} deps
 * @param {() => import('../game/room-state.js').RoomState} deps.getState
 * @param {(msg: any) => number | null} deps.send
 * @param {() => void} deps.onNewCourse  the host wants to pick another course (lobby)
 * @param {() => void} deps.onLeave
 * @param {import('../audio/audio.js').Audio} deps.audio  the page's sound
 */
export function createGameScreen({ getState, send, onNewCourse, onLeave, audio }) {
  const stage = byId('course-stage');
  const hudHoleCount = byId('hud-hole-count');
  const hudHoleName = byId('hud-hole-name');
  const hudPar = byId('hud-par');
  const strokeCount = byId('stroke-count');
  const hudTurn = byId('hud-turn');
  const hudTimer = byId('hud-timer');
  const power = /** @type {HTMLElement} */ (document.querySelector('.power'));
  const powerFill = byId('power-fill');
  const powerReadout = byId('power-readout');
  const toasts = byId('toasts');
  const panel = byId('scoreboard-panel');
  const toggle = byId('toggle-scoreboard');
  const table = /** @type {HTMLTableElement} */ (byId('scoreboard'));
  const finalResults = byId('final-results');
  const finalActions = byId('final-actions');
  const rematch = /** @type {HTMLButtonElement} */ (byId('rematch'));
  const newCourse = /** @type {HTMLButtonElement} */ (byId('back-to-lobby'));
  const finalHint = byId('final-hint');
  const holeReplays = createHoleReplays(byId('hole-replays'), byId('hole-replay-list'));
  const flag = createFlagSlot(byId('flag-banner'));
  const announcer = createAnnouncer(byId('announcements'));
  const leaveButton = byId('leave-game');
  const confirmLeave = createConfirm({
    dialog: byId('confirm-leave'),
    confirmButton: /** @type {HTMLButtonElement} */ (byId('confirm-leave-yes')),
    cancelButton: /** @type {HTMLButtonElement} */ (byId('confirm-leave-no')),
    onConfirm: () => onLeave(),
  });
  bindMuteButton(/** @type {HTMLButtonElement} */ (byId('mute')), audio);
  const zoomToggle = createZoomToggle(
    /** @type {HTMLButtonElement} */ (byId('zoom-toggle')),
    (whole) => view?.showWholeHole(whole),
  );
  const cueFollower = createMomentFollower({
    lookaheadMs: SOUND_LOOKAHEAD_MS,
    lateMs: SOUND_LATE_MS,
  });
  const fateFollower = createMomentFollower({
    lookaheadMs: FATE_LOOKAHEAD_MS,
    lateMs: FATE_LATE_MS,
  });
  /** Each shot's moments (shotMoments), by the motion playing it. @type {WeakMap<object, import('../game/shot-moments.js').Moment[]>} */
  const shotMomentsOf = new WeakMap();

  /** @type {ReturnType<typeof createCourseView> | null} */
  let view = null;
  /** @type {ReturnType<typeof attachAimController> | null} */
  let aim = null;
  /** @type {ReturnType<typeof mountFlagstick> | null} */
  let flagstick = null;
  /** @type {ReturnType<typeof createBallMotion> | null} */
  let motion = null;
  /** The hole's movers, posed by the physics (null: none on this hole). */
  let movers = /** @type {import('../game/replay.js').MoverPoses | null} */ (null);
  /** The hole on screen (its clock: startedAt, dtS). */
  let shownHole = /** @type {{ startedAt: number, dtS: number } | null} */ (null);
  /** Identifies the hole on screen: level, index and start time. */
  let holeKey = '';
  /** "Race the record": the record holder's ghost on this hole, once loaded. */
  let ghost = /** @type {import('../game/ghost.js').Ghost | null} */ (null);
  /** When the local player's first shot of the hole was hit (performance.now), or null. */
  let ghostStartMs = /** @type {number | null} */ (null);
  let ghostHoled = false;
  /** The local player's shot sent but not yet answered: its message ref. */
  let pendingShotRef = /** @type {number | null} */ (null);
  let queue = Promise.resolve();
  let frame = 0;
  let hudTimerId = 0;
  let visible = false;
  let lastPowerText = '';

  toggle.addEventListener('click', () => setPanel(panel.hidden, true));
  byId('close-scoreboard').addEventListener('click', () => setPanel(false, true));
  panel.addEventListener('keydown', (event) => {
    if (event.key === 'Escape') setPanel(false, true);
  });
  rematch.addEventListener('click', () => send({ type: CLIENT.START }));
  newCourse.addEventListener('click', () => onNewCourse());
  // Leaving a course being played gives the seat up for good: ask first. In the results
  // (and for a spectator) there is nothing to lose.
  leaveButton.addEventListener('click', () => {
    if (leaveNeedsConfirm(getState())) confirmLeave.open();
    else onLeave();
  });

  /** @param {boolean} open @param {boolean} [byUser] */
  function setPanel(open, byUser = false) {
    if (!open) confirmLeave.close(false);
    panel.hidden = !open;
    toggle.setAttribute('aria-expanded', String(open));
    if (open) renderBoard();
    else if (byUser) view?.svg.focus({ preventScroll: true });
  }

  function renderBoard() {
    const state = getState();
    if (!state.room) return;
    const board = shownScoreboard(state.room, buildScoreboard);
    renderScoreboard(table, board, state.you?.id ?? null);
    holeReplays.render(keptHoles(state.room));
    renderFinal(board.rows);
  }

  /** @param {import('../game/scoreboard-model.js').ShownRow[]} rows  ranked */
  function renderFinal(rows) {
    const { room, you } = getState();
    const finished = room?.phase === PHASE.FINISHED;
    finalResults.hidden = !finished;
    finalActions.hidden = !finished;
    if (!finished) return;
    const winners = rows.filter((row) => row.rank === 1 && !row.left);
    clear(finalResults).append(
      h(
        'p',
        { class: 'winner' },
        winners.length === 0
          ? 'Course complete.'
          : winners.length === 1
            ? `${winners[0].name} wins with ${winners[0].total} (${formatToPar(winners[0].toPar)})!`
            : `A tie: ${winners.map((w) => w.name).join(' and ')} with ${winners[0].total}.`,
      ),
      h(
        'ol',
        {},
        rows.map((row) =>
          h(
            'li',
            {
              value: String(row.rank),
              'data-player': row.name,
              'data-left': row.left ? 'true' : null,
              class: row.left ? 'left' : null,
            },
            totalText(row).total === '–'
              ? `${row.name}: no hole finished`
              : `${row.name}: ${row.total} (${formatToPar(row.toPar)})`,
            row.left ? h('span', { class: 'row-note' }, 'left') : null,
          ),
        ),
      ),
    );
    const host = !!you && room.hostId === you.id;
    rematch.hidden = !host;
    newCourse.hidden = !host;
    const hostName = room.players.find((p) => p.id === room.hostId)?.name ?? 'The host';
    finalHint.textContent = host
      ? 'Play the same course again, or pick another one.'
      : `${hostName} can start a rematch or pick a new course.`;
  }

  /** Runs `task` after every earlier message has been handled. */
  function enqueue(task) {
    queue = queue.then(task).catch((err) => {
      console.error('Flagstick: could not handle a game message', err);
    });
    return queue;
  }

  /**
   * Makes sure the course on screen is the room's current hole.
   * @param {any} hole
   * @param {any[]} players  the balls to place (holeStart's or the snapshot's)
   */
  async function setupHole(hole, players) {
    const key = `${hole.levelId}#${hole.index}@${hole.startedAt}`;
    if (key !== holeKey || !view) {
      holeKey = key;
      // The level's settings (the banner's wind) are fetched while the physics loads.
      const levelInfo = getLevel(hole.levelId);
      const replay = await createHoleReplay(hole);
      if (holeKey !== key) return; // A newer hole started meanwhile.
      aim?.dispose();
      flagstick?.dispose();
      view?.dispose();
      const level = courseGeometry(hole, hole.world.bounds ? undefined : await viewBoxOf(hole));
      view = createCourseView(stage, {
        level,
        artworkUrl: artworkUrl(hole.levelId),
        label: `Hole ${hole.index + 1} of ${hole.count}: ${hole.name}. Drag back anywhere to aim and release to shoot, or use the arrow keys to aim and hold space to charge.`,
        zoomToBall: true,
        onFit: ({ needsZoom }) => zoomToggle.setNeeded(needsZoom),
      });
      view.showWholeHole(zoomToggle.wholeHole);
      const stick = (flagstick = mountFlagstick(view));
      levelInfo
        .then((info) => stick.setWind(info?.settings?.wind))
        .catch(() => stick.setWind(undefined));
      movers = replay.movers;
      motion = createBallMotion({
        simulate: replay,
        onMismatch: (report) => {
          send({
            type: CLIENT.DESYNC,
            shotId: report.shotId,
            hash: report.hash,
            x: report.x,
            y: report.y,
          });
          document.body.dataset.desyncs = String(Number(document.body.dataset.desyncs ?? 0) + 1);
        },
      });
      aim = attachAimController(/** @type {any} */ (view), {
        canShoot: () => canShoot(),
        ballPosition: () => {
          const mine = me(getState());
          return mine ? (view?.ballPosition(mine.id) ?? mine.ball) : null;
        },
        defaultAngle: () => {
          const mine = me(getState());
          const cup = hole.world.cup;
          if (!mine || !cup) return 0;
          return Math.atan2(cup.y - mine.ball.y, cup.x - mine.ball.x);
        },
        onAim: showAim,
        onShoot: shoot,
        onRefused: showRefusal,
      });
      showBanner(hole, levelInfo);
      ghost = null;
      ghostStartMs = null;
      ghostHoled = false;
      if (getState().room?.options?.raceRecord) {
        loadGhost(hole.levelId, replay, { getRecords, loadReplay }).then((found) => {
          if (holeKey !== key) return;
          ghost = found;
          syncBalls();
        });
      }
    }
    shownHole = hole;
    motion?.reset(players, (tick) => holeClock(hole).tickStartMs(tick));
    view?.clearFates();
    syncBalls();
  }

  /**
   * The hole clock read on this screen now (game/hole-time.js), with the latest offset.
   * @param {{ startedAt: number, dtS: number }} hole
   */
  function holeClock(hole) {
    const offsetMs = getState().clockOffsetMs + Date.now() - performance.now();
    return localHoleClock(hole, offsetMs);
  }

  async function viewBoxOf(hole) {
    const level = await getLevel(hole.levelId);
    return level?.viewBox ?? [0, 0, 1000, 1000];
  }

  /**
   * @param {any} hole
   * @param {Promise<any>} levelInfo  GET /api/levels/:id (for settings.wind)
   */
  async function showBanner(hole, levelInfo) {
    const { room } = getState();
    const courseName = room?.course?.name ?? hole.name;
    const info = { holeNumber: hole.index + 1, courseName, wind: undefined };
    const level = await levelInfo;
    if (level?.settings?.wind !== undefined) info.wind = level.settings.wind;
    if (holeKey.startsWith(`${hole.levelId}#${hole.index}@`)) await flag.show(info);
  }

  function canShoot() {
    const state = getState();
    const mine = me(state);
    if (!mine || !motion) return false;
    return shootability(state, { moving: motion.isMoving(mine.id) || pendingShotRef !== null }).ok;
  }

  /** A try to aim that did nothing: the shared rule's reason, under the player's ball. */
  function showRefusal() {
    const state = getState();
    const mine = me(state);
    if (!mine || !view || !motion) return;
    const moving = motion.isMoving(mine.id) || pendingShotRef !== null;
    const refusal = refusalNow(state, { moving });
    if (!refusal) return;
    const at = view.ballPosition(mine.id) ?? mine.ball;
    const text = refusal.message.charAt(0).toUpperCase() + refusal.message.slice(1);
    view.showNote(text, at.x, at.y);
  }

  /** @param {import('../input/aim-controller.js').AimState | null} state */
  function showAim(state) {
    view?.setAim(state);
    const percent = state ? Math.round(state.power * 100) : 0;
    power.classList.toggle('visible', !!state);
    powerFill.style.width = `${percent}%`;
    power.setAttribute('aria-valuenow', String(percent));
    // The HUD's hint says what space does while it is held.
    if (hudTurn.classList.contains('charging') !== !!aim?.charging) refreshHud();
    const text = state ? `Power ${percent}%` : '';
    // Announce in steps of 10 % so a screen reader is not flooded while dragging.
    const rounded = state ? `Power ${Math.round(percent / 10) * 10}%` : '';
    if (rounded !== lastPowerText) {
      lastPowerText = rounded;
      powerReadout.textContent = rounded;
    }
    power.dataset.power = text;
  }

  /** @param {{ vx: number, vy: number }} vector */
  function shoot(vector) {
    const state = getState();
    const mine = me(state);
    const hole = state.room?.hole;
    if (!mine || !hole || !motion || !canShoot()) return;
    // The hole tick now: the movers as the player saw them when they let go.
    const clock = holeClock(hole);
    const tick = clock.tickAt(performance.now());
    const ref = send({ type: CLIENT.SHOT, vx: vector.vx, vy: vector.vy, tick });
    if (ref === null) {
      showToast(toasts, 'Not connected: the shot was not sent.', { kind: 'bad' });
      return;
    }
    pendingShotRef = ref;
    ghostStartMs ??= performance.now(); // the race starts with your first shot
    // The same multiplication the server does (shared/game), so the replay starts from
    // the same numbers and this ball moves at once.
    const velocity = shotVelocity(vector.vx, vector.vy, hole.maxShotSpeed);
    motion.predict(mine.id, mine.ball, velocity, tick, clock.tickStartMs(tick));
    refreshHud();
  }

  function syncBalls() {
    const { room, you } = getState();
    if (!view || !room) return;
    view.setBalls([
      ...room.players.map((p) => {
        const position = view?.ballPosition(p.id) ?? p.ball;
        return {
          id: p.id,
          name: p.name,
          color: p.color,
          mine: p.id === you?.id,
          holed: p.holeStatus === HOLE_STATUS.HOLED,
          offline: !p.connected,
          x: position.x,
          y: position.y,
        };
      }),
      ...(ghost ? [ghostView(ghost)] : []),
    ]);
  }

  /** @param {import('../game/ghost.js').Ghost} g */
  function ghostView(g) {
    const at = g.positionAt(ghostElapsedS());
    ghostHoled = at.holed;
    return {
      id: GHOST_ID,
      name: `${g.name}'s record (${g.strokes})`,
      color: '#ffffff',
      ghost: true,
      holed: at.holed,
      x: at.x,
      y: at.y,
    };
  }

  /**
   * How far into the record's shots the ghost is: from your first shot, or on a hole with
   * movers from the hole clock (each of its shots at the hole time it was hit: the blades
   * are where they were for it).
   */
  const ghostElapsedS = () => {
    if (movers && shownHole && ghost) {
      return holeClock(shownHole).holeS(performance.now()) - ghost.firstS;
    }
    return ghostStartMs === null ? 0 : (performance.now() - ghostStartMs) / 1000;
  };

  /**
   * Follows every shot being played back and hands on what comes due now: its sounds to the
   * audio, its moments to the course (the ball's fate). Both come from the same replay the
   * ball is drawn from, so they happen when the ball is seen to make them. Runs before the
   * frame's motion step, which lets a finished shot go.
   * @param {number} nowMs
   */
  function followShots(nowMs) {
    const hole = getState().room?.hole;
    if (!motion || !view || !hole) return;
    const animate = !reducedMotion();
    const { maxShotSpeed } = hole;
    const zones = hole.world.zones;
    for (const [playerId, m] of motion.playing()) {
      const startMs = m.playback.startMs;
      // One shotMoments per shot, for its sounds and its fate alike.
      const momentsOf = () => {
        let moments = shotMomentsOf.get(m);
        if (!moments) {
          moments = shotMoments(m.result, { zones, cup: hole.world.cup });
          shotMomentsOf.set(m, moments);
        }
        return moments;
      };
      const cuesOf = () =>
        shotCues(m.result, {
          power: shotPower(m.velocity, maxShotSpeed),
          maxShotSpeed,
          zones,
          moments: momentsOf(),
        });
      for (const { item, atMs } of cueFollower.due(m, cuesOf, startMs, nowMs))
        audio.play(item, atMs);
      for (const { item, atMs } of fateFollower.due(m, momentsOf, startMs, nowMs)) {
        view.playFate(playerId, item, atMs, { animate, maxShotSpeed });
        // An ace, an albatross, an eagle: a burst of gold at the cup, after the drop.
        if (
          item.kind === MOMENT.CUP &&
          animate &&
          isBigScore(scoreName(strokesAfter(playerId, m), hole.par ?? null))
        )
          view.playBurst(atMs + BURST_DELAY_MS, item.tS);
      }
    }
  }

  /**
   * A player's strokes on the hole once the shot being played counts: the room's (a shot
   * counts from the moment it is accepted), one more while it is the local prediction.
   * @param {string} playerId
   * @param {import('../game/ball-motion.js').Motion} m
   */
  function strokesAfter(playerId, m) {
    const strokes = findPlayer(getState(), playerId)?.strokes ?? 0;
    return m.shotId === null ? strokes + 1 : strokes;
  }

  /**
   * A hole in one's fanfare, after the ball has dropped on screen.
   * @param {any} msg  shotResult
   * @param {number} nowMs
   */
  function celebrate(msg, nowMs) {
    const m = motion?.playing().get(msg.playerId);
    const replayed = m && m.shotId === msg.shotId ? m : null;
    const startMs = replayed ? replayed.playback.startMs : nowMs;
    const dropS = replayed ? (replayed.result.restTime ?? replayed.playback.durationS) : 0;
    const cupTS = Math.max(dropS, (nowMs - startMs) / 1000);
    const cue = fanfareCue(msg.strokes, getState().room?.hole?.par ?? null, cupTS);
    if (cue) audio.play(cue, startMs + cue.tS * 1000);
  }

  function tick() {
    frame = requestAnimationFrame(tick);
    if (!view || !motion) return;
    const now = performance.now();
    followShots(now);
    const positions = motion.frame(now);
    let anyMoving = false;
    const animate = !reducedMotion();
    for (const [id, p] of positions) {
      view.setBallPosition(id, p.x, p.y);
      if (!p.moving) view.reviveBall(id, { animate });
      anyMoving ||= p.moving;
    }
    view.frameFates(now);
    // The blades on the hole clock, where the physics has them now.
    if (movers && shownHole) {
      view.setMoverPoses(movers.posesAt(holeClock(shownHole).holeS(now)), movers.stride);
    }
    followBall(positions);
    view.moveCamera(now);
    if (ghost) {
      // The ghost does not count as moving: nobody waits for it.
      const at = ghost.positionAt(ghostElapsedS());
      if (at.holed !== ghostHoled) syncBalls();
      view.setBallPosition(GHOST_ID, at.x, at.y);
    }
    view.layoutLabels();
    flagstick?.frame(performance.now());
    const moving = String(anyMoving);
    if (view.svg.dataset.moving !== moving) view.svg.dataset.moving = moving;
  }

  /**
   * Points the zoomed course at the ball to watch (game/followed-ball.js).
   * @param {Map<string, { x: number, y: number, moving: boolean }>} positions
   */
  function followBall(positions) {
    if (!view || !motion) return;
    const state = getState();
    const mine = me(state);
    const playing = motion.playing();
    const rolling = [];
    for (const [id, p] of positions) {
      if (p.moving) rolling.push({ id, startMs: playing.get(id)?.playback.startMs ?? 0 });
    }
    const id = followedBall({
      mine: mine?.id ?? null,
      minePlaying: !!mine && !mine.holeStatus && state.you?.role !== 'spectator',
      rolling,
    });
    view.follow((id && positions.get(id)) || null);
  }

  function refreshHud() {
    const state = getState();
    const { room, you } = state;
    if (!room) return;
    const hole = room.hole;
    const mine = me(state);
    if (hole) {
      // "Hole 1/11 · Windmill": the number never cut, the name cut where the HUD is narrow.
      setText(hudHoleCount, `${hole.index + 1}/${hole.count}`);
      setText(hudHoleName, ` · ${hole.name}`);
      setText(hudPar, typeof hole.par === 'number' ? ` Par ${hole.par}` : '');
    }
    setText(strokeCount, mine && you?.role !== 'spectator' ? String(mine.strokes) : '–');
    const able = canShoot();
    if (view) {
      view.svg.classList.toggle('cannot-shoot', !able);
      if (view.svg.dataset.canShoot !== String(able)) view.svg.dataset.canShoot = String(able);
    }
    hudTurn.classList.toggle('mine', able);
    hudTurn.classList.toggle('charging', able && !!aim?.charging);
    setText(hudTurn, turnText(state, able));

    const now = serverNow(state);
    /** @type {string[]} */
    const timers = [];
    if (room.phase === PHASE.BETWEEN && room.nextHoleAt) {
      timers.push(`Next hole in ${formatCountdown(secondsLeft(room.nextHoleAt, now))}`);
    } else if (room.phase === PHASE.PLAYING && hole?.deadline) {
      timers.push(`Time left ${formatCountdown(secondsLeft(hole.deadline, now))}`);
    }
    const turnDeadline = room.phase === PHASE.PLAYING ? (room.turn?.deadline ?? null) : null;
    if (turnDeadline) timers.push(`Turn ${formatCountdown(secondsLeft(turnDeadline, now))}`);
    const timer = timers.join(' · ');
    if (hudTimer.hidden !== !timer) hudTimer.hidden = !timer;
    // Each countdown whole (a phone held upright breaks the line between two, never in one).
    if (hudTimer.textContent !== timer) {
      clear(hudTimer);
      timers.forEach((text, i) => {
        if (i > 0) hudTimer.append(' · ');
        hudTimer.append(h('span', { class: 'hud-countdown' }, text));
      });
    }
    // When the turn passes on, in server time: a countdown alone cannot show that a
    // reload kept the turn's deadline where it was.
    const deadlineText = turnDeadline ? String(turnDeadline) : '';
    if ((hudTimer.dataset.turnDeadline ?? '') !== deadlineText) {
      if (deadlineText) hudTimer.dataset.turnDeadline = deadlineText;
      else delete hudTimer.dataset.turnDeadline;
    }
  }

  function turnText(state, able) {
    const { room, you } = state;
    const mine = me(state);
    if (!mine) return you?.role === 'spectator' ? 'Watching' : '';
    if (room.phase === PHASE.BETWEEN) return 'Hole finished';
    if (room.phase === PHASE.FINISHED) return 'Course finished';
    if (mine.holeStatus === HOLE_STATUS.HOLED) return 'In the cup! Waiting for the others';
    if (mine.holeStatus) return 'Done with this hole. Waiting for the others';
    if (motion?.isMoving(mine.id) || pendingShotRef !== null) return 'Rolling…';
    // room.turn is the mode's (shared/game/modes): null where everyone shoots at once.
    if (room.turn && room.turn.playerId !== mine.id) {
      const who = room.turn?.playerId ? findPlayer(state, room.turn.playerId)?.name : null;
      return who ? `${who}’s turn` : 'Waiting for a player to come back';
    }
    // The bindings of input/aim-controller.js: space released shoots, Escape cancels.
    if (able && aim?.charging) return 'Release Space to shoot · Esc to cancel';
    // The way the player last aimed: a phone with a keyboard is told of the keys.
    const how = aim?.input === 'keyboard' ? 'arrows to aim · hold Space' : 'drag back to shoot';
    if (able) return room.turn ? `Your turn: ${how}` : `Your shot: ${how}`;
    return '';
  }

  /**
   * Handles one server message, after the room state has taken it in.
   * @param {any} msg
   */
  function handle(msg) {
    return enqueue(async () => {
      const state = getState();
      const room = state.room;
      const now = performance.now();
      switch (msg.type) {
        case SERVER.WELCOME:
        case SERVER.SNAPSHOT: {
          const snapshot = msg.room;
          pendingShotRef = null;
          // The same hole keeps its view; the balls are reset to the snapshot's.
          if (snapshot.hole && snapshot.phase !== PHASE.LOBBY)
            await setupHole(snapshot.hole, snapshot.players);
          break;
        }
        case SERVER.HOLE_START:
          pendingShotRef = null;
          aim?.resetAim();
          setPanel(false);
          await setupHole(msg.hole, msg.players);
          // A new hole (the next one, or the first of a rematch) starts clean: the last
          // hole's toasts and announcements are taken down.
          clearToasts(toasts);
          announcer.clear();
          showToast(toasts, [
            h('strong', {}, `Hole ${msg.hole.index + 1}`),
            ` · ${msg.hole.name}${typeof msg.hole.par === 'number' ? ` · par ${msg.hole.par}` : ''}`,
          ]);
          view?.svg.focus({ preventScroll: true });
          break;
        case SERVER.SHOT:
          if (msg.shot.playerId === state.you?.id) pendingShotRef = null;
          if (room?.hole && msg.shot.hole === room.hole.index) {
            motion?.shot(msg.shot, holeClock(room.hole).tickStartMs(msg.shot.tick));
          }
          // Your own ball is on its way (a shot from another tab of yours, say): stop aiming.
          // Someone else's shot leaves your aim alone: where everyone shoots at once, a drag
          // held while a friend shoots must still shoot when it is let go.
          if (msg.shot.playerId === state.you?.id) aim?.cancel();
          break;
        case SERVER.SHOT_RESULT: {
          if (msg.holeStatus === HOLE_STATUS.HOLED) celebrate(msg, now);
          motion?.result(msg);
          if (msg.playerId === state.you?.id) {
            // A hole-out is announced to everyone, this player included (announcement).
            const text = shotOutcomeText(msg.outcome);
            if (text) showToast(toasts, text, { kind: msg.outcome });
            if (msg.holeStatus === HOLE_STATUS.CAPPED)
              showToast(
                toasts,
                `That is ${plural(msg.strokes, 'stroke')}, the most a hole allows.`,
              );
          }
          syncBalls();
          break;
        }
        case SERVER.PLAYER_JOINED:
          motion?.place(msg.player.id, msg.player.ball);
          syncBalls();
          break;
        case SERVER.PLAYER_LEFT:
          motion?.remove(msg.playerId);
          syncBalls();
          break;
        case SERVER.PLAYER_CONNECTION:
          syncBalls();
          break;
        case SERVER.HOLE_TIMER: {
          // Only worth saying to someone who still has to finish, or is waiting for others.
          const left = (room?.players ?? []).filter((p) => !p.holeStatus);
          const seconds = Math.round(msg.remainingMs / 1000);
          const mine = me(state);
          // The clock starts at the first hole-out: that player is the one holed out now
          // (their announcement has just named them, with their score).
          const first = (room?.players ?? []).find((p) => p.holeStatus === HOLE_STATUS.HOLED);
          if (left.length > 0 && mine) {
            showToast(
              toasts,
              mine.holeStatus
                ? `The others have ${seconds} s to finish.`
                : `${first ? `${first.name} holed out` : 'The hole clock runs'}: ${seconds} s left to finish.`,
            );
          }
          break;
        }
        case SERVER.HOLE_END: {
          const names = new Map((room?.players ?? []).map((p) => [p.id, p.name]));
          const par = msg.scoreboard?.holes?.[msg.index]?.par ?? null;
          const lines = holeToastLines(msg.results ?? [], names, par, msg.records ?? []);
          showToast(
            toasts,
            [
              h('strong', {}, `Hole ${msg.index + 1} done`),
              ...lines.map((line) =>
                h(
                  'div',
                  { 'data-player': line.name },
                  `${line.name}: ${line.text} (${line.strokes})`,
                  line.badges.map((badge) =>
                    h('span', { class: 'record-badge', 'data-testid': 'record-badge' }, badge),
                  ),
                ),
              ),
            ],
            { durationMs: 5000, kind: 'hole-result' },
          );
          setPanel(true);
          break;
        }
        case SERVER.COURSE_END:
          setPanel(true);
          break;
        case SERVER.ERROR:
          if (pendingShotRef !== null && msg.ref === pendingShotRef) {
            pendingShotRef = null;
            const mine = me(state);
            if (mine) motion?.cancelPrediction(mine.id);
            showToast(toasts, msg.message, { kind: 'bad' });
          }
          break;
      }
      if (!panel.hidden) renderBoard();
      refreshHud();
    });
  }

  return {
    handle,
    /**
     * Shows an `announcement` at once: it is news about people, not about the hole being
     * set up, so it does not wait in the message queue.
     * @param {any} msg
     */
    announce(msg) {
      const shown = shownAnnouncement(msg, getState().you?.id ?? null);
      if (shown) announcer.show(shown);
    },
    show() {
      if (visible) return;
      visible = true;
      frame = requestAnimationFrame(tick);
      hudTimerId = window.setInterval(refreshHud, HUD_REFRESH_MS);
      const { room } = getState();
      if (room?.phase === PHASE.FINISHED || room?.phase === PHASE.BETWEEN) setPanel(true);
      refreshHud();
    },
    hide() {
      visible = false;
      cancelAnimationFrame(frame);
      window.clearInterval(hudTimerId);
      aim?.cancel();
    },
    /** Leaves the room's game: frees the course, the flag and the handlers. */
    dispose() {
      this.hide();
      aim?.dispose();
      flagstick?.dispose();
      view?.dispose();
      flag.dispose();
      zoomToggle.setNeeded(false);
      aim = null;
      flagstick = null;
      view = null;
      motion = null;
      movers = null;
      shownHole = null;
      ghost = null;
      holeKey = '';
      pendingShotRef = null;
      setPanel(false);
      announcer.clear();
    },
  };
}
