/**
 * The built-in courses as files: LEVELS_DIR holds one folder per course with a `course.json`
 * (`{ id?, name?, holes: [file | { file, par?, name? }] }`) and its holes' SVG files. This
 * module reads that layout and names every hole with its level id, `<course>-<file>` (both
 * slugged): the one rule for built-in ids, which the catalog plays and tools look levels up
 * by. Nothing here checks a level; a folder without a course.json is not a course.
 */
import { readdir, readFile } from 'node:fs/promises';
import { basename, join } from 'node:path';

/**
 * A file or course name as an id: lower case letters, digits and dashes.
 * @param {string} text
 */
export function slug(text) {
  return text
    .toLowerCase()
    .replace(/\.svg$/, '')
    .replace(/[^a-z0-9]+/g, '-')
    .replace(/^-+|-+$/g, '')
    .slice(0, 40);
}

/**
 * @typedef {object} BuiltinHoleFile
 * @property {string} id      the level id
 * @property {string} path    its SVG file
 * @property {string} fileName as course.json names it
 * @property {any} hole       its course.json entry (par, name)
 *
 * @typedef {{ id: string, name: string, dir: string, holes: BuiltinHoleFile[] }} BuiltinCourse
 */

/**
 * Every course of `levelsDir`, folders in name order, holes in course.json order.
 * @param {string} levelsDir
 * @param {{ warn?: Function, error?: Function }} [log]
 * @returns {Promise<BuiltinCourse[]>}  none when the folder cannot be read (logged)
 */
export async function builtinCourses(levelsDir, log) {
  let dirs;
  try {
    dirs = (await readdir(levelsDir, { withFileTypes: true }))
      .filter((d) => d.isDirectory())
      .map((d) => d.name)
      .sort();
  } catch (err) {
    log?.warn?.({ event: 'builtin_missing', levelsDir, err: String(err) }, 'no built-in levels');
    return [];
  }
  const courses = [];
  for (const dir of dirs) {
    const file = join(levelsDir, dir, 'course.json');
    let course;
    try {
      course = JSON.parse(await readFile(file, 'utf8'));
    } catch (err) {
      if (/** @type {any} */ (err).code !== 'ENOENT') {
        log?.error?.({ event: 'course_invalid', file, err: String(err) }, 'course.json unreadable');
      }
      continue;
    }
    const id = slug(typeof course.id === 'string' ? course.id : dir);
    const list = Array.isArray(course.holes) ? course.holes : [];
    /** @type {BuiltinHoleFile[]} */
    const holes = [];
    for (const [i, hole] of list.entries()) {
      const fileName = typeof hole === 'string' ? hole : (hole?.file ?? hole?.svg ?? hole?.path);
      if (typeof fileName !== 'string') {
        log?.error?.({ event: 'course_invalid', file, hole: i }, 'course.json hole without a file');
        continue;
      }
      holes.push({
        id: `${id}-${slug(basename(fileName))}`,
        path: join(levelsDir, dir, fileName),
        fileName,
        hole,
      });
    }
    courses.push({ id, name: typeof course.name === 'string' ? course.name : dir, dir, holes });
  }
  return courses;
}
