// Collection shape meshes, fetched once and kept (LRU, bounded).
import { api } from './api.js';
import { decodeMesh } from './mesh.js';

export class MeshCache {
  constructor(limit = 200) {
    this.limit = limit;
    this.map = new Map(); // index -> Promise<decoded mesh>
    this.generation = 0;  // bumped by clear(): meshes loaded before belong to old shape indices
  }

  get(index) {
    let p = this.map.get(index);
    if (p) {
      this.map.delete(index);
      this.map.set(index, p);
      return p;
    }
    p = api.shapeMesh(index).then(decodeMesh);
    p.catch(() => this.map.delete(index));
    this.map.set(index, p);
    while (this.map.size > this.limit) this.map.delete(this.map.keys().next().value);
    return p;
  }

  /** Keep a mesh that came with another answer (a slider answer's preview mesh). */
  put(index, mesh) {
    this.map.delete(index);
    this.map.set(index, Promise.resolve(mesh));
    while (this.map.size > this.limit) this.map.delete(this.map.keys().next().value);
  }

  /** Indices cached or loading (the page tells the server which preview meshes it has). */
  keys() { return [...this.map.keys()]; }

  /** The cached (or loading) mesh of `index` without fetching it or touching the LRU order; null when absent. */
  peek(index) { return this.map.get(index) || null; }

  has(index) { return this.map.has(index); }
  clear() { this.map.clear(); this.generation++; }
}
