// Collection panel (thesis §5.4, second panel): the shapes of the collection with thumbnails;
// pick the shape to show, add shapes from files, remove shapes. The list is virtualized: only the
// rows in view (and a few either side) are in the page, between two spacers that keep the
// scrollbar true to the whole list, so 10,000 shapes cost as much as 20 (docs/BENCHMARKS.md
// "Collection list at scale"). The shapes come a page at a time (shape_index.js): a row whose page
// is not in yet shows a placeholder and asks for its page. Thumbnails are asked for only when a
// row scrolls into view (IntersectionObserver), and drawn when the page is quiet (thumbnails.js).

/** Height of one row in CSS pixels (style.css `#shape-list li`). */
export const ROW_HEIGHT = 36;
/** Rows rendered above and below the visible ones. */
const OVERSCAN = 8;

/** The rows [first, last) to render for a list scrolled to `scrollTop`, `height` pixels tall. */
export function visibleRange(count, scrollTop, height, row = ROW_HEIGHT, overscan = OVERSCAN) {
  const first = Math.min(count, Math.max(0, Math.floor(scrollTop / row) - overscan));
  const last = Math.min(count, Math.ceil((scrollTop + height) / row) + overscan);
  return { first, last: Math.max(first, last) };
}

export class CollectionPanel {
  /**
   * @param thumbnails {url(shape) -> cached data URL | null, request(shape, done(url))}
   */
  constructor({ onSelect, onAdd, onRemove, thumbnails = null }) {
    this.thumbnails = thumbnails;
    this.list = document.getElementById('shape-list');
    this.observer = thumbnails && 'IntersectionObserver' in window
      ? new IntersectionObserver((entries) => this._visible(entries), { root: this.list, rootMargin: '64px' })
      : null;
    this.filter = document.getElementById('shape-filter');
    this.count = document.getElementById('collection-count');
    this.removeBtn = document.getElementById('remove-shape');
    this.file = document.getElementById('add-shape-file');
    this.index = null;     // the collection's shapes (ShapeIndex)
    this.filtered = null;  // with a filter: the loaded shapes that pass it, in order
    this.range = null;     // rows in the page: {first, last}
    this.missing = false;  // some rows in the page wait for their page of shapes
    this.pendingCurrent = null; // setCurrent's name while its page is not in
    this.current = null;   // name of the shape the session started from
    this.chosen = null;    // index of the highlighted list item
    this.filter.addEventListener('input', () => this.render());
    this.list.addEventListener('scroll', () => {
      if (this.scrollFrame) return;
      this.scrollFrame = requestAnimationFrame(() => { this.scrollFrame = null; this._paint(); });
    });
    this.list.addEventListener('click', (e) => {
      const li = e.target.closest('li');
      if (!li || li.dataset.index === undefined) return;
      this.chosen = Number(li.dataset.index);
      this._paint(true);
      onSelect(this.index.at(this.chosen));
    });
    this.removeBtn.addEventListener('click', () => {
      const s = this.index?.at(this.chosen);
      if (s) onRemove(s);
    });
    this.file.addEventListener('change', async () => {
      const f = this.file.files[0];
      this.file.value = '';
      if (f) onAdd(f);
    });
  }

  /** The collection's shapes (a ShapeIndex: total, at(i), named(name), pages on demand). */
  setShapes(index) {
    this.unsubscribe?.();
    this.index = index;
    this.unsubscribe = index.onChange(() => this._pagesIn());
    this.count.textContent = `(${index.total})`;
    this.render();
  }

  setCurrent(name) {
    if (name === this.current) return;
    this.current = name;
    const s = this.index?.named(name);
    this.pendingCurrent = s ? null : name;
    if (s) this.chosen = s.index;
    if (!this.reveal(name)) this._paint(true);
  }

  /** A page of shapes came in: the current shape's row, filter matches, placeholders. */
  _pagesIn() {
    const name = this.pendingCurrent;
    if (name && this.index.named(name)) {
      this.current = null;
      this.setCurrent(name);
      return;
    }
    if (this.filtered) this.render();
    else if (this.missing) this._paint(true);
  }

  /** Rows in the list (every shape, or the filter's matches). */
  _shownCount() {
    return this.filtered ? this.filtered.length : this.index?.total ?? 0;
  }

  /** The shape of row `i`, undefined while its page is not in. */
  _shownAt(i) {
    return this.filtered ? this.filtered[i] : this.index.at(i);
  }

  /**
   * Scroll the list so the row of shape `name` is in view (rendered). False when no shown row
   * has that name (unknown, or filtered out).
   */
  reveal(name) {
    const i = this.filtered ? this.filtered.findIndex((s) => s.name === name)
      : this.index?.named(name)?.index ?? -1; // unfiltered, row i is shape i
    if (i < 0) return false;
    const h = this.list.clientHeight || ROW_HEIGHT * 5;
    const top = i * ROW_HEIGHT;
    if (top < this.list.scrollTop || top + ROW_HEIGHT > this.list.scrollTop + h)
      this.list.scrollTop = Math.max(0, top - (h - ROW_HEIGHT) / 2);
    this._paint(true);
    return true;
  }

  /** List items scrolled into view: ask for their thumbnails. */
  _visible(entries) {
    for (const e of entries) {
      if (!e.isIntersecting) continue;
      this.observer.unobserve(e.target);
      const s = this.index?.at(Number(e.target.dataset.index));
      if (s) this.thumbnails.request(s, () => this.thumbnailReady(s));
    }
  }

  /** The thumbnail of `s` is cached: show it in its list item. */
  thumbnailReady(s) {
    const url = this.thumbnails?.url(s);
    const img = this.list.querySelector(`li[data-index="${s.index}"] img.thumb`);
    if (url && img && img.src !== url) img.src = url;
  }

  /** The filter or the shapes changed: the shown rows anew. */
  render() {
    const q = this.filter.value.trim().toLowerCase();
    this.filtered = q && this.index ? this.index.loaded().filter((s) => s.name.toLowerCase().includes(q)) : null;
    this._paint(true);
    this.removeBtn.disabled = this.chosen == null;
  }

  _row(s) {
    const li = document.createElement('li');
    li.dataset.index = s.index;
    li.dataset.name = s.name;
    li.setAttribute('role', 'option');
    if (s.index === this.chosen) {
      li.classList.add('selected');
      li.setAttribute('aria-selected', 'true');
    }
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
    return li;
  }

  static _spacer(rows) {
    const li = document.createElement('li');
    li.className = 'spacer';
    li.setAttribute('aria-hidden', 'true');
    li.style.height = `${rows * ROW_HEIGHT}px`;
    return li;
  }

  /** The row of a shape whose page is not in yet. */
  static _placeholder() {
    const li = document.createElement('li');
    li.className = 'pending';
    li.setAttribute('aria-hidden', 'true');
    const name = document.createElement('span');
    name.className = 'name';
    name.textContent = '…';
    li.append(name);
    return li;
  }

  /** Render the rows in view; `force` also when they are the same rows (selection, new list). */
  _paint(force = false) {
    const h = Math.max(this.list.clientHeight, ROW_HEIGHT * 5);
    const count = this._shownCount();
    const range = visibleRange(count, this.list.scrollTop, h);
    if (!force && this.range && range.first === this.range.first && range.last === this.range.last) return;
    this.range = range;
    const frag = document.createDocumentFragment();
    if (range.first > 0) frag.appendChild(CollectionPanel._spacer(range.first));
    this.missing = false;
    for (let i = range.first; i < range.last; ++i) {
      const s = this._shownAt(i);
      if (!s) this.missing = true;
      frag.appendChild(s ? this._row(s) : CollectionPanel._placeholder());
    }
    if (range.last < count) frag.appendChild(CollectionPanel._spacer(count - range.last));
    if (this.missing) this.index.ensure(range.first, range.last).catch(() => {}); // retried on the next paint
    this.observer?.disconnect();
    this.list.replaceChildren(frag);
    if (this.observer)
      for (const li of this.list.children) if (li.dataset.index !== undefined && !li.firstChild.src) this.observer.observe(li);
    this.removeBtn.disabled = this.chosen == null;
  }
}
