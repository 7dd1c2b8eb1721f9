// Export of the session's shape: a download through fetch (a plain link could not carry the
// access token), saved from a blob under the server's file name (Content-Disposition).
import { api } from '../api.js';
import { setStatus } from '../status.js';
import { fileNameFromDisposition } from '../page_model.js';

export async function exportShape(sessionId, format) {
  if (!sessionId) return;
  setStatus(`exporting ${format.toUpperCase()}…`);
  let blob, name;
  try {
    const res = await fetch(api.exportUrl(sessionId, format));
    if (!res.ok) {
      let msg = `export: HTTP ${res.status}`;
      try {
        msg = (await res.json()).error || msg;
      } catch {
        /* not JSON */
      }
      throw new Error(msg);
    }
    name = fileNameFromDisposition(res.headers.get('Content-Disposition'), `shape.${format}`);
    blob = await res.blob();
  } catch (e) {
    setStatus(`export failed: ${e.message}`);
    return;
  }
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  setStatus(`exported ${name}`);
}
