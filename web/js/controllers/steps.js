// The session on the page: runs script steps, applies the session state to the store and the
// panels, reloads the session mesh, and turns picks into part and edge selections.
import { api } from '../api.js';
import { decodeMesh } from '../mesh.js';
import { setStatus, showError, setText, setTiming } from '../status.js';
import { adjacentParts } from '../panels/explore.js';
import { formatFigure, historyText, selectedEdgeOf, selectionAfterState } from '../page_model.js';

export class StepController {
  /** `app`: the store, the session client, the viewer, the panels and the other controllers. */
  constructor(app) {
    this.app = app;
  }

  currentShape() {
    return this.app.session.state?.shape || null;
  }

  selectedEdge() {
    return selectedEdgeOf(this.currentShape());
  }

  applyState(state) {
    this.app.hook.state = state;
    const { p, q } = this.app.store.get();
    this.app.store.set(selectionAfterState(state?.shape || null, { p, q }));
    this.render();
  }

  render() {
    const { session, store, panels, viewer } = this.app;
    const state = session.state;
    const shape = this.currentShape();
    const { p, q, relations } = store.get();
    setText(document.getElementById('shape-name'), shape ? shape.name : '(no shape)');
    setText(document.getElementById('caption-current'), shape ? `current: ${shape.name}` : '');
    setText(document.getElementById('history-info'), historyText(state));
    panels.collection.setCurrent(shape?.origin_shape || null);
    panels.coanalysis.setShapeByName(shape?.origin_shape || null);
    panels.explore.setParts(shape, p, q);
    const edge = q != null ? this.selectedEdge() : null;
    panels.explore.setEdge(edge, edge?.relation ? relations.get(edge.relation) : null);
    panels.explore.setHistory(state);
    viewer.setOverlay(state, { p, q });
    this.updateButtons();
  }

  updateButtons() {
    const state = this.app.session.state;
    const { q, p, fits, editing, collection } = this.app.store.get();
    this.app.panels.explore.setButtons({
      hasShape: !!state?.has_shape,
      hasEdge: !!this.selectedEdge() && q != null,
      hasP: p != null,
      hasFit: fits.length > 0,
      canUndo: !!state?.can_undo,
      canRedo: !!state?.can_redo,
      editing: !!editing,
      analyzed: !!collection?.analyzed,
    });
  }

  async reloadMesh({ refit = false } = {}) {
    const { viewer, session, panels } = this.app;
    const shape = this.currentShape();
    if (panels.coanalysis.active) return; // the co-analysis view shows the stored shape
    if (!shape) {
      viewer.clearCurrent();
      return;
    }
    const buf = await api.sessionMesh(session.id);
    viewer.setCurrentMesh(decodeMesh(buf), { refit: refit || !viewer.current });
  }

  /** Reload the state and mesh after a failing step (the session keeps the states before it). */
  async recover(e, context) {
    showError(e, context);
    this.app.hook.errors.push(e.message);
    try {
      await this.app.session.refresh();
      await this.reloadMesh();
    } catch {
      /* keep the message */
    }
  }

  /** Run steps; refresh the mesh when the server says so. Errors go to the status bar. */
  async act(steps, done = null, { refit = false, fits = true } = {}) {
    const { session, edit } = this.app;
    if (this.app.store.get().editing) edit.cancel();
    try {
      const res = await session.run(steps);
      if (res.mesh_changed) await this.reloadMesh({ refit });
      if (fits) await this.app.fits.refresh({ quiet: true });
      setStatus(done || 'ready');
      reportTiming(res);
      return res;
    } catch (e) {
      await this.recover(e, steps.map((s) => s.op).join(', '));
      return null;
    }
  }

  /** Forget the part, edge and fit selection (a new shape is coming). */
  clearSelection() {
    this.app.store.set({ p: null, q: null, fits: [], chosenFit: 0 });
  }

  async selectShape(name) {
    this.clearSelection();
    this.app.fits.clearPreview();
    this.app.panels.explore.setFits([], 0);
    await this.act([{ op: 'select_shape', shape: name }], `shape ${name}`, { refit: true, fits: false });
  }

  onPick({ part, shift }) {
    const { p, editing } = this.app.store.get();
    if (editing) return;
    if (part == null || part < 0) {
      if (!shift) this.pickPart(null);
      return;
    }
    if (shift && p != null && part !== p) {
      if (!adjacentParts(this.currentShape(), p).includes(part)) {
        setStatus(`parts ${p} and ${part} are not adjacent`, { error: true });
        return;
      }
      this.selectEdge(p, part);
      return;
    }
    this.pickPart(part);
  }

  pickPart(p) {
    this.app.store.set({ p, q: null });
    const part = this.currentShape()?.parts.find((x) => x.index === p);
    this.render();
    if (part) setStatus(`part ${p} (${part.label_name}) selected: shift-click an adjacent part or pick q`);
  }

  async selectEdge(p, q) {
    if (p == null || q == null) return;
    this.app.store.set({ p, q });
    const r = await this.act([{ op: 'select_edge', edge: [p, q] }], null, { fits: false });
    if (r) {
      const e = this.selectedEdge();
      setStatus(`edge ${p}–${q}${e?.relation ? ' (' + e.relation + ')' : ''} selected`);
      await this.app.fits.refresh({ quiet: true });
    }
  }
}

export function reportTiming(res) {
  if (res?.timing_ms?.engine != null) setTiming(`engine ${formatFigure(res.timing_ms.engine)} ms`);
}
