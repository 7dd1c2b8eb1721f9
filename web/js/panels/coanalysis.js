// The co-analysis panels (thesis §5.4, Figure 5.1: features, segmentation, co-analysis) and
// manual label painting. The panel shows one collection shape as it is stored (its mesh and
// labels from GET /api/shapes/{i}/mesh) while its "co-analysis view" is on:
// - feature weights (0 disables a feature) and one feature drawn as a color map per face, with
//   a legend of its min and max (GET /api/shapes/{i}/features);
// - the segmentation and clustering algorithms with their counts and refinement, run as a
//   coanalyze job with a progress bar (POST /api/jobs, polled by jobs.js; Cancel = DELETE);
// - painting: click a face to give it the current label, shift-click to paint its connected
//   segment (edge-connected faces sharing the clicked face's label), ctrl-click to pick the
//   clicked face's label as the current one; Save writes PUT /api/shapes/{i}/labels.
// Unsaved paint is kept per shape while the page lives (switching shapes keeps it), counted in
// the panel, and a page unload with unsaved paint asks first.
// The engine does the math; the page only maps values to colors and edits label arrays.
import * as THREE from 'three';
import { api } from '../api.js';
import { decodeMesh } from '../mesh.js';
import { JobRunner } from '../jobs.js';
import { setStatus, showError } from '../status.js';

/** Color stops of the continuous feature map (viridis), from min to max. */
const RAMP = ['#440154', '#3b528b', '#21918c', '#5ec962', '#fde725'].map((c) => new THREE.Color(c));

/** The ramp color of t in [0, 1] (clamped), into `out`. */
export function rampColor(t, out = new THREE.Color()) {
  const x = Math.min(1, Math.max(0, Number.isFinite(t) ? t : 0)) * (RAMP.length - 1);
  const i = Math.min(RAMP.length - 2, Math.floor(x));
  return out.copy(RAMP[i]).lerp(RAMP[i + 1], x - i);
}

/** A distinct color for category k of a categorical feature (the Shape Context cluster index). */
export function categoryColor(k, out = new THREE.Color()) {
  return out.setHSL(((k * 0.618034) % 1 + 1) % 1, 0.65, 0.55);
}

/**
 * Edge-connected face neighbours of a PSM1 mesh (vertices welded by position, so a seam of
 * duplicated vertices still connects): an array of arrays of face indices.
 */
export function faceNeighbours(mesh) {
  const { nv, nf, positions: P, indices: I } = mesh;
  const weld = new Int32Array(nv);
  const byPos = new Map();
  for (let v = 0; v < nv; ++v) {
    const key = `${P[3 * v]},${P[3 * v + 1]},${P[3 * v + 2]}`;
    let id = byPos.get(key);
    if (id === undefined) { id = byPos.size; byPos.set(key, id); }
    weld[v] = id;
  }
  const edges = new Map();
  const nb = Array.from({ length: nf }, () => []);
  for (let f = 0; f < nf; ++f) {
    for (let c = 0; c < 3; ++c) {
      const a = weld[I[3 * f + c]], b = weld[I[3 * f + (c + 1) % 3]];
      if (a === b) continue;
      const key = a < b ? a * nv + b : b * nv + a;
      const others = edges.get(key);
      if (others) {
        for (const g of others) if (g !== f) { nb[f].push(g); nb[g].push(f); }
        others.push(f);
      } else edges.set(key, [f]);
    }
  }
  return nb;
}

/** Faces edge-connected to `start` through faces whose label equals start's label. */
export function connectedSegment(neighbours, labels, start) {
  const label = labels[start];
  const seen = new Uint8Array(labels.length);
  const out = [start];
  seen[start] = 1;
  for (let i = 0; i < out.length; ++i)
    for (const g of neighbours[out[i]])
      if (!seen[g] && labels[g] === label) { seen[g] = 1; out.push(g); }
  return out;
}

const $ = (id) => document.getElementById(id);

export class CoanalysisPanel {
  /**
   * @param viewer   the model viewer (its current mesh is replaced while the view is on)
   * @param palette  () => label colors (THREE.Color by label index)
   * @param onView   (active) => … the view was switched on/off (off: show the session shape again)
   * @param onCollectionChanged  async () => … labels changed in the database (reload the collection)
   */
  constructor({ viewer, palette, onView, onCollectionChanged }) {
    Object.assign(this, { viewer, palette, onView, onCollectionChanged });
    this.options = null;        // GET /api/coanalysis/options
    this.labels = [];           // the collection's labels [{index, name, color}]
    this.shapes = null;         // the collection's shapes (ShapeIndex: at(i), named(name))
    this.shapeIndex = null;     // the collection shape of the view
    this.mesh = null;           // its decoded mesh; mesh.labels is the edited labeling
    this.neighbours = null;     // faceNeighbours(mesh), built on the first shift-click
    this.stored = null;         // Int32Array: the labels as the database has them
    this.unsaved = new Map();   // shape name -> Int32Array of unsaved painted labels
    this.feature = null;        // {feature, values, min, max, categories} of the color map
    this.active = false;
    this.loadToken = 0;

    this.el = {
      view: $('coanalysis-view'), weights: $('feature-weights'), map: $('feature-map'),
      legend: $('feature-legend'), legendMin: $('feature-min'), legendMax: $('feature-max'),
      ramp: $('feature-ramp'), seg: $('seg-method'), segCount: $('seg-count'),
      cluster: $('cluster-method'), clusterCount: $('cluster-count'), refine: $('coanalysis-refine'),
      keepNames: $('coanalysis-keep-names'), run: $('run-coanalysis'), cancel: $('cancel-coanalysis'), state: $('coanalysis-state'),
      progress: $('coanalysis-progress'), paint: $('paint-mode'), paintLabel: $('paint-label'),
      swatch: $('paint-swatch'), newLabel: $('new-label-name'), addLabel: $('add-label'),
      save: $('save-labels'), revert: $('revert-labels'), paintState: $('paint-state'),
      shape: $('coanalysis-shape'),
    };
    this.jobs = new JobRunner({
      onProgress: (j) => this._progress(j),
      onDone: (j) => this._jobDone(j),
      onFailed: (j) => this._jobEnded(j),
      onError: (e) => this._jobError(e),
    });
    this.jobId = null;
    this.jobLog = [];           // every status the page showed (tests)

    viewer.colorOverride = (geometry, mesh) => this._colorFeature(geometry, mesh);
    this.el.view.addEventListener('change', () => this.setActive(this.el.view.checked));
    this.el.map.addEventListener('change', () => this._chooseFeature(this.el.map.value));
    this.el.paint.addEventListener('change', () => {
      if (this.el.paint.checked) {
        this.el.map.value = '';
        this._chooseFeature('');
        this.setActive(true);
      }
      this._renderPaintState();
    });
    this.el.paintLabel.addEventListener('change', () => this._renderSwatch());
    this.el.seg.addEventListener('change', () => this._renderCounts());
    this.el.cluster.addEventListener('change', () => this._renderCounts());
    this.el.run.addEventListener('click', () => this.run());
    this.el.cancel.addEventListener('click', () => this.cancel());
    this.el.save.addEventListener('click', () => this.save());
    this.el.revert.addEventListener('click', () => this.revert());
    this.el.addLabel.addEventListener('click', () => this.addLabel());
    window.addEventListener('beforeunload', (e) => {
      if (!this.unsaved.size) return;
      e.preventDefault();
      e.returnValue = ''; // the browser asks "leave the page?"
    });
  }

  // ---------------------------------------------------------------- setup
  /** Load the options and fill the controls. */
  async init() {
    try {
      this.options = await api.coanalysisOptions();
    } catch (e) { showError(e, 'co-analysis options'); return; }
    const o = this.options;
    this.el.weights.replaceChildren(...o.features.map((f) => {
      const l = document.createElement('label');
      l.title = f.title;
      const input = document.createElement('input');
      Object.assign(input, { type: 'number', min: '0', step: '0.1', value: String(f.weight) });
      input.dataset.feature = f.name;
      input.id = `weight-${f.name}`;
      l.append(document.createTextNode(f.name + ' '), input);
      return l;
    }));
    this.el.map.replaceChildren(new Option('— labels —', ''),
      ...o.features.map((f) => new Option(`${f.name}: ${f.title}`, f.name)));
    this.el.seg.replaceChildren(...o.segmentation.map((s) => new Option(s.name, s.name)));
    this.el.cluster.replaceChildren(...o.clustering.map((c) => new Option(c.name, c.name)));
    const d = o.defaults;
    this.el.seg.value = d.segment;
    this.el.cluster.value = d.cluster;
    this.el.segCount.value = d.segments;
    this.el.clusterCount.value = d.clusters;
    this.el.segCount.max = this.el.clusterCount.max = String(o.limits?.segments?.[1] ?? 1000);
    this.el.refine.checked = !!d.refine;
    this.el.keepNames.checked = !!d.keep_names;
    this._renderCounts();
  }

  /** The collection answer changed: its labels (paint choices) and shapes (a ShapeIndex). */
  setCollection(c, shapes) {
    this.labels = c.labels || [];
    this.shapes = shapes;
    const keep = this.el.paintLabel.value;
    this.el.paintLabel.replaceChildren(new Option('unlabeled (−1)', '-1'),
      ...this.labels.map((l) => new Option(`${l.index}: ${l.name}`, String(l.index))));
    this.el.paintLabel.value = [...this.el.paintLabel.options].some((x) => x.value === keep) ? keep
      : (this.labels.length ? '0' : '-1');
    this._renderSwatch();
    if (this.shapeIndex == null && shapes.total) this.shapeIndex = 0;
    this._renderPaintState();
  }

  /** The shape the view shows (collection index); reloads it when the view is on. */
  async setShape(index) {
    if (index == null || index === this.shapeIndex) return;
    this._keepUnsaved();
    this.shapeIndex = index;
    if (this.active) await this.load();
    else this._renderPaintState();
  }

  setShapeByName(name) {
    const s = this.shapes?.named(name);
    if (s && this.shapeIndex !== s.index && !this.active) this.shapeIndex = s.index;
  }

  /** Switch the co-analysis view (the stored shape in the viewer) on or off. */
  async setActive(on) {
    this.el.view.checked = on;
    if (on === this.active) { if (on && !this.mesh) await this.load(); return; }
    this.active = on;
    if (on) {
      await this.load();
    } else {
      this._keepUnsaved();
      this.el.paint.checked = false;
      this.el.map.value = '';
      this.feature = null;
      this.mesh = null;
      this.el.legend.hidden = true;
      this._renderPaintState();
    }
    this.onView?.(on);
  }

  get shapeName() { return this.shapeIndex == null ? null : this.shapes?.at(this.shapeIndex)?.name ?? null; }

  /** Fetch the stored mesh of the current shape and show it (with its unsaved paint, if any). */
  async load({ refit = false } = {}) {
    if (this.shapeIndex == null) return;
    const token = ++this.loadToken;
    const index = this.shapeIndex;
    try {
      const mesh = decodeMesh(await api.shapeMesh(index));
      if (token !== this.loadToken) return;
      mesh.labels = new Int32Array(mesh.labels); // editable, detached from the buffer
      this.stored = new Int32Array(mesh.labels);
      const pending = this.unsaved.get(this.shapeName);
      if (pending && pending.length === mesh.nf) mesh.labels.set(pending);
      this.mesh = mesh;
      this.neighbours = null;
      const sameShape = this.viewer.current && this.viewer.current.mesh.nf === mesh.nf && !refit;
      this.viewer.setOverlay(null, { p: null, q: null });
      this.viewer.setCurrentMesh(mesh, { refit: !sameShape });
      if (this.el.map.value) await this._chooseFeature(this.el.map.value);
      this._renderPaintState();
      await this.viewer.nextFrame();
    } catch (e) { showError(e, 'co-analysis view'); }
  }

  // ---------------------------------------------------------------- feature color map
  async _chooseFeature(name) {
    if (!name) {
      this.feature = null;
      this.el.legend.hidden = true;
      this.viewer.recolor();
      return;
    }
    this.el.paint.checked = false;
    this._renderPaintState();
    if (!this.active) { await this.setActive(true); return; } // load() comes back here
    const index = this.shapeIndex;
    try {
      setStatus(`computing ${name} of ${this.shapeName}…`, { busy: true });
      const f = await api.shapeFeature(index, name);
      if (index !== this.shapeIndex || this.el.map.value !== name) return;
      this.feature = { ...f, values: Float32Array.from(f.values) };
      this._renderLegend();
      this.viewer.recolor();
      await this.viewer.nextFrame();
      setStatus(`${name} of ${this.shapeName}: ${fmt(f.min)} … ${fmt(f.max)}`);
    } catch (e) { showError(e, `feature ${name}`); }
  }

  /** viewer.colorOverride: per-face feature colors while a feature map is shown. */
  _colorFeature(geometry, mesh) {
    const f = this.feature;
    if (!this.active || !f || mesh !== this.mesh || f.values.length !== mesh.nf) return false;
    const a = geometry.getAttribute('color');
    const arr = a.array;
    const span = f.max - f.min;
    const c = new THREE.Color();
    for (let i = 0; i < mesh.nf; ++i) {
      if (f.categories > 0) categoryColor(Math.round(f.values[i]), c);
      else rampColor(span > 0 ? (f.values[i] - f.min) / span : 0.5, c);
      for (let k = 0; k < 3; ++k) { arr[9 * i + 3 * k] = c.r; arr[9 * i + 3 * k + 1] = c.g; arr[9 * i + 3 * k + 2] = c.b; }
    }
    a.needsUpdate = true;
    return true;
  }

  _renderLegend() {
    const f = this.feature;
    this.el.legend.hidden = !f;
    if (!f) return;
    this.el.legendMin.textContent = fmt(f.min);
    this.el.legendMax.textContent = fmt(f.max);
    const cv = this.el.ramp;
    const ctx = cv.getContext('2d');
    const w = cv.width, h = cv.height;
    const c = new THREE.Color();
    const k = Math.max(1, Math.round(f.max - f.min) + 1);
    for (let x = 0; x < w; ++x) {
      const t = x / (w - 1);
      if (f.categories > 0) categoryColor(Math.min(k - 1, Math.floor(t * k)) + Math.round(f.min), c);
      else rampColor(t, c);
      ctx.fillStyle = `#${c.getHexString()}`;
      ctx.fillRect(x, 0, 1, h);
    }
    this.el.legend.title = f.categories > 0 ? `${f.feature}: cluster index 0…${f.categories - 1}` : f.feature;
  }

  // ---------------------------------------------------------------- co-analysis job
  /** The job request from the controls. @throws Error naming a bad control. */
  request() {
    const weights = {};
    for (const input of this.el.weights.querySelectorAll('input[data-feature]')) {
      const v = Number(input.value);
      if (input.value.trim() === '' || !Number.isFinite(v) || v < 0)
        throw new Error(`weight of ${input.dataset.feature} must be a number >= 0 (0 disables it)`);
      weights[input.dataset.feature] = v;
    }
    const int = (el, what) => {
      const v = Number(el.value);
      if (!Number.isInteger(v) || v < 1) throw new Error(`${what} must be a whole number >= 1`);
      return v;
    };
    return {
      segment: this.el.seg.value, segments: int(this.el.segCount, 'segments'),
      cluster: this.el.cluster.value, clusters: int(this.el.clusterCount, 'clusters'),
      refine: this.el.refine.checked, keep_names: this.el.keepNames.checked, weights,
    };
  }

  async run() {
    let body;
    try { body = this.request(); } catch (e) { this._state(e.message, { error: true }); showError(e, 'co-analysis'); return; }
    this._keepUnsaved();
    if (this.unsaved.size && !window.confirm(`Co-analysis replaces every shape's labels; discard the unsaved paint of ${[...this.unsaved.keys()].join(', ')}?`)) return;
    this.unsaved.clear();
    this.jobLog = [];
    this.el.run.disabled = true;
    this.el.cancel.hidden = false;
    this.el.progress.hidden = false;
    this.el.progress.value = 0;
    this._state('starting…');
    await this.jobs.start('coanalyze', body);
  }

  async cancel() {
    if (!this.jobId) return;
    try { await api.cancelJob(this.jobId); this._state('cancelling…'); } catch (e) { showError(e, 'cancel'); }
  }

  _progress(j) {
    this.jobId = j.job;
    this.jobLog.push({ state: j.state, progress: j.progress || 0, message: j.message });
    this.el.progress.hidden = false;
    this.el.progress.value = j.progress || 0;
    this._state(`${j.message || j.state} ${Math.round((j.progress || 0) * 100)}%`);
  }

  async _jobDone(j) {
    this._progress(j);
    this._endJob();
    // The job's message carries per label its share of the shapes and of the area, and says
    // "degenerate result" when the labeling collapsed: shown as a warning then.
    this._state(`done: ${j.message}`, { error: /degenerate result/.test(j.message || '') });
    this.el.progress.value = 1;
    await this.onCollectionChanged?.();
    await this.setActive(true);
    await this.load();
    setStatus(`co-analysis done: ${j.message}; run the parameterization to explore with the new labels`);
  }

  _jobEnded(j) {
    this.jobLog.push({ state: j.state, progress: j.progress || 0, message: j.message, error: j.error });
    this._endJob();
    const what = j.state === 'cancelled' ? 'cancelled: the labels are unchanged' : `failed: ${j.error || j.message}`;
    this._state(what, { error: j.state !== 'cancelled' });
    if (j.state === 'cancelled') setStatus(`co-analysis ${what}`);
    else showError(new Error(j.error || 'the job failed'), 'co-analysis');
  }

  _jobError(e) {
    this.jobLog.push({ state: 'error', error: e.message });
    this._endJob();
    this._state(e.message, { error: true });
    showError(e, 'co-analysis');
  }

  _endJob() {
    this.jobId = null;
    this.el.run.disabled = false;
    this.el.cancel.hidden = true;
  }

  _state(text, { error = false } = {}) {
    this.el.state.textContent = text;
    this.el.state.classList.toggle('error', error);
  }

  // ---------------------------------------------------------------- painting
  get currentLabel() { return Number(this.el.paintLabel.value); }

  set currentLabel(l) {
    this.el.paintLabel.value = String(l);
    this._renderSwatch();
  }

  /** A viewer pick; returns true when painting consumed it. */
  handlePick({ face, shift = false, ctrl = false }) {
    if (!this.active || !this.el.paint.checked) return false;
    if (!this.mesh || face == null || face < 0 || face >= this.mesh.nf) return true;
    const labels = this.mesh.labels;
    if (ctrl) {
      this.currentLabel = labels[face];
      setStatus(`current label: ${this._labelName(labels[face])} (picked from face ${face})`);
      return true;
    }
    const l = this.currentLabel;
    let faces = [face];
    if (shift) {
      this.neighbours ??= faceNeighbours(this.mesh);
      faces = connectedSegment(this.neighbours, labels, face);
    }
    for (const f of faces) labels[f] = l;
    this._keepUnsaved();
    this.viewer.recolor();
    this._renderPaintState();
    setStatus(`${faces.length} face${faces.length === 1 ? '' : 's'} painted ${this._labelName(l)} (unsaved)`);
    return true;
  }

  /** Remember the current shape's paint when it differs from the stored labels. */
  _keepUnsaved() {
    const name = this.shapeName;
    if (!this.mesh || !this.stored || !name) return;
    if (equalArrays(this.mesh.labels, this.stored)) this.unsaved.delete(name);
    else this.unsaved.set(name, new Int32Array(this.mesh.labels));
  }

  async save() {
    this._keepUnsaved();
    const entries = [...this.unsaved.entries()];
    if (!entries.length) return;
    try {
      for (const [name, labels] of entries) {
        const s = this.shapes?.named(name);
        if (!s) throw new Error(`shape ${name} is no longer in the collection`);
        setStatus(`saving the labels of ${name}…`, { busy: true });
        await api.putLabels(s.index, Array.from(labels));
        this.unsaved.delete(name);
        if (name === this.shapeName) this.stored = new Int32Array(labels);
      }
      this._renderPaintState();
      await this.onCollectionChanged?.();
      setStatus(`labels of ${entries.map(([n]) => n).join(', ')} saved`);
    } catch (e) {
      this._renderPaintState();
      showError(e, 'save labels');
    }
  }

  revert() {
    if (this.mesh && this.stored) this.mesh.labels.set(this.stored);
    if (this.shapeName) this.unsaved.delete(this.shapeName);
    this.viewer.recolor();
    this._renderPaintState();
  }

  async addLabel() {
    const name = this.el.newLabel.value.trim();
    if (!name) { setStatus('type the new label\'s name first', { error: true }); return; }
    try {
      const l = await api.addLabel(name);
      this.el.newLabel.value = '';
      await this.onCollectionChanged?.();
      this.currentLabel = l.index;
      setStatus(`label ${l.name} added`);
    } catch (e) { showError(e, 'add label'); }
  }

  _labelName(l) { return l < 0 ? 'unlabeled' : (this.labels.find((x) => x.index === l)?.name ?? `label ${l}`); }

  _renderSwatch() {
    const l = this.labels.find((x) => x.index === this.currentLabel);
    this.el.swatch.style.background = l ? l.color : '#777777';
  }

  _renderCounts() {
    const seg = this.options?.segmentation.find((s) => s.name === this.el.seg.value);
    const cl = this.options?.clustering.find((c) => c.name === this.el.cluster.value);
    this.el.segCount.disabled = !!seg && !seg.parameters.includes('segments');
    this.el.clusterCount.disabled = !!cl && !cl.parameters.includes('clusters');
  }

  _renderPaintState() {
    const n = this.unsaved.size;
    const here = this.shapeName && this.unsaved.has(this.shapeName);
    this.el.save.disabled = n === 0;
    this.el.revert.disabled = !here;
    this.el.paintState.textContent = n ? `unsaved: ${[...this.unsaved.keys()].join(', ')}` : (this.mesh ? 'saved' : '');
    this.el.paintState.classList.toggle('error', n > 0);
    this.el.shape.textContent = this.active && this.shapeName ? `showing stored ${this.shapeName}` : '';
  }

  // ---------------------------------------------------------------- test hooks
  /** A client point where a click hits `face` (its centroid, visible), or null. */
  canvasPointForFace(face) {
    const cur = this.viewer.current;
    if (!cur || face < 0 || face >= cur.mesh.nf) return null;
    const pos = cur.geometry.getAttribute('position').array;
    const c = new THREE.Vector3((pos[9 * face] + pos[9 * face + 3] + pos[9 * face + 6]) / 3,
      (pos[9 * face + 1] + pos[9 * face + 4] + pos[9 * face + 7]) / 3,
      (pos[9 * face + 2] + pos[9 * face + 5] + pos[9 * face + 8]) / 3);
    const s = this.viewer.toClient(c);
    const x = Math.round(s.x), y = Math.round(s.y);
    return this.viewer.pick(x, y)?.face === face ? { x, y } : null;
  }

  /** Hook state for tests. */
  snapshot() {
    return {
      active: this.active, shapeIndex: this.shapeIndex, shapeName: this.shapeName,
      labels: this.mesh ? Array.from(this.mesh.labels) : null,
      stored: this.stored ? Array.from(this.stored) : null,
      unsaved: [...this.unsaved.keys()], currentLabel: this.currentLabel,
      feature: this.feature ? { feature: this.feature.feature, min: this.feature.min, max: this.feature.max } : null,
    };
  }

  /** The color (r, g, b in 0..1) the current shape's face f is drawn with. */
  faceColor(f) {
    const a = this.viewer.current?.geometry.getAttribute('color').array;
    return a ? [a[9 * f], a[9 * f + 1], a[9 * f + 2]] : null;
  }
}

function equalArrays(a, b) {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; ++i) if (a[i] !== b[i]) return false;
  return true;
}

function fmt(x) {
  if (x == null || !Number.isFinite(x)) return '—';
  const a = Math.abs(x);
  return a !== 0 && (a < 1e-3 || a >= 1e4) ? x.toExponential(2) : String(Number(x.toPrecision(4)));
}

