/**
 * The upload screen: a hole file, chosen or dropped, is checked right here with the same
 * loader the server runs (shared/level, on the browser's DOMParser), previewed through
 * the same allowlist sanitizer, and each problem is listed and marked next to the element
 * it names. A file without errors is uploaded at once (POST /api/levels); the server's
 * word is final, and its error, if any, is shown the same way.
 *
 * The designer's loop: "Check only…" sends the next file to the server's check without
 * publishing it (`?check=1`), and "Publish it" then uploads those same bytes. An upload's
 * edit token is kept in this browser (client/net/edit-tokens.js), and "Your holes" lists the
 * holes it can edit: "Replace…" sends the next file as the hole's new version (PUT), and
 * "Delete" removes it after asking. A browser without a hole's token shows no such controls.
 *
 * Nothing from the file is ever inserted as HTML: the preview is the sanitizer's output
 * parsed as XML (an inert document: no script runs, nothing is fetched) and imported
 * node by node; every message is a text node.
 */
import { h, s, clear, byId, SVG_NS } from '../ui/dom.js';
import { isSvg } from '@shared/level/dom.js';
import { LIMITS as LEVEL_LIMITS } from '@shared/level/limits.js';
import { uploadLevel, replaceLevel, deleteLevel, listLevels, artworkUrl } from '../net/api.js';
import { analyse, analysisPanel } from '../analysis/analysis-view.js';
import { createConfirm } from '../ui/confirm.js';
import { versionLabel } from '../ui/level-label.js';

/** Style properties that change where a shape is or how big it is (text, mostly). */
const GEOMETRY_PROPERTIES = new Set([
  'display',
  'font-size',
  'font-family',
  'font-weight',
  'font-style',
  'font-stretch',
  'letter-spacing',
  'word-spacing',
  'text-anchor',
  'dominant-baseline',
  'writing-mode',
]);

/** Prefix of the ids in the preview's measuring copy of the artwork. */
const MEASURE_ID_PREFIX = 'measure-';

/** The loader's raw-size limit, checked before reading a huge file into memory. */
const MAX_BYTES = LEVEL_LIMITS.maxBytes;

/**
 * @typedef {{ code: string, message: string, element: string | null }} Problem
 * @typedef {(style: string) => [string, string][]} ReadStyle  a style attribute's declarations
 */

/**
 * What the next file chosen or dropped is for: an upload, a check that publishes nothing, or
 * a new version of one of this browser's holes.
 * @typedef {{ kind: 'upload' } | { kind: 'check' } | { kind: 'replace', id: string, name: string }} Intent
 */

/**
 * @param {object} hooks
 * @param {(level: { id: string, name: string }) => void} hooks.onUploaded  a hole was
 *   uploaded, replaced or deleted: the lists of levels are out of date
 * @param {() => void} hooks.onFile  a file was chosen: the screen must be showing
 * @param {ReturnType<typeof import('../net/edit-tokens.js').createEditTokens>} hooks.editTokens
 */
export function createUploadScreen({ onUploaded, onFile, editTokens }) {
  const input = /** @type {HTMLInputElement} */ (byId('upload-input'));
  const dropZone = byId('drop-zone');
  const screen = byId('screen-upload');
  const stage = byId('preview-stage');
  const list = byId('upload-problems');
  const status = byId('upload-status');
  const done = byId('upload-done');
  const checkOnly = byId('upload-check-only');
  const checkedRow = byId('upload-checked');
  const publish = byId('upload-publish');
  const myHoles = byId('my-holes');
  const mineList = byId('my-holes-list');
  const confirmText = byId('delete-confirm-text');
  let generation = 0;
  /** @type {Intent} */
  let intent = { kind: 'upload' };
  /** The bytes the server last checked without publishing, and the file's name. */
  let checked =
    /** @type {{ bytes: Uint8Array, fileName: string, markers: Map<string, any> } | null} */ (null);
  /** What "Your holes" shows now (ids, versions, names), so an unchanged list is not redrawn. */
  let mineShown = '';
  /** The hole "Delete" asked about. */
  let deleting = /** @type {{ id: string, name: string } | null} */ (null);
  const confirmDelete = createConfirm({
    dialog: byId('delete-confirm'),
    confirmButton: /** @type {HTMLButtonElement} */ (byId('delete-confirm-yes')),
    cancelButton: /** @type {HTMLButtonElement} */ (byId('delete-confirm-no')),
    onConfirm: () => {
      if (deleting) void remove(deleting);
    },
  });
  /** The blob: URL of the preview picture, revoked when replaced. */
  let previewUrl = '';
  /** The blob: URL of the analysis's heatmap, revoked when replaced. */
  let heatmapUrl = '';
  const analysisBox = byId('upload-analysis');
  /** @type {Promise<any> | null} */
  let levelModule = null;

  // Loaded on first use, so the other screens never pay for the level loader.
  function loadLevelModule() {
    levelModule ??= Promise.all([
      import('@shared/level/index.js'),
      import('@shared/level/xml-dom.js'),
      import('@shared/level/css.js'),
    ]).then(([level, xml, css]) => ({
      ...level,
      parseXml: xml.parseXml,
      /** @type {ReadStyle} */
      readStyle: (style) => {
        const read = css.sanitizeDeclarationList(style);
        return 'declarations' in read ? read.declarations : [];
      },
    }));
    return levelModule;
  }

  input.addEventListener('change', () => {
    const file = input.files?.[0];
    if (file) check(file);
  });
  // The picker closed without a file: what it was opened for is off.
  input.addEventListener('cancel', () => {
    intent = { kind: 'upload' };
    setStatus('');
  });

  /**
   * Opens the file picker for `next`.
   * @param {Intent} next
   * @param {string} prompt  what the status line says meanwhile
   */
  function choose(next, prompt) {
    intent = next;
    setStatus(prompt);
    input.value = '';
    input.click();
  }

  checkOnly.addEventListener('click', () =>
    choose({ kind: 'check' }, 'Choose the file to check; nothing will be published.'),
  );
  publish.addEventListener('click', () => {
    if (!checked) return;
    const { bytes, fileName, markers } = checked;
    checkedRow.hidden = true;
    void send(bytes, { kind: 'upload' }, { fileName, markers, level: null, mine: ++generation });
  });

  // Dropping works anywhere on the screen; the zone lights up while a file is over it.
  let dragDepth = 0;
  screen.addEventListener('dragenter', (event) => {
    if (!hasFiles(event)) return;
    event.preventDefault();
    dragDepth++;
    dropZone.classList.add('dragging');
  });
  screen.addEventListener('dragover', (event) => {
    if (!hasFiles(event)) return;
    event.preventDefault();
    if (event.dataTransfer) event.dataTransfer.dropEffect = 'copy';
  });
  screen.addEventListener('dragleave', () => {
    dragDepth = Math.max(0, dragDepth - 1);
    if (dragDepth === 0) dropZone.classList.remove('dragging');
  });
  screen.addEventListener('drop', (event) => {
    event.preventDefault();
    dragDepth = 0;
    dropZone.classList.remove('dragging');
    const file = event.dataTransfer?.files?.[0];
    if (file) check(file);
  });

  /** @param {DragEvent} event */
  function hasFiles(event) {
    return [...(event.dataTransfer?.types ?? [])].includes('Files');
  }

  /** @param {string} text @param {'ok' | 'bad' | ''} [kind] */
  function setStatus(text, kind = '') {
    status.textContent = text;
    status.className = `upload-status ${kind}`;
  }

  /**
   * Checks a file, previews it, and uploads it when it has no errors.
   * @param {File} file
   */
  async function check(file) {
    const mine = ++generation;
    const purpose = intent;
    intent = { kind: 'upload' };
    onFile();
    done.hidden = true;
    checkedRow.hidden = true;
    checked = null;
    clear(list);
    clear(stage);
    clearAnalysis();
    if (file.size > MAX_BYTES) {
      const kib = Math.ceil(file.size / 1024);
      showProblems(
        [
          {
            code: 'FILE_TOO_LARGE',
            message: `${file.name} is ${kib} KiB; a hole may be at most 512 KiB. Fix: remove embedded images (File > Clean Up Document) or save as Optimized SVG.`,
            element: null,
          },
        ],
        [],
      );
      setStatus('This file is too large to be a hole.', 'bad');
      return;
    }
    setStatus(`Checking ${file.name}…`);
    let bytes;
    try {
      bytes = new Uint8Array(await file.arrayBuffer());
    } catch (err) {
      setStatus(`Could not read ${file.name}: ${err.message}`, 'bad');
      return;
    }
    const { loadLevel, sanitizeSvg, parseXml, readStyle } = await loadLevelModule();
    if (mine !== generation) return;
    const level = loadLevel(bytes, { parseXml, fileName: file.name });
    let text = null;
    try {
      text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
    } catch {
      // Not UTF-8: the loader has said so; there is nothing to preview.
    }
    let markers = new Map();
    if (text !== null) {
      let safe = null;
      try {
        safe = sanitizeSvg(text, { parseXml });
      } catch {
        // Unparseable XML: the loader reported it; no preview.
      }
      if (safe) markers = drawPreview(safe, level, parseXml, readStyle);
    }
    showProblems(level.errors ?? [], level.warnings ?? [], markers);
    void showAnalysis(level, mine);
    if (!level.ok) {
      const n = level.errors.length;
      setStatus(
        `${n} ${n === 1 ? 'problem' : 'problems'} to fix in ${file.name}. Fix them in Inkscape, save, and drop the file again.`,
        'bad',
      );
      return;
    }
    await send(bytes, purpose, { fileName: file.name, markers, level, mine });
  }

  /**
   * Plays the hole in a worker (the hole analysis, as the server and level-check play it) and
   * shows what it found, with the heatmap; nothing for a hole too broken to play.
   * @param {any} level  loadLevel's output
   * @param {number} mine  the check's generation
   */
  async function showAnalysis(level, mine) {
    clearAnalysis();
    if (!level.ok && !(level.errors ?? []).some((e) => e.code === 'CUP_UNREACHABLE')) return;
    analysisBox.append(
      h(
        'p',
        { class: 'muted', 'data-testid': 'analysis-running' },
        'Playing the hole to analyse it…',
      ),
    );
    let result;
    try {
      result = await analyse(level);
    } catch (err) {
      if (mine !== generation) return;
      clearAnalysis();
      analysisBox.append(
        h(
          'p',
          { class: 'form-error' },
          `The analysis failed here: ${/** @type {Error} */ (err).message}`,
        ),
      );
      return;
    }
    if (mine !== generation) return;
    clearAnalysis();
    if (!result.analysis) return;
    if (result.heatmap) {
      heatmapUrl = URL.createObjectURL(new Blob([result.heatmap], { type: 'image/svg+xml' }));
    }
    analysisBox.append(analysisPanel(result.analysis, heatmapUrl || null));
  }

  function clearAnalysis() {
    clear(analysisBox);
    if (heatmapUrl) URL.revokeObjectURL(heatmapUrl);
    heatmapUrl = '';
  }

  /**
   * Sends a file that passed the local check to the server: as an upload, a check that
   * publishes nothing, or a hole's new version; and shows the server's word on it.
   * @param {Uint8Array} bytes
   * @param {Intent} purpose
   * @param {{ fileName: string, markers: Map<string, any>, level: any, mine: number }} context
   */
  async function send(bytes, purpose, { fileName, markers, level, mine }) {
    const shownName = level?.name || fileName;
    const token = purpose.kind === 'replace' ? editTokens.get(purpose.id) : null;
    if (purpose.kind === 'replace' && token === null) {
      setStatus(`This browser can no longer edit “${purpose.name}”.`, 'bad');
      return;
    }
    setStatus(
      purpose.kind === 'check'
        ? `${shownName} looks good here. Checking it on the server…`
        : purpose.kind === 'replace'
          ? `${shownName} looks good. Replacing “${purpose.name}”…`
          : `${shownName} looks good. Uploading…`,
    );
    const answer =
      purpose.kind === 'check'
        ? await uploadLevel(bytes, { check: true })
        : purpose.kind === 'replace'
          ? await replaceLevel(purpose.id, /** @type {string} */ (token), bytes)
          : await uploadLevel(bytes);
    if (mine !== generation) return;
    // The server's loader has the last word: its problems replace the ones found here.
    if (!answer.ok) {
      const err = answer.error;
      const errors = answer.errors?.length ? answer.errors : [err];
      showProblems(errors, answer.warnings ?? level?.warnings ?? [], markers);
      setStatus(`The server did not accept it: ${err.message}`, 'bad');
      return;
    }
    const answered = answer.level;
    showProblems([], answered.warnings ?? level?.warnings ?? [], markers);
    const name = answered.name ?? shownName;
    const par = answered.par ?? level?.par;
    const parText = typeof par === 'number' ? ` (par ${par})` : '';
    if (purpose.kind === 'check') {
      checked = { bytes, fileName, markers };
      setStatus(
        `“${name}”${parText} passes every check on the server. Nothing was published.`,
        'ok',
      );
      checkedRow.hidden = false;
      return;
    }
    const picture = /** @type {HTMLImageElement | null} */ (stage.querySelector('img.preview-art'));
    if (picture) picture.src = artworkUrl(answered.versionId ?? answered.id);
    if (answered.editToken) editTokens.keep(answered.id, answered.editToken);
    if (purpose.kind === 'replace') {
      setStatus(
        answered.duplicate
          ? `“${name}” is already this file: nothing changed.`
          : `Replaced “${purpose.name}” with “${name}”${parText}: it is version ${answered.version} now. Rooms playing the old version finish with it.`,
        'ok',
      );
    } else {
      const again = answered.duplicate ? ' (it was uploaded before)' : '';
      setStatus(`Uploaded “${name}”${parText}${again}. It is in the course picker now.`, 'ok');
    }
    done.hidden = false;
    onUploaded({ id: answered.id, name });
    void showMine();
  }

  /**
   * Lists the holes this browser keeps an edit token for, as the server lists them now,
   * with Replace and Delete; a token whose level the server no longer lists is forgotten.
   */
  async function showMine() {
    const ids = editTokens.levelIds();
    if (ids.length === 0) {
      myHoles.hidden = true;
      mineShown = '';
      return;
    }
    const answer = await listLevels();
    if (!answer.ok) return; // the list stays as it was; the next visit tries again
    const listed = new Map(answer.levels.filter((l) => !l.builtin).map((l) => [l.id, l]));
    for (const id of ids) if (!listed.has(id)) editTokens.forget(id);
    const levels = ids.map((id) => listed.get(id)).filter((l) => l !== undefined);
    levels.sort((a, b) => (a.createdAt ?? '').localeCompare(b.createdAt ?? ''));
    // Redrawn only when it changed: a button being pressed stays the one pressed.
    const key = JSON.stringify(levels.map((l) => [l.id, l.version, l.name, l.updatedAt]));
    if (key === mineShown) return;
    mineShown = key;
    clear(mineList);
    for (const level of levels) {
      const replace = h(
        'button',
        { type: 'button', 'data-action': 'replace', 'aria-label': `Replace ${level.name}` },
        'Replace…',
      );
      replace.addEventListener('click', () =>
        choose(
          { kind: 'replace', id: level.id, name: level.name },
          `Choose the new file for “${level.name}”.`,
        ),
      );
      const del = h(
        'button',
        { type: 'button', 'data-action': 'delete', 'aria-label': `Delete ${level.name}` },
        'Delete',
      );
      del.addEventListener('click', () => {
        deleting = { id: level.id, name: level.name };
        confirmText.textContent = `Delete “${level.name}” for good? Rooms playing it now finish it, and nobody can pick it again.`;
        confirmDelete.open();
      });
      mineList.append(
        h(
          'li',
          { class: 'my-hole', 'data-level-id': level.id, 'data-level-name': level.name },
          h('img', {
            src: artworkUrl(level.versionId ?? level.id),
            alt: '',
            loading: 'lazy',
            width: '64',
            height: '48',
          }),
          h(
            'span',
            { class: 'my-hole-text' },
            h('span', { class: 'hole-name' }, level.name),
            h(
              'span',
              { class: 'muted hole-version', 'data-testid': 'hole-version' },
              versionLabel(level),
            ),
          ),
          replace,
          del,
        ),
      );
    }
    myHoles.hidden = levels.length === 0;
  }

  /**
   * Deletes one of this browser's holes (asked first).
   * @param {{ id: string, name: string }} level
   */
  async function remove(level) {
    deleting = null;
    const token = editTokens.get(level.id);
    if (token === null) return;
    setStatus(`Deleting “${level.name}”…`);
    const answer = await deleteLevel(level.id, token);
    if (!answer.ok) {
      setStatus(`The server did not delete it: ${answer.error.message}`, 'bad');
      return;
    }
    editTokens.forget(level.id);
    setStatus(`Deleted “${level.name}”. It is gone from the course picker.`, 'ok');
    onUploaded({ id: level.id, name: level.name });
    await showMine();
    checkOnly.focus();
  }

  /**
   * Draws the sanitized artwork with the physics geometry and the markers on top, and
   * finds where each named element is (in the artwork's user units) for its marker.
   *
   * The picture is the sanitized SVG as an <img> (blob: URL): an image runs nothing and
   * fetches nothing, and its own styles apply inside it, where the page's CSP (no inline
   * style) does not reach. Over it lies an inline <svg> with the same viewBox holding the
   * walls, the tee and the markers, and an invisible copy of the artwork's shapes
   * (without any style) used only to measure where each element is.
   * @param {string} safeSvg
   * @param {any} level
   * @param {(text: string) => Document} parseXml  shared/level's browser parser
   * @param {ReadStyle} readStyle  shared/level's reading of a style attribute
   * @returns {Map<string, { x: number, y: number, width: number, height: number }>}
   */
  function drawPreview(safeSvg, level, parseXml, readStyle) {
    let doc;
    try {
      doc = parseXml(safeSvg);
    } catch {
      return new Map();
    }
    const root = doc.documentElement;
    if (!isSvg(root, 'svg')) return new Map();
    const viewBox = Array.isArray(level.viewBox)
      ? level.viewBox
      : (root.getAttribute('viewBox') ?? '0 0 100 100')
          .trim()
          .split(/[\s,]+/)
          .map(Number);
    const [, , vw, vh] = viewBox;

    if (previewUrl) URL.revokeObjectURL(previewUrl);
    previewUrl = URL.createObjectURL(new Blob([safeSvg], { type: 'image/svg+xml' }));
    const picture = h('img', {
      class: 'preview-art',
      src: previewUrl,
      alt: `Preview of ${level.name || 'the hole'}`,
    });
    const measure = s('g', {
      class: 'preview-measure',
      visibility: 'hidden',
      'aria-hidden': 'true',
    });
    for (const child of root.childNodes) {
      const copy = inertCopy(child, readStyle);
      if (copy) measure.append(copy);
    }
    const geometry = s('g', { class: 'preview-geometry' });
    const overlay = s(
      'svg',
      {
        class: 'preview-overlay',
        viewBox: viewBox.join(' '),
        preserveAspectRatio: root.getAttribute('preserveAspectRatio') ?? 'xMidYMid meet',
        'aria-hidden': 'true',
      },
      measure,
      geometry,
    );
    const box = h('div', { class: 'preview-box' }, picture, overlay);
    if (vw > 0 && vh > 0) {
      box.style.aspectRatio = `${vw} / ${vh}`;
      box.style.setProperty('--ratio', String(vw / vh));
    }
    clear(stage).append(box);

    const r = level.ball?.r ?? 1;
    for (const wall of level.walls ?? []) {
      const d = wall.segments.map(([x1, y1, x2, y2]) => `M${x1} ${y1}L${x2} ${y2}`).join('');
      if (d) geometry.append(s('path', { class: 'preview-wall', d, 'stroke-width': 0.3 * r }));
    }
    if (level.ball) {
      geometry.append(
        s('circle', {
          class: 'preview-ball',
          cx: level.ball.x,
          cy: level.ball.y,
          r,
          'stroke-width': 0.15 * r,
        }),
      );
    }

    /** @type {Map<string, { x: number, y: number, width: number, height: number }>} */
    const boxes = new Map();
    const ids = new Set(
      [...(level.errors ?? []), ...(level.warnings ?? [])].map((p) => p.element).filter(Boolean),
    );
    const toRoot = overlay.getScreenCTM()?.inverse();
    const rootId = root.getAttribute('id');
    for (const id of ids) {
      const found =
        id === rootId
          ? { x: viewBox[0], y: viewBox[1], width: vw, height: vh }
          : (elementBox(measure, id, toRoot) ?? geometryBox(level, id));
      if (found) boxes.set(id, found);
    }
    return boxes;
  }

  /**
   * A copy of a node of the sanitized artwork for measuring only, in the real SVG
   * namespace (shared/level's parser reads SVG in an inert namespace, so that the page's
   * CSP reports no inline style): elements and their geometry attributes, without style
   * attributes or <style>, which the CSP forbids inline and which do not move a shape.
   * @param {Node} node
   * @param {ReadStyle} readStyle
   * @returns {Element | null}
   */
  function inertCopy(node, readStyle) {
    if (node.nodeType !== 1) return null;
    const el = /** @type {Element} */ (node);
    if (!isSvg(el) || el.localName === 'style') return null;
    const copy = document.createElementNS(SVG_NS, el.localName);
    for (const attr of el.attributes) {
      if (attr.name.startsWith('on')) continue;
      if (attr.name === 'style') {
        // Only what moves or sizes a shape, as presentation attributes.
        for (const [property, value] of readStyle(attr.value)) {
          if (GEOMETRY_PROPERTIES.has(property) && !/[<>"\\]|url\(/i.test(value)) {
            copy.setAttribute(property, value);
          }
        }
        continue;
      }
      // Ids (and the local references to them, which <use> needs) are prefixed, so the
      // copy can never take an id the page uses.
      let value = attr.value;
      if (attr.localName === 'id') value = MEASURE_ID_PREFIX + value;
      else if (attr.localName === 'href' && value.startsWith('#'))
        value = `#${MEASURE_ID_PREFIX}${value.slice(1)}`;
      else value = value.replace(/url\(\s*(["']?)#/g, `url($1#${MEASURE_ID_PREFIX}`);
      copy.setAttributeNS(attr.namespaceURI, attr.name, value);
    }
    for (const child of el.childNodes) {
      if (child.nodeType === 3 || child.nodeType === 4) {
        copy.append(document.createTextNode(child.nodeValue ?? ''));
        continue;
      }
      const inner = inertCopy(child, readStyle);
      if (inner) copy.append(inner);
    }
    return copy;
  }

  /**
   * The element's bounding box in the root's user units, or null when it is not drawn
   * (removed by the sanitizer, hidden, or not a graphic).
   */
  function elementBox(container, id, toRoot) {
    const el = container.querySelector(`[id="${CSS.escape(MEASURE_ID_PREFIX + id)}"]`);
    if (!el || !toRoot || typeof (/** @type {any} */ (el).getBBox) !== 'function') return null;
    let bbox;
    try {
      bbox = /** @type {SVGGraphicsElement} */ (el).getBBox();
    } catch {
      return null;
    }
    const ctm = /** @type {SVGGraphicsElement} */ (el).getScreenCTM();
    if (!ctm || (bbox.width === 0 && bbox.height === 0)) return null;
    const m = toRoot.multiply(ctm);
    const corners = [
      [bbox.x, bbox.y],
      [bbox.x + bbox.width, bbox.y],
      [bbox.x, bbox.y + bbox.height],
      [bbox.x + bbox.width, bbox.y + bbox.height],
    ].map(([x, y]) => [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f]);
    return boundsOf(corners);
  }

  /** The box of a wall or zone the loader found, by its id. */
  function geometryBox(level, id) {
    const wall = (level.walls ?? []).find((w) => w.id === id);
    if (wall)
      return boundsOf(
        wall.segments.flatMap(([a, b, c, d]) => [
          [a, b],
          [c, d],
        ]),
      );
    const zone = (level.zones ?? []).find((z) => z.id === id);
    if (zone) return boundsOf(zone.polygon);
    return null;
  }

  /**
   * Lists the problems, numbered, and marks each one that has a place in the preview.
   * @param {Problem[]} errors
   * @param {Problem[]} warnings
   * @param {Map<string, { x: number, y: number, width: number, height: number }>} [boxes]
   */
  function showProblems(errors, warnings, boxes = new Map()) {
    clear(list);
    const overlay = /** @type {SVGSVGElement | null} */ (
      stage.querySelector('svg.preview-overlay')
    );
    const markerLayer = overlay ? s('g', { class: 'preview-markers' }) : null;
    const scale = overlay ? previewUnitsPerPixel(overlay) : 1;
    const all = [
      ...errors.map((p) => ({ ...p, kind: 'error' })),
      ...warnings.map((p) => ({ ...p, kind: 'warning' })),
    ];
    all.forEach((problem, i) => {
      const n = i + 1;
      const box = problem.element ? boxes.get(problem.element) : null;
      const item = h(
        'li',
        {
          class: problem.kind,
          'data-code': problem.code,
          'data-element': problem.element ?? '',
          tabindex: '0',
        },
        h('span', { class: 'problem-number', 'aria-hidden': 'true' }, String(n)),
        h(
          'span',
          { class: 'problem-message' },
          h(
            'span',
            { class: 'visually-hidden' },
            `${problem.kind === 'error' ? 'Error' : 'Warning'} ${n}: `,
          ),
          problem.message,
        ),
        h(
          'span',
          { class: 'problem-code' },
          problem.code,
          problem.element ? ` · element #${problem.element}` : '',
          problem.element && !box ? ' (not shown in the preview)' : '',
        ),
      );
      list.append(item);
      if (box && markerLayer) {
        const pad = 4 * scale;
        const outline = s('rect', {
          class: `preview-highlight ${problem.kind}`,
          x: box.x - pad,
          y: box.y - pad,
          width: box.width + 2 * pad,
          height: box.height + 2 * pad,
          'data-element': problem.element,
        });
        const radius = 11 * scale;
        // Top right of the element, kept inside the hole so that a marker for the whole
        // document (or an element at the edge) is not cut off.
        const vb = overlay?.viewBox.baseVal;
        const clampX = (x) =>
          vb ? Math.min(vb.x + vb.width - radius, Math.max(vb.x + radius, x)) : x;
        const clampY = (y) =>
          vb ? Math.min(vb.y + vb.height - radius, Math.max(vb.y + radius, y)) : y;
        const marker = s(
          'g',
          {
            class: `preview-marker ${problem.kind}`,
            transform: `translate(${clampX(box.x + box.width + pad)} ${clampY(box.y - pad)})`,
            'data-element': problem.element,
            'data-number': n,
          },
          s('circle', { r: radius, 'stroke-width': 2 * scale }),
          s('text', { 'font-size': 13 * scale }, String(n)),
        );
        markerLayer.append(outline, marker);
        const activate = (on) => outline.classList.toggle('active', on);
        item.addEventListener('mouseenter', () => activate(true));
        item.addEventListener('mouseleave', () => activate(false));
        item.addEventListener('focus', () => activate(true));
        item.addEventListener('blur', () => activate(false));
      }
    });
    if (markerLayer && overlay) {
      overlay.querySelector('.preview-markers')?.remove();
      overlay.append(markerLayer);
    }
    if (all.length === 0 && overlay) {
      list.append(h('li', { class: 'ok' }, 'No problems found.'));
    }
  }

  return {
    /** Called when the screen is shown. */
    show() {
      input.focus({ preventScroll: true });
      void showMine();
    },
    /** Clears the last result (a new visit starts fresh). */
    reset() {
      generation++;
      intent = { kind: 'upload' };
      checked = null;
      confirmDelete.close(false);
      // Drawn again once the server has listed them.
      myHoles.hidden = true;
      mineShown = '';
      clear(mineList);
      input.value = '';
      clear(list);
      clear(stage);
      clearAnalysis();
      setStatus('');
      done.hidden = true;
      checkedRow.hidden = true;
    },
  };
}

/** @param {number[][]} points */
function boundsOf(points) {
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (const [x, y] of points) {
    minX = Math.min(minX, x);
    minY = Math.min(minY, y);
    maxX = Math.max(maxX, x);
    maxY = Math.max(maxY, y);
  }
  if (!Number.isFinite(minX)) return null;
  return { x: minX, y: minY, width: maxX - minX, height: maxY - minY };
}

/** How many of the preview's user units one screen pixel is, to size markers. */
function previewUnitsPerPixel(svg) {
  const m = svg.getScreenCTM();
  const scale = m ? Math.sqrt(m.a * m.a + m.b * m.b) : 0;
  return scale > 0 ? 1 / scale : 1;
}
