// Small thumbnails of collection shapes (the collection list, the k best fits), rendered lazily
// with the viewer's renderer into a tiny render target (no extra WebGL context) and cached on the
// client: in memory, and as PNG data URLs in localStorage so a reload shows them at once.
// The queue only works when the page has been quiet for a while (no slider move, no request in
// flight), and a thumbnail's pixels are read back asynchronously (a pixel-pack buffer and a
// fence, readRenderTargetPixelsAsync) into CPU-backed 2D canvases: a synchronous readback
// blocked the page for up to 50 ms while software WebGL finished the frame, and a slider move
// arriving then waited for it.
import * as THREE from 'three';
import { buildGeometry, colorGeometry } from './mesh.js';

const SIZE = 64;
const STORE = 'partsynth.thumb.';

export class Thumbnails {
  /**
   * @param renderer the viewer's WebGLRenderer
   * @param {{isBusy: () => boolean, quietMs: number}} options when to wait
   */
  constructor(renderer, { isBusy = () => false, quietMs = 800 } = {}) {
    this.renderer = renderer;
    this.isBusy = isBusy;
    this.quietMs = quietMs;
    this.target = null; // created on the first thumbnail
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x1b1e23);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x444a55, 2.2));
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
    this.material = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
    this.pixels = new Uint8Array(SIZE * SIZE * 4);
    this.images = new Map(); // key -> {data: ImageData, url: string}
    this.queue = new Map();  // key -> {load: () => Promise<mesh>, palette, done: [callbacks]}
    this.lastActivity = 0;
    this.timer = null;
    this.rendered = 0;       // thumbnails rendered by this page (tests)
    this.generation = 0;     // bumped by clear(): a job that started before is dropped
  }

  /** Something time-critical happened (a slider move): wait quietMs before the next thumbnail. */
  noteActivity() { this.lastActivity = performance.now(); }

  /** The cached data URL of `key` (memory or localStorage), or null. */
  url(key) {
    const hit = this.images.get(key);
    if (hit) return hit.url;
    let url = null;
    try { url = localStorage.getItem(STORE + key); } catch { /* storage disabled */ }
    return url && url.startsWith('data:image/png') ? url : null;
  }

  /** Draw the cached thumbnail of `key` into `canvas` now; false when it is not cached in memory. */
  paint(canvas, key) {
    const hit = this.images.get(key);
    if (!hit) return false;
    canvas.width = SIZE;
    canvas.height = SIZE;
    canvas.getContext('2d').putImageData(hit.data, 0, 0);
    return true;
  }

  /**
   * Render the thumbnail of `key` when the page is quiet; `load()` resolves with the decoded mesh,
   * `done(url, imageData)` is called when it is ready (at once when it is cached in memory).
   */
  request(key, load, palette, done) {
    const hit = this.images.get(key);
    if (hit) { done(hit.url, hit.data); return; }
    const job = this.queue.get(key);
    if (job) { job.done.push(done); return; }
    const stored = this.url(key);
    if (stored) { this._decode(key, stored, done); return; }
    this.queue.set(key, { load, palette, done: [done] });
    this._schedule(0);
  }

  /** Drop queued requests whose key fails `keep` (e.g. fits no longer shown). */
  prune(keep) { for (const k of [...this.queue.keys()]) if (!keep(k)) this.queue.delete(k); }

  _schedule(ms) {
    if (this.timer != null) return;
    this.timer = setTimeout(() => { this.timer = null; this._pump(); }, ms);
  }

  async _pump() {
    if (!this.queue.size) return;
    const quiet = performance.now() - this.lastActivity;
    if (this.isBusy() || quiet < this.quietMs) { this._schedule(Math.max(50, this.quietMs - quiet)); return; }
    const [key, job] = this.queue.entries().next().value;
    this.queue.delete(key);
    const gen = this.generation;
    try {
      const mesh = await job.load();
      if (gen !== this.generation) { /* the collection changed meanwhile */ } else if (this.isBusy() || performance.now() - this.lastActivity < this.quietMs) {
        this.queue.set(key, job); // not now: back in the queue
      } else {
        const img = await this._render(mesh, job.palette);
        this.images.set(key, img);
        try { localStorage.setItem(STORE + key, img.url); } catch { /* quota: memory only */ }
        for (const d of job.done) d(img.url, img.data);
      }
    } catch { /* a thumbnail is optional */ }
    this._schedule(16);
  }

  /** A thumbnail of localStorage into memory (no rendering). */
  _decode(key, url, done) {
    const im = new Image();
    im.onload = () => {
      const ctx = canvas2d().getContext('2d', { willReadFrequently: true });
      ctx.drawImage(im, 0, 0);
      const img = { data: ctx.getImageData(0, 0, SIZE, SIZE), url };
      this.images.set(key, img);
      done(img.url, img.data);
    };
    im.src = url;
  }

  /** Render `mesh` into the thumbnail target and read it back without blocking the page. */
  async _render(mesh, palette) {
    if (!this.target) this.target = new THREE.WebGLRenderTarget(SIZE, SIZE);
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
    this.renderer.setRenderTarget(prev);
    this.scene.remove(obj);
    try {
      await this.renderer.readRenderTargetPixelsAsync(this.target, 0, 0, SIZE, SIZE, this.pixels);
    } finally {
      g.dispose();
    }
    const data = new ImageData(SIZE, SIZE);
    for (let y = 0; y < SIZE; ++y) // flip: GL rows start at the bottom
      data.data.set(this.pixels.subarray((SIZE - 1 - y) * SIZE * 4, (SIZE - y) * SIZE * 4), y * SIZE * 4);
    const c = canvas2d();
    c.getContext('2d', { willReadFrequently: true }).putImageData(data, 0, 0);
    this.rendered++;
    return { data, url: c.toDataURL('image/png') };
  }

  /** Forget the in-memory images and the queue (the collection changed; keys carry the content). */
  clear() { this.images.clear(); this.queue.clear(); this.generation++; }
}

/** A SIZE×SIZE canvas for one thumbnail's encoding (use it with willReadFrequently: CPU-backed). */
function canvas2d() {
  const c = document.createElement('canvas');
  c.width = SIZE;
  c.height = SIZE;
  return c;
}

/** The cache key of a collection shape's thumbnail: its name and what its picture depends on. */
export function thumbnailKey(collectionName, shape, labels) {
  const colors = (shape.labels || []).map((l) => labels?.[l]?.color ?? l).join(',');
  return `${collectionName}/${shape.name}/${shape.faces}/${shape.vertices ?? ''}/${colors}`;
}
