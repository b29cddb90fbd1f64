/**
 * The lobby: the room code and share link, the players (host badge, who is away, and
 * announcements of who went away, came back or left), the course picker (built-in courses, and uploaded holes with thumbnails, picked in the order
 * to play, each with its version and upload date), the options, and the start button. An
 * uploaded hole is picked by its latest version's address, which the room then plays to its
 * end; a card stands for its level, whichever version the room holds. Only the host may change anything; the
 * others see the host's choices as they are made (`options` messages).
 */
import { h, clear, byId } from '../ui/dom.js';
import { createAnnouncer } from '../ui/announcer.js';
import { attachCopy } from '../ui/copy.js';
import { shownAnnouncement } from '../game/announcements.js';
import { listLevels, artworkUrl, getRecords } from '../net/api.js';
import { replayPath } from '../ui/hole-replays.js';
import { CLIENT, LIMITS, PHASE, parseVersionAddress } from '@shared/protocol.js';
import { parLabel, versionLabel } from '../ui/level-label.js';
import { showsItScrolls } from '../ui/scroll-hint.js';
import { DEFAULT_OPTIONS } from '@shared/game/options.js';
import { modePolicy, MODE_POLICIES } from '@shared/game/modes/index.js';
import { plural } from '@shared/plural.js';

/** How often the list of uploaded holes is refreshed while the lobby is open. */
const LEVELS_REFRESH_MS = 15_000;

/**
 * @param {object} deps
 * @param {() => any} deps.getState   the RoomState (room-state.js)
 * @param {(msg: any) => number | null} deps.send
 * @param {() => void} deps.onLeave
 */
export function createLobbyScreen({ getState, send, onLeave }) {
  const code = byId('room-code');
  const shareLink = /** @type {HTMLInputElement} */ (byId('share-link'));
  const copyButton = byId('copy-link');
  const playerList = byId('player-list');
  const playerCount = byId('player-count');
  const picker = /** @type {HTMLFieldSetElement} */ (byId('course-picker'));
  const builtins = byId('builtin-courses');
  const uploadList = byId('upload-list');
  const uploadsEmpty = byId('uploads-empty');
  const summary = byId('custom-summary');
  const form = /** @type {HTMLFormElement} */ (byId('options-form'));
  const mode = /** @type {HTMLSelectElement} */ (byId('opt-mode'));
  const maxStrokes = /** @type {HTMLInputElement} */ (byId('opt-max-strokes'));
  const timeLimit = /** @type {HTMLInputElement} */ (byId('opt-time-limit'));
  const turnLimit = /** @type {HTMLInputElement} */ (byId('opt-turn-limit'));
  const turnLimitField = byId('opt-turn-limit-field');
  const modeHelp = byId('opt-mode-help');
  const maxPlayers = /** @type {HTMLInputElement} */ (byId('opt-max-players'));
  const raceRecord = /** @type {HTMLInputElement} */ (byId('opt-race-record'));
  const courseRecords = byId('course-records');
  const errorLine = byId('lobby-error');
  const start = /** @type {HTMLButtonElement} */ (byId('start-game'));
  const startHint = byId('start-hint');
  const announcer = createAnnouncer(byId('lobby-announcements'));
  // The modes the game has (shared/game/modes), each with its own label: a new mode needs
  // no change here.
  mode.replaceChildren(
    ...Object.values(MODE_POLICIES).map((policy) =>
      h('option', { value: policy.name }, policy.label),
    ),
  );

  /** @type {{ courses: any[], levels: any[] }} */
  let catalogue = { courses: [], levels: [] };
  let refreshTimer = 0;
  /** Holes the host has asked for but the server has not confirmed yet. */
  let pendingHoles = /** @type {string[] | null} */ (null);

  maxPlayers.max = String(LIMITS.maxPlayers);
  maxStrokes.min = String(LIMITS.maxStrokesMin);
  maxStrokes.max = String(LIMITS.maxStrokesMax);
  timeLimit.max = String(LIMITS.holeTimeLimitSMax);
  turnLimit.max = String(LIMITS.turnTimeLimitSMax);

  attachCopy(copyButton, () => shareLink.value, shareLink);
  shareLink.addEventListener('focus', () => shareLink.select());
  byId('leave-room').addEventListener('click', () => onLeave());

  form.addEventListener('submit', (event) => event.preventDefault());
  mode.addEventListener('change', () => configure({ mode: mode.value }));
  raceRecord.addEventListener('change', () => configure({ raceRecord: raceRecord.checked }));
  for (const [input, field, min, max] of /** @type {const} */ ([
    [maxStrokes, 'maxStrokes', LIMITS.maxStrokesMin, LIMITS.maxStrokesMax],
    [timeLimit, 'holeTimeLimitS', 0, LIMITS.holeTimeLimitSMax],
    [turnLimit, 'turnTimeLimitS', 0, LIMITS.turnTimeLimitSMax],
    [maxPlayers, 'maxPlayers', 1, LIMITS.maxPlayers],
  ])) {
    input.addEventListener('change', () => {
      const value = Math.round(Number(input.value));
      if (!Number.isFinite(value) || value < min || value > max) {
        errorLine.textContent = `${input.labels?.[0]?.textContent?.trim() ?? field}: a whole number from ${min} to ${max}.`;
        render();
        return;
      }
      configure({ [field]: value });
    });
  }

  start.addEventListener('click', () => {
    errorLine.textContent = '';
    send({ type: CLIENT.START });
  });

  /** @param {Record<string, unknown>} fields */
  function configure(fields) {
    errorLine.textContent = '';
    send({ type: CLIENT.CONFIGURE, ...fields });
  }

  function isHost() {
    const { you, room } = getState();
    return !!you && !!room && room.hostId === you.id;
  }

  /** The hole ids of the custom course being built (null when a built-in course is picked). */
  function customHoles() {
    if (pendingHoles) return pendingHoles;
    const course = getState().room?.course;
    return course && course.id === null ? course.holes.map((hole) => hole.levelId) : null;
  }

  /**
   * The level a course's hole is a version of.
   * @param {string} address
   */
  const levelOf = (address) => parseVersionAddress(address).levelId;

  /**
   * The address to play a level by now: its latest version's (the level id of a built-in
   * hole, or of one this list does not know).
   * @param {string} address  any version's
   */
  function latest(address) {
    const level = catalogue.levels.find((l) => !l.builtin && l.id === levelOf(address));
    return level?.versionId ?? address;
  }

  /**
   * Adds a level to the custom course, or takes it out; the holes kept move to their latest
   * versions, as a host choosing again would pick them.
   * @param {{ id: string, versionId?: string }} level
   */
  function toggleHole(level) {
    const holes = (customHoles() ?? []).map(latest);
    const at = holes.findIndex((address) => levelOf(address) === level.id);
    if (at >= 0) holes.splice(at, 1);
    else if (holes.length < LIMITS.maxHoles) holes.push(level.versionId ?? level.id);
    if (holes.length === 0) {
      const first = catalogue.courses[0];
      pendingHoles = null;
      if (first) configure({ course: { id: first.id } });
      return;
    }
    pendingHoles = holes;
    configure({ course: { holes } });
    render();
  }

  function renderPlayers(room, you) {
    clear(playerList);
    for (const player of room.players) {
      const item = h(
        'li',
        {
          class: player.connected ? null : 'offline',
          'data-player': player.name,
          'data-player-id': player.id,
        },
        h('span', { class: 'swatch', 'aria-hidden': 'true' }),
        h('span', { class: 'player-name' }, player.name),
        player.id === room.hostId
          ? h('span', { class: 'badge host', 'data-testid': 'host-badge' }, 'Host')
          : null,
        you && player.id === you.id ? h('span', { class: 'badge' }, 'You') : null,
        player.connected ? null : h('span', { class: 'badge' }, 'Away'),
      );
      setSwatch(item.querySelector('.swatch'), player.color);
      playerList.append(item);
    }
    const seats = room.options?.maxPlayers ?? LIMITS.maxPlayers;
    const watching = room.spectators ? `, ${room.spectators} watching` : '';
    playerCount.textContent = `(${room.players.length}/${seats}${watching})`;
  }

  /**
   * A course's strip of hole pictures, which scrolls sideways and says so where they overflow.
   * @param {HTMLElement[]} pictures
   */
  function stripOf(pictures) {
    const strip = h('span', { class: 'course-strip', 'aria-hidden': 'true' }, pictures);
    showsItScrolls(strip);
    return strip;
  }

  function renderCourses(room, host) {
    const course = room.course;
    const holes = customHoles();
    clear(builtins);
    for (const c of catalogue.courses) {
      const id = `course-${c.id}`;
      const input = /** @type {HTMLInputElement} */ (
        h('input', { type: 'radio', name: 'course', id, value: c.id, 'data-course-id': c.id })
      );
      input.checked = !holes && course?.id === c.id;
      input.addEventListener('change', () => {
        pendingHoles = null;
        if (input.checked) configure({ course: { id: c.id } });
      });
      builtins.append(
        h(
          'label',
          { class: 'course-option', for: id },
          input,
          h(
            'span',
            { class: 'course-text' },
            h('strong', {}, c.name),
            h('span', { class: 'muted' }, ` · ${plural(c.holes.length, 'hole')}`),
            stripOf(
              c.holes.map((levelId) =>
                h('img', {
                  src: artworkUrl(levelId),
                  alt: '',
                  loading: 'lazy',
                  width: '48',
                  height: '36',
                }),
              ),
            ),
          ),
        ),
      );
    }
    if (catalogue.courses.length === 0 && course && course.id) {
      builtins.append(
        h('p', { class: 'muted' }, `${course.name}, ${plural(course.holes.length, 'hole')}`),
      );
    }

    const uploads = catalogue.levels.filter((level) => !level.builtin);
    // A custom course may include uploads this list has not caught up with yet (or that
    // were deleted since the host picked them: the room still plays them).
    for (const id of holes ?? []) {
      if (!uploads.some((u) => u.id === levelOf(id))) {
        const known = course?.holes.find((hole) => hole.levelId === id);
        const builtin = catalogue.levels.find((l) => l.id === id);
        uploads.push({
          id: levelOf(id),
          versionId: id,
          name: known?.name ?? builtin?.name ?? id,
          par: known?.par ?? builtin?.par ?? null,
        });
      }
    }
    uploadsEmpty.hidden = uploads.length > 0;
    clear(uploadList);
    for (const level of uploads) {
      const order = holes ? holes.findIndex((address) => levelOf(address) === level.id) : -1;
      const version = versionLabel(level);
      const button = h(
        'button',
        {
          type: 'button',
          class: 'hole-card',
          'aria-pressed': String(order >= 0),
          'data-level-id': level.id,
          'data-level-name': level.name,
          'aria-label': `${level.name}, ${parLabel(level.par, level.analysis)}${version ? `, ${version}` : ''}${order >= 0 ? `, hole ${order + 1} of the course` : ''}`,
          disabled: !host,
        },
        h('img', {
          src: artworkUrl(level.versionId ?? level.id),
          alt: '',
          loading: 'lazy',
          width: '160',
          height: '120',
        }),
        h('span', { class: 'hole-name' }, level.name),
        h(
          'span',
          { class: 'muted', 'data-testid': 'hole-par' },
          parLabel(level.par, level.analysis),
        ),
        version
          ? h(
              'span',
              { class: 'muted hole-version', 'data-testid': 'hole-version', 'aria-hidden': 'true' },
              version,
            )
          : null,
        order >= 0 ? h('span', { class: 'order', 'aria-hidden': 'true' }, String(order + 1)) : null,
      );
      button.addEventListener('click', () => toggleHole(level));
      uploadList.append(h('li', {}, button));
    }
    clear(summary);
    if (holes && holes.length) {
      const names = holes.map(
        (id) =>
          course?.holes.find((hole) => hole.levelId === id)?.name ??
          uploads.find((u) => u.id === levelOf(id))?.name ??
          id,
      );
      const clearButton = h('button', { type: 'button', disabled: !host }, 'Clear');
      clearButton.addEventListener('click', () => {
        pendingHoles = null;
        const first = catalogue.courses[0];
        if (first) configure({ course: { id: first.id } });
      });
      summary.append(
        `Custom course, ${holes.length} ${holes.length === 1 ? 'hole' : 'holes'}: ${names.join(' → ')}`,
        clearButton,
      );
    } else if (course) {
      summary.append(`Playing: ${course.name}, ${plural(course.holes.length, 'hole')}.`);
    }
  }

  /** The holes whose records are on screen (their level ids, in order). */
  let recordsShown = '';

  /**
   * Each hole of the course and its record (the best of all time), or that it has none.
   * @param {any} course  the room's course
   */
  async function renderRecords(course) {
    const holes = course?.holes ?? [];
    const key = holes.map((/** @type {any} */ hole) => hole.levelId).join(' ');
    if (key === recordsShown) return;
    recordsShown = key;
    const tables = await Promise.all(
      holes.map((/** @type {any} */ hole) => getRecords(hole.levelId)),
    );
    if (recordsShown !== key) return; // another course meanwhile
    clear(courseRecords);
    holes.forEach((/** @type {any} */ hole, i) => {
      const best = tables[i]?.allTime?.[0];
      // The analysis of the version the room plays (the list has every level's latest).
      const listed = catalogue.levels.find(
        (/** @type {any} */ l) => (l.versionId ?? l.id) === hole.levelId,
      );
      courseRecords.append(
        h(
          'li',
          { 'data-level-id': hole.levelId, 'data-record': best ? String(best.strokes) : null },
          h('span', { class: 'record-hole' }, `${i + 1}. ${hole.name}`),
          h(
            'span',
            { class: 'record-par muted', 'data-testid': 'hole-par' },
            parLabel(hole.par, listed?.analysis),
          ),
          best
            ? h(
                'span',
                { class: 'record-holder' },
                `${best.name}, ${best.strokes} ${best.strokes === 1 ? 'stroke' : 'strokes'} `,
                h(
                  'a',
                  { href: replayPath(best.replayId), target: '_blank', rel: 'noopener' },
                  'watch',
                ),
              )
            : h('span', { class: 'muted' }, 'no record yet'),
        ),
      );
    });
  }

  function renderOptions(room, host) {
    const options = room.options ?? {};
    // Do not overwrite a field the host is typing in.
    const active = document.activeElement;
    if (active !== mode) mode.value = options.mode ?? DEFAULT_OPTIONS.mode;
    if (active !== maxStrokes)
      maxStrokes.value = String(options.maxStrokes ?? DEFAULT_OPTIONS.maxStrokes);
    if (active !== timeLimit)
      timeLimit.value = String(options.holeTimeLimitS ?? DEFAULT_OPTIONS.holeTimeLimitS);
    if (active !== turnLimit)
      turnLimit.value = String(options.turnTimeLimitS ?? DEFAULT_OPTIONS.turnTimeLimitS);
    if (active !== maxPlayers) maxPlayers.value = String(options.maxPlayers ?? LIMITS.maxPlayers);
    raceRecord.checked = options.raceRecord === true;
    const policy = modePolicy(options.mode ?? DEFAULT_OPTIONS.mode);
    turnLimitField.hidden = !policy?.usesTurnTimeLimit;
    modeHelp.textContent = policy?.description ?? '';
    for (const input of [mode, maxStrokes, timeLimit, turnLimit, maxPlayers, raceRecord])
      input.disabled = !host;
  }

  function render() {
    const { you, room } = getState();
    if (!room) return;
    const host = isHost();
    code.textContent = room.code;
    shareLink.value = room.shareUrl || `${location.origin}${room.sharePath}`;
    renderPlayers(room, you);
    picker.disabled = !host;
    picker.setAttribute('aria-disabled', String(!host));
    renderCourses(room, host);
    void renderRecords(room.course);
    renderOptions(room, host);
    const hostName = room.players.find((p) => p.id === room.hostId)?.name ?? 'the host';
    start.disabled = !host || !room.course;
    start.textContent = room.phase === PHASE.FINISHED ? 'Start the course' : 'Start game';
    if (you?.role === 'spectator')
      startHint.textContent = `You are watching. ${hostName} starts the game.`;
    else if (!host) startHint.textContent = `${hostName} picks the course and starts the game.`;
    else if (!room.course) startHint.textContent = 'Pick a course first.';
    else
      startHint.textContent = `${room.players.length} ${room.players.length === 1 ? 'player' : 'players'} ready.`;
  }

  async function refreshLevels() {
    const answer = await listLevels();
    if (!answer.ok) {
      errorLine.textContent = answer.error.message;
      return;
    }
    catalogue = { courses: answer.courses, levels: answer.levels };
    recordsShown = ''; // records change as holes are played: read them again too
    render();
  }

  return {
    render,
    refreshLevels,
    /** @param {any} msg  an `announcement`: who went away, came back or left */
    announce(msg) {
      const shown = shownAnnouncement(msg, getState().you?.id ?? null);
      if (shown) announcer.show(shown);
    },
    /** Called on `options` from the server: its course replaces any pending choice. */
    confirmOptions() {
      pendingHoles = null;
      render();
    },
    /** @param {{ code: string, message: string }} error */
    showError(error) {
      pendingHoles = null;
      errorLine.textContent = error.message;
      render();
    },
    show() {
      render();
      refreshLevels();
      window.clearInterval(refreshTimer);
      refreshTimer = window.setInterval(refreshLevels, LEVELS_REFRESH_MS);
    },
    hide() {
      window.clearInterval(refreshTimer);
      announcer.clear();
    },
  };
}

/** Sets a swatch's colour through the CSSOM (the CSP allows no inline style attributes). */
export function setSwatch(el, color) {
  if (el && /^#[0-9a-f]{6}$/i.test(color ?? '')) el.style.setProperty('--swatch', color);
}
