/**
 * The flag lab (/flag/): the seed's application grown up. Every control of the model
 * (grid, pins, backend, integrator, auto or fixed step, springs and dampers per group,
 * wind speed, direction and gusts) and the readouts to judge it (frame rate, GPU time,
 * substeps, step against the critical step, strain, an energy plot), with a warning
 * whenever the configuration is unstable. The settings live in the URL, so a
 * configuration can be shared (and the browser tests can open one).
 */
import { Vector2, WebGLRenderer } from 'three';
import { checkState } from '@shared/flag/detectors.js';
import { mechanicalEnergy } from '@shared/flag/energy.js';
import {
  DEFAULT_PARAMS,
  LAB_LIMITS,
  resolveParams,
  SPRING_GROUPS,
  windLimitMPerS,
} from '@shared/flag/params.js';
import { clothCanvas, drawLabPattern } from './banner-art.js';
import { chooseMode, probeFlagSupport } from './capabilities.js';
import { fetchFlagShaders, FlagRuntime } from './flag-runtime.js';
import { FlagView } from './flag-view.js';
import { EnergyPlot } from './energy-plot.js';
import { GpuTimer } from './gpu-timer.js';

const $ = (/** @type {string} */ id) => /** @type {HTMLElement} */ (document.getElementById(id));
const form = /** @type {HTMLFormElement} */ ($('controls'));
const canvas = /** @type {HTMLCanvasElement} */ ($('flag-canvas'));
const warning = $('warning');
const notice = $('notice');
const status = $('status');
const readout = (/** @type {string} */ id) =>
  /** @type {HTMLElement} */ (document.querySelector(`[data-testid="${id}"]`));

const [defaultWindX, , defaultWindZ] = DEFAULT_PARAMS.windMPerS;

/** Everything a user sets, with the defaults of shared/flag/params.js. */
function defaultSettings() {
  return {
    cols: DEFAULT_PARAMS.cols,
    rows: DEFAULT_PARAMS.rows,
    pins: DEFAULT_PARAMS.pins,
    backend: 'auto',
    integrator: 'nsv',
    stepMode: 'auto',
    dtMs: 0.5,
    springs: structuredClone(DEFAULT_PARAMS.springs),
    windSpeed: Math.round(Math.hypot(defaultWindX, defaultWindZ) * 10) / 10,
    windDir: Math.round((Math.atan2(defaultWindZ, defaultWindX) * 180) / Math.PI),
    gust: 0.35,
  };
}

/** @typedef {ReturnType<typeof defaultSettings>} Settings */

/**
 * Reads the settings from the URL (?cols=48&integrator=rk4&structural.k=800&...),
 * clamping numbers to the lab's limits and ignoring what it does not know.
 * @param {URLSearchParams} query
 */
function settingsFromQuery(query) {
  const s = defaultSettings();
  const num = (/** @type {string} */ key, /** @type {number} */ min, /** @type {number} */ max) => {
    const text = query.get(key);
    const value = text === null ? NaN : Number(text);
    return Number.isFinite(value) ? Math.min(max, Math.max(min, value)) : null;
  };
  s.cols = Math.round(num('cols', LAB_LIMITS.cols.min, LAB_LIMITS.cols.max) ?? s.cols);
  s.rows = Math.round(num('rows', LAB_LIMITS.rows.min, LAB_LIMITS.rows.max) ?? s.rows);
  const pick = (
    /** @type {string} */ key,
    /** @type {string[]} */ allowed,
    /** @type {string} */ fallback,
  ) => {
    const value = query.get(key);
    return value !== null && allowed.includes(value) ? value : fallback;
  };
  s.pins = /** @type {Settings['pins']} */ (pick('pins', ['pole', 'corners', 'top'], s.pins));
  s.backend = pick('backend', ['auto', 'gpu-float', 'gpu-half', 'cpu'], s.backend);
  s.integrator = pick('integrator', ['euler', 'nsv', 'rk4'], s.integrator);
  s.stepMode = pick('step', ['auto', 'fixed'], s.stepMode);
  s.dtMs = num('dtMs', LAB_LIMITS.dtS.min * 1000, LAB_LIMITS.dtS.max * 1000) ?? s.dtMs;
  for (const group of SPRING_GROUPS) {
    const kLimits = LAB_LIMITS.stiffnessNPerM[group];
    const k = num(`${group}.k`, kLimits.min, kLimits.max);
    const c = num(`${group}.c`, LAB_LIMITS.dampingNsPerM.min, LAB_LIMITS.dampingNsPerM.max);
    if (k !== null) s.springs[group].stiffnessNPerM = k;
    if (c !== null) s.springs[group].dampingNsPerM = c;
  }
  s.windSpeed =
    num('wind', LAB_LIMITS.windSpeedMPerS.min, LAB_LIMITS.windSpeedMPerS.max) ?? s.windSpeed;
  s.windDir = num('windDir', -180, 180) ?? s.windDir;
  s.gust = num('gust', LAB_LIMITS.gust.min, LAB_LIMITS.gust.max) ?? s.gust;
  return s;
}

/**
 * The strongest wind this cloth holds with these gusts [m/s], to the slider's 0.1 m/s
 * (params.js windLimitMPerS: a soft sheet in a gale would stretch to several times its
 * size, outside what the stability bound covers).
 * @param {Settings} s
 */
function windLimit(s) {
  return (
    Math.floor(10 * windLimitMPerS({ ...DEFAULT_PARAMS, springs: s.springs, gust: s.gust })) / 10
  );
}

/**
 * The settings with the wind held to what the cloth holds, and the note that says so
 * ('' when the wind is within it).
 * @param {Settings} s
 * @returns {{ settings: Settings, note: string }}
 */
function holdWind(s) {
  const limit = windLimit(s);
  if (s.windSpeed <= limit) return { settings: s, note: '' };
  return {
    settings: { ...s, windSpeed: limit },
    note: `Wind held at ${limit.toFixed(1)} m/s: a cloth of ${s.springs.structural.stiffnessNPerM} N/m structural stiffness holds no more${s.gust > 0 ? ' with these gusts' : ''}.`,
  };
}

/** @param {Settings} s */
function queryFromSettings(s) {
  const q = new URLSearchParams();
  const d = defaultSettings();
  const put = (
    /** @type {string} */ key,
    /** @type {unknown} */ value,
    /** @type {unknown} */ fallback,
  ) => {
    if (value !== fallback) q.set(key, String(value));
  };
  put('cols', s.cols, d.cols);
  put('rows', s.rows, d.rows);
  put('pins', s.pins, d.pins);
  put('backend', s.backend, d.backend);
  put('integrator', s.integrator, d.integrator);
  put('step', s.stepMode, d.stepMode);
  put('dtMs', s.dtMs, d.dtMs);
  for (const group of SPRING_GROUPS) {
    put(`${group}.k`, s.springs[group].stiffnessNPerM, d.springs[group].stiffnessNPerM);
    put(`${group}.c`, s.springs[group].dampingNsPerM, d.springs[group].dampingNsPerM);
  }
  put('wind', s.windSpeed, d.windSpeed);
  put('windDir', s.windDir, d.windDir);
  put('gust', s.gust, d.gust);
  return q;
}

/** @param {Settings} s */
function paramsFromSettings(s) {
  const angle = (s.windDir * Math.PI) / 180;
  return resolveParams({
    cols: s.cols,
    rows: s.rows,
    pins: s.pins,
    springs: s.springs,
    windMPerS: [s.windSpeed * Math.cos(angle), 0, s.windSpeed * Math.sin(angle)],
    gust: s.gust,
  });
}

/** @param {string} name */
function field(name) {
  return /** @type {HTMLInputElement} */ (form.elements.namedItem(name));
}

/** @param {Settings} s */
function writeForm(s) {
  field('cols').value = String(s.cols);
  field('rows').value = String(s.rows);
  field('pins').value = s.pins;
  field('backend').value = s.backend;
  field('integrator').value = s.integrator;
  for (const radio of form.querySelectorAll('input[name="stepMode"]')) {
    const input = /** @type {HTMLInputElement} */ (radio);
    input.checked = input.value === s.stepMode;
  }
  field('dtMs').value = String(s.dtMs);
  field('dtMs').disabled = s.stepMode === 'auto';
  for (const group of SPRING_GROUPS) {
    field(`${group}.k`).value = String(s.springs[group].stiffnessNPerM);
    field(`${group}.c`).value = String(s.springs[group].dampingNsPerM);
  }
  field('windSpeed').max = String(windLimit(s));
  field('windSpeed').value = String(s.windSpeed);
  field('windDir').value = String(s.windDir);
  field('gust').value = String(s.gust);
  field('windSpeedOut').value = s.windSpeed.toFixed(1);
  field('windDirOut').value = String(s.windDir);
  field('gustOut').value = s.gust.toFixed(2);
}

/**
 * Reads one number input; an invalid or out-of-range entry is marked and ignored.
 * @param {string} name @param {number} min @param {number} max @param {number} previous
 */
function readNumber(name, min, max, previous) {
  const input = field(name);
  const value = Number(input.value);
  if (input.value.trim() === '' || !Number.isFinite(value) || value < min || value > max) {
    input.setCustomValidity(`between ${min} and ${max}`);
    input.reportValidity();
    return previous;
  }
  input.setCustomValidity('');
  return value;
}

/** @param {Settings} previous */
function readForm(previous) {
  const s = structuredClone(previous);
  s.cols = Math.round(readNumber('cols', LAB_LIMITS.cols.min, LAB_LIMITS.cols.max, s.cols));
  s.rows = Math.round(readNumber('rows', LAB_LIMITS.rows.min, LAB_LIMITS.rows.max, s.rows));
  s.pins = /** @type {Settings['pins']} */ (field('pins').value);
  s.backend = field('backend').value;
  s.integrator = field('integrator').value;
  const mode = /** @type {HTMLInputElement | null} */ (
    form.querySelector('input[name="stepMode"]:checked')
  );
  s.stepMode = mode?.value ?? 'auto';
  s.dtMs = readNumber('dtMs', LAB_LIMITS.dtS.min * 1000, LAB_LIMITS.dtS.max * 1000, s.dtMs);
  for (const group of SPRING_GROUPS) {
    const k = LAB_LIMITS.stiffnessNPerM[group];
    const c = LAB_LIMITS.dampingNsPerM;
    s.springs[group].stiffnessNPerM = readNumber(
      `${group}.k`,
      k.min,
      k.max,
      s.springs[group].stiffnessNPerM,
    );
    s.springs[group].dampingNsPerM = readNumber(
      `${group}.c`,
      c.min,
      c.max,
      s.springs[group].dampingNsPerM,
    );
  }
  s.windSpeed = Number(field('windSpeed').value);
  s.windDir = Number(field('windDir').value);
  s.gust = Number(field('gust').value);
  return s;
}

/** @param {HTMLElement} element @param {string} text */
function show(element, text) {
  element.hidden = text === '';
  element.textContent = text;
}

async function main() {
  const support = probeFlagSupport();
  status.dataset.webgl2 = String(support.webgl2);
  status.dataset.floatTargets = String(support.floatTargets);
  status.dataset.halfFloatTargets = String(support.halfFloatTargets);
  status.dataset.timerQuery = String(support.timerQuery);
  if (!support.webgl2) {
    status.dataset.mode = 'static';
    show(warning, 'This browser has no WebGL 2: the flag lab cannot draw the cloth.');
    status.textContent = 'WebGL 2: unavailable';
    return;
  }

  const initial = holdWind(settingsFromQuery(new URLSearchParams(location.search)));
  let settings = initial.settings;
  /** What the notice says about a wind held to what the cloth holds. */
  let windNote = initial.note;
  writeForm(settings);
  const sources = await fetchFlagShaders();
  const renderer = new WebGLRenderer({ canvas, antialias: true });
  renderer.setPixelRatio(Math.min(2, globalThis.devicePixelRatio || 1));
  const timer = new GpuTimer(renderer.getContext());
  const plot = new EnergyPlot(/** @type {HTMLCanvasElement} */ ($('energy-plot')));
  const pattern = clothCanvas(DEFAULT_PARAMS);
  drawLabPattern(pattern);

  /** @type {FlagRuntime} */
  let runtime;
  /** @type {FlagView} */
  let view;
  let paused = false;
  /** A blow-up message stays up this long after the reset it caused [ms]. */
  let blowUpUntil = 0;
  let blowUpText = '';
  /** What the notice says about the backend (half-float, CPU), beside the slow motion note. */
  let backendNote = '';

  function build() {
    runtime?.dispose();
    view?.dispose();
    const params = paramsFromSettings(settings);
    const mode = /** @type {'gpu-float' | 'gpu-half' | 'cpu'} */ (
      chooseMode(support, /** @type {any} */ (settings.backend))
    );
    runtime = new FlagRuntime({
      renderer,
      sources,
      params,
      mode,
      integrator: /** @type {'euler' | 'nsv' | 'rk4'} */ (settings.integrator),
      fixedStepS: settings.stepMode === 'fixed' ? settings.dtMs / 1000 : null,
    });
    // The back shows the pattern from behind, as dye soaked through: its stripes and grid
    // run on unbroken over a fold, which is what the lab is for (the banner prints both
    // sides to read; docs/flag.md, "The back of the cloth").
    view = new FlagView(sources, params, { canvas: pattern, back: 'through' });
    runtime.refresh();
    plot.clear();
    status.dataset.mode = mode;
    status.textContent =
      `WebGL 2: yes · float targets: ${support.floatTargets ? 'yes' : 'no'} · ` +
      `half-float targets: ${support.halfFloatTargets ? 'yes' : 'no'} · running: ${mode}` +
      (settings.backend !== 'auto' && settings.backend !== mode
        ? ` (${settings.backend} unavailable)`
        : '') +
      ` · ${support.renderer}`;
    backendNote =
      mode === 'gpu-half'
        ? 'Half-float targets: positions keep 11 significant bits (about 1 mm here), so the cloth moves in visible steps.'
        : mode === 'cpu'
          ? 'CPU reference: the same model in JavaScript, drawn by WebGL 2.'
          : '';
    show(notice, [backendNote, windNote].filter(Boolean).join(' '));
  }

  /** @param {Settings} wanted */
  function apply(wanted) {
    const held = holdWind(wanted);
    const next = held.settings;
    windNote = held.note;
    const rebuild =
      next.cols !== settings.cols ||
      next.rows !== settings.rows ||
      next.pins !== settings.pins ||
      next.backend !== settings.backend;
    const previous = settings;
    settings = next;
    blowUpUntil = 0; // a new configuration starts with a clean slate
    const query = queryFromSettings(settings).toString();
    history.replaceState(null, '', `${location.pathname}${query ? `?${query}` : ''}`);
    writeForm(settings);
    if (rebuild) {
      build();
      return;
    }
    if (next.integrator !== previous.integrator) {
      runtime.setIntegrator(/** @type {'euler' | 'nsv' | 'rk4'} */ (next.integrator));
    }
    runtime.setFixedStep(next.stepMode === 'fixed' ? next.dtMs / 1000 : null);
    runtime.setParams(paramsFromSettings(next));
  }

  form.addEventListener('change', () => apply(readForm(settings)));
  form.addEventListener('input', (event) => {
    // Sliders act while they move; number fields on change.
    if (/** @type {HTMLInputElement} */ (event.target).type === 'range') apply(readForm(settings));
  });
  form.addEventListener('submit', (event) => event.preventDefault());
  $('reset').addEventListener('click', () => {
    runtime.reset();
    plot.clear();
  });
  $('pause').addEventListener('click', () => {
    paused = !paused;
    $('pause').textContent = paused ? 'Resume' : 'Pause';
  });
  $('defaults').addEventListener('click', () => apply(defaultSettings()));

  build();

  let frames = 0;
  let fpsFrames = 0;
  let fpsSince = performance.now();
  let last = performance.now();
  let lastReadout = 0;
  /** @type {import('./flag-runtime.js').FramePlan | null} */
  let plan = null;
  let strain = 0;

  const drawingSize = new Vector2();
  function resize() {
    const width = canvas.clientWidth;
    const height = canvas.clientHeight;
    const size = renderer.getSize(drawingSize);
    if (size.x !== width || size.y !== height) {
      renderer.setSize(width, height, false);
      view.frame({ aspect: width / Math.max(1, height) });
    }
  }

  /** @param {number} now */
  function tick(now) {
    const frameDtS = Math.min((now - last) / 1000, 1 / 30);
    last = now;
    resize();
    timer.begin();
    if (!paused && frameDtS > 0) plan = runtime.frame(frameDtS);
    const textures = runtime.textures();
    view.setState(textures.position, textures.normal);
    view.render(renderer);
    timer.end();
    frames += 1;
    fpsFrames += 1;
    status.dataset.frames = String(frames);
    status.dataset.steps = String(runtime.sim.steps);

    // Energy and the detectors read the state back: every frame on small grids,
    // every fourth on large ones, where a read-back stalls the GPU longer.
    const cells = settings.cols * settings.rows;
    if (!paused && (cells <= 4096 || frames % 4 === 0)) {
      const state = runtime.sim.readState();
      const health = checkState(state, runtime.params);
      if (!health.ok) {
        blowUpText = `The simulation blew up at t = ${runtime.sim.timeS.toFixed(2)} s (${health.detail}); it was reset.`;
        blowUpUntil = now + 6000;
        runtime.reset();
        plot.clear();
      } else {
        strain = health.strain;
        plot.add(
          runtime.sim.timeS,
          mechanicalEnergy(state.position, state.velocity, runtime.params),
        );
      }
    }

    if (now - lastReadout > 250) {
      lastReadout = now;
      const fps = (fpsFrames * 1000) / (now - fpsSince);
      fpsFrames = 0;
      fpsSince = now;
      readout('flag-fps').textContent = `${fps.toFixed(0)} fps`;
      readout('flag-gpu-time').textContent = timer.available
        ? timer.lastMs === null
          ? 'measuring…'
          : `${timer.lastMs.toFixed(2)} ms`
        : 'unavailable (no EXT_disjoint_timer_query)';
      if (plan) {
        readout('flag-substeps').textContent = `${plan.substeps} × ${plan.integrator}`;
        readout('flag-step').textContent =
          `${(plan.stepS * 1000).toFixed(3)} ms${settings.stepMode === 'auto' ? ' (auto)' : ''}`;
        readout('flag-critical-step').textContent =
          plan.criticalStepS > 0
            ? `${(plan.criticalStepS * 1000).toFixed(3)} ms`
            : 'none (unstable at any step)';
      }
      readout('flag-strain').textContent = `${(100 * strain).toFixed(1)} %`;
      plot.draw();
      let text = '';
      if (plan && !plan.stable) {
        text =
          plan.criticalStepS > 0
            ? `Unstable: a fixed step of ${(plan.stepS * 1000).toFixed(3)} ms exceeds the critical step of ${plan.integrator} for these springs, ${(plan.criticalStepS * 1000).toFixed(3)} ms. Choose auto or a smaller step.`
            : 'Unstable: explicit Euler needs damping in every spring group (h ≤ c/k). Add damping, or choose NSV or RK4.';
      } else if (plan?.fallback) {
        text = `Unstable configuration: ${plan.fallback}.`;
      }
      if (now < blowUpUntil) text = text ? `${blowUpText} ${text}` : blowUpText;
      show(warning, text);
      warning.dataset.unstable = String(!!plan && !plan.stable);
      const slowNote = plan?.slowMotion
        ? `Slow motion: this flag needs more substeps than a frame allows; it runs at ${Math.round((100 * plan.simulatedS) / Math.max(frameDtS, 1e-6))} % of real time.`
        : '';
      show(notice, [backendNote, windNote, slowNote].filter(Boolean).join(' '));
    }
    requestAnimationFrame(tick);
  }
  requestAnimationFrame(tick);
}

main().catch((err) => {
  show(warning, `The flag lab failed to start: ${err.message}`);
  status.dataset.error = err.message;
  console.error(err);
});
