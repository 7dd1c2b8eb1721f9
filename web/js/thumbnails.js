// Small thumbnails of collection shapes, rendered lazily with the viewer's renderer into a tiny
// render target and copied into 2D canvases (no extra WebGL contexts).
import * as THREE from 'three';
import { buildGeometry, colorGeometry } from './mesh.js';

const SIZE = 64;

export class Thumbnails {
  constructor(renderer) {
    this.renderer = renderer;
    this.target = new THREE.WebGLRenderTarget(SIZE, SIZE);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x1b1e23);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x444a55, 2.2));
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
    this.material = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
    this.pixels = new Uint8Array(SIZE * SIZE * 4);
    this.images = new Map(); // shape index -> ImageData
  }

  /** Draw shape `index` (decoded mesh) into `canvas`. */
  draw(canvas, index, mesh, palette) {
    let img = this.images.get(index);
    if (!img) {
      const g = buildGeometry(mesh);
      colorGeometry(g, mesh, palette);
      const obj = new THREE.Mesh(g, this.material);
      this.scene.add(obj);
      const s = g.boundingSphere;
      const dir = new THREE.Vector3(0.35, 0.45, 1).normalize();
      this.camera.position.copy(s.center).addScaledVector(dir, s.radius / Math.sin(THREE.MathUtils.degToRad(17.5)));
      this.camera.near = s.radius / 20;
      this.camera.far = s.radius * 20;
      this.camera.lookAt(s.center);
      this.camera.updateProjectionMatrix();
      const prev = this.renderer.getRenderTarget();
      this.renderer.setRenderTarget(this.target);
      this.renderer.render(this.scene, this.camera);
      this.renderer.readRenderTargetPixels(this.target, 0, 0, SIZE, SIZE, this.pixels);
      this.renderer.setRenderTarget(prev);
      this.scene.remove(obj);
      g.dispose();
      img = new ImageData(SIZE, SIZE);
      for (let y = 0; y < SIZE; ++y) // flip: GL rows start at the bottom
        img.data.set(this.pixels.subarray((SIZE - 1 - y) * SIZE * 4, (SIZE - y) * SIZE * 4), y * SIZE * 4);
      this.images.set(index, img);
    }
    canvas.width = SIZE;
    canvas.height = SIZE;
    canvas.getContext('2d').putImageData(img, 0, 0);
  }

  clear() { this.images.clear(); }
}
