// Collection panel (thesis §5.4, second panel): the shapes of the collection; pick the shape to
// show, add shapes from files, remove shapes.
export class CollectionPanel {
  constructor({ onSelect, onAdd, onRemove }) {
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
      const name = document.createElement('span');
      name.textContent = s.name;
      const meta = document.createElement('span');
      meta.className = 'meta';
      meta.textContent = `${s.faces} faces`;
      li.append(name, meta);
      frag.appendChild(li);
    }
    this.list.replaceChildren(frag);
    this.removeBtn.disabled = this.chosen == null;
  }
}
