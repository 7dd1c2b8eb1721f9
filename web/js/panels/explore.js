// Parameterization & exploration panel (thesis §5.4, sixth panel; §4.4–4.5): run the
// parameterization, pick an adjacency edge with two drop-downs, move its one or two parameters
// with sliders drawn over the relation's density, choose among the k best fits, edit the OBB with
// a gizmo, copy / delete / proxy parts, Select (exchange), undo / redo, export.
import { drawDensity } from '../density.js';
import { setText } from '../status.js';

const $ = (id) => document.getElementById(id);

export class ExplorePanel {
  constructor(handlers) {
    this.h = handlers;
    this.partP = $('part-p');
    this.partQ = $('part-q');
    this.sliders = $('sliders');
    this.fits = $('fits');
    this.sliderEls = [];
    this.sliderKey = '';
    this.dragging = false;
    this.gesture = null;   // id of the slider drag in progress

    this.partP.addEventListener('change', () => handlers.onPickP(this.partP.value === '' ? null : Number(this.partP.value)));
    this.partQ.addEventListener('change', () => this.partQ.value !== '' && handlers.onPickQ(Number(this.partQ.value)));
    $('run-analyze').addEventListener('click', () => handlers.onAnalyze());
    $('select-fit').addEventListener('click', () => handlers.onSelectFit());
    $('edit-mode').addEventListener('click', () => handlers.onEdit('gizmo'));
    $('copy-part').addEventListener('click', () => handlers.onEdit('copy'));
    $('edit-accept').addEventListener('click', () => handlers.onAccept());
    $('edit-cancel').addEventListener('click', () => handlers.onCancel());
    $('delete-edge').addEventListener('click', () => handlers.onDeleteEdge());
    $('undo').addEventListener('click', () => handlers.onUndo());
    $('redo').addEventListener('click', () => handlers.onRedo());
    $('export-glb').addEventListener('click', () => handlers.onExport('glb'));
    $('export-obj').addEventListener('click', () => handlers.onExport('obj'));
    for (const id of ['fit-single', 'fit-all', 'omega', 'fit-k', 'exclude-self'])
      $(id).addEventListener('change', () => handlers.onFitOptions());
    for (const r of document.querySelectorAll('input[name=gizmo-mode]'))
      r.addEventListener('change', () => handlers.onGizmoMode(r.value));
    window.addEventListener('resize', () => this._redrawDensity());
  }

  fitOptions() {
    const omega = Number($('omega').value);
    const k = Math.max(1, Math.min(20, Math.round(Number($('fit-k').value) || 5)));
    return { all_relations: $('fit-all').checked, omega: omega >= 0 ? omega : 0.2, k,
      exclude_self: $('exclude-self').checked };
  }

  setAnalyzeState(text, { running = false, progress = null } = {}) {
    $('analyze-state').textContent = text;
    $('run-analyze').disabled = running;
    const bar = $('job-progress');
    bar.hidden = progress == null;
    if (progress != null) bar.value = progress;
  }

  setLabels(labels) {
    const sel = $('proxy-label');
    const keep = sel.value;
    sel.replaceChildren(new Option('same label', ''), ...labels.map((l) => new Option(`proxy: ${l.name}`, l.name)));
    sel.value = keep;
  }
  proxyLabel() { return $('proxy-label').value || null; }

  /** Fill the drop-downs: all parts for p, the parts adjacent to p for q. */
  setParts(shape, p, q) {
    const parts = shape?.parts || [];
    const name = (x) => `${x.index}: ${x.label_name || 'label ' + x.label}${x.origin?.copy ? ' (copy)' : ''}${x.origin?.exchanged ? ' *' : ''}`;
    // Rebuilt only when something shown changed (every slider answer carries the state).
    const key = JSON.stringify([parts.map(name), p, q, p == null ? [] : adjacentParts(shape, p)]);
    if (key === this.partsKey) return;
    this.partsKey = key;
    const optsP = [new Option('—', ''), ...parts.map((x) => new Option(name(x), String(x.index)))];
    this.partP.replaceChildren(...optsP);
    this.partP.value = p == null ? '' : String(p);
    const adj = p == null ? [] : adjacentParts(shape, p);
    const optsQ = [new Option(adj.length ? '—' : (p == null ? 'pick p first' : 'no adjacent part'), ''),
      ...adj.map((i) => new Option(name(parts[i]), String(i)))];
    this.partQ.replaceChildren(...optsQ);
    this.partQ.value = q == null ? '' : String(q);
  }

  /**
   * Sliders of the selected edge: one per parameter, over the edge's score range, with the
   * relation's density strip behind. Rebuilt only when the edge changes.
   */
  setEdge(edge, relation) {
    const key = edge ? `${edge.index}:${edge.p}:${edge.q}:${edge.relation}:${(edge.parameters || []).length}` : '';
    setText($('relation-info'), edge
      ? (edge.relation ? `relation ${edge.relation}${edge.mode ? ' · ' + edge.mode : ''}` : 'this label pair does not occur in the collection')
      : '');
    if (key !== this.sliderKey) {
      this.sliderKey = key;
      this.sliderEls = [];
      this.sliders.replaceChildren();
      const n = edge ? (edge.parameters || []).length : 0;
      for (let i = 0; i < n; ++i) {
        const min = edge.score_min?.[i] ?? relation?.score_range?.[i]?.[0] ?? -1;
        const max = edge.score_max?.[i] ?? relation?.score_range?.[i]?.[1] ?? 1;
        const wrap = document.createElement('div');
        wrap.className = 'slider';
        const head = document.createElement('div');
        head.className = 'slider-head';
        const label = document.createElement('span');
        label.textContent = `parameter ${i + 1}`;
        const value = document.createElement('span');
        value.className = 'value';
        head.append(label, value);
        const track = document.createElement('div');
        track.className = 'slider-track';
        const canvas = document.createElement('canvas');
        const input = document.createElement('input');
        input.type = 'range';
        input.min = String(min);
        input.max = String(max);
        input.step = String((max - min) / 200 || 0.01);
        input.id = `param-${i}`;
        input.dataset.testid = `slider-${i}`;
        input.setAttribute('aria-label', `parameter ${i + 1}`);
        track.append(canvas, input);
        wrap.append(head, track);
        this.sliders.appendChild(wrap);
        const el = { input, value, canvas, min, max, density: relation?.density?.[i], range: relation?.score_range?.[i] };
        this.sliderEls.push(el);
        input.addEventListener('input', () => {
          setText(el.value, Number(input.value).toFixed(3));
          this.h.onSlide(this.sliderEls.map((s) => Number(s.input.value)), this.gesture);
        });
        // One drag is one gesture: its moves are one undo step (X-Gesture, docs/API.md).
        input.addEventListener('pointerdown', () => { this.dragging = true; this.gesture = newGestureId(); });
        input.addEventListener('pointerup', () => { this.dragging = false; this.gesture = null; });
        input.addEventListener('change', () => { this.dragging = false; this.gesture = null; });
      }
      requestAnimationFrame(() => this._redrawDensity());
    }
    if (edge) this.setSliderValues(edge.parameters || []);
  }

  setSliderValues(values, { force = false } = {}) {
    if (this.dragging && !force) return;
    values.forEach((v, i) => {
      const s = this.sliderEls[i];
      if (!s) return;
      s.input.value = String(v);
      setText(s.value, Number(v).toFixed(3));
    });
  }

  sliderValues() { return this.sliderEls.map((s) => Number(s.input.value)); }

  _redrawDensity() {
    for (const s of this.sliderEls) {
      const r = s.range || [s.min, s.max];
      drawDensity(s.canvas, s.density, r[0], r[1], s.min, s.max);
    }
  }

  /** The k best fits as clickable previews (thumbnails drawn later by drawThumb). */
  setFits(fits, chosen) {
    // The same shapes as shown (a slider move within one neighbourhood): update in place, keep
    // the drawn thumbnails.
    const names = (fits || []).map((f) => `${f.shape}:${f.rank}`).join(' ');
    if (names && names === this.fitsShown && this.fits.children.length === fits.length) {
      fits.forEach((f, i) => {
        const d = this.fits.children[i];
        d.classList.toggle('chosen', i === chosen);
        d.title = `${f.rank ?? i + 1}. ${f.name} (distance ${Number(f.distance).toPrecision(3)})`;
        setText(d.querySelector('.dist'), Number(f.distance).toPrecision(3));
      });
      return;
    }
    this.fitsShown = names;
    this.fits.replaceChildren();
    (fits || []).forEach((f, i) => {
      const d = document.createElement('div');
      d.className = 'fit' + (i === chosen ? ' chosen' : '');
      d.dataset.rank = String(f.rank ?? i + 1);
      d.dataset.name = f.name;
      d.title = `${f.rank ?? i + 1}. ${f.name} (distance ${Number(f.distance).toPrecision(3)})`;
      const c = document.createElement('canvas');
      c.width = 54; c.height = 54;
      const n = document.createElement('div');
      n.textContent = f.name;
      const dist = document.createElement('div');
      dist.className = 'dist';
      dist.textContent = Number(f.distance).toPrecision(3);
      d.append(c, n, dist);
      d.addEventListener('click', () => this.h.onChooseFit(i));
      this.fits.appendChild(d);
    });
  }

  chooseFit(i) {
    this.fits.querySelectorAll('.fit').forEach((d, j) => d.classList.toggle('chosen', j === i));
  }

  fitCanvas(i) { return this.fits.querySelectorAll('.fit canvas')[i] || null; }

  setButtons({ hasShape, hasEdge, hasP, hasFit, canUndo, canRedo, editing, analyzed }) {
    $('select-fit').disabled = !(hasEdge && hasFit) || editing;
    $('edit-mode').disabled = !hasEdge || editing || !analyzed;
    $('copy-part').disabled = !hasEdge || editing;
    $('delete-edge').disabled = !hasEdge || editing;
    $('undo').disabled = !canUndo || editing;
    $('redo').disabled = !canRedo || editing;
    $('export-glb').disabled = !hasShape;
    $('export-obj').disabled = !hasShape;
    $('edit-accept').hidden = !editing;
    $('edit-cancel').hidden = !editing;
    $('gizmo-modes').hidden = !editing;
    this.partP.disabled = editing || !hasShape;
    this.partQ.disabled = editing || !hasP;
    for (const s of this.sliderEls) s.input.disabled = editing;
  }

  setGizmoMode(mode) {
    for (const r of document.querySelectorAll('input[name=gizmo-mode]')) r.checked = r.value === mode;
  }

  /** The history list; a new state appends its action instead of rebuilding the list. */
  setHistory(state) {
    const ol = $('history');
    const actions = state?.actions || [];
    const cur = state ? (state.cursor ?? (state.can_redo ? null : actions.length - 1)) : -1;
    const shown = this.historyShown || [];
    let same = 0;
    while (same < shown.length && same < actions.length && shown[same] === actions[same]) ++same;
    while (ol.children.length > same) ol.lastElementChild.remove();
    for (let i = same; i < actions.length; ++i) {
      const li = document.createElement('li');
      li.textContent = actions[i];
      ol.appendChild(li);
    }
    this.historyShown = actions.slice();
    ol.querySelector('li.current')?.classList.remove('current');
    ol.children[cur]?.classList.add('current');
    if (same < actions.length) // scrolled in the next frame, when the layout is done anyway
      requestAnimationFrame(() => { ol.scrollTop = ol.scrollHeight; });
  }
}

let gestures = 0;
/** A fresh id for the X-Gesture header of one slider drag. */
export function newGestureId() { return `drag-${Date.now().toString(36)}-${++gestures}`; }

/** Parts adjacent to p (from the state's edges), in index order. */
export function adjacentParts(shape, p) {
  const s = new Set();
  for (const e of shape?.edges || []) {
    if (e.p === p) s.add(e.q);
    else if (e.q === p) s.add(e.p);
  }
  return [...s].sort((a, b) => a - b);
}

/** The edge between p and q (either order), or null. */
export function findEdge(shape, p, q) {
  return (shape?.edges || []).find((e) => (e.p === p && e.q === q) || (e.p === q && e.q === p)) || null;
}
