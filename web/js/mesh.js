// Decoding of the binary mesh format (docs/API.md "Binary mesh") and three.js geometry building.
// Geometry is non-indexed (three vertices per face) so that per-face label colors are plain vertex
// colors and a raycast's faceIndex is the face of the binary mesh.
import * as THREE from 'three';

/** @returns {{nv, nf, positions: Float32Array, indices: Uint32Array, labels: Int32Array, parts: Int32Array}} */
export function decodeMesh(buffer) {
  if (buffer.byteLength < 12) throw new Error('mesh: truncated header');
  const head = new Uint8Array(buffer, 0, 4);
  const magic = String.fromCharCode(...head);
  if (magic !== 'PSM1') throw new Error(`mesh: bad magic '${magic}'`);
  const dv = new DataView(buffer);
  const nv = dv.getUint32(4, true), nf = dv.getUint32(8, true);
  const need = 12 + 12 * nv + 12 * nf + 8 * nf;
  if (buffer.byteLength < need)
    throw new Error(`mesh: ${buffer.byteLength} bytes, expected ${need} for ${nv} vertices, ${nf} faces`);
  let off = 12;
  const positions = new Float32Array(buffer, off, 3 * nv); off += 12 * nv;
  const indices = new Uint32Array(buffer, off, 3 * nf); off += 12 * nf;
  const labels = new Int32Array(buffer, off, nf); off += 4 * nf;
  const parts = new Int32Array(buffer, off, nf);
  return { nv, nf, positions, indices, labels, parts };
}

/** The bytes of a base64 string (a mesh inside a JSON answer) as an ArrayBuffer. */
export function base64ToBuffer(text) {
  if (Uint8Array.fromBase64) return Uint8Array.fromBase64(text).buffer;
  const bin = atob(text);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
  return out.buffer;
}

/** Non-indexed geometry with normals and a color attribute (filled by colorGeometry). */
export function buildGeometry(mesh) {
  const { nf, positions: P, indices: I } = mesh;
  const pos = new Float32Array(9 * nf);
  for (let f = 0; f < nf; ++f) {
    for (let c = 0; c < 3; ++c) {
      const v = I[3 * f + c];
      pos[9 * f + 3 * c] = P[3 * v];
      pos[9 * f + 3 * c + 1] = P[3 * v + 1];
      pos[9 * f + 3 * c + 2] = P[3 * v + 2];
    }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(9 * nf), 3));
  g.computeVertexNormals();
  g.computeBoundingBox();
  g.computeBoundingSphere();
  return g;
}

const GRAY = new THREE.Color('#b8bcc2');
const UNLABELED = new THREE.Color('#777777');

/**
 * Color the faces: by label (palette: array of THREE.Color by label index) or gray.
 * `highlight` (optional Set of part indices) is brightened.
 */
export function colorGeometry(geometry, mesh, palette, { labels = true, highlight = null } = {}) {
  const col = geometry.getAttribute('color');
  const a = col.array;
  const tmp = new THREE.Color();
  for (let f = 0; f < mesh.nf; ++f) {
    const l = mesh.labels[f];
    const base = labels ? (l >= 0 && palette[l] ? palette[l] : UNLABELED) : GRAY;
    tmp.copy(base);
    if (highlight && highlight.has(mesh.parts[f])) tmp.lerp(WHITE, 0.35);
    for (let c = 0; c < 3; ++c) {
      a[9 * f + 3 * c] = tmp.r; a[9 * f + 3 * c + 1] = tmp.g; a[9 * f + 3 * c + 2] = tmp.b;
    }
  }
  col.needsUpdate = true;
}
const WHITE = new THREE.Color('#ffffff');

/** Faces of each part: Map part -> array of face indices. */
export function facesByPart(mesh) {
  const m = new Map();
  for (let f = 0; f < mesh.nf; ++f) {
    const p = mesh.parts[f];
    if (!m.has(p)) m.set(p, []);
    m.get(p).push(f);
  }
  return m;
}
