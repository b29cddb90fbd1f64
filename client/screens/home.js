/**
 * The home screen: your name, then create a room or join one by its code. Opened from a
 * share link, the code is filled in and, when the name is known from an earlier visit,
 * the join happens at once; else typing the name and pressing Enter joins.
 */
import { byId } from '../ui/dom.js';
import { JOIN_CODE_LENGTH, LIMITS, SHARE_PATH_PREFIX, parseJoinCode } from '@shared/protocol.js';
import { checkPlayerName } from '@shared/game/player-name.js';

/** What the server's rule (shared/game/player-name.js) refuses, said to a person. */
const NAME_PROBLEMS = {
  empty: 'Enter your name first: the others will see it on your ball.',
  long: `A name may be at most ${LIMITS.nameMaxChars} characters.`,
  control: 'A name may not contain control characters.',
};

/**
 * @param {string} raw
 * @returns {{ ok: true, name: string } | { ok: false, message: string }}
 */
export function checkName(raw) {
  const checked = checkPlayerName(raw);
  return checked.ok ? checked : { ok: false, message: NAME_PROBLEMS[checked.problem] };
}

/**
 * @param {string} raw
 * @returns {{ ok: true, code: string } | { ok: false, message: string }}
 */
export function checkCode(raw) {
  if (!raw.trim())
    return { ok: false, message: 'Enter the 6-character room code, or ask for the share link.' };
  const code = parseJoinCode(raw);
  if (!code) {
    return {
      ok: false,
      message: `A room code is ${JOIN_CODE_LENGTH} letters and digits, like K7M2QX (no 0, 1, I, L, O or U).`,
    };
  }
  return { ok: true, code };
}

/**
 * What a share link names when it is not a room code (a mistyped or cut link such as
 * /join/K7M2Q0), for the home screen to say so; null for any other address.
 * @param {string} pathname  location.pathname
 * @returns {string | null}
 */
export function mistypedShareCode(pathname) {
  if (!pathname.startsWith(SHARE_PATH_PREFIX)) return null;
  let text = pathname.slice(SHARE_PATH_PREFIX.length).replace(/\/+$/, '');
  try {
    text = decodeURIComponent(text);
  } catch {
    // Left as it is: shown as text either way.
  }
  if (!text || checkCode(text).ok) return null;
  return text.slice(0, 32);
}

/**
 * What Enter in the home form does: join when a code is typed, whatever it is (a wrong
 * code is reported, never turned into a new room), else create a room.
 * @param {string} codeText  the code field as typed
 * @returns {'join' | 'create'}
 */
export function enterAction(codeText) {
  return codeText.trim() ? 'join' : 'create';
}

/**
 * @param {object} hooks
 * @param {(name: string) => void} hooks.onCreate
 * @param {(code: string, name: string) => void} hooks.onJoin
 * @param {() => string} hooks.rememberedName
 */
export function createHomeScreen({ onCreate, onJoin, rememberedName }) {
  const form = /** @type {HTMLFormElement} */ (byId('home-form'));
  const nameInput = /** @type {HTMLInputElement} */ (byId('player-name'));
  const codeInput = /** @type {HTMLInputElement} */ (byId('join-code'));
  const createButton = /** @type {HTMLButtonElement} */ (byId('create-room'));
  const joinButton = /** @type {HTMLButtonElement} */ (byId('join-button'));
  const error = byId('home-error');
  const hint = byId('home-join-hint');
  let busy = false;

  nameInput.maxLength = LIMITS.nameMaxChars;
  codeInput.maxLength = JOIN_CODE_LENGTH + 2; // room for a pasted "K7M-2QX"
  nameInput.value = rememberedName();

  codeInput.addEventListener('input', () => {
    const start = codeInput.selectionStart;
    codeInput.value = codeInput.value.toUpperCase();
    codeInput.setSelectionRange(start, start);
  });
  // Enter in either field does what the form is filled in for: with a code typed (or
  // filled in by a share link) it joins that room, else it creates one. Left to the
  // browser, Enter would press the form's first button, "Create room", and a share link
  // opened by a new player would make a new room instead of joining theirs.
  form.addEventListener('keydown', (event) => {
    if (event.key !== 'Enter' || event.isComposing) return;
    if (!(event.target instanceof HTMLInputElement)) return;
    event.preventDefault();
    if (enterAction(codeInput.value) === 'join') join();
    else create();
  });
  form.addEventListener('submit', (event) => {
    event.preventDefault();
    const submitter = /** @type {HTMLButtonElement | null} */ (
      /** @type {SubmitEvent} */ (event).submitter
    );
    if (submitter === joinButton) join();
    else if (submitter === createButton) create();
    else if (enterAction(codeInput.value) === 'join') join();
    else create();
  });

  function name() {
    const checked = checkName(nameInput.value);
    if (!checked.ok) {
      setError(checked.message);
      nameInput.focus();
      return null;
    }
    return checked.name;
  }

  function create() {
    if (busy) return;
    const n = name();
    if (n) onCreate(n);
  }

  function join() {
    if (busy) return;
    const n = name();
    if (!n) return;
    const checked = checkCode(codeInput.value);
    if (!checked.ok) {
      setError(checked.message);
      codeInput.focus();
      return;
    }
    onJoin(checked.code, n);
  }

  /** @param {string} text */
  function setError(text) {
    error.textContent = text;
  }

  return {
    /**
     * @param {{ code?: string | null, message?: string }} [options]  a code from a share link
     */
    show({ code = null, message = '' } = {}) {
      setBusy(false);
      const mistyped = code || message ? null : mistypedShareCode(location.pathname);
      setError(
        mistyped
          ? `There is no room “${mistyped}”: a room code is ${JOIN_CODE_LENGTH} letters and digits, like K7M2QX. Check the link, or type the code.`
          : message,
      );
      if (mistyped) codeInput.value = mistyped.toUpperCase().slice(0, codeInput.maxLength);
      if (code) {
        codeInput.value = code;
        hint.hidden = false;
        hint.textContent = `Joining room ${code}: type your name and press Enter or Join.`;
        joinButton.textContent = `Join ${code}`;
      } else {
        hint.hidden = true;
        joinButton.textContent = 'Join';
      }
      if (!nameInput.value) nameInput.value = rememberedName();
      (nameInput.value ? (code ? joinButton : createButton) : nameInput).focus({
        preventScroll: true,
      });
    },
    /** @param {boolean} on  while a create or join is on its way */
    setBusy,
    setError,
  };

  /** @param {boolean} on */
  function setBusy(on) {
    busy = on;
    createButton.disabled = on;
    joinButton.disabled = on;
  }
}
