// The model viewer (thesis §4.4.1, Figure 5.1 left): the current session shape colored by label,
// the best-fit preview beside it, the OBBs of the selected part p and its symmetric parts, a line
// between the OBB centers of p and q, contact centers, and the OBB gizmo of edit mode.
// It only draws what the engine computed (OBB transforms come from the server) and renders on
// demand (software WebGL: no animation loop, antialias off, no shadows), and only the layer that
// changed: the current shape (main canvas) or the top layer with the preview and the OBB overlay
// (preview.js, overlay.js). A slider move redraws the top layer; the current shape is not
// re-rendered.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { buildGeometry, colorGeometry, facesByPart } from './mesh.js';
import { obbMatrix, obbBox } from './obb.js';
import { OverlayLines, overlayItems } from './overlay.js';
import { PreviewView } from './preview.js';

const COLORS = { p: 0xffd23f, sym: 0xff8c42, q: 0x3fd2ff, line: 0xffffff, contact: 0xff3fb4,
  edit: 0x7cff6b };

export class Viewer extends EventTarget {
  constructor(container) {
    super();
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: false, powerPreference: 'low-power' });
    this.renderer.setPixelRatio(1);
    this.renderer.setClearColor(0x2a2e35);
    container.appendChild(this.renderer.domElement);
    this.canvas = this.renderer.domElement;
    this.canvas.tabIndex = 0;

    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
    this.camera.position.set(2, 1.5, 3);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x444a55, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(2, 4, 3);
    this.scene.add(sun);
    this.camera.add(new THREE.DirectionalLight(0xffffff, 0.6));
    this.scene.add(this.camera);

    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.requestRender());

    this.material = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
    this.previewMaterial = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
    this.wireMaterial = new THREE.MeshBasicMaterial({ color: 0x111111, wireframe: true,
      transparent: true, opacity: 0.35 });

    this.current = null;   // { mesh (decoded), geometry, object, wire, partFaces }
    this.preview = null;   // { shapeIndex, mesh, geometry, object, wire } of the shown preview
    this.overlay = new OverlayLines();
    this.previewView = new PreviewView(container, { material: this.previewMaterial,
      wireMaterial: this.wireMaterial, overlay: this.overlay });

    this.palette = [];
    this.flags = { labels: true, obbs: true, contacts: false, wireframe: false, preview: true };
    this.selection = { p: null, q: null };
    this.state = null;

    // Edit mode (thesis Figure 4.7): a gizmo on p's drawn OBB.
    this.gizmoTarget = new THREE.Object3D();
    this.gizmoBox = new THREE.LineSegments(obbBox(), new THREE.LineBasicMaterial({ color: COLORS.edit }));
    this.gizmoTarget.add(this.gizmoBox);
    this.gizmo = null; // TransformControls, created on the first edit (0.2–0.5 s of set-up)
    this.gizmoHelper = null;
    this.editing = false;

    this.raycaster = new THREE.Raycaster();
    this._renderQueued = false;
    this._dirty = new Set();  // 'main', 'top' (preview and overlay): what the next frame redraws
    this._frameWaiters = [];
    this.renderStats = { main: 0, top: 0 }; // layers drawn (tests, timing)
    this._setupPicking();
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  // ---------------------------------------------------------------- rendering
  resize() {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.previewView.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  /**
   * Redraw `layers` ('main', 'top'; default both: the camera moved) in the next animation frame;
   * several requests before it are drawn once.
   */
  requestRender(layers = ['main', 'top']) {
    for (const l of layers) this._dirty.add(l);
    if (this._renderQueued) return;
    this._renderQueued = true;
    requestAnimationFrame(() => {
      this._renderQueued = false;
      this.renderNow();
      const waiters = this._frameWaiters;
      this._frameWaiters = [];
      for (const w of waiters) w();
    });
  }

  /**
   * Compile the current shape's shader program now, without waiting for it: the GPU process
   * compiles it while the page waits for its first requests, instead of in the first frame.
   */
  precompile() {
    const g = new THREE.BufferGeometry();
    for (const a of ['position', 'normal', 'color']) g.setAttribute(a, new THREE.BufferAttribute(new Float32Array(9), 3));
    const m = new THREE.Mesh(g, this.material);
    this.scene.add(m);
    try { this.renderer.compile(this.scene, this.camera); } finally { this.scene.remove(m); g.dispose(); }
  }

  /** Draw the layers marked dirty now (synchronously), e.g. right after a slider's answer. */
  renderNow() {
    const d = this._dirty;
    this._dirty = new Set();
    if (d.has('main')) {
      const t = performance.now();
      this.renderer.render(this.scene, this.camera);
      this.renderStats.main++;
      if (this.current && this.renderStats.firstShapeMs == null) this.renderStats.firstShapeMs = performance.now() - t;
    }
    if (d.has('top')) { this.previewView.render(this.camera); this.renderStats.top++; }
  }

  /** Resolves in the animation frame after the pending layers have been drawn. */
  nextFrame() {
    return new Promise((resolve) => {
      this._frameWaiters.push(() => requestAnimationFrame(() => resolve()));
      this.requestRender([]);
    });
  }

  /** Resolves in the next animation frame (after drawing pending layers synchronously now). */
  async paintNow() {
    this.renderNow();
    await new Promise((r) => requestAnimationFrame(r));
  }

  setPalette(palette) { this.palette = palette; this.recolor(); this.previewView.recolor(palette, this.flags); }

  setFlags(flags) {
    const labelsChanged = flags.labels !== undefined && flags.labels !== this.flags.labels;
    Object.assign(this.flags, flags);
    this.recolor();
    if (labelsChanged) this.previewView.recolor(this.palette, this.flags);
    if (this.current) this.current.wire.visible = this.flags.wireframe;
    this.previewView.setFlags(this.flags);
    this.overlay.setFlags({ obbs: this.flags.obbs, contacts: this.flags.contacts });
    this.requestRender();
  }

  recolor() {
    const hl = this.selection.p != null ? new Set([this.selection.p]) : null;
    // colorOverride(geometry, mesh) (the co-analysis panel's feature map) returns true when it colored.
    if (this.current && !this.colorOverride?.(this.current.geometry, this.current.mesh)) colorGeometry(this.current.geometry, this.current.mesh, this.palette,
      { labels: this.flags.labels, highlight: hl });
    this.requestRender(['main']);
  }

  // ---------------------------------------------------------------- the current shape
  /** Show a decoded session mesh; refit the camera when `refit`. */
  setCurrentMesh(mesh, { refit = true } = {}) {
    this.requestRender();
    if (this.current) this._dispose(this.current);
    const geometry = buildGeometry(mesh);
    const object = new THREE.Mesh(geometry, this.material);
    const wire = new THREE.Mesh(geometry, this.wireMaterial);
    wire.visible = this.flags.wireframe;
    wire.raycast = () => {};
    object.add(wire);
    this.scene.add(object);
    this.current = { mesh, geometry, object, wire, partFaces: facesByPart(mesh) };
    this._colored = this.selection.p;
    this.recolor();
    if (refit) this.frame();
    this._placePreview();
    this.requestRender();
  }

  clearCurrent() {
    if (this.current) this._dispose(this.current);
    this.current = null;
    this.clearPreview();
    this.requestRender();
  }

  /** Camera on the current shape plus the preview slot to its right. */
  frame() {
    if (!this.current) return;
    const box = this.current.geometry.boundingBox.clone();
    const size = box.getSize(new THREE.Vector3());
    const slot = box.clone().translate(new THREE.Vector3(size.x + this._gap(), 0, 0));
    box.union(slot);
    const center = box.getCenter(new THREE.Vector3());
    const radius = box.getSize(new THREE.Vector3()).length() / 2;
    const fov = THREE.MathUtils.degToRad(this.camera.fov);
    const fit = Math.max(radius / Math.sin(fov / 2), radius / Math.sin(Math.atan(Math.tan(fov / 2) * this.camera.aspect)));
    const dir = new THREE.Vector3(0.35, 0.45, 1).normalize();
    this.camera.position.copy(center).addScaledVector(dir, fit * 0.95);
    this.camera.near = fit / 100;
    this.camera.far = fit * 10;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(center);
    this.controls.update();
    this.requestRender();
  }

  _gap() {
    if (!this.current) return 0.3;
    return this.current.geometry.boundingSphere.radius * 0.35;
  }

  // ---------------------------------------------------------------- the preview
  /**
   * Build (once) the preview object of collection shape `shapeIndex` (decoded mesh) so that
   * showing it later is a visibility swap.
   */
  preparePreview(shapeIndex, mesh) {
    this.previewView.prepare(shapeIndex, mesh, this.palette, this.flags);
  }

  /** Warm the preview renderer up (its WebGL context and shader) before the first fit. */
  warmUpPreview() { return this.previewView.warmUp(); }

  /** Show collection shape `shapeIndex` (decoded mesh) beside the current shape. */
  setPreview(shapeIndex, mesh) {
    if (this.preview && this.preview.shapeIndex === shapeIndex) return false;
    const item = this.previewView.prepare(shapeIndex, mesh, this.palette, this.flags);
    this.preview = { shapeIndex, ...item };
    this.previewView.show(shapeIndex);
    this._placePreview();
    this.requestRender(['top']);
    return true;
  }

  clearPreview() {
    if (!this.preview) return;
    this.previewView.show(null);
    this.preview = null;
    this.requestRender(['top']);
  }

  /** Forget the kept preview objects (the collection changed). */
  clearPreviewCache() {
    this.clearPreview();
    this.previewView.clear();
  }

  _placePreview() {
    if (!this.preview || !this.current) return;
    const a = this.current.geometry.boundingBox, b = this.preview.geometry.boundingBox;
    const ca = a.getCenter(new THREE.Vector3()), cb = b.getCenter(new THREE.Vector3());
    this.preview.object.position.set(a.max.x + this._gap() - b.min.x, a.min.y - b.min.y, ca.z - cb.z);
    this.requestRender(['top']);
  }

  _dispose(item) {
    this.scene.remove(item.object);
    item.geometry.dispose();
  }

  // ---------------------------------------------------------------- overlays
  /**
   * Draw the OBBs of p and its symmetric parts, q's OBB, the p–q center line and the contact
   * centers, from the session state (drawn OBBs as the engine computed them).
   */
  setOverlay(state, selection) {
    this.state = state;
    this.selection = { ...selection };
    this.overlay.setItems(overlayItems(state?.shape, this.selection, COLORS, drawnObb, symmetricParts));
    // Recolor (a color buffer upload and a main redraw) only when the highlighted part changed.
    if (this._colored !== this.selection.p) { this._colored = this.selection.p; this.recolor(); }
    this.requestRender(['top']);
  }

  // ---------------------------------------------------------------- edit mode (gizmo)
  /** The TransformControls gizmo, created on first use (not needed for the first paint). */
  _ensureGizmo() {
    if (this.gizmo) return this.gizmo;
    this.gizmo = new TransformControls(this.camera, this.canvas);
    this.gizmo.setSize(0.9);
    this.gizmoHelper = this.gizmo.getHelper();
    this.gizmo.addEventListener('change', () => this.requestRender());
    this.gizmo.addEventListener('dragging-changed', (e) => {
      this.controls.enabled = !e.value;
      if (e.value) this._gizmoDragged = true;
    });
    this.gizmo.addEventListener('objectChange', () => {
      if (this.gizmo.mode === 'scale') { // similarity transforms only: keep the scale uniform
        const s = this.gizmoTarget.scale;
        const d = [s.x, s.y, s.z].map((v) => Math.abs(v - this._lastScale));
        const u = [s.x, s.y, s.z][d.indexOf(Math.max(...d))];
        s.setScalar(Math.max(u, 1e-3));
        this._lastScale = s.x;
      }
      this.dispatchEvent(new CustomEvent('gizmochange'));
    });
    return this.gizmo;
  }

  /** Attach the gizmo to `obb` (p's drawn OBB). */
  startEdit(obb, mode = 'translate') {
    const m = obbMatrix(obb);
    const pos = new THREE.Vector3(), quat = new THREE.Quaternion(), scl = new THREE.Vector3();
    m.decompose(pos, quat, scl);
    this.gizmoTarget.position.copy(pos);
    this.gizmoTarget.quaternion.copy(quat);
    this.gizmoTarget.scale.setScalar(1);
    this.gizmoBox.scale.copy(scl);
    this.gizmoTarget.updateMatrixWorld(true);
    this._editStart = this.gizmoTarget.matrixWorld.clone();
    this._lastScale = 1;
    this.scene.add(this.gizmoTarget);
    this._ensureGizmo().attach(this.gizmoTarget);
    this.gizmo.setMode(mode);
    this.scene.add(this.gizmoHelper);
    this.editing = true;
    this.requestRender();
  }

  setGizmoMode(mode) { this.gizmo?.setMode(mode); this.requestRender(); }

  /** The similarity transform (world) from the start of the edit to now, a THREE.Matrix4. */
  editTransform() {
    this.gizmoTarget.updateMatrixWorld(true);
    return this.gizmoTarget.matrixWorld.clone().multiply(this._editStart.clone().invert());
  }

  /** Decomposition about the OBB center: {translate, rotate: {axis, radians}, scale}. */
  editTransformAboutCenter() {
    const start = new THREE.Vector3(), q0 = new THREE.Quaternion(), s0 = new THREE.Vector3();
    this._editStart.decompose(start, q0, s0);
    const t = this.gizmoTarget;
    const dq = t.quaternion.clone().multiply(q0.clone().invert()).normalize();
    let angle = 2 * Math.acos(Math.min(1, Math.abs(dq.w)));
    const sgn = dq.w < 0 ? -1 : 1;
    const sinHalf = Math.sqrt(Math.max(0, 1 - dq.w * dq.w));
    const axis = sinHalf > 1e-9 ? [sgn * dq.x / sinHalf, sgn * dq.y / sinHalf, sgn * dq.z / sinHalf] : [0, 1, 0];
    if (sinHalf <= 1e-9) angle = 0;
    const tr = t.position.clone().sub(start);
    return { translate: tr.toArray(), rotate: { axis, radians: angle }, scale: t.scale.x };
  }

  stopEdit() {
    this.gizmo?.detach();
    if (this.gizmoHelper) this.scene.remove(this.gizmoHelper);
    this.scene.remove(this.gizmoTarget);
    this.editing = false;
    this.controls.enabled = true;
    this.requestRender();
  }

  /** Screen point (client px) of a gizmo handle ('X', 'Y', 'Z', 'XY', …) in the current mode. */
  gizmoHandlePoint(name = 'X') {
    if (!this.editing) return null;
    this.scene.updateMatrixWorld(true);
    // The gizmo (its pickers) is the helper's TransformControlsGizmo child: getHelper() is the
    // public way to it.
    const gz = this.gizmo.getHelper().children.find((c) => c.isTransformControlsGizmo);
    gz.updateMatrixWorld(true);
    const picker = gz.picker[this.gizmo.mode];
    const handle = picker.children.find((c) => c.name === name);
    if (!handle) return null;
    handle.geometry.computeBoundingBox();
    const c = handle.geometry.boundingBox.getCenter(new THREE.Vector3()).applyMatrix4(handle.matrixWorld);
    const first = (pt) => { // the handle a press at client point pt grabs, as TransformControls picks
      const r = this.canvas.getBoundingClientRect();
      this.raycaster.setFromCamera(new THREE.Vector2(((pt.x - r.left) / r.width) * 2 - 1, -((pt.y - r.top) / r.height) * 2 + 1), this.camera);
      return this.raycaster.intersectObject(picker, true)[0]?.object.name ?? null;
    };
    const center = this.toClient(c);
    if (first(center) === name) return center;
    // Rings (rotate mode): the box center is the gizmo center; use a point on the ring itself.
    const pos = handle.geometry.getAttribute('position');
    const v = new THREE.Vector3();
    for (let i = 0; i < pos.count; i += Math.max(1, Math.floor(pos.count / 200))) {
      const pt = this.toClient(v.fromBufferAttribute(pos, i).applyMatrix4(handle.matrixWorld));
      const q = { x: Math.round(pt.x), y: Math.round(pt.y) };
      if (first(q) === name) return q;
    }
    return center;
  }

  /** The gizmo's mode ('translate', 'rotate', 'scale'), or null outside edit mode. */
  gizmoMode() { return this.editing ? this.gizmo.mode : null; }

  // ---------------------------------------------------------------- picking
  _setupPicking() {
    let down = null;
    this.canvas.addEventListener('pointerdown', (e) => {
      down = { x: e.clientX, y: e.clientY };
      this._gizmoDragged = false;
    });
    this.canvas.addEventListener('pointerup', (e) => {
      if (!down) return;
      const moved = Math.hypot(e.clientX - down.x, e.clientY - down.y);
      down = null;
      if (moved > 4 || e.button !== 0 || this._gizmoDragged || this.gizmo?.dragging) return;
      if (this.editing && this.gizmo?.axis) return; // a click on the gizmo
      const hit = this.pick(e.clientX, e.clientY);
      this.dispatchEvent(new CustomEvent('pick', { detail: { ...(hit || { face: -1, part: -1 }), shift: e.shiftKey, ctrl: e.ctrlKey || e.metaKey } }));
    });
  }

  /** Raycast at a client point: {face, part, label} of the current shape, or null. */
  pick(clientX, clientY) {
    if (!this.current) return null;
    const r = this.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.camera);
    const hits = this.raycaster.intersectObject(this.current.object, false);
    if (!hits.length) return null;
    const face = hits[0].faceIndex;
    return { face, part: this.current.mesh.parts[face], label: this.current.mesh.labels[face] };
  }

  /** Client coordinates of a world point. */
  toClient(v) {
    const r = this.canvas.getBoundingClientRect();
    const p = v.clone().project(this.camera);
    return { x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height };
  }

  /** A client point where a click hits `part` of the current shape (for tests), or null. */
  canvasPointForPart(part) {
    const faces = this.current?.partFaces.get(part);
    if (!faces) return null;
    const pos = this.current.geometry.getAttribute('position').array;
    const r = this.canvas.getBoundingClientRect();
    const stride = Math.max(1, Math.floor(faces.length / 400));
    let best = null;
    for (let i = 0; i < faces.length; i += stride) {
      const f = faces[i];
      const c = new THREE.Vector3(
        (pos[9 * f] + pos[9 * f + 3] + pos[9 * f + 6]) / 3,
        (pos[9 * f + 1] + pos[9 * f + 4] + pos[9 * f + 7]) / 3,
        (pos[9 * f + 2] + pos[9 * f + 5] + pos[9 * f + 8]) / 3);
      const s = this.toClient(c);
      if (s.x < r.left + 2 || s.y < r.top + 2 || s.x > r.right - 2 || s.y > r.bottom - 2) continue;
      const x = Math.round(s.x), y = Math.round(s.y);
      const hit = this.pick(x, y);
      // Prefer points whose neighbours hit the same part (robust to a pixel of rounding).
      if (hit && hit.part === part) {
        const around = [[3, 0], [-3, 0], [0, 3], [0, -3]].filter(([dx, dy]) => this.pick(x + dx, y + dy)?.part === part).length;
        if (around === 4) return { x, y, face: hit.face };
        if (!best) best = { x, y, face: hit.face };
      }
    }
    return best;
  }
}

/** The OBB to draw for a part: the engine's drawn OBB (after parameter edits). */
export function drawnObb(part) {
  return part.drawn_obb || part.display_obb || part.obb;
}

/** Parts symmetric to p (including p) from the state's symmetry groups. */
export function symmetricParts(shape, p) {
  for (const g of shape.symmetry_groups || []) {
    const members = Array.isArray(g) ? g : (g.parts || []);
    if (members.includes(p)) return members;
  }
  return [p];
}
