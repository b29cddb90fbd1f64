/**
 * The HUD's "Whole hole" switch: where the hole needs zoom (the ball would be drawn under
 * MIN_BALL_PX across), it shows the whole hole instead of the zoomed view that follows the
 * ball, and back. A toggle button (`aria-pressed` true while the whole hole is shown) whose
 * name stays the same whichever way it is set, as a switch's should; the icon shows the
 * state to the eye. It is hidden where the hole needs no zoom; the choice lasts across holes.
 */

/**
 * @param {HTMLButtonElement} button
 * @param {(wholeHole: boolean) => void} onChange
 */
export function createZoomToggle(button, onChange) {
  let wholeHole = false;
  const render = () => {
    button.setAttribute('aria-pressed', String(wholeHole));
    button.title = wholeHole
      ? 'The whole hole is shown: press to follow the ball'
      : 'Following the ball: press to see the whole hole';
  };
  const onClick = () => {
    wholeHole = !wholeHole;
    render();
    onChange(wholeHole);
  };
  button.addEventListener('click', onClick);
  render();
  return {
    /** Whether the player asked for the whole hole. */
    get wholeHole() {
      return wholeHole;
    },
    /**
     * Shows the switch only where the hole on screen needs zoom.
     * @param {boolean} needed
     */
    setNeeded(needed) {
      if (button.hidden === needed) button.hidden = !needed;
    },
    dispose() {
      button.removeEventListener('click', onClick);
    },
  };
}
