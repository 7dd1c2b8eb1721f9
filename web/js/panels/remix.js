// Remix panel (docs/REMIX.md): run `partsynth remix` on the server as a job with progress, show the
// kept shapes as a grid of thumbnails (rendered by the server) with their sources and check values,
// and open one in the session — its script's steps replayed there, so it can be explored, exchanged
// further and exported like any other session shape. Cancel stops a running remix (DELETE
// /api/jobs/{id}; the job stops between two batches of candidates and writes nothing).
import { api } from '../api.js';
import { JobRunner } from '../jobs.js';

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v; else if (k === 'text') e.textContent = v; else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

function fmt(v) { return v == null ? '∞' : Math.abs(v) >= 100 ? v.toFixed(0) : Number(v.toPrecision(3)).toString(); }

export class RemixPanel {
  /** @param onOpen(steps, name): run a kept shape's script steps in the viewer's session. */
  constructor({ onOpen, onError, onProgress = () => {} }) {
    this.onOpen = onOpen;
    this.onError = onError;
    this.urls = [];
    this.count = el('input', { type: 'number', id: 'remix-count', min: '1', max: '500', value: '12' });
    this.seed = el('input', { type: 'number', id: 'remix-seed', min: '0', value: '1' });
    this.run = el('button', { id: 'remix-run', class: 'primary', text: 'Remix' });
    this.cancel = el('button', { id: 'remix-cancel', text: 'Cancel' });
    this.cancel.hidden = true;
    this.progress = el('progress', { id: 'remix-progress', max: '1', value: '0' });
    this.progress.hidden = true;
    this.message = el('div', { id: 'remix-message', class: 'muted' });
    this.grid = el('div', { id: 'remix-grid', style: 'display:grid;grid-template-columns:repeat(2,1fr);gap:6px' });
    const body = el('div', { class: 'panel-body' },
      el('div', { class: 'row' }, el('label', { for: 'remix-count', text: 'shapes ' }), this.count,
        el('label', { for: 'remix-seed', text: ' seed ' }), this.seed, this.run, this.cancel),
      this.progress, this.message, this.grid);
    this.panel = el('details', { class: 'panel', id: 'panel-remix' }, el('summary', { text: 'Remix' }), body);
    document.getElementById('panels').append(this.panel);
    this.jobs = new JobRunner({
      onProgress: (j) => {
        this.progress.hidden = false;
        this.progress.value = j.progress || 0;
        if (!this.cancelling) this.message.textContent = j.message || '';
        this.cancel.hidden = false;
        onProgress(j);
      },
      onDone: (j) => { this._ended(); onProgress(j); this._show(j); }, // a short job may end before its first poll
      onFailed: (j) => {
        this._ended();
        this.message.textContent = j.state === 'cancelled' ? 'remix cancelled: nothing was kept'
          : `remix ${j.state}: ${j.error || j.message}`;
      },
      onError: (e) => { this._ended(); this.onError(e); },
    });
    this.cancel.addEventListener('click', async () => {
      const id = this.jobs.current;
      if (!id) return;
      this.cancelling = true;
      this.cancel.disabled = true;
      this.message.textContent = 'cancelling…';
      try { await api.cancelJob(id); } catch (e) { this.onError(e); }
    });
    this.run.addEventListener('click', () => {
      this.run.disabled = true;
      this.jobs.start('remix', { count: Number(this.count.value) || 12, seed: Number(this.seed.value) || 0 });
    });
  }

  /** The job ended (done, failed, cancelled or unreachable): the panel can start another. */
  _ended() {
    this.progress.hidden = true;
    this.run.disabled = false;
    this.cancel.hidden = true;
    this.cancel.disabled = false;
    this.cancelling = false;
  }

  async _show(job) {
    this.message.textContent = job.message || 'done';
    this.job = job.job;
    try {
      this.doc = await api.remix(job.job);
    } catch (e) { this.onError(e); return; }
    for (const u of this.urls) URL.revokeObjectURL(u);
    this.urls = [];
    this.grid.replaceChildren();
    for (const s of this.doc.shapes) {
      const img = el('img', { alt: s.name, width: '120', height: '120', style: 'display:block;margin:auto' });
      const checks = Object.entries(s.checks)
        .map(([name, c]) => `${name} ${fmt(c.value)} (${c.rule} ${fmt(c.threshold)})${c.applies ? '' : ' n/a'}`).join('\n');
      const open = el('button', { class: 'remix-open', text: 'open' });
      open.addEventListener('click', () => this.onOpen(s.script.steps, s.name));
      const card = el('div', { class: 'remix-card', 'data-name': s.name, title: checks, style: 'border:1px solid var(--border);border-radius:4px;padding:4px;font-size:11px' },
        img, el('div', { text: `${s.name} · ${s.sources.join(', ')}` }),
        el('div', { class: 'muted', text: s.relations.join(', ') }), open);
      this.grid.append(card);
      api.remixThumbnail(job.job, s.name).then((blob) => {
        const u = URL.createObjectURL(blob);
        this.urls.push(u);
        img.src = u;
      }).catch(() => { img.alt = `${s.name} (no thumbnail)`; });
    }
  }
}
