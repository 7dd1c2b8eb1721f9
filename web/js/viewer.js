// The model viewer (thesis §4.4.1, Figure 5.1 left): the current session shape colored by label,
// the best-fit preview beside it, the OBBs of the selected part p and its symmetric parts, a line
// between the OBB centers of p and q, contact centers, and the OBB gizmo of edit mode.
// It only draws what the engine computed (OBB transforms come from the server) and renders on
// demand (software WebGL: no animation loop, antialias off, no shadows).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { buildGeometry, colorGeometry, facesByPart } from './mesh.js';
import { obbMatrix, obbBox, obbCenter } from './obb.js';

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
    this.previewMaterial = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide,
      transparent: true, opacity: 0.92 });
    this.wireMaterial = new THREE.MeshBasicMaterial({ color: 0x111111, wireframe: true,
      transparent: true, opacity: 0.35 });

    this.current = null;   // { mesh (decoded), geometry, object, wire, partFaces }
    this.preview = null;   // { shapeIndex, mesh, geometry, object, wire }
    this.overlay = new THREE.Group();
    this.contacts = new THREE.Group();
    this.scene.add(this.overlay, this.contacts);

    this.palette = [];
    this.flags = { labels: true, obbs: true, contacts: false, wireframe: false, preview: true };
    this.selection = { p: null, q: null };
    this.state = null;

    // Edit mode (thesis Figure 4.7): a gizmo on p's drawn OBB.
    this.gizmoTarget = new THREE.Object3D();
    this.gizmoBox = new THREE.LineSegments(obbBox(), new THREE.LineBasicMaterial({ color: COLORS.edit }));
    this.gizmoTarget.add(this.gizmoBox);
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
    this.editing = false;

    this.raycaster = new THREE.Raycaster();
    this._renderQueued = false;
    this._frameWaiters = [];
    this._setupPicking();
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  // ---------------------------------------------------------------- rendering
  resize() {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this._renderQueued) return;
    this._renderQueued = true;
    requestAnimationFrame(() => {
      this._renderQueued = false;
      this.renderer.render(this.scene, this.camera);
      const waiters = this._frameWaiters;
      this._frameWaiters = [];
      for (const w of waiters) w();
    });
  }

  /** Resolves after the next frame with the current scene has been drawn. */
  nextFrame() {
    return new Promise((resolve) => { this._frameWaiters.push(resolve); this.requestRender(); });
  }

  setPalette(palette) { this.palette = palette; this.recolor(); }

  setFlags(flags) {
    Object.assign(this.flags, flags);
    this.recolor();
    if (this.current) this.current.wire.visible = this.flags.wireframe;
    if (this.preview) {
      this.preview.wire.visible = this.flags.wireframe;
      this.preview.object.visible = this.flags.preview;
    }
    this.overlay.visible = this.flags.obbs;
    this.contacts.visible = this.flags.contacts;
    this.requestRender();
  }

  recolor() {
    const hl = this.selection.p != null ? new Set([this.selection.p]) : null;
    if (this.current) colorGeometry(this.current.geometry, this.current.mesh, this.palette,
      { labels: this.flags.labels, highlight: hl });
    if (this.preview) colorGeometry(this.preview.geometry, this.preview.mesh, this.palette,
      { labels: this.flags.labels });
    this.requestRender();
  }

  // ---------------------------------------------------------------- the current shape
  /** Show a decoded session mesh; refit the camera when `refit`. */
  setCurrentMesh(mesh, { refit = true } = {}) {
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
  /** Show collection shape `shapeIndex` (decoded mesh) beside the current shape. */
  setPreview(shapeIndex, mesh) {
    if (this.preview && this.preview.shapeIndex === shapeIndex) return false;
    this.clearPreview();
    const geometry = buildGeometry(mesh);
    const object = new THREE.Mesh(geometry, this.previewMaterial);
    object.raycast = () => {};
    const wire = new THREE.Mesh(geometry, this.wireMaterial);
    wire.visible = this.flags.wireframe;
    wire.raycast = () => {};
    object.add(wire);
    object.visible = this.flags.preview;
    this.scene.add(object);
    this.preview = { shapeIndex, mesh, geometry, object, wire };
    colorGeometry(geometry, mesh, this.palette, { labels: this.flags.labels });
    this._placePreview();
    this.requestRender();
    return true;
  }

  clearPreview() {
    if (this.preview) this._dispose(this.preview);
    this.preview = null;
    this.requestRender();
  }

  _placePreview() {
    if (!this.preview || !this.current) return;
    const a = this.current.geometry.boundingBox, b = this.preview.geometry.boundingBox;
    const ca = a.getCenter(new THREE.Vector3()), cb = b.getCenter(new THREE.Vector3());
    this.preview.object.position.set(a.max.x + this._gap() - b.min.x, a.min.y - b.min.y, ca.z - cb.z);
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
    for (const g of [this.overlay, this.contacts]) {
      for (const c of [...g.children]) { g.remove(c); c.geometry?.dispose(); c.material?.dispose(); }
    }
    const shape = state?.shape;
    if (shape) {
      const { p, q } = this.selection;
      const parts = shape.parts || [];
      const box = (part, color) => {
        const line = new THREE.LineSegments(obbBox(), new THREE.LineBasicMaterial({ color, depthTest: false }));
        line.renderOrder = 2;
        line.matrixAutoUpdate = false;
        line.matrix.copy(obbMatrix(drawnObb(part)));
        line.userData.part = part.index;
        this.overlay.add(line);
      };
      if (p != null && parts[p]) {
        for (const s of symmetricParts(shape, p)) if (s !== p && parts[s]) box(parts[s], COLORS.sym);
        box(parts[p], COLORS.p);
      }
      if (q != null && parts[q]) {
        box(parts[q], COLORS.q);
        if (p != null && parts[p]) {
          const g = new THREE.BufferGeometry().setFromPoints([obbCenter(drawnObb(parts[p])), obbCenter(drawnObb(parts[q]))]);
          const line = new THREE.Line(g, new THREE.LineBasicMaterial({ color: COLORS.line, depthTest: false }));
          line.renderOrder = 3;
          this.overlay.add(line);
        }
      }
      const pts = [];
      for (const e of shape.edges || []) if (e.contact?.center) pts.push(new THREE.Vector3(...e.contact.center));
      if (pts.length) {
        const g = new THREE.BufferGeometry().setFromPoints(pts);
        const m = new THREE.PointsMaterial({ color: COLORS.contact, size: 7, sizeAttenuation: false, depthTest: false });
        const points = new THREE.Points(g, m);
        points.renderOrder = 4;
        this.contacts.add(points);
      }
    }
    this.overlay.visible = this.flags.obbs;
    this.contacts.visible = this.flags.contacts;
    // Recolor (a color buffer upload) only when the highlighted part changed.
    if (this._colored !== this.selection.p) { this._colored = this.selection.p; this.recolor(); }
    else this.requestRender();
  }

  // ---------------------------------------------------------------- edit mode (gizmo)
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
    this.gizmo.attach(this.gizmoTarget);
    this.gizmo.setMode(mode);
    this.scene.add(this.gizmoHelper);
    this.editing = true;
    this.requestRender();
  }

  setGizmoMode(mode) { this.gizmo.setMode(mode); this.requestRender(); }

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
    this.gizmo.detach();
    this.scene.remove(this.gizmoHelper);
    this.scene.remove(this.gizmoTarget);
    this.editing = false;
    this.controls.enabled = true;
    this.requestRender();
  }

  /** Screen point (client px) of a gizmo handle ('X', 'Y', 'Z', 'XY', …) in the current mode. */
  gizmoHandlePoint(name = 'X') {
    if (!this.editing) return null;
    this.scene.updateMatrixWorld(true);
    const gz = this.gizmo._gizmo;
    gz.updateMatrixWorld(true);
    const picker = gz.picker[this.gizmo.mode];
    const handle = picker.children.find((c) => c.name === name);
    if (!handle) return null;
    handle.geometry.computeBoundingBox();
    const c = handle.geometry.boundingBox.getCenter(new THREE.Vector3()).applyMatrix4(handle.matrixWorld);
    return this.toClient(c);
  }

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
      if (moved > 4 || e.button !== 0 || this._gizmoDragged || this.gizmo.dragging) return;
      if (this.editing && this.gizmo.axis) return; // a click on the gizmo
      const hit = this.pick(e.clientX, e.clientY);
      this.dispatchEvent(new CustomEvent('pick', { detail: { ...(hit || { face: -1, part: -1 }), shift: e.shiftKey } }));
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
