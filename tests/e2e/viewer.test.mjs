#!/usr/bin/env node
// Browser test of the viewer (web/) against a real `partsynth serve` on the 400-chair sample:
// load, pick a part on the canvas, shift-click an adjacent part, drag a slider and compare the
// preview with `partsynth explore`, drag the OBB gizmo, Select (exchange), export a GLB and
// validate it, reload and find the session intact. Screenshots of every step go to the artifact
// folder; slider-to-screen and load-to-ready times are printed (never asserted).
//
// Usage: node tests/e2e/viewer.test.mjs PARTSYNTH_BINARY [ARTIFACT_DIR]
//   (or PARTSYNTH_BIN / PARTSYNTH_E2E_ARTIFACTS in the environment)
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { browserTest, ROOT, run, median, poll } from './lib.mjs';

const { bin, artifacts, check, shot, H, idle, start } =
  browserTest({ name: 'e2e_viewer', artifacts: 'build/e2e-artifacts', count: 400 });

async function scenario(context, url, sample) {
  const db = sample.db;
  const page = context.pages()[0] || await context.newPage();
  const consoleErrors = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));

  // ---------------------------------------------------------------- 1. load
  const loadStart = Date.now();
  await page.goto(url);
  await poll(() => H(page, () => window.partsynth && window.partsynth.ready), { what: 'window.partsynth.ready', timeoutMs: 30000 });
  const loadWall = Date.now() - loadStart;
  const readyAt = await H(page, () => window.partsynth.readyAt);
  await idle(page);
  check(await page.locator('#panel-coanalysis').isVisible(), 'page loaded; the co-analysis placeholder is visible');
  // The access token (docs/API.md "Trust model"): taken from the announced URL, gone from the
  // address bar, kept for the tab; the API refuses a request without it.
  check(!new URL(page.url()).searchParams.has('token') && await H(page, () => sessionStorage.getItem('partsynth.token')) === new URL(url).searchParams.get('token'),
    `the page keeps the access token and removed it from the address bar (${page.url()})`);
  const bare = await fetch(new URL('/api/collection', url));
  check(bare.status === 401, `GET /api/collection without the token: ${bare.status}`);
  await shot(page, 'loaded');

  // Pick a chair with back, seat and legs and no arms through the collection panel (a real click).
  const coll = await H(page, () => fetch('/api/collection').then((r) => r.json()));
  check(coll.analyzed && coll.shapes.length === 400 && coll.relations.length > 0, `collection: ${coll.shapes.length} shapes, ${coll.relations.length} relations`);
  const lab = Object.fromEntries(coll.labels.map((l) => [l.name, l.index]));
  const target = coll.shapes.find((s) => s.index > 0 && [lab.back, lab.seat, lab.legs].every((l) => s.labels.includes(l)) && !s.labels.includes(lab.arm));
  check(!!target, `a chair with back, seat and legs: ${target?.name}`);
  check(await H(page, (n) => window.partsynth.revealShape(n), target.name), `the list scrolls to ${target.name}`);
  await page.locator(`#shape-list li[data-name="${target.name}"]`).scrollIntoViewIfNeeded();
  await page.locator(`#shape-list li[data-name="${target.name}"]`).click();
  await poll(() => H(page, (n) => window.partsynth.state?.shape?.origin_shape === n, target.name), { what: `shape ${target.name}` });
  await idle(page);
  check((await page.locator('#shape-name').textContent()).includes(target.name), `shape ${target.name} shown after a click in the collection list`);
  await shot(page, 'shape-selected');

  // ---------------------------------------------------------------- 2. pick a part on the canvas
  const shape = await H(page, () => window.partsynth.state.shape);
  const seat = shape.parts.find((p) => p.label_name === 'seat');
  const legEdges = shape.edges.filter((e) => e.relation && [e.p, e.q].includes(seat.index) &&
    shape.parts[e.p === seat.index ? e.q : e.p].label_name === 'legs');
  check(!!seat && legEdges.length > 0, `seat part ${seat?.index} with ${legEdges.length} leg edge(s)`);
  // A leg that is visible on the canvas.
  let leg = null, legPoint = null;
  for (const e of legEdges) {
    const l = e.p === seat.index ? e.q : e.p;
    legPoint = await H(page, (p) => window.partsynth.canvasPointForPart(p), l);
    if (legPoint) { leg = l; break; }
  }
  check(leg != null, `leg part ${leg} visible at (${legPoint?.x}, ${legPoint?.y})`);
  await page.mouse.click(legPoint.x, legPoint.y);
  await poll(() => H(page, (l) => window.partsynth.selection().p === l, leg), { what: `part ${leg} selected by a click` });
  check((await page.locator('#part-p').inputValue()) === String(leg), `click on the canvas selected part ${leg} (drop-down p follows)`);
  await shot(page, 'part-picked');

  // ---------------------------------------------------------------- 3. shift-click the seat
  const seatPoint = await H(page, (p) => window.partsynth.canvasPointForPart(p), seat.index);
  check(!!seatPoint, `seat visible at (${seatPoint?.x}, ${seatPoint?.y})`);
  await page.keyboard.down('Shift');
  await page.mouse.click(seatPoint.x, seatPoint.y);
  await page.keyboard.up('Shift');
  await poll(() => H(page, ([l, s]) => {
    const sel = window.partsynth.state?.shape?.selection;
    return sel && sel.moving === l && sel.anchor === s;
  }, [leg, seat.index]), { what: `edge ${leg}:${seat.index} selected by shift-click` });
  await idle(page);
  const nSliders = await page.locator('#sliders input[type=range]').count();
  check(nSliders >= 1, `shift-click selected edge ${leg}:${seat.index}; ${nSliders} slider(s) with density strips`);
  const fits0 = await H(page, () => window.partsynth.lastFits);
  check(fits0.length > 0, `best fits listed after the edge selection (${fits0.map((f) => f.name).join(', ')})`);
  const preview0 = await H(page, () => window.partsynth.preview?.name);
  await shot(page, 'edge-selected');

  // ---------------------------------------------------------------- 4. drag the slider
  const slider = page.locator('#param-0');
  await slider.scrollIntoViewIfNeeded();
  const box = await slider.boundingBox();
  const [min, max, val] = await slider.evaluate((el) => [Number(el.min), Number(el.max), Number(el.value)]);
  const thumbX = box.x + 5 + ((val - min) / (max - min)) * (box.width - 10);
  const y = box.y + box.height / 2;
  const targetFraction = (val - min) / (max - min) < 0.5 ? 0.85 : 0.15;
  await page.mouse.move(thumbX, y);
  await page.mouse.down();
  const toX = box.x + 5 + targetFraction * (box.width - 10);
  for (let i = 1; i <= 12; ++i) {
    await page.mouse.move(thumbX + ((toX - thumbX) * i) / 12, y);
    await page.waitForTimeout(15);
  }
  await page.mouse.up();
  await idle(page);
  let timing = await H(page, () => window.partsynth.lastTiming);
  const sliderVal = Number(await slider.inputValue());
  check(timing && Math.abs(sliderVal - val) > (max - min) * 0.2, `slider dragged from ${val.toFixed(3)} to ${sliderVal.toFixed(3)} (range ${min.toFixed(3)}..${max.toFixed(3)})`);
  await checkPreviewMatchesCli(page, db, target.name, leg, seat.index, preview0);
  fs.copyFileSync(await shot(page, 'slider-dragged'), path.join(artifacts, 'viewer.png'));

  // Keyboard moves on the range input: several samples for the timing figures.
  await slider.focus();
  const before = (await H(page, () => window.partsynth.timings.length));
  for (let i = 0; i < 9; ++i) {
    await page.keyboard.press(targetFraction > 0.5 ? 'ArrowLeft' : 'ArrowRight');
    await page.keyboard.press(targetFraction > 0.5 ? 'ArrowLeft' : 'ArrowRight');
    await idle(page);
  }
  const timings = (await H(page, () => window.partsynth.timings)).slice(before);
  check(timings.length >= 5, `${timings.length} keyboard slider moves answered`);
  await checkPreviewMatchesCli(page, db, target.name, leg, seat.index, null);

  // Rapid moves: the page coalesces them (never more than one request in flight).
  for (let i = 0; i < 15; ++i) await page.keyboard.press(targetFraction > 0.5 ? 'ArrowRight' : 'ArrowLeft');
  await idle(page);
  await checkPreviewMatchesCli(page, db, target.name, leg, seat.index, null);

  // ---------------------------------------------------------------- 5. drag the gizmo
  const sliderBefore = await page.locator('#sliders input[type=range]').evaluateAll((els) => els.map((e) => Number(e.value)));
  await page.locator('#edit-mode').click();
  await poll(() => H(page, () => !!window.partsynth.gizmoHandlePoint('X')), { what: 'the gizmo' });
  await page.waitForTimeout(100);
  await shot(page, 'gizmo-shown');
  // The X arrow of the translate gizmo; drag along its screen direction.
  const hx = await H(page, () => window.partsynth.gizmoHandlePoint('X'));
  const hc = await H(page, () => window.partsynth.gizmoHandlePoint('XYZ')) || hx;
  let dx = hx.x - hc.x, dy = hx.y - hc.y;
  const len = Math.hypot(dx, dy) || 1;
  dx /= len; dy /= len;
  const dist = 70;
  await page.mouse.move(hx.x, hx.y);
  await page.waitForTimeout(50);
  await page.mouse.down();
  for (let i = 1; i <= 10; ++i) {
    await page.mouse.move(hx.x + (dx * dist * i) / 10, hx.y + (dy * dist * i) / 10);
    await page.waitForTimeout(20);
  }
  await page.mouse.up();
  const moved = await H(page, () => {
    const m = window.partsynth.viewer?.editTransform?.();
    return m ? m.elements.slice(12, 15) : null;
  });
  await shot(page, 'gizmo-dragged');
  await page.locator('#edit-accept').click();
  await idle(page);
  const sliderAfter = await page.locator('#sliders input[type=range]').evaluateAll((els) => els.map((e) => Number(e.value)));
  const changed = sliderAfter.some((v, i) => Math.abs(v - sliderBefore[i]) > 1e-6);
  check(changed, `gizmo drag (translation ${moved ? moved.map((x) => x.toFixed(3)).join(', ') : '?'}) moved the slider(s) ${sliderBefore.map((v) => v.toFixed(3))} → ${sliderAfter.map((v) => v.toFixed(3))}`);
  const actions = await H(page, () => window.partsynth.state.actions);
  check(actions[actions.length - 1].startsWith('gizmo'), `the history ends with the gizmo edit (${actions.length} actions)`);
  await shot(page, 'gizmo-accepted');

  // ---------------------------------------------------------------- 6. Select (exchange)
  await idle(page);
  const fits = await H(page, () => window.partsynth.lastFits);
  // Prefer another shape than the current one as the donor.
  const chosen = Math.max(0, fits.findIndex((f) => f.name !== target.name));
  if (chosen > 0) await page.locator('#fits .fit').nth(chosen).click();
  await idle(page);
  const donor = fits[chosen].name;
  const histBefore = await H(page, () => window.partsynth.state.history);
  await page.locator('#select-fit').click();
  await poll(() => H(page, (h) => window.partsynth.state.history > h, histBefore), { what: 'the exchange' });
  await idle(page);
  const afterX = await H(page, () => window.partsynth.state);
  const exchanged = afterX.shape.parts.filter((p) => p.origin?.exchanged);
  check(exchanged.length > 0 && exchanged.every((p) => p.origin.shape === donor), `Select exchanged ${exchanged.length} part(s) with ${donor}`);
  check((await H(page, () => window.partsynth.errors)).length === 0, 'no server errors shown');
  await shot(page, 'exchanged');

  // ---------------------------------------------------------------- 7. export GLB and validate
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#export-glb').click()]);
  const glb = path.join(artifacts, download.suggestedFilename() || 'shape.glb');
  await download.saveAs(glb);
  const v = spawnSync(process.execPath, [path.join(ROOT, 'tools/validate-gltf.mjs'), glb], { encoding: 'utf8' });
  check(v.status === 0, `exported ${path.basename(glb)} (${fs.statSync(glb).size} bytes) validates: ${v.stdout.trim()}${v.stderr}`);

  // ---------------------------------------------------------------- 8. reload: the session resumes
  const sid = await H(page, () => window.partsynth.sessionId);
  await page.reload();
  await poll(() => H(page, () => window.partsynth && window.partsynth.ready), { what: 'ready after reload', timeoutMs: 30000 });
  await idle(page);
  const resumed = await H(page, () => window.partsynth.state);
  check(resumed.session === sid && resumed.shape.name === afterX.shape.name &&
    JSON.stringify(resumed.actions) === JSON.stringify(afterX.actions) && resumed.history === afterX.history,
  `reload resumed session ${sid.slice(0, 8)}…: shape ${resumed.shape.name}, ${resumed.actions.length} actions`);
  check((await page.locator('#shape-name').textContent()).includes(resumed.shape.name), 'the resumed shape is shown');
  await shot(page, 'reloaded');

  // Undo from the panel: the exchange is undone.
  await page.locator('#undo').click();
  await poll(() => H(page, (c) => window.partsynth.state.cursor === c - 1, resumed.cursor), { what: 'undo' });
  await idle(page);
  check(!(await H(page, () => window.partsynth.state.shape.parts.some((p) => p.origin?.exchanged))), 'Undo restored the shape before the exchange');
  await shot(page, 'undone');

  check(consoleErrors.length === 0, `no console errors${consoleErrors.length ? ': ' + consoleErrors.join(' | ') : ''}`);

  // ---------------------------------------------------------------- speed (printed, not asserted)
  const all = timings;
  const fig = {
    machine: `${os.cpus().length}-core ${os.cpus()[0]?.model ?? ''}`.trim(),
    load_average: os.loadavg(),
    load_ready_ms: Math.round(readyAt),
    load_wall_ms: loadWall,
    slider_moves: all.length,
    server_engine_ms_median: median(all.map((t) => t.server_ms)),
    server_total_ms_median: median(all.map((t) => t.server_total_ms)),
    request_ms_median: median(all.map((t) => t.request_ms)),
    page_ms_median: median(all.map((t) => t.apply_ms)),
    render_ms_median: median(all.map((t) => t.render_ms)),
    preview_mesh_fetched: all.filter((t) => t.mesh_fetched).length,
    first_shape_render_ms: await H(page, () => window.partsynth.viewer.renderStats.firstShapeMs ?? null),
    total_ms_median: median(all.map((t) => t.total_ms)),
    total_ms_max: Math.max(...all.map((t) => t.total_ms)),
  };
  fs.writeFileSync(path.join(artifacts, 'timings.json'), JSON.stringify({ figures: fig, samples: all }, null, 2));
  console.log('speed (not asserted):');
  console.log(`  page load to ready: ${fig.load_ready_ms} ms (navigation start to window.partsynth.ready; wall ${loadWall} ms)`);
  console.log(`  slider change to preview on screen, median of ${fig.slider_moves}: total ${fig.total_ms_median.toFixed(1)} ms ` +
    `(request ${fig.request_ms_median.toFixed(1)} ms incl. server ${fig.server_total_ms_median?.toFixed(2)} ms of which engine ${fig.server_engine_ms_median?.toFixed(2)} ms; ` +
    `page update ${fig.page_ms_median?.toFixed(1)} ms; render to the next frame ${fig.render_ms_median.toFixed(1)} ms); max ${fig.total_ms_max.toFixed(1)} ms; ` +
    `${fig.preview_mesh_fetched} moves fetched a preview mesh`);
  console.log(`  load average ${os.loadavg().map((x) => x.toFixed(1)).join(' ')}; first render of the shape ${fig.first_shape_render_ms?.toFixed(0)} ms`);
}

/** The previewed best fit equals what `partsynth explore … --set VALUES --json` reports. */
async function checkPreviewMatchesCli(page, db, shapeName, p, q, previous) {
  const t = await H(page, () => window.partsynth.lastTiming);
  const preview = await H(page, () => window.partsynth.preview);
  const out = JSON.parse(run(bin, ['-q', 'explore', db, '--shape', shapeName, '--edge', `${p}:${q}`, '--set', t.values.join(','), '--json']));
  const cli = out.best_fits[0]?.name;
  check(preview && preview.name === cli && t.preview === cli,
    `preview after the move to ${t.values.map((x) => x.toFixed(4)).join(',')} is ${preview?.name}; explore --set says ${cli}`);
  if (previous != null) check(preview.name !== previous, `the preview changed (${previous} → ${preview.name})`);
}

start(scenario);
