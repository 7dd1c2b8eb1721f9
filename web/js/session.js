// The viewer's session on the server: its id (kept in localStorage so a reload resumes), its
// state, and the one queue every step request goes through — at most one request in flight;
// slider moves are coalesced (the latest values are sent when the previous request returns).
import { api, ApiError } from './api.js';

const KEY = 'partsynth.session';

export class SessionClient extends EventTarget {
  constructor() {
    super();
    this.id = null;
    this.state = null;
    this._chain = Promise.resolve();
    this._busy = 0;
    this._coalesced = new Map(); // key -> {build, resolveList}
  }

  /** Resume the stored session, or create one (when none is stored or the server forgot it). */
  async open() {
    // On a first visit boot.js creates the session (and selects the first shape) while the
    // modules load: wait for it, then open it as a stored one.
    const created = window.partsynthBoot?.session ? await window.partsynthBoot.session : null;
    const stored = localStorage.getItem(KEY);
    if (stored) {
      try {
        this.state = await api.session(stored);
        this.id = stored;
        return { resumed: stored !== created, state: this.state };
      } catch (e) {
        if (!(e instanceof ApiError) || e.status !== 404) throw e;
      }
    }
    const { session } = await api.createSession();
    this.id = session;
    localStorage.setItem(KEY, session);
    this.state = await api.session(session);
    return { resumed: false, state: this.state };
  }

  async reset() {
    localStorage.removeItem(KEY);
    return this.open();
  }

  get busy() { return this._busy > 0; }

  /** True while a coalesced request of `key` waits to be sent (a newer runLatest call). */
  hasPending(key) { return this._coalesced.has(key); }

  /** Run steps (serialized with every other request); resolves with the response. */
  run(steps) {
    return this._enqueue(() => api.steps(this.id, steps));
  }

  /**
   * Coalesced run: while a request is in flight, later calls with the same key replace the
   * pending one; `build()` is called when the request is actually sent and returns the steps
   * (or {steps, headers}). Resolves with the
   * response of the request that carried this call's (or a newer) values, or null when
   * superseded.
   */
  runLatest(key, build) {
    return new Promise((resolve, reject) => {
      const pending = this._coalesced.get(key);
      if (pending) {
        pending.build = build;
        pending.waiters.push({ resolve, reject });
        return;
      }
      const entry = { build, waiters: [{ resolve, reject }] };
      this._coalesced.set(key, entry);
      this._enqueue(async () => {
        this._coalesced.delete(key);
        const req = entry.build();
        return api.steps(this.id, req.steps ?? req, req.headers).then((res) => ({ res, req }));
      }).then(({ res, req }) => {
        entry.waiters.forEach((w, i) => w.resolve(i === entry.waiters.length - 1 ? { ...res, request: req } : null));
      }, (err) => entry.waiters.forEach((w) => w.reject(err)));
    });
  }

  _enqueue(fn) {
    this._busy++;
    this.dispatchEvent(new CustomEvent('busy', { detail: true }));
    const p = this._chain.then(fn);
    this._chain = p.catch(() => {}).finally(() => {
      this._busy--;
      if (!this._busy) this.dispatchEvent(new CustomEvent('busy', { detail: false }));
    });
    return p.then((res) => {
      // Before the next queued request is built (it may depend on what this answer carried).
      if (res && res.res) this.dispatchEvent(new CustomEvent('response', { detail: res.res }));
      if (res && res.res && res.res.state) this._setState(res.res.state);
      else if (res && res.state) this._setState(res.state);
      return res;
    }, (err) => {
      // A failing step keeps the states before it: refresh ours.
      if (err instanceof ApiError && err.body && err.body.state) this._setState(err.body.state);
      throw err;
    });
  }

  _setState(state) {
    this.state = state;
    this.dispatchEvent(new CustomEvent('state', { detail: state }));
  }

  /** Re-read the state (after errors that do not carry it). */
  async refresh() {
    const s = await this._enqueue(() => api.session(this.id).then((state) => ({ state })));
    return s.state;
  }
}
