// The partsynth viewer: wires the model viewer, the panels and the server session together.
// The browser renders and collects input; every exploration/synthesis action is a script step
// sent to the server (docs/API.md), which does the math.
import * as THREE from 'three';
import { api, ApiError } from './api.js';
import { decodeMesh, base64ToBuffer } from './mesh.js';
import { MeshCache } from './meshcache.js';
import { SessionClient } from './session.js';
import { setStatus, showError, setTiming, setText } from './status.js';
import { Thumbnails, thumbnailKey } from './thumbnails.js';
import { Viewer, drawnObb } from './viewer.js';
import { setupRenderingPanel } from './panels/rendering.js';
import { CollectionPanel } from './panels/collection.js';
import { ExplorePanel, adjacentParts, findEdge } from './panels/explore.js';
import { JobRunner } from './jobs.js';
import { CoanalysisPanel } from './panels/coanalysis.js';
import { RemixPanel } from './panels/remix.js';

const t_start = performance.now();
performance.mark('partsynth:main'); // the modules are loaded and evaluated

// ------------------------------------------------------------------ model of the page
const ui = {
  collection: null,
  palette: [],
  relations: new Map(), // name -> relation
  p: null,              // selected part (may be picked before q)
  q: null,
  fits: [],             // the k best fits shown
  chosenFit: 0,         // index into fits of the previewed fit
  editing: null,        // null | 'gizmo' | 'copy'
  changing: 0,          // shape uploads / removals in progress
  shapeKey: null,       // identity of the displayed session mesh
};

const hook = {
  ready: false,
  state: null,
  lastFits: [],
  lastTiming: null,
  timings: [],
  preview: null,        // {shape, name} of the previewed fit
  sessionId: null,
  errors: [],
  get busy() { return session.busy || pendingPreview > 0; },
  pickFace: (face, opts = {}) => onPick({ face, part: viewer.current?.mesh.parts[face] ?? -1, shift: !!opts.shift }),
  canvasPointForPart: (part) => viewer.canvasPointForPart(part),
  gizmoHandlePoint: (name) => viewer.gizmoHandlePoint(name),
  gizmoMode: () => viewer.gizmoMode(),
  jobProgress: [],      // {state, progress, message} as the page showed them
  thumbnailsRendered: () => thumbs.rendered,
  selection: () => ({ p: ui.p, q: ui.q }),
  loadMs: null,
};
window.partsynth = hook;

const viewer = new Viewer(document.getElementById('viewer'));
hook._viewer = viewer;
performance.mark('partsynth:viewer');
viewer.precompile();
performance.mark('partsynth:precompile');
// Not while the collection changes: shape indices shift when one is removed.
const thumbs = new Thumbnails(viewer.renderer, { isBusy: () => hook.busy || !hook.ready || ui.changing > 0 });
const meshes = new MeshCache();
const session = new SessionClient();
let pendingPreview = 0;

session.addEventListener('busy', (e) => {
  if (e.detail && !document.getElementById('status').classList.contains('error')) setStatus('working…', { busy: true });
});

// ------------------------------------------------------------------ panels
setupRenderingPanel(viewer);

const collectionPanel = new CollectionPanel({
  thumbnails: {
    url: (s) => thumbs.url(shapeThumbKey(s)),
    request: (s, done) => thumbs.request(shapeThumbKey(s), () => {
      // By name at load time: indices shift when a shape is removed meanwhile.
      const cur = ui.collection?.shapes?.find((x) => x.name === s.name);
      if (!cur) return Promise.reject(new Error(`${s.name} was removed`));
      return meshes.peek(cur.index) || api.shapeMesh(cur.index).then(decodeMesh);
    }, ui.palette, (url) => done(url)),
  },
  onSelect: (s) => { coanalysis.setShape(s.index); if (session.id) selectShape(s.name); },
  onAdd: (file) => addShape(file),
  onRemove: (s) => removeShape(s),
});
/** Scroll the (virtualized) collection list to a shape's row: false when no row shows it. */
hook.revealShape = (name) => collectionPanel.reveal(name);

const explore = new ExplorePanel({
  onPickP: (p) => pickPart(p),
  onPickQ: (q) => selectEdge(ui.p, q),
  onSlide: (values, gesture) => slide(gesture),
  onFitOptions: () => refreshFits(),
  onChooseFit: (i) => chooseFit(i),
  onSelectFit: () => exchange(),
  onEdit: (kind) => startEdit(kind),
  onAccept: () => acceptEdit(),
  onCancel: () => cancelEdit(),
  onGizmoMode: (m) => viewer.setGizmoMode(m),
  onDeleteEdge: () => act([{ op: 'delete_edge' }], 'edge deleted'),
  onUndo: () => act([{ op: 'undo' }], 'undone'),
  onRedo: () => act([{ op: 'redo' }], 'redone'),
  onExport: (format) => exportShape(format),
  onAnalyze: () => jobs.analyze(),
});

const jobs = new JobRunner({
  onProgress: (job) => {
    hook.jobProgress.push({ state: job.state, progress: job.progress || 0, message: job.message });
    explore.setAnalyzeState(`${job.message || job.state} ${Math.round((job.progress || 0) * 100)}%`,
      { running: true, progress: job.progress || 0 });
  },
  onDone: async (job) => {
    hook.jobProgress.push({ state: job.state, progress: job.progress, message: job.message });
    await loadCollection();
    explore.setAnalyzeState('parameterization done', { progress: 1 }); // the bar stays at 100 %
    if (!session.id) { // the page started before the collection was analyzed
      await session.open();
      hook.sessionId = session.id;
      applyState(session.state);
    }
    // Sessions keep the old context until they select a shape again.
    // (The shape shown before may have been removed meanwhile: then the first one.)
    const names = new Set((ui.collection.shapes || []).map((s) => s.name));
    const origin = session.state?.shape?.origin_shape;
    const name = origin && names.has(origin) ? origin : ui.collection.shapes?.[0]?.name;
    if (name) await selectShape(name);
    setStatus('parameterization done: the collection can be explored');
  },
  onFailed: (job) => {
    explore.setAnalyzeState('parameterization failed');
    showError(new Error(job.error || job.message || 'the job failed'), 'parameterization');
  },
  onError: (e) => { explore.setAnalyzeState(''); showError(e, 'parameterization'); },
});

// Co-analysis panels (features, segmentation, clustering, label painting): while its view is
// on, the viewer shows the stored collection shape and painting takes the clicks.
const coanalysis = new CoanalysisPanel({
  viewer,
  palette: () => ui.palette,
  onView: (on) => { if (!on) reloadSessionMesh().then(() => renderState()).catch((e) => showError(e, 'session mesh')); },
  onCollectionChanged: async () => { meshes.clear(); viewer.clearPreviewCache(); await loadCollection(); },
});
hook.coanalysis = coanalysis;
coanalysis.init();

viewer.addEventListener('pick', (e) => { if (!coanalysis.handlePick(e.detail)) onPick(e.detail); });

// Remix panel: a kept shape opens by replaying its script in this session (then explore, export).
hook.remix = new RemixPanel({
  onOpen: async (steps, name) => {
    ui.p = null; ui.q = null; ui.fits = []; ui.chosenFit = 0;
    await act(steps, `remixed shape ${name}`, { refit: true, fits: false });
    renderState();
  },
  onError: (e) => showError(e, 'remix'),
  onProgress: (j) => hook.jobProgress.push({ state: j.state, progress: j.progress, message: j.message }),
});

window.addEventListener('keydown', (e) => {
  if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
  if (ui.editing) {
    const mode = { w: 'translate', e: 'rotate', r: 'scale' }[e.key.toLowerCase()];
    if (mode) { viewer.setGizmoMode(mode); explore.setGizmoMode(mode); }
    if (e.key === 'Enter') acceptEdit();
    if (e.key === 'Escape') cancelEdit();
  } else if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'z') {
    e.preventDefault();
    act([{ op: e.shiftKey ? 'redo' : 'undo' }]);
  }
});

// ------------------------------------------------------------------ state → page
session.addEventListener('state', (e) => applyState(e.detail));

function currentShape() { return session.state?.shape || null; }

function applyState(state) {
  hook.state = state;
  const shape = state?.shape || null;
  const sel = shape?.selection || null;
  if (sel) {
    ui.p = sel.moving;
    ui.q = sel.anchor;
  } else {
    ui.q = null;
  }
  if (shape && ui.p != null && !shape.parts.some((x) => x.index === ui.p)) { ui.p = null; ui.q = null; }
  if (!shape) { ui.p = null; ui.q = null; }
  renderState();
}

function selectedEdge() {
  const shape = currentShape();
  const sel = shape?.selection;
  if (!sel || sel.edge == null) return null;
  return shape.edges.find((e) => e.index === sel.edge) || null;
}

function renderState() {
  const state = session.state;
  const shape = currentShape();
  setText(document.getElementById('shape-name'), shape ? shape.name : '(no shape)');
  setText(document.getElementById('caption-current'), shape ? `current: ${shape.name}` : '');
  setText(document.getElementById('history-info'), state
    ? `history ${state.history ?? 0}${state.cursor != null && state.cursor >= 0 ? ` · at ${state.cursor + 1}` : ''}` : '');
  collectionPanel.setCurrent(shape?.origin_shape || null);
  coanalysis.setShapeByName(shape?.origin_shape || null);
  explore.setParts(shape, ui.p, ui.q);
  const edge = ui.q != null ? selectedEdge() : null;
  explore.setEdge(edge, edge?.relation ? ui.relations.get(edge.relation) : null);
  explore.setHistory(state);
  viewer.setOverlay(state, { p: ui.p, q: ui.q });
  updateButtons();
}

function updateButtons() {
  const state = session.state;
  explore.setButtons({
    hasShape: !!state?.has_shape,
    hasEdge: !!selectedEdge() && ui.q != null,
    hasP: ui.p != null,
    hasFit: ui.fits.length > 0,
    canUndo: !!state?.can_undo,
    canRedo: !!state?.can_redo,
    editing: !!ui.editing,
    analyzed: !!ui.collection?.analyzed,
  });
}

// ------------------------------------------------------------------ collection
async function loadCollection() {
  const c = await api.collection();
  performance.mark('partsynth:collection-fetched');
  ui.collection = c;
  ui.palette = [];
  for (const l of c.labels || []) ui.palette[l.index] = new THREE.Color(l.color);
  ui.relations = new Map((c.relations || []).map((r) => [r.name, r]));
  viewer.setPalette(ui.palette);
  thumbs.clear();
  collectionPanel.setShapes(c.shapes || []);
  explore.setLabels(c.labels || []);
  coanalysis.setCollection(c);
  document.getElementById('collection-name').textContent =
    `${c.name}${c.family ? ' · ' + c.family : ''} · ${c.analyzed ? (c.analysis_stale ? 'analysis stale' : 'analyzed') : 'not analyzed'}`;
  explore.setAnalyzeState(c.analyzed ? (c.analysis_stale ? 'stale: run it again' : 'done') : 'needed before exploring');
  renderLegend(c.labels || []);
}

function renderLegend(labels) {
  const el = document.getElementById('viewer-legend');
  el.replaceChildren(...labels.map((l) => {
    const s = document.createElement('span');
    const sw = document.createElement('span');
    sw.className = 'swatch';
    sw.style.background = l.color;
    s.append(sw, document.createTextNode(l.name));
    return s;
  }));
}

async function addShape(file) {
  const ext = (file.name.split('.').pop() || '').toLowerCase();
  const name = file.name.replace(/\.[^.]+$/, '');
  ui.changing++;
  try {
    setStatus(`adding ${file.name}…`, { busy: true });
    const r = await api.addShape(name, ext, await file.arrayBuffer());
    await loadCollection();
    setStatus(`added ${r?.name ?? name}; run the parameterization to explore with it`);
  } catch (e) { showError(e, `add ${file.name}`); } finally { ui.changing--; }
}

async function removeShape(s) {
  ui.changing++;
  try {
    await api.removeShape(s.index);
    meshes.clear(); // shape indices after the removed one shift
    viewer.clearPreviewCache();
    await loadCollection();
    setStatus(`removed ${s.name}`);
  } catch (e) { showError(e, `remove ${s.name}`); } finally { ui.changing--; }
}

// ------------------------------------------------------------------ session mesh
async function reloadSessionMesh({ refit = false } = {}) {
  const shape = currentShape();
  if (coanalysis.active) return; // the co-analysis view shows the stored shape
  if (!shape) { viewer.clearCurrent(); return; }
  const buf = await api.sessionMesh(session.id);
  viewer.setCurrentMesh(decodeMesh(buf), { refit: refit || !viewer.current });
  ui.shapeKey = `${shape.name}/${session.state.cursor}`;
}

/** Run steps; refresh the mesh when the server says so. Errors go to the status bar. */
async function act(steps, done = null, { refit = false, fits = true } = {}) {
  if (ui.editing) cancelEdit();
  try {
    const res = await session.run(steps);
    if (res.mesh_changed) await reloadSessionMesh({ refit });
    if (fits) await refreshFits({ quiet: true });
    if (done) setStatus(done);
    else setStatus('ready');
    reportTiming(res);
    return res;
  } catch (e) {
    showError(e, steps.map((s) => s.op).join(', '));
    hook.errors.push(e.message);
    // The session keeps the states before a failing step: show them.
    try { await session.refresh(); await reloadSessionMesh(); } catch { /* keep the message */ }
    return null;
  }
}

async function selectShape(name) {
  ui.p = null; ui.q = null; ui.fits = []; ui.chosenFit = 0;
  viewer.clearPreview();
  hook.preview = null;
  explore.setFits([], 0);
  await act([{ op: 'select_shape', shape: name }], `shape ${name}`, { refit: true, fits: false });
}

// ------------------------------------------------------------------ picking and edges
function onPick({ part, shift }) {
  if (ui.editing) return;
  if (part == null || part < 0) {
    if (!shift) pickPart(null);
    return;
  }
  if (shift && ui.p != null && part !== ui.p) {
    if (!adjacentParts(currentShape(), ui.p).includes(part)) {
      setStatus(`parts ${ui.p} and ${part} are not adjacent`, { error: true });
      return;
    }
    selectEdge(ui.p, part);
    return;
  }
  pickPart(part);
}

function pickPart(p) {
  ui.p = p;
  ui.q = null;
  const shape = currentShape();
  const part = shape?.parts.find((x) => x.index === p);
  renderState();
  if (part) setStatus(`part ${p} (${part.label_name}) selected: shift-click an adjacent part or pick q`);
}

async function selectEdge(p, q) {
  if (p == null || q == null) return;
  ui.p = p; ui.q = q;
  const r = await act([{ op: 'select_edge', edge: [p, q] }], null, { fits: false });
  if (r) {
    const e = selectedEdge();
    setStatus(`edge ${p}–${q}${e?.relation ? ' (' + e.relation + ')' : ''} selected`);
    await refreshFits({ quiet: true });
  }
}

// ------------------------------------------------------------------ sliders and best fits
function bestFitStep() {
  return { op: 'best_fit', ...explore.fitOptions() };
}

/**
 * A slider move: coalesced, at most one request in flight, the latest values win. The moves of
 * one drag carry its `gesture` id: the server keeps them as one undo step.
 */
async function slide(gesture = null) {
  const tInput = performance.now();
  lastSlide = tInput;
  thumbs.noteActivity();
  let sent = null;
  try {
    pendingPreview++;
    const res = await session.runLatest('slide', () => {
      sent = { values: explore.sliderValues(), t: performance.now() };
      // The answer carries the new best fit's mesh when the page does not have it yet.
      const headers = { ...previewMeshHeader(), ...(gesture ? { 'X-Gesture': gesture } : {}) };
      return { steps: [{ op: 'set_parameters', values: sent.values }, bestFitStep()], headers };
    });
    if (!res) return; // superseded by a newer move
    const tApplied = performance.now(); // the state is applied to the panels and the overlay
    const fits = res.results?.[1]?.result || [];
    const shipped = res.preview_mesh || null; // kept by the 'response' listener
    const fetched = fits[0] ? !meshes.has(fitIndex(fits[0])) : false;
    await showFits(fits, 0);
    // Draw the changed layers (overlay; preview when the best fit changed) now; the preview is
    // on screen in the animation frame that follows.
    await viewer.paintNow();
    const tFrame = performance.now();
    const t = res.client_timing || {};
    const timing = {
      values: sent.values,
      server_ms: res.timing_ms?.engine ?? null,
      server_total_ms: t.server_total_ms ?? null,
      request_ms: (t.parsed ?? tApplied) - sent.t,
      apply_ms: tApplied - (t.parsed ?? tApplied),
      render_ms: tFrame - tApplied,
      total_ms: tFrame - sent.t,
      since_input_ms: tFrame - tInput,
      preview: hook.preview?.name ?? null,
      mesh_fetched: fetched,
      mesh_shipped: !!shipped,
    };
    hook.lastTiming = timing;
    hook.timings.push(timing);
    if (!session._coalesced.has('slide')) explore.setSliderValues(selectedEdge()?.parameters || []);
    setTiming(`engine ${fmt(timing.server_ms)} ms · request ${fmt(timing.request_ms)} ms · page ${fmt(timing.apply_ms)} ms · render ${fmt(timing.render_ms)} ms`);
    const notices = (res.results || []).flatMap((r) => r.notices || []);
    setStatus(notices.length ? notices.join('; ') : `best fit ${hook.preview?.name ?? '—'}`);
  } catch (e) {
    showError(e, 'parameters');
    hook.errors.push(e.message);
  } finally {
    pendingPreview--;
  }
}

/** Asks the server to send the best fit's mesh along unless the page has it (docs/API.md). */
/**
 * The collection (database) index of a best fit: fits carry the index of the session's analysis,
 * which differs after a shape was removed and before the parameterization runs again.
 */
function fitIndex(f) {
  const s = ui.collection?.shapes?.find((x) => x.name === f.name);
  return s ? s.index : f.shape;
}

function previewMeshHeader() { return { 'X-Preview-Mesh': meshes.keys().join(',') || 'none' }; }

/** Keep the mesh an answer carried (before the next coalesced request lists what the page has). */
session.addEventListener('response', (e) => {
  const m = e.detail?.preview_mesh;
  if (m && !meshes.has(m.shape)) meshes.put(m.shape, decodeMesh(base64ToBuffer(m.psm1)));
});

/** Best fits for the current parameters (after edge selection, option changes, edits). */
async function refreshFits({ quiet = false } = {}) {
  const edge = selectedEdge();
  if (!edge || ui.q == null || !edge.relation || !(edge.parameters || []).length) {
    ui.fits = [];
    explore.setFits([], 0);
    viewer.clearPreview();
    hook.preview = null;
    hook.lastFits = [];
    updateButtons();
    return;
  }
  try {
    pendingPreview++;
    const res = await session.runLatest('fits', () => ({ steps: [bestFitStep()], headers: previewMeshHeader() }));
    if (!res) return;
    await showFits(res.results?.[0]?.result || [], 0);
    if (!quiet) setStatus(`best fit ${hook.preview?.name ?? '—'}`);
  } catch (e) {
    if (!quiet || !(e instanceof ApiError && e.status === 422)) showError(e, 'best fit');
  } finally {
    pendingPreview--;
  }
}

async function showFits(fits, chosen) {
  ui.fits = fits;
  ui.chosenFit = Math.min(chosen, Math.max(0, fits.length - 1));
  hook.lastFits = fits;
  explore.setFits(fits, ui.chosenFit);
  updateButtons();
  await showPreview(ui.chosenFit);
  schedulePrefetch(fits);
  scheduleThumbnails();
}

const PREFETCH_QUIET_MS = 150;
let prefetchTimer = null;
let lastSlide = -Infinity; // performance.now() of the last slider move

/**
 * Fetch the k fits' meshes and build their preview objects one at a time once the slider has
 * been quiet for PREFETCH_QUIET_MS: choosing a fit, or a later move that makes it the best fit,
 * then only swaps which kept object is visible. Not during a drag: every slider answer ships the
 * new best fit's mesh itself, and building the other fits then (their answers and geometry on the
 * main thread) delayed the next answer by 20–40 ms (docs/BENCHMARKS.md "Browser viewer").
 */
function schedulePrefetch(fits) {
  clearTimeout(prefetchTimer);
  const gen = meshes.generation;
  const step = async () => {
    prefetchTimer = null;
    if (ui.fits !== fits || gen !== meshes.generation) return; // replaced meanwhile
    const wait = PREFETCH_QUIET_MS - (performance.now() - lastSlide);
    if (hook.busy || wait > 0) { prefetchTimer = setTimeout(step, Math.max(wait, 30)); return; }
    const f = fits.find((x) => !viewer.previewView.has(fitIndex(x)));
    if (!f) return;
    const i = fitIndex(f);
    try {
      const m = await meshes.get(i);
      if (gen === meshes.generation) viewer.preparePreview(i, m);
    } catch { return; } // a prefetch is optional: the fit is fetched when chosen
    prefetchTimer = setTimeout(step, 0);
  };
  prefetchTimer = setTimeout(step, PREFETCH_QUIET_MS);
}

async function showPreview(i) {
  const f = ui.fits[i];
  if (!f) { viewer.clearPreview(); hook.preview = null; return; }
  const index = fitIndex(f);
  const mesh = await meshes.get(index);
  if (ui.fits[i] !== f) return; // replaced meanwhile
  viewer.setPreview(index, mesh);
  hook.preview = { shape: f.shape, name: f.name, rank: f.rank ?? i + 1 };
  setText(document.getElementById('caption-preview'), `best fit ${f.rank ?? i + 1}: ${f.name}`);
}

async function chooseFit(i) {
  ui.chosenFit = i;
  explore.chooseFit(i);
  try { await showPreview(i); await viewer.nextFrame(); } catch (e) { showError(e, 'preview'); }
}

/** Thumbnails of the k best fits: drawn at once when cached, else queued for a quiet moment. */
function scheduleThumbnails() {
  const fits = ui.fits;
  const keys = new Set();
  fits.forEach((f, i) => {
    const s = ui.collection?.shapes?.find((x) => x.name === f.name);
    if (!s) return;
    const key = shapeThumbKey(s);
    keys.add(key);
    const c = explore.fitCanvas(i);
    if (c && thumbs.paint(c, key)) return;
    thumbs.request(key, () => meshes.get(s.index), ui.palette, () => {
      const cc = ui.fits === fits ? explore.fitCanvas(i) : null;
      if (cc) thumbs.paint(cc, key);
      collectionPanel.thumbnailReady(s);
    });
  });
}

function shapeThumbKey(s) { return thumbnailKey(ui.collection?.name ?? '', s, ui.collection?.labels); }

// ------------------------------------------------------------------ synthesis
async function exchange() {
  const f = ui.fits[ui.chosenFit];
  if (!f) return;
  const rank = f.rank ?? ui.chosenFit + 1;
  const res = await act([{ op: 'exchange', best_fit: rank }], null, { fits: false });
  if (!res) return;
  const r = res.results?.[0]?.result;
  viewer.clearPreview();
  hook.preview = null;
  await refreshFits({ quiet: true });
  setStatus(`exchanged with ${r?.donor ?? f.name}${r?.notices?.length ? ': ' + r.notices.join('; ') : ''}`);
}

// A download through fetch (a plain link could not carry the access token), saved from a blob
// under the server's file name (Content-Disposition).
async function exportShape(format) {
  if (!session.id) return;
  setStatus(`exporting ${format.toUpperCase()}…`);
  let blob, name = `shape.${format}`;
  try {
    const res = await fetch(api.exportUrl(session.id, format));
    if (!res.ok) {
      let msg = `export: HTTP ${res.status}`;
      try { msg = (await res.json()).error || msg; } catch { /* not JSON */ }
      throw new Error(msg);
    }
    const m = (res.headers.get('Content-Disposition') || '').match(/filename="?([^";]+)"?/);
    if (m) name = m[1];
    blob = await res.blob();
  } catch (e) {
    setStatus(`export failed: ${e.message}`);
    return;
  }
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  setStatus(`exported ${name}`);
}

// ------------------------------------------------------------------ edit mode (gizmo, copy)
function startEdit(kind) {
  const shape = currentShape();
  const part = shape?.parts.find((x) => x.index === ui.p);
  if (!part || ui.q == null) return;
  ui.editing = kind;
  viewer.startEdit(drawnObb(part), 'translate');
  explore.setGizmoMode('translate');
  updateButtons();
  setStatus(kind === 'copy'
    ? 'place the copy of the part with the gizmo (it must cross the OBB of q), then Accept'
    : 'move, rotate or scale the OBB (W/E/R), then Accept');
}

function cancelEdit() {
  if (!ui.editing) return;
  ui.editing = null;
  viewer.stopEdit();
  updateButtons();
  setStatus('edit cancelled');
}

async function acceptEdit() {
  if (!ui.editing) return;
  const kind = ui.editing;
  let step;
  if (kind === 'gizmo') {
    step = { op: 'gizmo', matrix: viewer.editTransform().toArray() }; // column-major
  } else {
    const t = viewer.editTransformAboutCenter();
    step = { op: 'copy_part', part: ui.p, to: ui.q, translate: t.translate, scale: t.scale };
    if (t.rotate.radians > 1e-9) step.rotate = t.rotate;
    const label = explore.proxyLabel();
    if (label) step.label = label;
  }
  ui.editing = null;
  viewer.stopEdit();
  updateButtons();
  try {
    pendingPreview++;
    const res = await session.run([step, bestFitStep()].filter(Boolean));
    if (res.mesh_changed) await reloadSessionMesh();
    explore.setSliderValues(selectedEdge()?.parameters || [], { force: true });
    await showFits(res.results?.[1]?.result || [], 0);
    const notices = (res.results || []).flatMap((r) => r.notices || []);
    setStatus((kind === 'copy' ? 'part copied' : 'OBB edit accepted') + (notices.length ? ': ' + notices.join('; ') : ''));
    reportTiming(res);
  } catch (e) {
    showError(e, kind === 'copy' ? 'copy part' : 'gizmo');
    hook.errors.push(e.message);
    try { await session.refresh(); await reloadSessionMesh(); } catch { /* keep the message */ }
  } finally {
    pendingPreview--;
  }
}

// ------------------------------------------------------------------ misc
function fmt(x) { return x == null ? '—' : Number(x).toFixed(1); }

function reportTiming(res) {
  if (res?.timing_ms?.engine != null) setTiming(`engine ${fmt(res.timing_ms.engine)} ms`);
}

// ------------------------------------------------------------------ start
async function start() {
  try {
    setStatus('loading the collection…', { busy: true });
    await loadCollection();
    performance.mark('partsynth:collection');
    let resumed = false;
    try {
      ({ resumed } = await session.open());
    } catch (e) {
      if (!(e instanceof ApiError) || e.status !== 409) throw e;
      // No session without an analyzed collection: the parameterization comes first.
      await coanalysis.setActive(true); // the stored shapes can still be co-analyzed and painted
      hook.ready = true;
      hook.readyAt = performance.now();
      setStatus(`${e.message} — run the parameterization first`, { error: true });
      return;
    }
    hook.sessionId = session.id;
    performance.mark('partsynth:session');
    applyState(session.state);
    if (session.state?.has_shape) {
      await reloadSessionMesh({ refit: true });
      if (session.state.last_fits?.length && selectedEdge()) await showFits(session.state.last_fits, 0);
    } else if (ui.collection.shapes?.length) {
      await selectShape(ui.collection.shapes[0].name);
    }
    performance.mark('partsynth:shape');
    await viewer.nextFrame();
    performance.mark('partsynth:ready');
    hook.loadMs = performance.now() - t_start;
    hook.readyAt = performance.now(); // since navigation start
    hook.ready = true;
    setStatus(`${resumed ? 'session resumed' : 'new session'} · ${ui.collection.analyzed ? 'click a part, shift-click an adjacent one' : 'run the parameterization to explore'}`);
    document.body.dataset.ready = '1';
    // Not needed for the first paint: the preview's renderer and shader, before the first fit.
    setTimeout(() => viewer.warmUpPreview().catch(() => {}), 0);
  } catch (e) {
    showError(e, 'start');
    hook.errors.push(e.message);
  }
}

start();
