// Oriented bounding boxes as the engine sends them: {center: [3], axes: [9, column-major: the
// columns are the box axes], half_extents: [3]} (graph_json.cpp).
import * as THREE from 'three';

/** Matrix mapping the cube [-1, 1]^3 onto the box. */
export function obbMatrix(obb) {
  const a = obb.axes, h = obb.half_extents, c = obb.center;
  const m = new THREE.Matrix4();
  m.set(
    a[0] * h[0], a[3] * h[1], a[6] * h[2], c[0],
    a[1] * h[0], a[4] * h[1], a[7] * h[2], c[1],
    a[2] * h[0], a[5] * h[1], a[8] * h[2], c[2],
    0, 0, 0, 1);
  return m;
}

export function obbCenter(obb) { return new THREE.Vector3(...obb.center); }

let unitBox = null;
/** The 12 edges of the cube [-1, 1]^3 (shared geometry: do not dispose). */
export function obbBox() {
  if (!unitBox) {
    unitBox = new THREE.EdgesGeometry(new THREE.BoxGeometry(2, 2, 2));
    unitBox.dispose = () => {};
  }
  return unitBox;
}
