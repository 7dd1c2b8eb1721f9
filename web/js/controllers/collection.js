// The collection: loads it into the store and the panels, adds and removes shapes.
import * as THREE from 'three';
import { api } from '../api.js';
import { setStatus, showError } from '../status.js';
import { thumbnailKey } from '../thumbnails.js';
import { analyzeStateText, collectionTitle, splitFileName } from '../page_model.js';
import { PAGE_SIZE, ShapeIndex } from '../shape_index.js';

export class CollectionController {
  /** `app`: the store, the viewer, the thumbnails, the mesh cache and the panels (main.js). */
  constructor(app) {
    this.app = app;
    this._changing = 0; // shape uploads / removals in progress
  }

  /** True while a shape is uploaded or removed (shape indices shift when one is removed). */
  get changing() {
    return this._changing > 0;
  }

  /**
   * Load the collection and the first page of its shapes; `fill` also reads the other pages in
   * the background (start() does that once the page is shown).
   */
  async load({ fill = true } = {}) {
    const { store, viewer, thumbs, panels } = this.app;
    const [c, first] = await Promise.all([api.collection(), api.shapes(0, PAGE_SIZE)]);
    const shapes = new ShapeIndex(first.total, (offset, limit) => api.shapes(offset, limit));
    shapes.seed(0, first);
    performance.mark('partsynth:collection-fetched');
    const palette = [];
    for (const l of c.labels || []) palette[l.index] = new THREE.Color(l.color);
    store.set({ collection: c, shapes, palette, relations: new Map((c.relations || []).map((r) => [r.name, r])) });
    viewer.setPalette(palette);
    thumbs.clear();
    panels.collection.setShapes(shapes);
    panels.explore.setLabels(c.labels || []);
    panels.coanalysis.setCollection(c, shapes);
    document.getElementById('collection-name').textContent = collectionTitle(c);
    panels.explore.setAnalyzeState(analyzeStateText(c));
    renderLegend(c.labels || []);
    if (fill) this.fill();
  }

  /** Read the pages of the collection's shapes not read yet (background). */
  fill() {
    const shapes = this.app.store.get().shapes;
    shapes?.fill().catch((e) => { if (this.app.store.get().shapes === shapes) showError(e, 'collection list'); });
  }

  /** The thumbnail cache key of a collection shape. */
  thumbnailKey(s) {
    const c = this.app.store.get().collection;
    return thumbnailKey(c?.name ?? '', s, c?.labels);
  }

  /** The shape of the collection named `name`, or undefined. */
  shapeNamed(name) {
    return this.app.store.get().shapes?.named(name);
  }

  async add(file) {
    const { name, ext } = splitFileName(file.name);
    this._changing++;
    try {
      setStatus(`adding ${file.name}…`, { busy: true });
      const r = await api.addShape(name, ext, await file.arrayBuffer());
      await this.load();
      setStatus(`added ${r?.name ?? name}; run the parameterization to explore with it`);
    } catch (e) {
      showError(e, `add ${file.name}`);
    } finally {
      this._changing--;
    }
  }

  async remove(s) {
    this._changing++;
    try {
      await api.removeShape(s.index);
      this.app.meshes.clear(); // shape indices after the removed one shift
      this.app.viewer.clearPreviewCache();
      await this.load();
      setStatus(`removed ${s.name}`);
    } catch (e) {
      showError(e, `remove ${s.name}`);
    } finally {
      this._changing--;
    }
  }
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
