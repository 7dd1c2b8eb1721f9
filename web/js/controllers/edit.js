// Edit mode: the OBB gizmo (the `gizmo` step) and placing a copy of a part (`copy_part`).
import { drawnObb } from '../viewer.js';
import { setStatus } from '../status.js';
import { editStep, noticesOf } from '../page_model.js';
import { reportTiming } from './steps.js';

export class EditController {
  /** `app`: the store, the session client, the viewer, the explore panel, the other controllers. */
  constructor(app) {
    this.app = app;
  }

  get editing() {
    return this.app.store.get().editing;
  }

  start(kind) {
    const { store, viewer, panels, steps } = this.app;
    const { p, q } = store.get();
    const part = steps.currentShape()?.parts.find((x) => x.index === p);
    if (!part || q == null) return;
    store.set({ editing: kind });
    viewer.startEdit(drawnObb(part), 'translate');
    panels.explore.setGizmoMode('translate');
    steps.updateButtons();
    setStatus(kind === 'copy'
      ? 'place the copy of the part with the gizmo (it must cross the OBB of q), then Accept'
      : 'move, rotate or scale the OBB (W/E/R), then Accept');
  }

  /** Stop editing and give the viewer's controls back. */
  _stop() {
    this.app.store.set({ editing: null });
    this.app.viewer.stopEdit();
    this.app.steps.updateButtons();
  }

  cancel() {
    if (!this.editing) return;
    this._stop();
    setStatus('edit cancelled');
  }

  async accept() {
    const kind = this.editing;
    if (!kind) return;
    const { store, viewer, panels, session, steps, fits } = this.app;
    const { p, q } = store.get();
    const step = kind === 'gizmo'
      ? editStep('gizmo', { matrix: viewer.editTransform().toArray() }) // column-major
      : editStep('copy', { about: viewer.editTransformAboutCenter(), p, q, label: panels.explore.proxyLabel() });
    this._stop();
    try {
      await fits.whilePending(async () => {
        const res = await session.run([step, fits.bestFitStep()]);
        if (res.mesh_changed) await steps.reloadMesh();
        panels.explore.setSliderValues(steps.selectedEdge()?.parameters || [], { force: true });
        await fits.show(res.results?.[1]?.result || [], 0);
        const notices = noticesOf(res);
        setStatus((kind === 'copy' ? 'part copied' : 'OBB edit accepted') + (notices.length ? ': ' + notices.join('; ') : ''));
        reportTiming(res);
      });
    } catch (e) {
      await steps.recover(e, kind === 'copy' ? 'copy part' : 'gizmo');
    }
  }
}
