// Pure functions of the viewer's page model: what the panels show for a session state, a
// collection or a server answer. No DOM, no three.js, no requests: node's test runner checks them
// (tests/web/page_model.test.mjs).

/**
 * The selected parts {p, q} after a new session state: the state's selection wins (moving part p,
 * anchor q); without one q is dropped and p is kept when the shape still has that part.
 */
export function selectionAfterState(shape, { p, q }) {
  if (!shape) return { p: null, q: null };
  const sel = shape.selection || null;
  if (sel) {
    p = sel.moving;
    q = sel.anchor;
  } else {
    q = null;
  }
  if (p != null && !(shape.parts || []).some((x) => x.index === p)) return { p: null, q: null };
  return { p, q };
}

/** The shape's selected adjacency edge (state.shape.selection.edge), or null. */
export function selectedEdgeOf(shape) {
  const sel = shape?.selection;
  if (!sel || sel.edge == null) return null;
  return (shape.edges || []).find((e) => e.index === sel.edge) || null;
}

/** "history N · at C" of a session state ('' without one; the cursor is 0-based). */
export function historyText(state) {
  if (!state) return '';
  const at = state.cursor != null && state.cursor >= 0 ? ` · at ${state.cursor + 1}` : '';
  return `history ${state.history ?? 0}${at}`;
}

/** Whether the collection's parameterization is done, stale or missing, in words. */
export function analysisWord(c) {
  if (!c.analyzed) return 'not analyzed';
  return c.analysis_stale ? 'analysis stale' : 'analyzed';
}

/** The page title line of a collection: "NAME · FAMILY · analyzed". */
export function collectionTitle(c) {
  return `${c.name}${c.family ? ' · ' + c.family : ''} · ${analysisWord(c)}`;
}

/** The parameterization button's state line for a collection. */
export function analyzeStateText(c) {
  if (!c.analyzed) return 'needed before exploring';
  return c.analysis_stale ? 'stale: run it again' : 'done';
}

/**
 * The collection (database) index of a best fit: fits carry the index of the session's analysis,
 * which differs after a shape was removed and before the parameterization runs again.
 */
export function collectionIndexOfFit(shapes, fit) {
  const s = shapes?.named(fit.name);
  return s ? s.index : fit.shape;
}

/** A duration or figure with one decimal, '—' when unknown. */
export function formatFigure(x) {
  return x == null ? '—' : Number(x).toFixed(1);
}

/** An uploaded file's shape name and lower-case extension: "Chair.OBJ" -> {name: "Chair", ext: "obj"}. */
export function splitFileName(fileName) {
  const m = fileName.match(/\.([^.]+)$/);
  return { name: m ? fileName.slice(0, m.index) : fileName, ext: m ? m[1].toLowerCase() : '' };
}

/** The file name of a Content-Disposition header (`attachment; filename="x.glb"`), else `fallback`. */
export function fileNameFromDisposition(header, fallback) {
  const m = (header || '').match(/filename="?([^";]+)"?/);
  return m ? m[1] : fallback;
}

/** Every notice of a steps answer's results, in order. */
export function noticesOf(res) {
  return (res?.results || []).flatMap((r) => r.notices || []);
}

/**
 * The script step that accepts an edit (docs/SCRIPT.md): `gizmo` with the OBB's column-major
 * matrix, or `copy_part` of part p onto q with the gizmo's translate / scale / rotation about the
 * part's center (rotation only when it turns at all) and an optional proxy label.
 */
export function editStep(kind, { matrix, about, p, q, label }) {
  if (kind === 'gizmo') return { op: 'gizmo', matrix };
  const step = { op: 'copy_part', part: p, to: q, translate: about.translate, scale: about.scale };
  if (about.rotate.radians > 1e-9) step.rotate = about.rotate;
  if (label) step.label = label;
  return step;
}

/**
 * What a key press does: {mode} (gizmo translate / rotate / scale on W / E / R), 'accept'
 * (Enter), 'cancel' (Escape) while editing; otherwise {op: 'undo' | 'redo'} for Ctrl/Cmd-Z and
 * Ctrl/Cmd-Shift-Z; null for any other key.
 */
export function keyCommand({ key, ctrlKey = false, metaKey = false, shiftKey = false }, editing) {
  const k = key.toLowerCase();
  if (editing) {
    const mode = { w: 'translate', e: 'rotate', r: 'scale' }[k];
    if (mode) return { mode };
    if (key === 'Enter') return 'accept';
    if (key === 'Escape') return 'cancel';
    return null;
  }
  if ((ctrlKey || metaKey) && k === 'z') return { op: shiftKey ? 'redo' : 'undo' };
  return null;
}

/**
 * The timing record of one slider answer (window.partsynth.timings): `t` holds the page's
 * performance.now() marks — input (the move), sent (request built), parsed (answer parsed;
 * missing: applied), applied (state applied to the panels), frame (drawn) — and `res` the answer.
 */
export function sliderTiming(t, res, { values, preview, meshFetched }) {
  const c = res.client_timing || {};
  const parsed = c.parsed ?? t.applied;
  return {
    values,
    server_ms: res.timing_ms?.engine ?? null,
    server_total_ms: c.server_total_ms ?? null,
    request_ms: parsed - t.sent,
    apply_ms: t.applied - parsed,
    render_ms: t.frame - t.applied,
    total_ms: t.frame - t.sent,
    since_input_ms: t.frame - t.input,
    preview: preview ?? null,
    mesh_fetched: meshFetched,
    mesh_shipped: !!res.preview_mesh,
  };
}
