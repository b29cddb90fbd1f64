/**
 * The mute switch: a toggle button (`aria-pressed` true while muted) whose name, "Mute", stays
 * the same whichever way it is set, as a switch's should; the icon shows the state to the eye.
 * The state itself is the page's sound's (client/audio/audio.js), remembered across reloads.
 */

/**
 * @param {HTMLButtonElement} button
 * @param {import('../audio/audio.js').Audio} audio
 * @returns {() => void}  unbinds
 */
export function bindMuteButton(button, audio) {
  const render = (/** @type {boolean} */ muted) => {
    button.setAttribute('aria-pressed', String(muted));
    button.title = muted ? 'Sound is off' : 'Sound is on';
  };
  const onClick = () => audio.setMuted(!audio.muted);
  button.addEventListener('click', onClick);
  const off = audio.onChange(render);
  render(audio.muted);
  return () => {
    button.removeEventListener('click', onClick);
    off();
  };
}
