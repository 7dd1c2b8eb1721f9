// Unit tests (node's test runner) of the viewer's page-model functions (web/js/page_model.js).
import test from 'node:test';
import assert from 'node:assert/strict';
import {
  selectionAfterState, selectedEdgeOf, historyText, collectionTitle, analyzeStateText,
  collectionIndexOfFit, formatFigure, splitFileName, fileNameFromDisposition, noticesOf, editStep,
  keyCommand, sliderTiming,
} from '../../web/js/page_model.js';

const shape = (extra = {}) => ({
  parts: [{ index: 0 }, { index: 1 }, { index: 2 }],
  edges: [{ index: 0, p: 0, q: 1 }, { index: 1, p: 1, q: 2, relation: 'leg:seat' }],
  ...extra,
});

test('the state\'s selection sets p (moving) and q (anchor)', () => {
  const s = shape({ selection: { moving: 2, anchor: 1, edge: 1 } });
  assert.deepEqual(selectionAfterState(s, { p: 0, q: null }), { p: 2, q: 1 });
});

test('without a selection q is dropped and p kept when the part still exists', () => {
  assert.deepEqual(selectionAfterState(shape(), { p: 1, q: 2 }), { p: 1, q: null });
  // Part 7 is gone (the shape changed): nothing stays selected.
  assert.deepEqual(selectionAfterState(shape(), { p: 7, q: 2 }), { p: null, q: null });
  // No shape: nothing selected.
  assert.deepEqual(selectionAfterState(null, { p: 1, q: 2 }), { p: null, q: null });
});

test('the selected edge is looked up by index, not position', () => {
  const s = shape({ edges: [{ index: 5 }, { index: 1, relation: 'leg:seat' }], selection: { edge: 1 } });
  assert.equal(selectedEdgeOf(s).relation, 'leg:seat');
  assert.equal(selectedEdgeOf(shape({ selection: { edge: 9 } })), null);
  assert.equal(selectedEdgeOf(shape({ selection: {} })), null);
  assert.equal(selectedEdgeOf(null), null);
});

test('history text counts from 1 at the cursor', () => {
  assert.equal(historyText(null), '');
  assert.equal(historyText({ history: 4, cursor: 2 }), 'history 4 · at 3');
  assert.equal(historyText({ history: 0, cursor: -1 }), 'history 0');
  assert.equal(historyText({}), 'history 0');
});

test('collection title and analysis state in words', () => {
  assert.equal(collectionTitle({ name: 'chairs', family: 'chairs', analyzed: true }), 'chairs · chairs · analyzed');
  assert.equal(collectionTitle({ name: 'mine', analyzed: true, analysis_stale: true }), 'mine · analysis stale');
  assert.equal(collectionTitle({ name: 'mine', analyzed: false }), 'mine · not analyzed');
  assert.equal(analyzeStateText({ analyzed: false }), 'needed before exploring');
  assert.equal(analyzeStateText({ analyzed: true, analysis_stale: true }), 'stale: run it again');
  assert.equal(analyzeStateText({ analyzed: true }), 'done');
});

test('a fit\'s collection index follows its name after a removal', () => {
  const byName = new Map([['a', { name: 'a', index: 0 }], ['c', { name: 'c', index: 1 }]]); // 'b' (1) was removed
  const c = { named: (n) => byName.get(n) }; // as ShapeIndex
  assert.equal(collectionIndexOfFit(c, { name: 'c', shape: 2 }), 1);
  assert.equal(collectionIndexOfFit(c, { name: 'gone', shape: 4 }), 4);
  assert.equal(collectionIndexOfFit(null, { name: 'c', shape: 2 }), 2);
});

test('figures have one decimal, unknown ones a dash', () => {
  assert.equal(formatFigure(12.345), '12.3');
  assert.equal(formatFigure(0), '0.0');
  assert.equal(formatFigure(null), '—');
  assert.equal(formatFigure(undefined), '—');
});

test('file names split into shape name and lower-case extension', () => {
  assert.deepEqual(splitFileName('Chair.OBJ'), { name: 'Chair', ext: 'obj' });
  assert.deepEqual(splitFileName('my.chair.ply'), { name: 'my.chair', ext: 'ply' });
  assert.deepEqual(splitFileName('chair'), { name: 'chair', ext: '' });
});

test('the download name comes from Content-Disposition', () => {
  assert.equal(fileNameFromDisposition('attachment; filename="chair_1.glb"', 'shape.glb'), 'chair_1.glb');
  assert.equal(fileNameFromDisposition('attachment; filename=x.obj', 'shape.obj'), 'x.obj');
  assert.equal(fileNameFromDisposition(null, 'shape.ply'), 'shape.ply');
  assert.equal(fileNameFromDisposition('inline', 'shape.ply'), 'shape.ply');
});

test('notices of every result, in order', () => {
  assert.deepEqual(noticesOf({ results: [{ notices: ['a'] }, {}, { notices: ['b', 'c'] }] }), ['a', 'b', 'c']);
  assert.deepEqual(noticesOf(null), []);
});

test('the accepting step of an edit', () => {
  const m = Array.from({ length: 16 }, (_, i) => i);
  assert.deepEqual(editStep('gizmo', { matrix: m }), { op: 'gizmo', matrix: m });
  const about = { translate: [1, 0, 0], scale: 2, rotate: { axis: [0, 1, 0], radians: 0.5 } };
  assert.deepEqual(editStep('copy', { about, p: 3, q: 1, label: 'arm' }),
    { op: 'copy_part', part: 3, to: 1, translate: [1, 0, 0], scale: 2, rotate: about.rotate, label: 'arm' });
  // No rotation and no label: the fields are left out.
  const still = { ...about, rotate: { axis: [0, 1, 0], radians: 0 } };
  assert.deepEqual(editStep('copy', { about: still, p: 3, q: 1, label: '' }),
    { op: 'copy_part', part: 3, to: 1, translate: [1, 0, 0], scale: 2 });
});

test('keys: W/E/R, Enter and Escape while editing; Ctrl-Z undo and Ctrl-Shift-Z redo otherwise', () => {
  assert.deepEqual(keyCommand({ key: 'E' }, 'gizmo'), { mode: 'rotate' });
  assert.deepEqual(keyCommand({ key: 'w' }, 'copy'), { mode: 'translate' });
  assert.equal(keyCommand({ key: 'Enter' }, 'gizmo'), 'accept');
  assert.equal(keyCommand({ key: 'Escape' }, 'gizmo'), 'cancel');
  assert.equal(keyCommand({ key: 'z', ctrlKey: true }, 'gizmo'), null); // no undo mid-edit
  assert.deepEqual(keyCommand({ key: 'z', ctrlKey: true }, null), { op: 'undo' });
  assert.deepEqual(keyCommand({ key: 'Z', metaKey: true, shiftKey: true }, null), { op: 'redo' });
  assert.equal(keyCommand({ key: 'z' }, null), null);
  assert.equal(keyCommand({ key: 'w' }, null), null);
});

test('slider timing splits the round trip at the parse and apply marks', () => {
  const t = { input: 100, sent: 102, applied: 150, frame: 160 };
  const res = { timing_ms: { engine: 3 }, client_timing: { parsed: 140, server_total_ms: 5 }, preview_mesh: {} };
  assert.deepEqual(sliderTiming(t, res, { values: [0.5], preview: 'chair_3', meshFetched: false }), {
    values: [0.5], server_ms: 3, server_total_ms: 5, request_ms: 38, apply_ms: 10, render_ms: 10,
    total_ms: 58, since_input_ms: 60, preview: 'chair_3', mesh_fetched: false, mesh_shipped: true,
  });
  // Without the client's parse mark the request ends when the state is applied.
  const bare = sliderTiming(t, {}, { values: [], preview: undefined, meshFetched: true });
  assert.equal(bare.request_ms, 48);
  assert.equal(bare.apply_ms, 0);
  assert.equal(bare.server_ms, null);
  assert.equal(bare.preview, null);
  assert.equal(bare.mesh_shipped, false);
});
