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
    // boot.js may have sent this GET already while the modules loaded.
    const early = method === 'GET' ? window.partsynthBoot?.take?.(`GET ${path}`) : null;
    res = await (early ? early.catch(() => fetch(path, init)) : fetch(path, init));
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
  const parsed = text ? JSON.parse(text) : null;
  const st = res.headers.get('Server-Timing');
  if (st && parsed && typeof parsed === 'object') parsed.client_timing = { parsed: performance.now(), ...serverTiming(st) };
  return parsed;
}

/** `Server-Timing: engine;dur=0.1, total;dur=0.9` -> {server_engine_ms: 0.1, server_total_ms: 0.9}. */
function serverTiming(header) {
  const out = {};
  for (const part of header.split(',')) {
    const m = part.trim().match(/^([\w-]+)\s*;.*?dur=([\d.]+)/);
    if (m) out[`server_${m[1]}_ms`] = Number(m[2]);
  }
  return out;
}

export const api = {
  // Without the shapes: the page reads them a page at a time (shape_index.js).
  collection: () => request('GET', '/api/collection?shapes=none'),
  shapes: (offset, limit) => request('GET', `/api/shapes?offset=${offset}&limit=${limit}`),
  shapeMesh: (index) => request('GET', `/api/shapes/${index}/mesh`, { binary: true }),
  addShape: (name, format, bytes) =>
    request('POST', `/api/shapes?name=${encodeURIComponent(name)}&format=${encodeURIComponent(format)}`,
      { body: bytes }),
  removeShape: (index) => request('DELETE', `/api/shapes/${index}`),

  startJob: (kind, options = {}) => request('POST', '/api/jobs', { json: { kind, ...options } }),
  job: (id) => request('GET', `/api/jobs/${encodeURIComponent(id)}`),
  cancelJob: (id) => request('DELETE', `/api/jobs/${encodeURIComponent(id)}`),

  coanalysisOptions: () => request('GET', '/api/coanalysis/options'),
  shapeFeature: (index, feature) =>
    request('GET', `/api/shapes/${index}/features?feature=${encodeURIComponent(feature)}`),
  putLabels: (index, labels) => request('PUT', `/api/shapes/${index}/labels`, { json: { labels } }),
  addLabel: (name) => request('POST', '/api/labels', { json: { name } }),

  createSession: () => request('POST', '/api/sessions'),
  session: (id) => request('GET', `/api/sessions/${id}`),
  sessionMesh: (id) => request('GET', `/api/sessions/${id}/mesh`, { binary: true }),
  /** `headers`: e.g. {'X-Preview-Mesh': '3,17'} (docs/API.md: the answer may carry the preview's mesh). */
  steps: (id, steps, headers = {}) =>
    request('POST', `/api/sessions/${id}/steps`, { json: Array.isArray(steps) ? { steps } : steps, headers }),
  remix: (job) => request('GET', `/api/remix/${encodeURIComponent(job)}`),
  remixThumbnail: async (job, name) =>
    new Blob([await request('GET', `/api/remix/${encodeURIComponent(job)}/thumbs/${encodeURIComponent(name)}.png`, { binary: true })], { type: 'image/png' }),
  exportUrl: (id, format) => `/api/sessions/${id}/export?format=${encodeURIComponent(format)}`,
};
