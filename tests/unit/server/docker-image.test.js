/**
 * The Docker image holds every file the server serves or reads at run time: the Dockerfile
 * copies it, and .dockerignore does not keep it out of the build context. (No Docker daemon
 * is needed: the rules are read the way `docker build` reads them.)
 */
import { readFileSync, existsSync } from 'node:fs';

const root = new URL('../../../', import.meta.url);
const read = (path) => readFileSync(new URL(path, root), 'utf8');

/** Files the running server opens from its install (server/http/*.js, server/levels/*.js). */
const RUNTIME_FILES = [
  'server/index.js',
  'server/levels/level-worker.js',
  'server/http/help.css',
  'client/index.html',
  'client/css/base.css',
  'shared/protocol.js',
  'shaders/cloth-accel.frag',
  'levels/classic/course.json',
  'levels/template.svg',
  'docs/levels.md',
  'package.json',
];

/**
 * .dockerignore as docker reads it: the last pattern that matches a path (or a folder
 * above it) decides; `!` re-includes.
 * @param {string} text
 */
function ignoreRules(text) {
  const rules = text
    .split('\n')
    .map((line) => line.trim())
    .filter((line) => line && !line.startsWith('#'))
    .map((line) => {
      const negated = line.startsWith('!');
      const pattern = (negated ? line.slice(1) : line).replace(/^\/+|\/+$/g, '');
      const source = pattern
        .split('**')
        .map((part) =>
          part
            .replace(/[.+^${}()|[\]\\]/g, '\\$&')
            .replace(/\*/g, '[^/]*')
            .replace(/\?/g, '[^/]'),
        )
        .join('.*');
      return { negated, regex: new RegExp(`^${source}(/.*)?$`) };
    });
  return (/** @type {string} */ path) => {
    let excluded = false;
    for (const rule of rules) if (rule.regex.test(path)) excluded = !rule.negated;
    return excluded;
  };
}

test('every file the server needs at run time is copied into the image', () => {
  const dockerfile = read('Dockerfile');
  const copied = [...dockerfile.matchAll(/^COPY\s+(.+)$/gm)].flatMap((m) => {
    const args = m[1]
      .trim()
      .split(/\s+/)
      .filter((a) => !a.startsWith('--'));
    return args.slice(0, -1);
  });
  const excluded = ignoreRules(read('.dockerignore'));
  for (const file of RUNTIME_FILES) {
    expect([file, existsSync(new URL(file, root))]).toEqual([file, true]);
    const copiedBy = copied.find(
      (src) => file === src || file.startsWith(`${src.replace(/\/$/, '')}/`),
    );
    expect([file, copiedBy !== undefined]).toEqual([file, true]);
    expect([file, excluded(file)]).toEqual([file, false]);
  }
  // What the image must not hold.
  for (const path of [
    'tests/unit/config.test.js',
    'docs/hosting.md',
    'node_modules/x',
    'data/levels',
  ]) {
    expect([path, excluded(path)]).toEqual([path, true]);
  }
});
