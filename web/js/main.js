// The partsynth viewer: wires the model viewer, the panels and the server session together
// around one store (store.js). The controllers (controllers/) own the page's behaviour: the
// collection, the session's steps and state, the sliders and best fits, edit mode, export.
// The browser renders and collects input; every exploration/synthesis action is a script step
// sent to the server (docs/API.md), which does the math.
import { api, ApiError } from './api.js';
import { decodeMesh } from './mesh.js';
import { MeshCache } from './meshcache.js';
import { SessionClient } from './session.js';
import { setStatus, showError } from './status.js';
import { Thumbnails } from './thumbnails.js';
import { Viewer } from './viewer.js';
import { Store, initialPageModel } from './store.js';
import { keyCommand } from './page_model.js';
import { setupRenderingPanel } from './panels/rendering.js';
import { CollectionPanel } from './panels/collection.js';
import { ExplorePanel } from './panels/explore.js';
import { JobRunner } from './jobs.js';
import { CoanalysisPanel } from './panels/coanalysis.js';
import { RemixPanel } from './panels/remix.js';
import { CollectionController } from './controllers/collection.js';
import { StepController } from './controllers/steps.js';
import { FitsController } from './controllers/fits.js';
import { EditController } from './controllers/edit.js';
import { exportShape } from './controllers/download.js';

const t_start = performance.now();
performance.mark('partsynth:main'); // the modules are loaded and evaluated

// ------------------------------------------------------------------ the app: store and services
const viewer = new Viewer(document.getElementById('viewer'));
performance.mark('partsynth:viewer');
viewer.precompile();
performance.mark('partsynth:precompile');

const app = {
  store: new Store(initialPageModel()),
  viewer,
  session: new SessionClient(),
  meshes: new MeshCache(),
  thumbs: null,
  panels: {},
  hook: null,
};
const { store, session, meshes } = app;
app.collection = new CollectionController(app);
app.steps = new StepController(app);
app.fits = new FitsController(app);
app.edit = new EditController(app);
const { collection, steps, fits, edit } = app;

// The page's test and measurement hook (tests/e2e, docs/BENCHMARKS.md "Browser viewer").
const hook = {
  ready: false,
  state: null,
  lastFits: [],
  lastTiming: null,
  timings: [],
  preview: null, // {shape, name} of the previewed fit
  sessionId: null,
  errors: [],
  get busy() { return session.busy || fits.pending; },
  pickFace: (face, opts = {}) => steps.onPick({ face, part: viewer.current?.mesh.parts[face] ?? -1, shift: !!opts.shift }),
  canvasPointForPart: (part) => viewer.canvasPointForPart(part),
  gizmoHandlePoint: (name) => viewer.gizmoHandlePoint(name),
  gizmoMode: () => viewer.gizmoMode(),
  jobProgress: [], // {state, progress, message} as the page showed them
  thumbnailsRendered: () => app.thumbs.rendered,
  selection: () => ({ p: store.get().p, q: store.get().q }),
  loadMs: null,
  viewer,
};
app.hook = hook;
window.partsynth = hook;

// Not while the collection changes: shape indices shift when one is removed.
app.thumbs = new Thumbnails(viewer.renderer, { isBusy: () => hook.busy || !hook.ready || collection.changing });

session.addEventListener('busy', (e) => {
  if (e.detail && !document.getElementById('status').classList.contains('error')) setStatus('working…', { busy: true });
});

// ------------------------------------------------------------------ panels
setupRenderingPanel(viewer);

app.panels.collection = new CollectionPanel({
  thumbnails: {
    url: (s) => app.thumbs.url(collection.thumbnailKey(s)),
    request: (s, done) => app.thumbs.request(collection.thumbnailKey(s), () => {
      // By name at load time: indices shift when a shape is removed meanwhile.
      const cur = collection.shapeNamed(s.name);
      if (!cur) return Promise.reject(new Error(`${s.name} was removed`));
      return meshes.peek(cur.index) || api.shapeMesh(cur.index).then(decodeMesh);
    }, store.get().palette, (url) => done(url)),
  },
  onSelect: (s) => { app.panels.coanalysis.setShape(s.index); if (session.id) steps.selectShape(s.name); },
  onAdd: (file) => collection.add(file),
  onRemove: (s) => collection.remove(s),
});
/** Scroll the (virtualized) collection list to a shape's row: false when no row shows it. */
hook.revealShape = (name) => app.panels.collection.reveal(name);

app.panels.explore = new ExplorePanel({
  onPickP: (p) => steps.pickPart(p),
  onPickQ: (q) => steps.selectEdge(store.get().p, q),
  onSlide: (values, gesture) => fits.slide(gesture),
  onFitOptions: () => fits.refresh(),
  onChooseFit: (i) => fits.choose(i),
  onSelectFit: () => fits.exchange(),
  onEdit: (kind) => edit.start(kind),
  onAccept: () => edit.accept(),
  onCancel: () => edit.cancel(),
  onGizmoMode: (m) => viewer.setGizmoMode(m),
  onDeleteEdge: () => steps.act([{ op: 'delete_edge' }], 'edge deleted'),
  onUndo: () => steps.act([{ op: 'undo' }], 'undone'),
  onRedo: () => steps.act([{ op: 'redo' }], 'redone'),
  onExport: (format) => exportShape(session.id, format),
  onAnalyze: () => jobs.analyze(),
});
const explore = app.panels.explore;

const jobs = new JobRunner({
  onProgress: (job) => {
    hook.jobProgress.push({ state: job.state, progress: job.progress || 0, message: job.message });
    explore.setAnalyzeState(`${job.message || job.state} ${Math.round((job.progress || 0) * 100)}%`,
      { running: true, progress: job.progress || 0 });
  },
  onDone: async (job) => {
    hook.jobProgress.push({ state: job.state, progress: job.progress, message: job.message });
    await collection.load();
    explore.setAnalyzeState('parameterization done', { progress: 1 }); // the bar stays at 100 %
    if (!session.id) { // the page started before the collection was analyzed
      await session.open();
      hook.sessionId = session.id;
      steps.applyState(session.state);
    }
    // Sessions keep the old context until they select a shape again.
    // (The shape shown before may have been removed meanwhile: then the first one.)
    const origin = session.state?.shape?.origin_shape;
    const name = origin && collection.shapeNamed(origin) ? origin : store.get().shapes?.at(0)?.name;
    if (name) await steps.selectShape(name);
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
app.panels.coanalysis = new CoanalysisPanel({
  viewer,
  palette: () => store.get().palette,
  onView: (on) => { if (!on) steps.reloadMesh().then(() => steps.render()).catch((e) => showError(e, 'session mesh')); },
  onCollectionChanged: async () => { meshes.clear(); viewer.clearPreviewCache(); await collection.load(); },
});
hook.coanalysis = app.panels.coanalysis;
app.panels.coanalysis.init();

viewer.addEventListener('pick', (e) => { if (!app.panels.coanalysis.handlePick(e.detail)) steps.onPick(e.detail); });

// Remix panel: a kept shape opens by replaying its script in this session (then explore, export).
hook.remix = new RemixPanel({
  onOpen: async (script, name) => {
    steps.clearSelection();
    await steps.act(script, `remixed shape ${name}`, { refit: true, fits: false });
    steps.render();
  },
  onError: (e) => showError(e, 'remix'),
  onProgress: (j) => hook.jobProgress.push({ state: j.state, progress: j.progress, message: j.message }),
});

window.addEventListener('keydown', (e) => {
  if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
  const command = keyCommand(e, store.get().editing);
  if (!command) return;
  if (command === 'accept') edit.accept();
  else if (command === 'cancel') edit.cancel();
  else if (command.mode) { viewer.setGizmoMode(command.mode); explore.setGizmoMode(command.mode); }
  else if (command.op) { e.preventDefault(); steps.act([{ op: command.op }]); }
});

session.addEventListener('state', (e) => steps.applyState(e.detail));

// ------------------------------------------------------------------ start
async function start() {
  try {
    setStatus('loading the collection…', { busy: true });
    await collection.load({ fill: false });
    performance.mark('partsynth:collection');
    let resumed = false;
    try {
      ({ resumed } = await session.open());
    } catch (e) {
      if (!(e instanceof ApiError) || e.status !== 409) throw e;
      // No session without an analyzed collection: the parameterization comes first.
      await app.panels.coanalysis.setActive(true); // the stored shapes can still be co-analyzed and painted
      hook.ready = true;
      hook.readyAt = performance.now();
      setStatus(`${e.message} — run the parameterization first`, { error: true });
      collection.fill();
      return;
    }
    hook.sessionId = session.id;
    performance.mark('partsynth:session');
    steps.applyState(session.state);
    const c = store.get().collection;
    const first = store.get().shapes?.at(0);
    if (session.state?.has_shape) {
      await steps.reloadMesh({ refit: true });
      if (session.state.last_fits?.length && steps.selectedEdge()) await fits.show(session.state.last_fits, 0);
    } else if (first) {
      await steps.selectShape(first.name);
    }
    performance.mark('partsynth:shape');
    await viewer.nextFrame();
    performance.mark('partsynth:ready');
    hook.loadMs = performance.now() - t_start;
    hook.readyAt = performance.now(); // since navigation start
    hook.ready = true;
    setStatus(`${resumed ? 'session resumed' : 'new session'} · ${c.analyzed ? 'click a part, shift-click an adjacent one' : 'run the parameterization to explore'}`);
    document.body.dataset.ready = '1';
    collection.fill(); // the rest of the shape list, now that the page is shown
    // Not needed for the first paint: the preview's renderer and shader, before the first fit.
    setTimeout(() => viewer.warmUpPreview().catch(() => {}), 0);
  } catch (e) {
    showError(e, 'start');
    hook.errors.push(e.message);
  }
}

start();
