#!/usr/bin/env node
// Browser test of the viewer's editing and collection features (web/) against a real
// `partsynth serve` on a small chair sample: the all-relations toggle and ω, the rotate and scale
// gizmo modes, copy part, a new proxy part, delete edge, adding a shape by upload (and the
// readable messages of server errors), removing a shape in the collection panel, and running the
// parameterization job with its progress bar reaching done. Every action is done in the page (real
// clicks, keys, file input); every check reads the result through the API as well as the page.
// Screenshots of each step go to the artifact folder.
//
// Usage: node tests/e2e/viewer_edit.test.mjs PARTSYNTH_BINARY [ARTIFACT_DIR]
//   (or PARTSYNTH_BIN / PARTSYNTH_E2E_ARTIFACTS in the environment)
import fs from 'node:fs';
import path from 'node:path';
import { browserTest, poll } from './lib.mjs';

const { check, shot, H, idle, start } =
  browserTest({ name: 'e2e_viewer_edit', artifacts: 'build/e2e-edit-artifacts', count: 40 });
/** JSON of an API call made from the page (same origin). */
const apiGet = (page, url) => H(page, (u) => fetch(u).then((r) => r.json()), url);
const apiSteps = (page, steps) => H(page, ([sid, st]) => fetch(`/api/sessions/${sid}/steps`, {
  method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify({ steps: st }),
}).then((r) => r.json()), [page._sid, steps]);
const serverState = (page) => apiGet(page, `/api/sessions/${page._sid}`);
const statusText = (page) => page.locator('#status').textContent();
const partByIndex = (shape, i) => shape.parts.find((p) => p.index === i);
/** The OBB the page draws for a part (viewer.js drawnObb). */
const drawn = (part) => part.drawn_obb || part.display_obb || part.obb;
const hasEdge = (shape, p, q) => shape.edges.some((e) => (e.p === p && e.q === q) || (e.p === q && e.q === p));

/** The body of the next POST .../steps the page sends with a step of `op` (that satisfies `pred`). */
function nextStepsRequest(page, op, pred = () => true) {
  const stepsOf = (r) => { const b = JSON.parse(r.postData() || '{}'); return b.steps || [b]; };
  return page.waitForRequest((r) => r.method() === 'POST' && /\/steps$/.test(r.url()) &&
    stepsOf(r).some((s) => s.op === op && pred(s)), { timeout: 20000 })
    .then((r) => JSON.parse(r.postData()));
}

/** Pick p and q with the two drop-downs (the picking by clicks is viewer.test.mjs's). */
async function selectEdgeByDropdowns(page, p, q) {
  await page.selectOption('#part-p', String(p));
  await poll(() => H(page, (pp) => window.partsynth.selection().p === pp, p), { what: `part ${p} in drop-down p` });
  await page.selectOption('#part-q', String(q));
  await poll(() => H(page, ([pp, qq]) => {
    const sel = window.partsynth.state?.shape?.selection;
    return sel && sel.moving === pp && sel.anchor === qq;
  }, [p, q]), { what: `edge ${p}:${q} selected` });
  await idle(page);
}

/** Drag the mouse from `a` by (dx, dy) in `n` steps. */
async function drag(page, a, dx, dy, n = 10) {
  await page.mouse.move(a.x, a.y);
  await page.waitForTimeout(50);
  await page.mouse.down();
  for (let i = 1; i <= n; ++i) {
    await page.mouse.move(a.x + (dx * i) / n, a.y + (dy * i) / n);
    await page.waitForTimeout(20);
  }
  await page.mouse.up();
}

function maxDiff(a, b) { return Math.max(...a.map((x, i) => Math.abs(x - b[i]))); }
/** Uniform scale, rotation angle and column norms of a column-major 4×4 similarity matrix. */
function similarity(m) {
  const norms = [0, 4, 8].map((c) => Math.hypot(m[c], m[c + 1], m[c + 2]));
  const s = norms[0];
  const cos = Math.max(-1, Math.min(1, ((m[0] + m[5] + m[10]) / s - 1) / 2));
  return { scale: s, radians: Math.acos(cos), norms };
}
/** The page's slider values equal the server's parameters of the selected edge. */
async function slidersFollowServer(page, st) {
  const sel = st.shape.selection;
  const edge = st.shape.edges.find((e) => e.index === sel?.edge);
  const sliders = await page.locator('#sliders input[type=range]').evaluateAll((els) => els.map((e) => Number(e.value)));
  const step = await page.locator('#sliders input[type=range]').evaluateAll((els) => els.map((e) => Number(e.step)));
  return !!edge && sliders.length === edge.parameters.length &&
    sliders.every((v, i) => Math.abs(v - edge.parameters[i]) <= step[i] + 1e-9);
}

async function scenario(context, url, coll) {
  const page = context.pages()[0] || await context.newPage();
  const consoleErrors = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  // Failed requests other than the uploads this test makes fail on purpose.
  const failed = [];
  page.on('response', (r) => {
    if (r.status() >= 400 && !(r.request().method() === 'POST' && /\/api\/shapes\?/.test(r.url()))) failed.push(`${r.status()} ${r.request().method()} ${r.url()}`);
  });

  // ---------------------------------------------------------------- load, pick a chair and an edge
  await page.goto(url);
  await poll(() => H(page, () => window.partsynth && window.partsynth.ready), { what: 'window.partsynth.ready', timeoutMs: 30000 });
  await idle(page);
  page._sid = await H(page, () => window.partsynth.sessionId);
  const c0 = await apiGet(page, '/api/collection');
  const lab = Object.fromEntries(c0.labels.map((l) => [l.name, l.index]));
  const target = c0.shapes.find((s) => s.index > 0 && [lab.back, lab.seat, lab.legs].every((l) => s.labels.includes(l)) && !s.labels.includes(lab.arm));
  check(!!target, `collection of ${c0.shapes.length} shapes; chair ${target?.name} has back, seat and legs`);
  await H(page, (n) => window.partsynth.revealShape(n), target.name); // the list is virtualized
  await page.locator(`#shape-list li[data-name="${target.name}"]`).click();
  await poll(() => H(page, (n) => window.partsynth.state?.shape?.origin_shape === n, target.name), { what: `shape ${target.name}` });
  await idle(page);
  let shape = (await serverState(page)).shape;
  const seat = shape.parts.find((p) => p.label_name === 'seat');
  const legEdge = shape.edges.find((e) => e.relation && [e.p, e.q].includes(seat.index) &&
    partByIndex(shape, e.p === seat.index ? e.q : e.p).label_name === 'legs');
  const leg = legEdge.p === seat.index ? legEdge.q : legEdge.p;
  await selectEdgeByDropdowns(page, leg, seat.index);
  check((await page.locator('#sliders input[type=range]').count()) >= 1, `edge ${leg}:${seat.index} (legs–seat) selected with the drop-downs`);
  await shot(page, 'edge-selected');

  // ---------------------------------------------------------------- collection thumbnails
  // Drawn lazily for the visible list items once the page is quiet, cached as PNG data URLs.
  await poll(() => page.locator('#shape-list li img.thumb[src^="data:image/png"]').count().then((n) => n >= 3),
    { what: 'thumbnails in the collection list', timeoutMs: 30000 });
  const thumbs = await page.locator('#shape-list li img.thumb').evaluateAll((els) => els.map((e) => !!e.src));
  const rendered = await H(page, () => window.partsynth.thumbnailsRendered());
  check(rendered >= 3 && thumbs.filter(Boolean).length < thumbs.length,
    `${thumbs.filter(Boolean).length} of ${thumbs.length} list items have a thumbnail (${rendered} rendered: only the visible ones)`);

  // ---------------------------------------------------------------- all relations + ω
  const kPage = Number(await page.locator('#fit-k').inputValue());
  let req = nextStepsRequest(page, 'best_fit');
  await page.locator('#fit-all').check();
  let body = await req;
  let bf = body.steps.find((s) => s.op === 'best_fit');
  check(bf.all_relations === true, `the "all relations" toggle sends best_fit with all_relations: true (ω ${bf.omega})`);
  await idle(page);
  req = nextStepsRequest(page, 'best_fit', (s) => s.omega === 0.9);
  await page.locator('#omega').fill('0.9');
  await page.locator('#omega').evaluate((e) => e.blur()); // commits the value: a change event
  body = await req;
  bf = body.steps.find((s) => s.op === 'best_fit');
  check(bf.all_relations === true && bf.omega === 0.9, `ω 0.9 is sent with the all-relations search (omega ${bf.omega})`);
  await idle(page);
  const pageFits = (await H(page, () => window.partsynth.lastFits)).map((f) => f.name);
  const shownFits = await page.locator('#fits .fit').evaluateAll((els) => els.map((e) => e.dataset.name));
  const apiFits = (await apiSteps(page, [{ op: 'best_fit', all_relations: true, omega: 0.9, k: kPage }])).results[0].result.map((f) => f.name);
  check(JSON.stringify(pageFits) === JSON.stringify(apiFits) && JSON.stringify(shownFits) === JSON.stringify(apiFits),
    `the listed fits are the engine's all-relations fits for ω 0.9: ${shownFits.join(', ')}`);
  const apiSingle = (await apiSteps(page, [{ op: 'best_fit', all_relations: false, k: kPage }])).results[0].result.map((f) => f.name);
  req = nextStepsRequest(page, 'best_fit', (s) => s.all_relations === false);
  await page.locator('#fit-single').check();
  bf = (await req).steps.find((s) => s.op === 'best_fit');
  await idle(page);
  const singleShown = await page.locator('#fits .fit').evaluateAll((els) => els.map((e) => e.dataset.name));
  check(bf.all_relations === false && JSON.stringify(singleShown) === JSON.stringify(apiSingle),
    `back to "this relation": all_relations false, fits ${singleShown.join(', ')} (engine: ${apiSingle.join(', ')}; sent ${JSON.stringify(bf)})`);
  await shot(page, 'fit-options');

  // ---------------------------------------------------------------- gizmo: rotate mode
  shape = (await serverState(page)).shape;
  const obb0 = drawn(partByIndex(shape, leg));
  const hist0 = (await serverState(page)).history;
  await page.locator('#edit-mode').click();
  await poll(() => H(page, () => window.partsynth.gizmoMode() === 'translate'), { what: 'edit mode' });
  await page.locator('#viewer canvas').first().focus();
  await page.keyboard.press('e');
  await poll(() => H(page, () => window.partsynth.gizmoMode() === 'rotate'), { what: 'rotate mode by the E key' });
  check(await page.locator('input[name=gizmo-mode][value=rotate]').isChecked(), 'E switches the gizmo to rotate (the radio follows)');
  await page.waitForTimeout(100);
  const ring = await H(page, () => window.partsynth.gizmoHandlePoint('Y') || window.partsynth.gizmoHandlePoint('Z'));
  check(!!ring, `a rotate ring of the gizmo at (${ring?.x}, ${ring?.y})`);
  await drag(page, ring, 45, 25);
  const rot = await H(page, () => window.partsynth.viewer.editTransformAboutCenter());
  check(rot.rotate.radians > 0.02, `dragging the ring rotated the OBB by ${rot.rotate.radians.toFixed(3)} rad`);
  await shot(page, 'gizmo-rotated');
  req = nextStepsRequest(page, 'gizmo');
  await page.locator('#edit-accept').click();
  body = await req;
  await idle(page);
  let st = await serverState(page);
  const sentRot = similarity(body.steps.find((s) => s.op === 'gizmo').matrix);
  check(Math.abs(sentRot.radians - rot.rotate.radians) < 1e-3 && Math.abs(sentRot.scale - 1) < 1e-4,
    `Accept sent the rotation as a gizmo matrix (${sentRot.radians.toFixed(3)} rad, scale ${sentRot.scale.toFixed(4)})`);
  check(st.history === hist0 + 1 && st.actions[st.actions.length - 1].startsWith('gizmo') && await slidersFollowServer(page, st),
    `the engine applied it ("${st.actions[st.actions.length - 1]}"); the sliders show its projected parameters`);
  const obb1 = drawn(partByIndex(st.shape, leg));
  void obb0;
  await shot(page, 'rotate-accepted');

  // ---------------------------------------------------------------- gizmo: scale mode
  await page.locator('#edit-mode').click();
  await poll(() => H(page, () => window.partsynth.gizmoMode() != null), { what: 'edit mode' });
  await page.locator('input[name=gizmo-mode][value=scale]').check();
  await poll(() => H(page, () => window.partsynth.gizmoMode() === 'scale'), { what: 'scale mode by the radio button' });
  await page.waitForTimeout(100);
  const sx = await H(page, () => window.partsynth.gizmoHandlePoint('X'));
  const sc = await H(page, () => window.partsynth.gizmoHandlePoint('XYZ'));
  check(!!sx && !!sc, `scale handles at (${sx?.x}, ${sx?.y}) and center (${sc?.x}, ${sc?.y})`);
  let dx = sx.x - sc.x, dy = sx.y - sc.y;
  const len = Math.hypot(dx, dy) || 1;
  dx /= len; dy /= len;
  await drag(page, sx, dx * 40, dy * 40);
  const scl = await H(page, () => window.partsynth.viewer.editTransformAboutCenter());
  check(Math.abs(scl.scale - 1) > 0.02, `dragging the X scale handle scaled by ${scl.scale.toFixed(3)} (kept uniform)`);
  req = nextStepsRequest(page, 'gizmo');
  await page.locator('#edit-accept').click();
  body = await req;
  await idle(page);
  st = await serverState(page);
  const sentScale = similarity(body.steps.find((s) => s.op === 'gizmo').matrix);
  check(Math.abs(sentScale.scale - scl.scale) < 1e-3 && maxDiff(sentScale.norms, sentScale.norms.map(() => sentScale.scale)) < 1e-4 && sentScale.radians < 1e-3,
    `Accept sent a uniform scale ×${sentScale.scale.toFixed(3)} without rotation`);
  const obb2 = drawn(partByIndex(st.shape, leg));
  check(st.actions[st.actions.length - 1].startsWith('gizmo') && st.history === hist0 + 2 && await slidersFollowServer(page, st) &&
    maxDiff([...obb1.center, ...obb1.half_extents], [...obb2.center, ...obb2.half_extents]) > 1e-6,
    'the engine applied the scale: a second gizmo state, the drawn OBB changed, the sliders follow');
  await shot(page, 'scale-accepted');

  // ---------------------------------------------------------------- copy part
  st = await serverState(page);
  const nParts = st.shape.parts.length;
  await page.locator('#copy-part').click();
  await poll(() => H(page, () => window.partsynth.gizmoMode() === 'translate'), { what: 'the copy gizmo' });
  req = nextStepsRequest(page, 'copy_part');
  await page.locator('#edit-accept').click();
  body = await req;
  await idle(page);
  st = await serverState(page);
  const copy = st.shape.parts[st.shape.parts.length - 1];
  check(st.shape.parts.length === nParts + 1 && copy.origin?.copy && copy.label_name === 'legs' && hasEdge(st.shape, copy.index, seat.index),
    `Copy part added part ${copy.index} (${copy.label_name}, a copy) adjacent to the seat; ${nParts} → ${st.shape.parts.length} parts`);
  check((await page.locator('#part-p option').allTextContents()).some((t) => t.startsWith(`${copy.index}:`) && t.includes('(copy)')),
    'the copy is listed in drop-down p');
  check(body.steps.find((s) => s.op === 'copy_part').label === undefined, 'a plain copy sends no label');
  await shot(page, 'copied');

  // ---------------------------------------------------------------- new proxy part (copy + label)
  await selectEdgeByDropdowns(page, leg, seat.index);
  await page.selectOption('#proxy-label', 'arm'); // the chair has no arm; one more back would be refused
  await page.locator('#copy-part').click();
  await poll(() => H(page, () => window.partsynth.gizmoMode() === 'translate'), { what: 'the proxy gizmo' });
  // Accepted where it is (it touches the seat like the leg it copies).
  req = nextStepsRequest(page, 'copy_part');
  await page.locator('#edit-accept').click();
  body = await req;
  await idle(page);
  st = await serverState(page);
  const proxy = st.shape.parts[st.shape.parts.length - 1];
  const sentLabel = body.steps.find((s) => s.op === 'copy_part').label;
  const errs1 = await H(page, () => window.partsynth.errors);
  check(sentLabel === 'arm' && st.shape.parts.length === nParts + 2 && proxy.origin?.copy && proxy.label_name === 'arm',
    `New proxy part: copy of a leg labeled ${proxy.label_name} (sent label ${sentLabel}); errors: ${errs1.join('; ') || 'none'}`);
  await page.selectOption('#proxy-label', '');
  await shot(page, 'proxy');

  // ---------------------------------------------------------------- delete edge (and undo)
  await selectEdgeByDropdowns(page, leg, seat.index);
  const beforeD = await serverState(page);
  const histD = beforeD.history;
  req = nextStepsRequest(page, 'delete_edge');
  await page.locator('#delete-edge').click();
  await req;
  await poll(() => H(page, (h) => window.partsynth.state.history > h, histD), { what: 'delete edge' });
  await idle(page);
  st = await serverState(page);
  // The leg had only this edge: the engine removes the part left without edges (docs/SCRIPT.md).
  const legEdges = beforeD.shape.edges.filter((e) => e.p === leg || e.q === leg).length;
  check(st.shape.edges.length === beforeD.shape.edges.length - 1 && /delete/i.test(st.actions[st.actions.length - 1]) &&
    st.shape.parts.length === beforeD.shape.parts.length - (legEdges === 1 ? 1 : 0),
    `Delete edge removed edge ${leg}–${seat.index} ("${st.actions[st.actions.length - 1]}"; ${beforeD.shape.edges.length} → ${st.shape.edges.length} edges, ${beforeD.shape.parts.length} → ${st.shape.parts.length} parts)`);
  const optsP = await page.locator('#part-p option').evaluateAll((els) => els.map((e) => e.value).filter(Boolean));
  check(optsP.length === st.shape.parts.length && (await page.locator('#sliders input[type=range]').count()) === 0,
    `the page follows: ${optsP.length} parts in drop-down p, no edge selected (no sliders)`);
  await shot(page, 'edge-deleted');
  await page.locator('#undo').click();
  await poll(() => H(page, (h) => window.partsynth.state.cursor === h - 2, histD + 1), { what: 'undo' });
  await idle(page);
  st = await serverState(page);
  check(hasEdge(st.shape, leg, seat.index) && st.shape.edges.length === beforeD.shape.edges.length, 'Undo brought the edge back');

  // ---------------------------------------------------------------- add shape (upload) + errors
  const donorFile = path.join(coll.dir, 'chairs', 'shapes', `${c0.shapes[1].name}.obj`);
  const upload = path.join(coll.dir, 'uploaded_chair.obj');
  fs.copyFileSync(donorFile, upload);
  await page.locator('#add-shape-file').setInputFiles(upload);
  await poll(() => H(page, () => window.partsynth.revealShape('uploaded_chair') && !!document.querySelector('#shape-list li[data-name="uploaded_chair"]')), { what: 'the uploaded shape in the list' });
  await idle(page);
  let c1 = await apiGet(page, '/api/collection');
  const added = c1.shapes.find((s) => s.name === 'uploaded_chair');
  check(added && c1.shapes.length === c0.shapes.length + 1 && c1.analysis_stale === true && added.faces === c0.shapes[1].faces,
    `Add shape uploaded uploaded_chair (${added?.faces} faces); ${c1.shapes.length} shapes, analysis stale`);
  check((await page.locator('#collection-count').textContent()).includes(String(c1.shapes.length)) &&
    (await statusText(page)).includes('added'), `the panel counts ${c1.shapes.length} shapes; status "${await statusText(page)}"`);
  await shot(page, 'shape-added');

  // The same file again: 409, shown as the server's readable message.
  await page.locator('#add-shape-file').setInputFiles(upload);
  await poll(async () => await page.locator('#status.error').count() === 1 && (await statusText(page)).includes('uploaded_chair.obj'),
    { what: 'an error message' });
  let msg = await statusText(page);
  check(/already has a shape uploaded_chair/.test(msg) && msg.includes('409') && !/\{|"error"/.test(msg),
    `a duplicate upload shows "${msg}"`);
  // A file the readers reject: 400 with the reader's message.
  const bad = path.join(coll.dir, 'broken.off');
  fs.writeFileSync(bad, 'OFF\n3 1 0\n0 0 0\n1 0 0\n');
  await page.locator('#add-shape-file').setInputFiles(bad);
  await poll(async () => (await statusText(page)).includes('broken.off') && await page.locator('#status.error').count() === 1,
    { what: 'the reader error' }); // not the "adding broken.off…" in between
  msg = await statusText(page);
  check(await page.locator('#status.error').count() === 1 && msg.includes('400') && !/\{|"error"|partsynth-serve-/.test(msg) &&
    /vertices|vertex|end of file/i.test(msg),
    `a broken OFF upload shows "${msg}"`);
  c1 = await apiGet(page, '/api/collection');
  check(!c1.shapes.some((s) => s.name === 'broken') && c1.shapes.length === c0.shapes.length + 1, 'the failed uploads changed nothing');
  await shot(page, 'upload-errors');

  // ---------------------------------------------------------------- remove shape
  // An early shape: the shapes after it move up one index in the collection, not in the analysis.
  const removeName = c0.shapes.find((x) => x.index >= 2 && x.name !== target.name).name;
  await H(page, (n) => window.partsynth.revealShape(n), removeName);
  await page.locator(`#shape-list li[data-name="${removeName}"]`).scrollIntoViewIfNeeded();
  await page.locator(`#shape-list li[data-name="${removeName}"]`).click();
  await idle(page);
  check(await page.locator(`#shape-list li[data-name="${removeName}"].selected`).count() === 1 && !(await page.locator('#remove-shape').isDisabled()),
    `${removeName} is highlighted in the list; Remove is enabled`);
  await page.locator('#remove-shape').click();
  await poll(() => H(page, (n) => !window.partsynth.revealShape(n) && !document.querySelector(`#shape-list li[data-name="${n}"]`), removeName), { what: 'the removed shape gone from the list' });
  await idle(page);
  const c2 = await apiGet(page, '/api/collection');
  check(!c2.shapes.some((s) => s.name === removeName) && c2.shapes.length === c1.shapes.length - 1 &&
    (await statusText(page)).includes(`removed ${removeName}`), `Remove selected deleted ${removeName} (${c2.shapes.length} shapes)`);
  await shot(page, 'shape-removed');

  // Exploring before the parameterization runs again: the previews are the fits' own meshes
  // (the fits carry the analysis's shape indices; the page maps them to the collection by name).
  st = await serverState(page);
  const e2 = st.shape.edges.find((e) => e.relation && (e.parameters || []).length);
  await page.locator('#exclude-self').check(); // the shown shape is the removed one: not as its own fit
  await selectEdgeByDropdowns(page, e2.p, e2.q);
  await poll(() => H(page, () => !!window.partsynth.preview && !!window.partsynth.viewer.preview), { what: 'a preview after the removal' });
  await idle(page);
  const pv = await H(page, () => ({ name: window.partsynth.preview.name, faces: window.partsynth.viewer.preview.mesh.nf }));
  const fitsNow = await H(page, () => window.partsynth.lastFits);
  const shifted = fitsNow.filter((f) => { const x = c2.shapes.find((y) => y.name === f.name); return x && x.index !== f.shape; }).length;
  check(c2.shapes.find((x) => x.name === pv.name)?.faces === pv.faces,
    `after the removal the preview of ${pv.name} is its own mesh (${pv.faces} faces; ${shifted} of ${fitsNow.length} fits have shifted indices)`);
  await page.locator('#exclude-self').uncheck();

  // ---------------------------------------------------------------- parameterization job
  await page.locator('#run-analyze').click();
  await poll(() => page.locator('#job-progress').isVisible(), { what: 'the progress bar' });
  check(await page.locator('#run-analyze').isDisabled(), 'the job runs: progress bar shown, Run disabled');
  await poll(() => H(page, () => document.getElementById('analyze-state').textContent === 'parameterization done'),
    { what: 'the job to finish', timeoutMs: 120000 });
  await idle(page);
  const seen = await H(page, () => window.partsynth.jobProgress);
  const bar = await page.locator('#job-progress').evaluate((e) => ({ value: e.value, hidden: e.hidden }));
  const values = seen.map((s) => s.progress);
  check(values.every((v, i) => i === 0 || v >= values[i - 1]) && seen[seen.length - 1].state === 'done' && bar.value === 1 && !bar.hidden,
    `the progress bar went ${values.map((v) => v.toFixed(2)).join(' → ')} and stays at 100 % (${seen.map((s) => s.message).filter(Boolean).slice(-2).join(' / ')})`);
  const c3 = await apiGet(page, '/api/collection');
  check(c3.analyzed && !c3.analysis_stale && c3.shapes.some((s) => s.name === 'uploaded_chair'), 'the collection is analyzed again, with the uploaded shape');
  const st3 = await serverState(page);
  check(st3.has_shape && st3.history === 1, `the session restarted on the new analysis (${st3.shape?.name})`);
  check((await H(page, () => window.partsynth.errors)).length === 0, 'no step errors');
  check(failed.length === 0, `no failed requests but the two bad uploads${failed.length ? ': ' + failed.join(' | ') : ''}`);
  const unexpected = consoleErrors.filter((m) => !/status of (409|400)/.test(m));
  check(unexpected.length === 0 && consoleErrors.length === 2,
    `no console errors but the two failed uploads (${consoleErrors.length})${unexpected.length ? ': ' + unexpected.join(' | ') : ''}`);
  await shot(page, 'reanalyzed');
}

start(scenario);
