/**
 * Simultaneous: every player shoots whenever their own ball is at rest. The mode has no
 * state of its own; every hook is empty.
 * @type {import('./index.js').ModePolicy}
 */
export const simultaneous = Object.freeze({
  name: 'simultaneous',
  label: 'Simultaneous',
  description: 'Everyone shoots whenever their own ball rests.',
  usesTurnTimeLimit: false,
  shotRefusal: () => null,
  view: () => null,
  holeStarting() {},
  holeStarted() {},
  shotStarted() {},
  shotEnded() {},
  playerReady() {},
  playerAway() {},
  playerGone() {},
  timeUp() {},
  holeEnded() {},
  timer: () => false,
});
