/**
 * End to end: the built-in Classic course in the browser. The lobby offers it by default,
 * its first hole draws the sanitized artwork with the physics walls on top, and a real
 * drag holes out. Also takes the README's picture of a built-in hole.
 */
import {
  test,
  expect,
  createRoom,
  dragShot,
  holeInOne,
  saveScreenshot,
} from './client-fixtures.js';

const FIRST_HOLE = '../../../levels/classic/01-first-putt.svg';

test('the Classic course is the default, draws its first hole and is played by a drag', async ({
  page,
  baseURL,
  consoleErrors,
}) => {
  await page.setViewportSize({ width: 1000, height: 650 });
  await createRoom(page, 'Ada');
  const classic = page.getByTestId('course-picker').locator('input[data-course-id="classic"]');
  await expect(classic).toBeChecked();
  await page.getByTestId('start-game').click();

  const course = page.getByTestId('course');
  await expect(course).toBeVisible();
  await expect(page.getByTestId('hole-number')).toHaveText(/^Hole 1\/9 · First Putt/);
  await expect(page.getByTestId('stroke-count')).toHaveText('0');
  await expect(page.getByTestId('ball')).toHaveAttribute('data-player', 'Ada');
  // The banner carries the hole number and the course's name (its label is what is printed).
  await expect(page.getByTestId('flag-canvas')).toHaveAttribute('aria-label', 'Hole 1, Classic', {
    timeout: 20_000,
  });

  // The walls on screen are the server's physics segments for this hole, one subpath each.
  const geometry = await (await fetch(`${baseURL}/api/levels/classic-01-first-putt`)).json();
  const segments = geometry.walls.reduce((n, wall) => n + wall.segments.length, 0);
  const wallPath = (await course.locator('.wall').getAttribute('d')) ?? '';
  expect(wallPath.split('M').length - 1).toBe(segments);
  // The artwork is the sanitized SVG, and it loaded.
  const art = course.locator('image');
  await expect.poll(() => art.evaluate((img) => img.getAttribute('href'))).toMatch(/\/svg$/);

  await saveScreenshot(page, 'game-classic');
  await dragShot(page, holeInOne(FIRST_HOLE));
  await expect(page.getByTestId('stroke-count')).toHaveText('1');
  await expect(page.locator('[data-testid="toast"].hole-result')).toContainText('Ada: Hole in one');
  // The course goes on to its second hole.
  await expect(page.getByTestId('hole-number')).toHaveText(/^Hole 2\/9 · Dogleg/);
  await expect(page.getByTestId('flag-canvas')).toHaveAttribute('aria-label', 'Hole 2, Classic');
  expect(consoleErrors).toEqual([]);
});
