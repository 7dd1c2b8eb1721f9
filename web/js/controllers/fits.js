// Sliders and best fits: a slider move sends the parameters and asks for the k best fits; the
// chosen fit is previewed next to the current shape; its meshes are prefetched in quiet moments;
// exchanging with a fit is the synthesis step of the thesis (§4.5).
import { decodeMesh, base64ToBuffer } from '../mesh.js';
import { ApiError } from '../api.js';
import { setStatus, showError, setText, setTiming } from '../status.js';
import { collectionIndexOfFit, formatFigure, noticesOf, sliderTiming } from '../page_model.js';

const PREFETCH_QUIET_MS = 150;

export class FitsController {
  /** `app`: the store, the session client, the viewer, the mesh cache, the thumbnails, the panels. */
  constructor(app) {
    this.app = app;
    this._pending = 0; // slider / fit requests in flight
    this._prefetchTimer = null;
    this._lastSlide = -Infinity; // performance.now() of the last slider move
    // Keep the mesh an answer carried (before the next coalesced request lists what the page has).
    app.session.addEventListener('response', (e) => {
      const m = e.detail?.preview_mesh;
      if (m && !app.meshes.has(m.shape)) app.meshes.put(m.shape, decodeMesh(base64ToBuffer(m.psm1)));
    });
  }

  /** True while a slider or best-fit request is in flight. */
  get pending() {
    return this._pending > 0;
  }

  /** Run fn() counted as a pending preview request. */
  async whilePending(fn) {
    this._pending++;
    try {
      return await fn();
    } finally {
      this._pending--;
    }
  }

  bestFitStep() {
    return { op: 'best_fit', ...this.app.panels.explore.fitOptions() };
  }

  /** The collection index of a best fit (see collectionIndexOfFit). */
  fitIndex(f) {
    return collectionIndexOfFit(this.app.store.get().shapes, f);
  }

  /** Asks the server to send the best fit's mesh along unless the page has it (docs/API.md). */
  previewMeshHeader() {
    return { 'X-Preview-Mesh': this.app.meshes.keys().join(',') || 'none' };
  }

  clearPreview() {
    this.app.viewer.clearPreview();
    this.app.hook.preview = null;
  }

  /**
   * A slider move: coalesced, at most one request in flight, the latest values win. The moves of
   * one drag carry its `gesture` id: the server keeps them as one undo step.
   */
  async slide(gesture = null) {
    const { session, panels, viewer, hook, thumbs, meshes, steps } = this.app;
    const input = performance.now();
    this._lastSlide = input;
    thumbs.noteActivity();
    let sent = null;
    try {
      await this.whilePending(async () => {
        const res = await session.runLatest('slide', () => {
          sent = { values: panels.explore.sliderValues(), t: performance.now() };
          // The answer carries the new best fit's mesh when the page does not have it yet.
          const headers = { ...this.previewMeshHeader(), ...(gesture ? { 'X-Gesture': gesture } : {}) };
          return { steps: [{ op: 'set_parameters', values: sent.values }, this.bestFitStep()], headers };
        });
        if (!res) return; // superseded by a newer move
        const applied = performance.now(); // the state is applied to the panels and the overlay
        const fits = res.results?.[1]?.result || [];
        const meshFetched = fits[0] ? !meshes.has(this.fitIndex(fits[0])) : false;
        await this.show(fits, 0);
        // Draw the changed layers (overlay; preview when the best fit changed) now; the preview
        // is on screen in the animation frame that follows.
        await viewer.paintNow();
        const frame = performance.now();
        const timing = sliderTiming({ input, sent: sent.t, applied, frame }, res,
          { values: sent.values, preview: hook.preview?.name, meshFetched });
        hook.lastTiming = timing;
        hook.timings.push(timing);
        if (!session.hasPending('slide')) panels.explore.setSliderValues(steps.selectedEdge()?.parameters || []);
        setTiming(`engine ${formatFigure(timing.server_ms)} ms · request ${formatFigure(timing.request_ms)} ms · page ${formatFigure(timing.apply_ms)} ms · render ${formatFigure(timing.render_ms)} ms`);
        const notices = noticesOf(res);
        setStatus(notices.length ? notices.join('; ') : `best fit ${hook.preview?.name ?? '—'}`);
      });
    } catch (e) {
      showError(e, 'parameters');
      hook.errors.push(e.message);
    }
  }

  /** Best fits for the current parameters (after edge selection, option changes, edits). */
  async refresh({ quiet = false } = {}) {
    const { store, panels, session, hook, steps } = this.app;
    const edge = steps.selectedEdge();
    if (!edge || store.get().q == null || !edge.relation || !(edge.parameters || []).length) {
      store.set({ fits: [] });
      panels.explore.setFits([], 0);
      this.clearPreview();
      hook.lastFits = [];
      steps.updateButtons();
      return;
    }
    try {
      await this.whilePending(async () => {
        const res = await session.runLatest('fits', () => ({ steps: [this.bestFitStep()], headers: this.previewMeshHeader() }));
        if (!res) return;
        await this.show(res.results?.[0]?.result || [], 0);
        if (!quiet) setStatus(`best fit ${hook.preview?.name ?? '—'}`);
      });
    } catch (e) {
      if (!quiet || !(e instanceof ApiError && e.status === 422)) showError(e, 'best fit');
    }
  }

  async show(fits, chosen) {
    const { store, hook, panels, steps } = this.app;
    const chosenFit = Math.min(chosen, Math.max(0, fits.length - 1));
    store.set({ fits, chosenFit });
    hook.lastFits = fits;
    panels.explore.setFits(fits, chosenFit);
    steps.updateButtons();
    await this.showPreview(chosenFit);
    this.schedulePrefetch(fits);
    this.scheduleThumbnails();
  }

  /**
   * Fetch the k fits' meshes and build their preview objects one at a time once the slider has
   * been quiet for PREFETCH_QUIET_MS: choosing a fit, or a later move that makes it the best
   * fit, then only swaps which kept object is visible. Not during a drag: every slider answer
   * ships the new best fit's mesh itself, and building the other fits then (their answers and
   * geometry on the main thread) delayed the next answer by 20–40 ms (docs/BENCHMARKS.md
   * "Browser viewer").
   */
  schedulePrefetch(fits) {
    const { store, meshes, viewer, hook } = this.app;
    clearTimeout(this._prefetchTimer);
    const gen = meshes.generation;
    const step = async () => {
      this._prefetchTimer = null;
      if (store.get().fits !== fits || gen !== meshes.generation) return; // replaced meanwhile
      const wait = PREFETCH_QUIET_MS - (performance.now() - this._lastSlide);
      if (hook.busy || wait > 0) {
        this._prefetchTimer = setTimeout(step, Math.max(wait, 30));
        return;
      }
      const f = fits.find((x) => !viewer.previewView.has(this.fitIndex(x)));
      if (!f) return;
      const i = this.fitIndex(f);
      try {
        const m = await meshes.get(i);
        if (gen === meshes.generation) viewer.preparePreview(i, m);
      } catch {
        return; // a prefetch is optional: the fit is fetched when chosen
      }
      this._prefetchTimer = setTimeout(step, 0);
    };
    this._prefetchTimer = setTimeout(step, PREFETCH_QUIET_MS);
  }

  async showPreview(i) {
    const { store, meshes, viewer, hook } = this.app;
    const f = store.get().fits[i];
    if (!f) {
      this.clearPreview();
      return;
    }
    const index = this.fitIndex(f);
    const mesh = await meshes.get(index);
    if (store.get().fits[i] !== f) return; // replaced meanwhile
    viewer.setPreview(index, mesh);
    hook.preview = { shape: f.shape, name: f.name, rank: f.rank ?? i + 1 };
    setText(document.getElementById('caption-preview'), `best fit ${f.rank ?? i + 1}: ${f.name}`);
  }

  async choose(i) {
    this.app.store.set({ chosenFit: i });
    this.app.panels.explore.chooseFit(i);
    try {
      await this.showPreview(i);
      await this.app.viewer.nextFrame();
    } catch (e) {
      showError(e, 'preview');
    }
  }

  /** Thumbnails of the k best fits: drawn at once when cached, else queued for a quiet moment. */
  scheduleThumbnails() {
    const { store, panels, thumbs, meshes, collection } = this.app;
    const { fits, palette } = store.get();
    fits.forEach((f, i) => {
      const s = collection.shapeNamed(f.name);
      if (!s) return;
      const key = collection.thumbnailKey(s);
      const c = panels.explore.fitCanvas(i);
      if (c && thumbs.paint(c, key)) return;
      thumbs.request(key, () => meshes.get(s.index), palette, () => {
        const cc = store.get().fits === fits ? panels.explore.fitCanvas(i) : null;
        if (cc) thumbs.paint(cc, key);
        panels.collection.thumbnailReady(s);
      });
    });
  }

  /** Exchange the chosen fit's part into the current shape (the `exchange` step). */
  async exchange() {
    const { fits, chosenFit } = this.app.store.get();
    const f = fits[chosenFit];
    if (!f) return;
    const rank = f.rank ?? chosenFit + 1;
    const res = await this.app.steps.act([{ op: 'exchange', best_fit: rank }], null, { fits: false });
    if (!res) return;
    const r = res.results?.[0]?.result;
    this.clearPreview();
    await this.refresh({ quiet: true });
    setStatus(`exchanged with ${r?.donor ?? f.name}${r?.notices?.length ? ': ' + r.notices.join('; ') : ''}`);
  }
}
