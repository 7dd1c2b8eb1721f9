// The status bar: readable messages, server errors, busy state and timing figures.
const el = () => document.getElementById('status');

/**
 * Set an element's text only when it differs: writing the same text still replaces the text node
 * and makes the next frame recompute style and layout (every slider answer updates these).
 */
export function setText(e, text) {
  if (e && e.textContent !== text) e.textContent = text;
}

export function setStatus(text, { error = false, busy = false } = {}) {
  const s = el();
  if (!s) return;
  setText(s, text);
  s.classList.toggle('error', error);
  s.classList.toggle('busy', busy);
  if (s.title !== text) s.title = text;
}

export function showError(err, context = '') {
  const msg = err && err.message ? err.message : String(err);
  const status = err && err.status ? ` (HTTP ${err.status})` : '';
  setStatus(`${context ? context + ': ' : ''}${msg}${status}`, { error: true });
  console.warn('partsynth:', context, err);
}

export function setTiming(text) {
  const t = document.getElementById('timing');
  setText(t, text);
}
