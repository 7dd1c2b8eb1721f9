// The model viewer's overlay: the OBBs of p, its symmetric parts and q, the line between the OBB
// centers of p and q, and the contact centers, as three.js lines drawn without depth test (always
// on top). The group lives in the scene of the top canvas (preview.js) together with the
// best-fit preview, so a slider move (the engine moves the drawn OBBs) redraws that light layer
// only — a few lines and at most one mesh — and never the current shape below it.
import * as THREE from 'three';
import { obbMatrix, obbBox, obbCenter } from './obb.js';

export class OverlayLines {
  constructor() {
    this.group = new THREE.Group();
    this.boxes = new THREE.Group();
    this.contacts = new THREE.Group();
    this.group.add(this.boxes, this.contacts);
    this.contacts.visible = false;
    this._materials = new Map(); // color -> LineBasicMaterial (kept: no program churn)
  }

  _material(color) {
    let m = this._materials.get(color);
    if (!m) {
      m = new THREE.LineBasicMaterial({ color, depthTest: false, transparent: true });
      this._materials.set(color, m);
    }
    return m;
  }

  /**
   * What to draw: boxes [{obb, color}], lines [{a: Vector3, b: Vector3, color}],
   * points [{p: Vector3, color}] (world coordinates).
   */
  setItems({ boxes, lines, points }) {
    for (const g of [this.boxes, this.contacts])
      for (const c of [...g.children]) { g.remove(c); if (c.geometry !== obbBox()) c.geometry.dispose(); }
    for (const { obb, color } of boxes) {
      const line = new THREE.LineSegments(obbBox(), this._material(color));
      line.renderOrder = 2;
      line.matrixAutoUpdate = false;
      line.matrix.copy(obbMatrix(obb));
      this.boxes.add(line);
    }
    for (const { a, b, color } of lines) {
      const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints([a, b]), this._material(color));
      line.renderOrder = 3;
      this.boxes.add(line);
    }
    if (points.length) {
      const g = new THREE.BufferGeometry().setFromPoints(points.map((x) => x.p));
      const m = new THREE.PointsMaterial({ color: points[0].color, size: 7, sizeAttenuation: false, depthTest: false });
      const pts = new THREE.Points(g, m);
      pts.renderOrder = 4;
      this.contacts.add(pts);
    }
  }

  setFlags({ obbs, contacts }) {
    this.boxes.visible = obbs;
    this.contacts.visible = contacts;
  }

  /** True when nothing would be drawn (no lines, or their layers hidden). */
  get empty() {
    return !(this.boxes.visible && this.boxes.children.length) &&
      !(this.contacts.visible && this.contacts.children.length);
  }
}

/** The overlay items of a session state and selection (drawn OBBs as the engine computed them). */
export function overlayItems(shape, { p, q }, colors, drawnObb, symmetricParts) {
  const items = { boxes: [], lines: [], points: [] };
  if (!shape) return items;
  const parts = shape.parts || [];
  if (p != null && parts[p]) {
    for (const s of symmetricParts(shape, p)) if (s !== p && parts[s]) items.boxes.push({ obb: drawnObb(parts[s]), color: colors.sym });
    items.boxes.push({ obb: drawnObb(parts[p]), color: colors.p });
  }
  if (q != null && parts[q]) {
    items.boxes.push({ obb: drawnObb(parts[q]), color: colors.q });
    if (p != null && parts[p])
      items.lines.push({ a: obbCenter(drawnObb(parts[p])), b: obbCenter(drawnObb(parts[q])), color: colors.line });
  }
  for (const e of shape.edges || [])
    if (e.contact?.center) items.points.push({ p: new THREE.Vector3(...e.contact.center), color: colors.contact });
  return items;
}
