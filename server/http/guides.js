/**
 * What a level designer on a hosted server needs without a copy of the repository:
 *   GET /levels/template.svg  the template to start from, as a download
 *   GET /help/levels          the guide (docs/levels.md), rendered to HTML
 *   GET /help/levels.md       the guide's Markdown source
 *   GET /help/help.css        the style of the server's own pages
 * Both files are read and the guide rendered once, at start. Neither is a level upload:
 * they are files of the install, and the template is served under the same sandboxing CSP
 * as uploaded artwork all the same.
 */
import express from 'express';
import { readFileSync } from 'node:fs';
import { renderMarkdown, escapeHtml } from './markdown.js';
import { SVG_CSP } from './levels-api.js';
import { API_ERROR } from '../../shared/protocol.js';
import { sendApiError } from './http-status.js';

export const TEMPLATE_PATH = '/levels/template.svg';
export const GUIDE_PATH = '/help/levels';

/**
 * @param {string} path
 * @param {any} [logger]
 */
function readOptional(path, logger) {
  try {
    return readFileSync(path);
  } catch (err) {
    logger?.warn({ event: 'guide_missing', path, err: String(err) }, 'file for /help missing');
    return null;
  }
}

/**
 * A page of the server's own (the guide, "not found"): the game's colours, no script.
 * @param {{ title: string, bar: string, body: string }} parts  bar and body are HTML
 */
export function serverPage({ title, bar, body }) {
  return `<!doctype html>
<html lang="en">
  <head>
    <meta charset="utf-8" />
    <meta name="viewport" content="width=device-width, initial-scale=1" />
    <meta name="color-scheme" content="dark" />
    <title>${escapeHtml(title)}</title>
    <link rel="icon" href="/favicon.svg" type="image/svg+xml" />
    <link rel="stylesheet" href="/css/base.css" />
    <link rel="stylesheet" href="/help/help.css" />
  </head>
  <body>
    <main class="page">
      <nav class="page-bar" aria-label="Flagstick">${bar}</nav>
${body}
    </main>
  </body>
</html>
`;
}

/**
 * @param {{ root: string, logger?: any }} deps  root: the install (with levels/ and docs/)
 */
export function guides({ root, logger }) {
  const router = express.Router();
  const template = readOptional(`${root}levels/template.svg`, logger);
  const guide = readOptional(`${root}docs/levels.md`, logger)?.toString('utf8') ?? null;
  const css = readFileSync(new URL('./help.css', import.meta.url));
  const html =
    guide === null
      ? null
      : serverPage({
          title: 'Making holes for Flagstick',
          bar: `<a href="/">← Flagstick</a>
        <a href="${TEMPLATE_PATH}" download>Download the template</a>
        <p>Check a hole on this server by uploading it: the upload screen lists every problem, with
        how to fix it. Or run <code>node tools/level-check.js</code> from a copy of Flagstick.</p>`,
          body: renderMarkdown(guide, {
            // The guide's relative links name files of the repository: the template is here.
            mapLink: (href) => (/(^|\/)levels\/template\.svg$/.test(href) ? TEMPLATE_PATH : null),
          }),
        });

  const missing = (/** @type {import('express').Response} */ res, what) =>
    sendApiError(res, API_ERROR.NOT_FOUND, `${what} is not installed on this server`);

  router.get(TEMPLATE_PATH, (_req, res) => {
    if (!template) return missing(res, 'the level template');
    res.setHeader('Content-Type', 'image/svg+xml; charset=utf-8');
    res.setHeader('Content-Disposition', 'attachment; filename="flagstick-template.svg"');
    res.setHeader('Content-Security-Policy', SVG_CSP);
    res.setHeader('Cache-Control', 'no-cache');
    res.send(template);
  });
  router.get(GUIDE_PATH, (_req, res) => {
    if (html === null) return missing(res, 'the level guide');
    res.setHeader('Cache-Control', 'no-cache');
    res.type('text/html; charset=utf-8').send(html);
  });
  router.get(`${GUIDE_PATH}.md`, (_req, res) => {
    if (guide === null) return missing(res, 'the level guide');
    res.setHeader('Cache-Control', 'no-cache');
    res.type('text/markdown; charset=utf-8').send(guide);
  });
  router.get('/help/help.css', (_req, res) => {
    res.setHeader('Cache-Control', 'no-cache');
    res.type('text/css; charset=utf-8').send(css);
  });
  return router;
}
