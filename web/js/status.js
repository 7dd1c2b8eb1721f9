// The status bar: readable messages, server errors, busy state and timing figures.
const el = () => document.getElementById('status');

export function setStatus(text, { error = false, busy = false } = {}) {
  const s = el();
  if (!s) return;
  s.textContent = text;
  s.classList.toggle('error', error);
  s.classList.toggle('busy', busy);
  s.title = text;
}

export function showError(err, context = '') {
  const msg = err && err.message ? err.message : String(err);
  const status = err && err.status ? ` (HTTP ${err.status})` : '';
  setStatus(`${context ? context + ': ' : ''}${msg}${status}`, { error: true });
  console.warn('partsynth:', context, err);
}

export function setTiming(text) {
  const t = document.getElementById('timing');
  if (t) t.textContent = text;
}
