// Collection panel (thesis §5.4, second panel): the shapes of the collection with thumbnails;
// pick the shape to show, add shapes from files, remove shapes. Thumbnails are asked for only
// when their list item scrolls into view (IntersectionObserver), and drawn when the page is quiet
// (thumbnails.js): the list of hundreds of shapes costs no mesh request at load.
export class CollectionPanel {
  /**
   * @param thumbnails {url(shape) -> cached data URL | null, request(shape, done(url))}
   */
  constructor({ onSelect, onAdd, onRemove, thumbnails = null }) {
    this.thumbnails = thumbnails;
    this.observer = thumbnails && 'IntersectionObserver' in window
      ? new IntersectionObserver((entries) => this._visible(entries),
        { root: document.getElementById('shape-list'), rootMargin: '64px' })
      : null;
    this.list = document.getElementById('shape-list');
    this.filter = document.getElementById('shape-filter');
    this.count = document.getElementById('collection-count');
    this.removeBtn = document.getElementById('remove-shape');
    this.file = document.getElementById('add-shape-file');
    this.shapes = [];
    this.current = null;   // name of the shape the session started from
    this.chosen = null;    // index of the highlighted list item
    this.filter.addEventListener('input', () => this.render());
    this.list.addEventListener('click', (e) => {
      const li = e.target.closest('li');
      if (!li) return;
      this.chosen = Number(li.dataset.index);
      this.render();
      onSelect(this.shapes.find((s) => s.index === this.chosen));
    });
    this.removeBtn.addEventListener('click', () => {
      const s = this.shapes.find((x) => x.index === this.chosen);
      if (s) onRemove(s);
    });
    this.file.addEventListener('change', async () => {
      const f = this.file.files[0];
      this.file.value = '';
      if (f) onAdd(f);
    });
  }

  setShapes(shapes) {
    this.shapes = shapes;
    this.count.textContent = `(${shapes.length})`;
    this.render();
  }

  setCurrent(name) {
    if (name === this.current) return;
    this.current = name;
    const s = this.shapes.find((x) => x.name === name);
    if (s) this.chosen = s.index;
    this.render();
    this.list.querySelector('li.selected')?.scrollIntoView({ block: 'nearest' });
  }

  /** List items scrolled into view: ask for their thumbnails. */
  _visible(entries) {
    for (const e of entries) {
      if (!e.isIntersecting) continue;
      this.observer.unobserve(e.target);
      const s = this.shapes.find((x) => x.index === Number(e.target.dataset.index));
      if (s) this.thumbnails.request(s, () => this.thumbnailReady(s));
    }
  }

  /** The thumbnail of `s` is cached: show it in its list item. */
  thumbnailReady(s) {
    const url = this.thumbnails?.url(s);
    const img = this.list.querySelector(`li[data-index="${s.index}"] img.thumb`);
    if (url && img && img.src !== url) img.src = url;
  }

  render() {
    const q = this.filter.value.trim().toLowerCase();
    const frag = document.createDocumentFragment();
    let shown = 0;
    for (const s of this.shapes) {
      if (q && !s.name.toLowerCase().includes(q)) continue;
      if (++shown > 2000) break;
      const li = document.createElement('li');
      li.dataset.index = s.index;
      li.dataset.name = s.name;
      li.setAttribute('role', 'option');
      if (s.index === this.chosen) li.classList.add('selected');
      const img = document.createElement('img');
      img.className = 'thumb';
      img.alt = '';
      img.width = 32;
      img.height = 32;
      const url = this.thumbnails?.url(s);
      if (url) img.src = url;
      const name = document.createElement('span');
      name.className = 'name';
      name.textContent = s.name;
      const meta = document.createElement('span');
      meta.className = 'meta';
      meta.textContent = `${s.faces} faces`;
      li.append(img, name, meta);
      frag.appendChild(li);
    }
    this.observer?.disconnect();
    this.list.replaceChildren(frag);
    if (this.observer) for (const li of this.list.children) if (!li.firstChild.src) this.observer.observe(li);
    this.removeBtn.disabled = this.chosen == null;
  }
}
