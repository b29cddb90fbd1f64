/**
 * Whose ball a zoomed course follows (course/camera.js), as a pure function: your own while
 * it rolls; else the shot begun last of those rolling, so that you watch someone else's
 * shot; else your own ball at rest, while you still have the hole to play (aiming from it);
 * else nobody, and the view stays where it is (you have holed out, or you only watch).
 */

/**
 * @param {object} state
 * @param {string | null} state.mine        your player id (null: a spectator)
 * @param {boolean} state.minePlaying       whether your ball is still in play on this hole
 * @param {Iterable<{ id: string, startMs: number }>} state.rolling  the balls rolling now,
 *   with when their shot began
 * @returns {string | null}  the player id of the ball to follow
 */
export function followedBall({ mine, minePlaying, rolling }) {
  let latest = /** @type {{ id: string, startMs: number } | null} */ (null);
  for (const ball of rolling) {
    if (ball.id === mine) return mine;
    if (!latest || ball.startMs > latest.startMs) latest = ball;
  }
  if (latest) return latest.id;
  return mine !== null && minePlaying ? mine : null;
}
