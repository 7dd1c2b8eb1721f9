// Collection shape meshes, fetched once and kept (LRU, bounded).
import { api } from './api.js';
import { decodeMesh } from './mesh.js';

export class MeshCache {
  constructor(limit = 200) {
    this.limit = limit;
    this.map = new Map(); // index -> Promise<decoded mesh>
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

  has(index) { return this.map.has(index); }
  clear() { this.map.clear(); }
}
