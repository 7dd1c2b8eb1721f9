#!/usr/bin/env node
// Browser test of the co-analysis panels (web/js/panels/coanalysis.js, thesis §5.4) against a
// real `partsynth serve` on a 12-chair sample: a feature shown as a color map (the canvas
// changes, the faces take the legend's colors), a co-analysis job run from the panel (the
// request carries the panel's settings, progress reaches done, the labels change in the viewer
// and in the database), label painting by real mouse clicks (click a face, shift-click a
// connected segment, ctrl-click to pick a label), unsaved paint kept across a shape switch and
// guarded on unload, Save, and a reload that shows the painted labels. Screenshots of every step
// go to the artifact folder.
//
// Usage: node tests/e2e/coanalysis.test.mjs PARTSYNTH_BINARY [ARTIFACT_DIR]
//   (or PARTSYNTH_BIN / PARTSYNTH_E2E_ARTIFACTS in the environment)
import { browserTest, poll } from './lib.mjs';

const { check, shot, H, idle, start } =
  browserTest({ name: 'e2e_coanalysis', artifacts: 'build/e2e-coanalysis-artifacts', count: 12 });
const snap = (page) => H(page, () => window.partsynth.coanalysis.snapshot());
/** The stored labels of collection shape `index` (GET /api/shapes/{index}/mesh, PSM1). */
const dbLabels = (page, index) => H(page, async (i) => {
  const b = await (await fetch(`/api/shapes/${i}/mesh`)).arrayBuffer();
  const dv = new DataView(b);
  const nv = dv.getUint32(4, true), nf = dv.getUint32(8, true);
  return Array.from(new Int32Array(b, 12 + 12 * nv + 12 * nf, nf));
}, index);

/** The viewer canvas as RGB pixels (read from a real screenshot of the element). */
async function canvasPixels(page) {
  const png = await page.locator('#viewer').screenshot();
  return H(page, async (b64) => {
    const blob = await (await fetch(`data:image/png;base64,${b64}`)).blob();
    const bmp = await createImageBitmap(blob);
    const c = new OffscreenCanvas(bmp.width, bmp.height);
    const ctx = c.getContext('2d');
    ctx.drawImage(bmp, 0, 0);
    const d = ctx.getImageData(0, 0, bmp.width, bmp.height).data;
    const out = [];
    for (let i = 0; i < d.length; i += 4) out.push(d[i], d[i + 1], d[i + 2]);
    return out;
  }, png.toString('base64'));
}

/** Fraction of pixels whose color differs by more than `tol` (sum over channels). */
function changedFraction(a, b, tol = 24) {
  let n = 0;
  const m = Math.min(a.length, b.length) / 3;
  for (let i = 0; i < m; ++i)
    if (Math.abs(a[3 * i] - b[3 * i]) + Math.abs(a[3 * i + 1] - b[3 * i + 1]) + Math.abs(a[3 * i + 2] - b[3 * i + 2]) > tol) ++n;
  return n / m;
}

/**
 * A visible face (a click at its returned point hits it) satisfying `pred(face, labels)`, or
 * null. Faces are scanned from `start` with a stride, so different calls find different faces.
 */
async function visibleFace(page, predSource, start = 0) {
  return H(page, ({ src, start }) => {
    const pred = new Function('f', 'labels', 'ctx', `return (${src});`);
    const p = window.partsynth.coanalysis;
    const labels = p.mesh.labels;
    const nf = p.mesh.nf;
    for (let k = 0; k < nf; ++k) {
      const f = (start + k * 7919) % nf;
      if (!pred(f, labels, p)) continue;
      const pt = p.canvasPointForFace(f);
      // Robust to a pixel of rounding: the neighbouring pixels hit the same face too.
      if (pt && [[1, 0], [-1, 0], [0, 1], [0, -1]].every(([dx, dy]) => p.viewer.pick(pt.x + dx, pt.y + dy)?.face === f))
        return { face: f, ...pt };
    }
    return null;
  }, { src: predSource, start });
}

/** Faces edge-connected to `start` with start's label (vertices welded by position), computed here. */
const expectedSegment = (page, start) => H(page, (s) => {
  const m = window.partsynth.coanalysis.mesh;
  const key = (v) => `${m.positions[3 * v]},${m.positions[3 * v + 1]},${m.positions[3 * v + 2]}`;
  const edgeFaces = new Map();
  for (let f = 0; f < m.nf; ++f) {
    for (let c = 0; c < 3; ++c) {
      const a = key(m.indices[3 * f + c]), b = key(m.indices[3 * f + (c + 1) % 3]);
      const e = a < b ? `${a}|${b}` : `${b}|${a}`;
      if (!edgeFaces.has(e)) edgeFaces.set(e, []);
      edgeFaces.get(e).push(f);
    }
  }
  const adj = Array.from({ length: m.nf }, () => new Set());
  for (const fs of edgeFaces.values()) for (const f of fs) for (const g of fs) if (f !== g) adj[f].add(g);
  const label = m.labels[s];
  const seen = new Set([s]);
  const queue = [s];
  while (queue.length) {
    const f = queue.pop();
    for (const g of adj[f]) if (!seen.has(g) && m.labels[g] === label) { seen.add(g); queue.push(g); }
  }
  return [...seen];
}, start);

async function click(page, pt, modifier = null) {
  if (modifier) await page.keyboard.down(modifier);
  await page.mouse.click(pt.x, pt.y);
  if (modifier) await page.keyboard.up(modifier);
}

async function scenario(context, url) {
  const page = context.pages()[0] || await context.newPage();
  const consoleErrors = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  const jobRequests = [];
  page.on('request', (r) => {
    if (r.method() === 'POST' && r.url().endsWith('/api/jobs')) jobRequests.push(JSON.parse(r.postData() || '{}'));
  });

  // ---------------------------------------------------------------- 1. load: the panels are filled
  await page.goto(url);
  await poll(() => H(page, () => window.partsynth && window.partsynth.ready), { what: 'window.partsynth.ready', timeoutMs: 30000 });
  await idle(page);
  const options = await H(page, () => fetch('/api/coanalysis/options').then((r) => r.json()));
  await poll(() => H(page, () => document.querySelectorAll('#seg-method option').length > 0), { what: 'the co-analysis options' });
  const segOptions = await page.locator('#seg-method option').evaluateAll((els) => els.map((e) => e.value));
  const clOptions = await page.locator('#cluster-method option').evaluateAll((els) => els.map((e) => e.value));
  const weightInputs = await page.locator('#feature-weights input').evaluateAll((els) => els.map((e) => [e.dataset.feature, Number(e.value)]));
  check(await page.locator('#panel-coanalysis').isVisible() &&
    JSON.stringify(segOptions) === JSON.stringify(options.segmentation.map((s) => s.name)) &&
    JSON.stringify(clOptions) === JSON.stringify(options.clustering.map((s) => s.name)),
  `co-analysis panel offers segmentation ${segOptions.join('/')} and clustering ${clOptions.join('/')}`);
  check(JSON.stringify(weightInputs) === JSON.stringify(options.features.map((f) => [f.name, f.weight])),
    `one weight input per feature with its default (${weightInputs.map(([n, w]) => `${n}=${w}`).join(', ')})`);
  await shot(page, 'loaded');

  // ---------------------------------------------------------------- 2. a feature as a color map
  await page.locator('#coanalysis-view').check();
  await poll(async () => (await snap(page)).active && (await snap(page)).labels, { what: 'the co-analysis view' });
  await idle(page);
  await H(page, () => window.partsynth.viewer.nextFrame());
  const s0 = await snap(page);
  check(JSON.stringify(s0.labels) === JSON.stringify(await dbLabels(page, s0.shapeIndex)),
    `co-analysis view shows stored shape ${s0.shapeName} with its database labels`);
  const labelsPixels = await canvasPixels(page);
  await shot(page, 'labels-view');

  await page.locator('#feature-map').selectOption('sdf');
  await poll(async () => (await snap(page)).feature?.feature === 'sdf', { what: 'the sdf color map', timeoutMs: 120000 });
  await H(page, () => window.partsynth.viewer.nextFrame());
  const api = await H(page, (i) => fetch(`/api/shapes/${i}/features?feature=sdf`).then((r) => r.json()), s0.shapeIndex);
  const sdfPixels = await canvasPixels(page);
  const changed = changedFraction(labelsPixels, sdfPixels);
  check(changed > 0.02, `canvas colors changed with the sdf map: ${(changed * 100).toFixed(1)}% of the pixels`);
  const legend = await H(page, () => ({
    shown: !document.getElementById('feature-legend').hidden,
    min: document.getElementById('feature-min').textContent, max: document.getElementById('feature-max').textContent,
  }));
  check(legend.shown && Number(legend.min) === Number(api.min.toPrecision(4)) && Number(legend.max) === Number(api.max.toPrecision(4)),
    `legend shows min ${legend.min} and max ${legend.max} (the API says ${api.min} … ${api.max})`);
  // The faces with the smallest and the largest value take the legend's end colors.
  const ends = await H(page, (values) => {
    const p = window.partsynth.coanalysis;
    let lo = 0, hi = 0;
    values.forEach((v, i) => { if (v < values[lo]) lo = i; if (v > values[hi]) hi = i; });
    const ramp = document.getElementById('feature-ramp');
    const d = ramp.getContext('2d').getImageData(0, 0, ramp.width, 1).data;
    const toSrgb = (x) => Math.round(255 * (x <= 0.0031308 ? 12.92 * x : 1.055 * x ** (1 / 2.4) - 0.055));
    return { lo: p.faceColor(lo).map(toSrgb), hi: p.faceColor(hi).map(toSrgb),
      left: [d[0], d[1], d[2]], right: [d[4 * (ramp.width - 1)], d[4 * (ramp.width - 1) + 1], d[4 * (ramp.width - 1) + 2]] };
  }, api.values);
  const close = (a, b) => a.every((x, i) => Math.abs(x - b[i]) <= 3);
  check(close(ends.lo, ends.left) && close(ends.hi, ends.right) && !close(ends.left, ends.right),
    `min face ${ends.lo} = legend left ${ends.left}; max face ${ends.hi} = legend right ${ends.right}`);
  await shot(page, 'feature-sdf');
  await page.locator('#feature-map').selectOption('base');
  await poll(async () => (await snap(page)).feature?.feature === 'base', { what: 'the base color map', timeoutMs: 120000 });
  await H(page, () => window.partsynth.viewer.nextFrame());
  const basePixels = await canvasPixels(page);
  check(changedFraction(sdfPixels, basePixels) > 0.01, `another feature (base) recolors the shape: ${(changedFraction(sdfPixels, basePixels) * 100).toFixed(1)}%`);
  await shot(page, 'feature-base');
  await page.locator('#feature-map').selectOption('');
  await H(page, () => window.partsynth.viewer.nextFrame());
  check(changedFraction(labelsPixels, await canvasPixels(page)) < 0.01, 'back to labels: the canvas shows the label colors again');

  // ---------------------------------------------------------------- 3. a co-analysis job from the panel
  const labelsBefore = await dbLabels(page, s0.shapeIndex);
  const namesBefore = (await H(page, () => fetch('/api/collection').then((r) => r.json()))).labels.map((l) => l.name);
  await page.locator('#seg-method').selectOption('ncuts');
  await page.locator('#seg-count').fill('5');
  await page.locator('#cluster-method').selectOption('histogram');
  await page.locator('#cluster-count').fill('3');
  await page.locator('#coanalysis-refine').check();
  await page.locator('#weight-gc').fill('0');
  await page.locator('#weight-cf').fill('0');
  await page.locator('#run-coanalysis').click();
  await poll(() => H(page, () => document.getElementById('coanalysis-state').textContent.startsWith('done')),
    { what: 'the co-analysis job to finish', timeoutMs: 300000, intervalMs: 100 });
  await idle(page);
  const req = jobRequests.at(-1);
  check(req && req.kind === 'coanalyze' && req.segment === 'ncuts' && req.segments === 5 && req.cluster === 'histogram' &&
    req.clusters === 3 && req.refine === true && req.keep_names === false && req.weights.gc === 0 && req.weights.cf === 0 && req.weights.sdf === 1,
  `the job request carries the panel's settings: ${JSON.stringify(req)}`);
  const log = await H(page, () => window.partsynth.coanalysis.jobLog);
  const progress = await page.locator('#coanalysis-progress').evaluate((e) => ({ value: e.value, hidden: e.hidden }));
  check(log.some((j) => j.state === 'running' && j.progress > 0 && j.progress < 1) && log.at(-1).state === 'done' &&
    progress.value === 1 && !progress.hidden,
  `progress bar went ${log.map((j) => j.progress.toFixed(2)).join(' → ')} to done (${log.at(-1).message})`);
  const coll1 = await H(page, () => fetch('/api/collection').then((r) => r.json()));
  check(JSON.stringify(coll1.labels.map((l) => l.name)) === '["label0","label1","label2"]',
    `the database's labels went from ${namesBefore.join(', ')} to ${coll1.labels.map((l) => l.name).join(', ')}`);
  await poll(async () => (await snap(page)).labels && JSON.stringify((await snap(page)).labels) !== JSON.stringify(labelsBefore), { what: 'the new labels in the viewer' });
  const s1 = await snap(page);
  const db1 = await dbLabels(page, s1.shapeIndex);
  check(JSON.stringify(s1.labels) === JSON.stringify(db1) && JSON.stringify(db1) !== JSON.stringify(labelsBefore),
    `viewer shows the job's labels of ${s1.shapeName} (= database, changed from before)`);
  const colorsMatch = await H(page, () => {
    const p = window.partsynth.coanalysis;
    const pal = p.palette();
    for (let f = 0; f < p.mesh.nf; f += 13) {
      const c = p.faceColor(f), q = pal[p.mesh.labels[f]];
      if (!q || Math.abs(c[0] - q.r) + Math.abs(c[1] - q.g) + Math.abs(c[2] - q.b) > 1e-3) return `face ${f}`;
    }
    return 'ok';
  });
  check(colorsMatch === 'ok', `faces are drawn in their new label's color (${colorsMatch})`);
  await shot(page, 'coanalyzed');

  // ---------------------------------------------------------------- 4. painting by mouse clicks
  await page.locator('#paint-mode').check();
  const L = 2;
  await page.locator('#paint-label').selectOption(String(L));
  const painted = [...s1.labels];
  const target = await visibleFace(page, `labels[f] !== ${L}`, 101);
  check(!!target, `a visible face ${target?.face} with label ${painted[target?.face]} at (${target?.x}, ${target?.y})`);
  await click(page, target);
  painted[target.face] = L;
  let s = await snap(page);
  check(JSON.stringify(s.labels) === JSON.stringify(painted) && s.unsaved.includes(s.shapeName),
    `click painted exactly face ${target.face} with label ${L} (unsaved)`);
  await shot(page, 'face-painted');

  // Shift-click: the clicked face's connected segment of its label, and nothing else.
  const segFace = await visibleFace(page, `labels[f] !== ${L} && labels[f] >= 0`, 3001);
  check(!!segFace, `a visible face ${segFace?.face} of label ${painted[segFace?.face]} for the segment`);
  const segment = await expectedSegment(page, segFace.face);
  await click(page, segFace, 'Shift');
  for (const f of segment) painted[f] = L;
  s = await snap(page);
  check(segment.length > 1 && JSON.stringify(s.labels) === JSON.stringify(painted),
    `shift-click painted the ${segment.length} faces of the connected segment, nothing else`);
  await shot(page, 'segment-painted');

  // Ctrl-click: picks the clicked face's label; paints nothing.
  const pickFace = await visibleFace(page, `labels[f] !== ${L} && labels[f] >= 0`, 7);
  check(!!pickFace, `a visible face ${pickFace?.face} of label ${painted[pickFace?.face]} to pick`);
  const K = painted[pickFace.face];
  await click(page, pickFace, 'Control');
  s = await snap(page);
  check(s.currentLabel === K && (await page.locator('#paint-label').inputValue()) === String(K) &&
    JSON.stringify(s.labels) === JSON.stringify(painted), `ctrl-click picked label ${K} as the current label; no face changed`);
  const withK = await visibleFace(page, `labels[f] !== ${K}`, 501);
  await click(page, withK);
  painted[withK.face] = K;
  s = await snap(page);
  check(JSON.stringify(s.labels) === JSON.stringify(painted), `the next click paints face ${withK.face} with the picked label ${K}`);
  await shot(page, 'label-picked');

  // Unsaved paint survives switching to another shape and back.
  const paintedShape = s.shapeName;
  const other = coll1.shapes.find((x) => x.name !== paintedShape);
  await H(page, (n) => window.partsynth.revealShape(n), other.name); // the list is virtualized
  await page.locator(`#shape-list li[data-name="${other.name}"]`).click();
  await poll(async () => (await snap(page)).shapeName === other.name && (await snap(page)).labels?.length === other.faces, { what: `shape ${other.name} in the view` });
  await idle(page);
  check((await page.locator('#paint-state').textContent()).includes(paintedShape), `switched to ${other.name}; the panel lists ${paintedShape} as unsaved`);
  await H(page, (n) => window.partsynth.revealShape(n), paintedShape); // the list is virtualized
  await page.locator(`#shape-list li[data-name="${paintedShape}"]`).click();
  await poll(async () => (await snap(page)).shapeName === paintedShape && JSON.stringify((await snap(page)).labels) === JSON.stringify(painted),
    { what: `the unsaved paint of ${paintedShape} back` });
  await idle(page);
  check(JSON.stringify(await dbLabels(page, s.shapeIndex)) === JSON.stringify(db1), 'back again: the unsaved paint is still shown, the database is untouched');

  // ---------------------------------------------------------------- 5. save, reload, find it again
  await page.locator('#save-labels').click();
  await poll(async () => (await snap(page)).unsaved.length === 0, { what: 'the labels to be saved' });
  const db2 = await dbLabels(page, s.shapeIndex);
  check(JSON.stringify(db2) === JSON.stringify(painted), `Save wrote the painted labels of ${paintedShape} to the database (PUT /api/shapes/${s.shapeIndex}/labels)`);
  const stale = (await H(page, () => fetch('/api/collection').then((r) => r.json()))).analysis_stale;
  check(stale === true && await page.locator('#save-labels').isDisabled(), 'the analysis is stale now; nothing is left to save');
  await shot(page, 'saved');

  await page.reload();
  await poll(() => H(page, () => window.partsynth && window.partsynth.ready), { what: 'ready after the reload', timeoutMs: 30000 });
  await idle(page);
  await page.locator('#coanalysis-view').check();
  await poll(async () => (await snap(page)).labels, { what: 'the co-analysis view after the reload' });
  s = await snap(page);
  check(s.shapeName === paintedShape && JSON.stringify(s.labels) === JSON.stringify(painted),
    `after a reload the view shows ${paintedShape} with the painted labels`);
  await H(page, () => window.partsynth.viewer.nextFrame());
  await shot(page, 'reloaded');

  // ---------------------------------------------------------------- 6. unsaved paint guards an unload
  await page.locator('#paint-mode').check();
  const last = await visibleFace(page, `labels[f] !== ctx.currentLabel`, 11);
  await click(page, last);
  check((await snap(page)).unsaved.length === 1, `one more face painted (${last.face}), unsaved`);
  const dialog = new Promise((resolve) => page.once('dialog', async (d) => { const t = d.type(); await d.dismiss(); resolve(t); }));
  await page.close({ runBeforeUnload: true });
  const type = await Promise.race([dialog, new Promise((r) => setTimeout(() => r('none'), 5000))]);
  check(type === 'beforeunload' && !page.isClosed(), `closing the page with unsaved paint asks first (${type} dialog); dismissed, the page stays`);
  check(JSON.stringify(await dbLabels(page, s.shapeIndex)) === JSON.stringify(painted), 'the unsaved face is not in the database');

  check(consoleErrors.length === 0, `no console errors${consoleErrors.length ? ': ' + consoleErrors.join(' | ') : ''}`);
}

start(scenario);
