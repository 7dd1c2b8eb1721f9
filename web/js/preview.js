// The top layer of the model viewer: the best-fit preview (thesis Figure 5.1: the best-fitting
// shape beside the current one) and the OBB overlay (overlay.js), drawn by a second WebGL
// renderer on a transparent canvas over the main one, with the main camera's pose: the preview
// looks as if it stood beside the current shape, but a slider move redraws only this layer (the
// lines and at most one mesh), never the current shape.
// Preview meshes are kept as three.js objects (geometry uploaded once); changing the preview
// swaps which cached object is visible.
import * as THREE from 'three';
import { buildGeometry, colorGeometry } from './mesh.js';

export class PreviewView {
  /**
   * @param container element the canvas is added to
   * @param {{material, wireMaterial, limit}} options shared materials, objects kept (LRU)
   */
  constructor(container, { material, wireMaterial, overlay = null, limit = 32 }) {
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'viewer-preview';
    this.canvas.dataset.testid = 'preview-canvas';
    // Hidden while it draws nothing (before the first fit, with the preview and OBBs off): an
    // empty full-size transparent layer still costs a composite every frame.
    this.canvas.style.visibility = 'hidden';
    container.appendChild(this.canvas);
    this.material = material;
    this.wireMaterial = wireMaterial;
    this.limit = limit;
    this.renderer = null; // created on first use (a WebGL context costs ~0.2 s to create)
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x444a55, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(2, 4, 3);
    this.scene.add(sun);
    this.camera = new THREE.PerspectiveCamera();
    this.headlight = new THREE.DirectionalLight(0xffffff, 0.6);
    this.camera.add(this.headlight);
    this.scene.add(this.camera);
    this.overlay = overlay;
    if (overlay) this.scene.add(overlay.group);
    this.objects = new Map(); // shape index -> {object, wire, geometry, mesh}
    this.shown = null;        // shape index shown, or null
    this.visible = true;      // the "best-fit preview" checkbox
    this.size = [1, 1];
  }

  _ensureRenderer() {
    if (this.renderer) return this.renderer;
    this.renderer = new THREE.WebGLRenderer({ canvas: this.canvas, antialias: false, alpha: true,
      powerPreference: 'low-power' });
    this.renderer.setPixelRatio(1);
    this.renderer.setClearColor(0x000000, 0);
    this.renderer.setSize(this.size[0], this.size[1], false);
    return this.renderer;
  }

  /** Create the renderer and compile the preview's shader program ahead of the first fit. */
  warmUp() {
    const r = this._ensureRenderer();
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(9), 3));
    g.setAttribute('normal', new THREE.BufferAttribute(new Float32Array(9), 3));
    g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(9), 3));
    const m = new THREE.Mesh(g, this.material);
    this.scene.add(m);
    const done = () => { this.scene.remove(m); g.dispose(); };
    return (r.compileAsync ? r.compileAsync(this.scene, this.camera) : Promise.resolve(r.compile(this.scene, this.camera)))
      .then(done, done);
  }

  setSize(w, h) {
    this.size = [w, h];
    if (this.renderer) this.renderer.setSize(w, h, false);
  }

  /** True when the object of `index` is built (showing it is only a visibility swap). */
  has(index) { return this.objects.has(index); }

  /** Build (and keep) the object of collection shape `index` from its decoded mesh. */
  prepare(index, mesh, palette, flags) {
    let item = this.objects.get(index);
    if (item) { // LRU: most recently used last
      this.objects.delete(index);
      this.objects.set(index, item);
      return item;
    }
    const geometry = buildGeometry(mesh);
    colorGeometry(geometry, mesh, palette, { labels: flags.labels });
    const object = new THREE.Mesh(geometry, this.material);
    object.raycast = () => {};
    const wire = new THREE.Mesh(geometry, this.wireMaterial);
    wire.raycast = () => {};
    wire.visible = flags.wireframe;
    object.add(wire);
    object.visible = false;
    this.scene.add(object);
    item = { object, wire, geometry, mesh, labels: flags.labels };
    this.objects.set(index, item);
    for (const [k, v] of this.objects) {
      if (this.objects.size <= this.limit) break;
      if (k === this.shown || k === index) continue;
      this.scene.remove(v.object);
      v.geometry.dispose();
      this.objects.delete(k);
    }
    return item;
  }

  /** Show shape `index` (prepared) at world position `position`; null hides the preview. */
  show(index, position = null) {
    if (this.shown != null && this.shown !== index) {
      const old = this.objects.get(this.shown);
      if (old) old.object.visible = false;
    }
    this.shown = index;
    const item = index == null ? null : this.objects.get(index);
    if (item) {
      if (position) item.object.position.copy(position);
      item.object.visible = this.visible;
    }
    return item;
  }

  current() { return this.shown == null ? null : this.objects.get(this.shown) || null; }

  /** Re-color every kept object (palette or label switch). */
  recolor(palette, flags) {
    for (const item of this.objects.values()) {
      colorGeometry(item.geometry, item.mesh, palette, { labels: flags.labels });
      item.labels = flags.labels;
    }
  }

  setFlags(flags) {
    this.visible = flags.preview;
    for (const item of this.objects.values()) item.wire.visible = flags.wireframe;
    const item = this.current();
    if (item) item.object.visible = this.visible;
  }

  /** Drop every kept object (the collection changed). */
  clear() {
    for (const item of this.objects.values()) { this.scene.remove(item.object); item.geometry.dispose(); }
    this.objects.clear();
    this.shown = null;
  }

  /** Render now with the pose and projection of `camera` (the main camera). */
  render(camera) {
    const item = this.current();
    const empty = !(item && this.visible) && (!this.overlay || this.overlay.empty);
    this.canvas.style.visibility = empty ? 'hidden' : '';
    if (empty) return;
    const r = this._ensureRenderer();
    this.camera.position.copy(camera.position);
    this.camera.quaternion.copy(camera.quaternion);
    this.camera.projectionMatrix.copy(camera.projectionMatrix);
    this.camera.projectionMatrixInverse.copy(camera.projectionMatrixInverse);
    this.camera.updateMatrixWorld(true);
    r.render(this.scene, this.camera);
  }
}
