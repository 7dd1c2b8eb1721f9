// Client of the `partsynth serve` JSON API (docs/API.md). Every call returns parsed JSON (or an
// ArrayBuffer for meshes) and throws ApiError with the server's readable message on failure.

export class ApiError extends Error {
  constructor(message, status, body) {
    super(message);
    this.name = 'ApiError';
    this.status = status;
    this.body = body;
  }
}

async function request(method, path, { json, body, headers = {}, binary = false } = {}) {
  const init = { method, headers: { ...headers } };
  if (json !== undefined) {
    init.body = JSON.stringify(json);
    init.headers['Content-Type'] = 'application/json';
  } else if (body !== undefined) {
    init.body = body;
    init.headers['Content-Type'] = 'application/octet-stream';
  }
  let res;
  try {
    res = await fetch(path, init);
  } catch (e) {
    throw new ApiError(`cannot reach the server (${method} ${path}): ${e.message}`, 0, null);
  }
  if (!res.ok) {
    let msg = `${method} ${path}: HTTP ${res.status}`;
    let parsed = null;
    try {
      const text = await res.text();
      try {
        parsed = JSON.parse(text);
        if (parsed && parsed.error) msg = parsed.error;
      } catch {
        if (text) msg += `: ${text.slice(0, 200)}`;
      }
    } catch { /* body unreadable: keep the status line */ }
    throw new ApiError(msg, res.status, parsed);
  }
  if (binary) return res.arrayBuffer();
  if (res.status === 204) return null;
  const text = await res.text();
  return text ? JSON.parse(text) : null;
}

export const api = {
  collection: () => request('GET', '/api/collection'),
  shapeMesh: (index) => request('GET', `/api/shapes/${index}/mesh`, { binary: true }),
  addShape: (name, format, bytes) =>
    request('POST', `/api/shapes?name=${encodeURIComponent(name)}&format=${encodeURIComponent(format)}`,
      { body: bytes }),
  removeShape: (index) => request('DELETE', `/api/shapes/${index}`),

  startJob: (kind, options = {}) => request('POST', '/api/jobs', { json: { kind, ...options } }),
  job: (id) => request('GET', `/api/jobs/${encodeURIComponent(id)}`),

  createSession: () => request('POST', '/api/sessions'),
  session: (id) => request('GET', `/api/sessions/${id}`),
  sessionMesh: (id) => request('GET', `/api/sessions/${id}/mesh`, { binary: true }),
  steps: (id, steps) =>
    request('POST', `/api/sessions/${id}/steps`, { json: Array.isArray(steps) ? { steps } : steps }),
  exportUrl: (id, format) => `/api/sessions/${id}/export?format=${encodeURIComponent(format)}`,
};
