// Long server jobs (the parameterization; later the co-analysis): start, poll the progress,
// report the end. Polling continues while the page stays responsive (the server answers while a
// job runs on its own thread).
import { api } from './api.js';

export class JobRunner {
  constructor({ onProgress, onDone, onFailed, onError, interval = 300 }) {
    Object.assign(this, { onProgress, onDone, onFailed, onError, interval });
    this.current = null;
  }

  async analyze() { return this.start('analyze'); }

  async start(kind, options = {}) {
    if (this.current) return;
    try {
      const { job } = await api.startJob(kind, options);
      this.current = job;
      this.onProgress({ job, kind, state: 'running', progress: 0, message: 'started' });
      await this._poll(job);
    } catch (e) {
      this.current = null;
      this.onError(e);
    }
  }

  async _poll(id) {
    for (;;) {
      await new Promise((r) => setTimeout(r, this.interval));
      const j = await api.job(id);
      if (j.state === 'running') { this.onProgress(j); continue; }
      this.current = null;
      if (j.state === 'done') await this.onDone(j);
      else await this.onFailed(j);
      return;
    }
  }
}
