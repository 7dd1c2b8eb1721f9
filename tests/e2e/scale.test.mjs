#!/usr/bin/env node
// Browser test of the viewer on a 10,000-shape analyzed collection (issue: every stage at scale):
// tiny chairs (tiny_chairs.mjs, 72 triangles each) imported and analyzed, `partsynth serve`, the
// page loads with a virtualized collection list (a few dozen rows in the page, not 10,000), the
// list scrolls to its end, a click on the last shape (index 9,999) loads it into the session, the
// paged API answers its last page, and a slider move on that shape finds best fits. The shapes
// reach the page a page of /api/shapes at a time (never in the collection answer). The page load
// time is printed (never asserted: tests/e2e/page_load_bench.mjs measures it for
// docs/BENCHMARKS.md).
//
// Usage: node tests/e2e/scale.test.mjs PARTSYNTH_BINARY [ARTIFACT_DIR]
//   PARTSYNTH_SCALE_SHAPES=N changes the number of shapes (default 10000).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { browserTest, median, run, poll } from './lib.mjs';
import { writeTinyChairs } from './tiny_chairs.mjs';

const N = Number(process.env.PARTSYNTH_SCALE_SHAPES || 10000);
const LAST = `tiny_${String(N - 1).padStart(5, '0')}`;

function tinyCollection(bin) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'partsynth-scale-'));
  const t0 = Date.now();
  const manifest = writeTinyChairs(path.join(dir, 'tiny'), N);
  const db = path.join(dir, 'tiny.psdb');
  run(bin, ['-q', 'import', manifest, '-o', db]);
  run(bin, ['-q', 'analyze', db]);
  return { dir, db, seconds: (Date.now() - t0) / 1000 };
}

const { check, ok, shot, H, idle, start } =
  browserTest({ name: 'e2e_scale', artifacts: 'build/e2e-scale-artifacts', collection: tinyCollection });

async function scenario(context, url) {
  const page = context.pages()[0] || await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  const requests = [];
  page.on('request', (r) => { const u = new URL(r.url()); if (u.pathname === '/api/collection' || u.pathname === '/api/shapes') requests.push(u.pathname + u.search); });

  const t0 = Date.now();
  await page.goto(url);
  await poll(() => H(page, () => window.partsynth && window.partsynth.ready), { what: 'window.partsynth.ready', timeoutMs: 60000 });
  const wall = Date.now() - t0;
  const readyAt = await H(page, () => window.partsynth.readyAt);
  console.log(`page load with ${N} shapes: ${wall} ms (goto to ready), ${Math.round(readyAt)} ms (navigation start to ready)`);
  await idle(page);
  check((await page.locator('#collection-count').textContent()) === `(${N})`, `the panel counts ${N} shapes`);
  const rows = await page.locator('#shape-list li[data-index]').count();
  check(rows > 0 && rows < 100, `the list is virtualized: ${rows} rows in the page for ${N} shapes`);
  // The shapes are paged: the collection answer comes without them, then pages of /api/shapes
  // (the first with the page, the rest in the background) until every shape is known.
  check(requests.includes('/api/collection?shapes=none') && !requests.includes('/api/collection'),
    `the page asks for the collection without its shapes: ${requests.slice(0, 3).join(', ')}`);
  await poll(() => requests.filter((r) => r.startsWith('/api/shapes?')).length >= Math.ceil(N / 500), { what: 'the shape pages', timeoutMs: 60000 });
  const pages = requests.filter((r) => r.startsWith('/api/shapes?'));
  check(pages.length === Math.ceil(N / 500) && pages.every((r) => /limit=500$/.test(r)),
    `${pages.length} pages of /api/shapes read: ${pages.slice(0, 2).join(', ')}, …`);
  // The filter sees the whole collection once the pages are in.
  await page.locator('#shape-filter').fill(LAST);
  await poll(() => H(page, (n) => document.querySelectorAll('#shape-list li[data-index]').length === 1 && !!document.querySelector(`#shape-list li[data-name="${n}"]`), LAST), { what: `the filter finds ${LAST}` });
  ok(`the filter finds ${LAST}`);
  await page.locator('#shape-filter').fill('');
  await shot(page, 'loaded');

  // Scroll the list to its end (as a user drags its scrollbar) and click the last shape.
  const list = page.locator('#shape-list');
  await list.evaluate((el) => { el.scrollTop = el.scrollHeight; });
  await poll(() => H(page, (n) => !!document.querySelector(`#shape-list li[data-name="${n}"]`), LAST), { what: `row ${LAST} after scrolling to the end` });
  const bottom = await list.evaluate((el) => {
    const last = el.querySelector('li[data-index]:last-of-type') || [...el.querySelectorAll('li[data-index]')].pop();
    return { lastIndex: Number([...el.querySelectorAll('li[data-index]')].pop().dataset.index), atEnd: el.scrollTop + el.clientHeight >= el.scrollHeight - 1, name: last?.dataset.name };
  });
  check(bottom.atEnd && bottom.lastIndex === N - 1, `scrolled to the end: the last row is shape ${bottom.lastIndex}`);
  await page.locator(`#shape-list li[data-name="${LAST}"]`).click();
  await poll(() => H(page, (n) => window.partsynth.state?.shape?.origin_shape === n, LAST), { what: `shape ${LAST} in the session`, timeoutMs: 30000 });
  await idle(page);
  const shown = await H(page, () => ({ name: document.getElementById('shape-name').textContent,
    faces: window.partsynth.viewer.current?.mesh?.nf ?? null, parts: window.partsynth.state.shape.parts.length }));
  check(shown.name.includes(LAST) && shown.parts === 6, `shape ${N - 1} (${LAST}) loaded: ${shown.parts} parts, ${shown.faces} faces drawn`);
  check(await page.locator(`#shape-list li[data-name="${LAST}"].selected`).count() === 1, `${LAST} is highlighted in the list`);
  await shot(page, 'last-shape');

  // The paged collection API: its last page.
  const pageJson = await H(page, (o) => fetch(`/api/shapes?offset=${o}&limit=20`).then((r) => r.json()), N - 10);
  check(pageJson.total === N && pageJson.shapes.length === 10 && pageJson.shapes[9].name === LAST && pageJson.shapes[9].index === N - 1,
    `GET /api/shapes?offset=${N - 10}&limit=20: total ${pageJson.total}, ${pageJson.shapes.length} shapes ending with ${pageJson.shapes.at(-1)?.name}`);

  // Exploration at scale: an edge of the last shape, a parameter change, best fits over 10,000.
  const sid = await H(page, () => window.partsynth.sessionId);
  const res = await H(page, (id) => fetch(`/api/sessions/${id}/steps`, { method: 'POST', headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ steps: [{ op: 'select_edge', edge: 'legs:seat' }, { op: 'set_parameters', range_fraction: [0.9] },
      { op: 'best_fit', all_relations: true, k: 5, exclude_self: true }] }) }).then((r) => r.json()), sid);
  const fits = res.results?.[2]?.result || [];
  check(fits.length === 5 && fits.every((f) => /^tiny_\d{5}$/.test(f.name) && f.name !== LAST),
    `explore on ${LAST}: best fits ${fits.map((f) => f.name).join(', ')}`);

  // Three more loads (a stored session, as a returning user): the figures of docs/BENCHMARKS.md.
  const loads = [Math.round(readyAt)];
  for (let i = 0; i < 3; ++i) {
    await page.reload();
    await poll(() => H(page, () => window.partsynth && window.partsynth.ready), { what: 'ready after a reload', timeoutMs: 60000 });
    loads.push(Math.round(await H(page, () => window.partsynth.readyAt)));
  }
  const load = fs.readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ');
  console.log(`page loads with ${N} shapes (navigation start to ready): ${loads.join(', ')} ms; median ${median(loads)} ms; load average ${load}`);
  check(errors.length === 0, `no page errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
}

start(scenario);
