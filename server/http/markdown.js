/**
 * Markdown to HTML for the guides the server shows (docs/levels.md at /help/levels), safe by
 * construction: every character of the source is escaped, and only the markup made here is
 * HTML. The subset is what the docs use (CommonMark-like, GitHub's heading anchors): ATX
 * headings, paragraphs, bullet and numbered lists with indented continuation lines, fenced
 * code, pipe tables, and inline code, **strong**, *emphasis* and [links](href).
 *
 * Links keep in-page anchors (#id) and absolute http(s) URLs; `mapLink` may turn a relative
 * one into a path this server serves; any other link becomes its plain text, so a page can
 * never point at a file the server does not have, or at a javascript: URL.
 */

/** @param {string} text */
export function escapeHtml(text) {
  return text
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;')
    .replace(/'/g, '&#39;');
}

/**
 * GitHub's anchor for a heading: lower case, punctuation dropped, spaces to dashes.
 * @param {string} text  the heading's source text
 */
export function headingId(text) {
  return text
    .replace(/[`*_]/g, '')
    .replace(/\[([^\]]*)\]\([^)]*\)/g, '$1')
    .trim()
    .toLowerCase()
    .replace(/[^\p{L}\p{N}\s-]/gu, '')
    .replace(/\s/g, '-');
}

/**
 * @param {string} text  one line (or paragraph) of source
 * @param {(href: string) => string | null} mapLink
 */
function inline(text, mapLink) {
  // Code spans first: their content is literal. Placeholders keep it out of the rest.
  /** @type {string[]} */
  const codes = [];
  let out = text.replace(/(`+)([\s\S]*?[^`])\1(?!`)/g, (_m, _ticks, code) => {
    codes.push(
      `<code>${escapeHtml(code.trim() === '' ? code : code.replace(/^ (.*) $/, '$1'))}</code>`,
    );
    return `\uE000${codes.length - 1}\uE000`;
  });
  /** @type {string[]} */
  const links = [];
  // The target may hold one level of balanced parentheses, as GitHub's does.
  out = out.replace(/\[([^\]]+)\]\(((?:[^()\s]|\([^()\s]*\))+)\)/g, (_m, label, href) => {
    const target = linkTarget(href, mapLink);
    const body = emphasis(escapeHtml(label));
    links.push(
      target === null
        ? body
        : `<a href="${escapeHtml(target)}"${/^https?:/.test(target) ? ' rel="noopener noreferrer"' : ''}>${body}</a>`,
    );
    return `\uE001${links.length - 1}\uE001`;
  });
  out = emphasis(escapeHtml(out));
  out = out.replace(/\uE001(\d+)\uE001/g, (_m, i) => links[Number(i)]);
  return out.replace(/\uE000(\d+)\uE000/g, (_m, i) => codes[Number(i)]);
}

/** @param {string} html  escaped text */
function emphasis(html) {
  return html
    .replace(/\*\*(?=\S)([\s\S]*?\S)\*\*/g, '<strong>$1</strong>')
    .replace(/(^|[^\w*])\*(?=\S)([^*]*?\S)\*(?![\w*])/g, '$1<em>$2</em>')
    .replace(/(^|[^\w])_(?=\S)([^_]*?\S)_(?!\w)/g, '$1<em>$2</em>');
}

/**
 * @param {string} href
 * @param {(href: string) => string | null} mapLink
 * @returns {string | null}
 */
function linkTarget(href, mapLink) {
  if (href.startsWith('#')) return href;
  if (/^https?:\/\//i.test(href)) return href;
  if (/^[a-z][a-z0-9+.-]*:/i.test(href)) return null; // javascript:, data:, file:, ...
  return mapLink(href);
}

/**
 * @param {string} line
 * @returns {string[]}  the cells of a pipe-table row
 */
function cells(line) {
  const inner = line.trim().replace(/^\|/, '').replace(/\|$/, '');
  const out = [];
  let cell = '';
  let inCode = false;
  for (let i = 0; i < inner.length; i += 1) {
    const c = inner[i];
    if (c === '`') inCode = !inCode;
    if (c === '\\' && inner[i + 1] === '|') {
      cell += '|';
      i += 1;
    } else if (c === '|' && !inCode) {
      out.push(cell.trim());
      cell = '';
    } else cell += c;
  }
  out.push(cell.trim());
  return out;
}

const FENCE = /^(\s*)(```|~~~)\s*([\w-]*)\s*$/;
const HEADING = /^(#{1,6})\s+(.*?)\s*#*\s*$/;
const ITEM = /^(\s*)([-*+]|\d{1,9}[.)])\s+(.*)$/;
const TABLE_RULE = /^\s*\|?\s*:?-+:?\s*(\|\s*:?-+:?\s*)*\|?\s*$/;

/**
 * @param {string} source  Markdown
 * @param {{ mapLink?: (href: string) => string | null }} [options]
 * @returns {string}  HTML (a fragment: the body's content)
 */
export function renderMarkdown(source, { mapLink = () => null } = {}) {
  // The two private-use characters mark code spans and links while a line is formatted.
  const lines = source
    .replace(/[\uE000\uE001]/g, '')
    .replace(/\r\n?/g, '\n')
    .split('\n');
  const html = [];
  let i = 0;
  const blank = (/** @type {string | undefined} */ line) => line === undefined || !line.trim();
  const startsBlock = (/** @type {string} */ line) =>
    HEADING.test(line) || FENCE.test(line) || ITEM.test(line) || line.trim().startsWith('|');

  while (i < lines.length) {
    const line = lines[i];
    if (blank(line)) {
      i += 1;
      continue;
    }
    const fence = FENCE.exec(line);
    if (fence) {
      const body = [];
      i += 1;
      while (i < lines.length && !new RegExp(`^\\s*${fence[2]}\\s*$`).test(lines[i])) {
        body.push(lines[i]);
        i += 1;
      }
      i += 1;
      const lang = fence[3] ? ` class="language-${escapeHtml(fence[3])}"` : '';
      html.push(`<pre><code${lang}>${escapeHtml(body.join('\n'))}</code></pre>`);
      continue;
    }
    const heading = HEADING.exec(line);
    if (heading) {
      const level = heading[1].length;
      html.push(
        `<h${level} id="${escapeHtml(headingId(heading[2]))}">${inline(heading[2], mapLink)}</h${level}>`,
      );
      i += 1;
      continue;
    }
    if (line.trim().startsWith('|') && TABLE_RULE.test(lines[i + 1] ?? '')) {
      const head = cells(line);
      i += 2;
      const rows = [];
      while (i < lines.length && lines[i].trim().startsWith('|')) rows.push(cells(lines[i++]));
      html.push(
        '<div class="table-wrap"><table><thead><tr>' +
          head.map((c) => `<th>${inline(c, mapLink)}</th>`).join('') +
          '</tr></thead><tbody>' +
          rows
            .map((r) => `<tr>${r.map((c) => `<td>${inline(c, mapLink)}</td>`).join('')}</tr>`)
            .join('') +
          '</tbody></table></div>',
      );
      continue;
    }
    const item = ITEM.exec(line);
    if (item) {
      const ordered = /\d/.test(item[2]);
      const indent = item[1].length;
      const items = [];
      while (i < lines.length) {
        const m = ITEM.exec(lines[i]);
        if (!m || m[1].length !== indent || /\d/.test(m[2]) !== ordered) break;
        const text = [m[3]];
        i += 1;
        // Continuation lines: indented further than the marker, until a blank line or a block.
        while (
          i < lines.length &&
          !blank(lines[i]) &&
          !ITEM.exec(lines[i]) &&
          /^\s+/.test(lines[i])
        ) {
          text.push(lines[i].trim());
          i += 1;
        }
        items.push(`<li>${inline(text.join(' '), mapLink)}</li>`);
        if (blank(lines[i]) && ITEM.exec(lines[i + 1] ?? '')?.[1].length === indent) i += 1;
      }
      const start = ordered ? Number.parseInt(item[2], 10) : 1;
      const tag = ordered ? 'ol' : 'ul';
      html.push(
        `<${tag}${ordered && start !== 1 ? ` start="${start}"` : ''}>${items.join('')}</${tag}>`,
      );
      continue;
    }
    const paragraph = [line.trim()];
    i += 1;
    while (i < lines.length && !blank(lines[i]) && !startsBlock(lines[i])) {
      paragraph.push(lines[i].trim());
      i += 1;
    }
    html.push(`<p>${inline(paragraph.join(' '), mapLink)}</p>`);
  }
  return html.join('\n');
}
