#!/usr/bin/env node
// Browser test of the viewer's Remix panel (web/js/panels/remix.js) against a real `partsynth
// serve` on a 40-chair sample: the remix runs as a server job with its progress shown, the kept
// shapes appear as a grid of thumbnails with their sources, "open" replays a shape's script in the
// session (the session's export is the remix's GLB byte for byte), and the session goes on (undo);
// Cancel stops a long remix job (DELETE /api/jobs/{id}) and the panel can run another.
//
// Usage: node tests/e2e/remix.test.mjs PARTSYNTH_BINARY [ARTIFACT_DIR]
import { browserTest, poll } from './lib.mjs';

const { check, shot, H, idle, openPage, start } =
  browserTest({ name: 'e2e_remix', artifacts: 'build/e2e-remix-artifacts', count: 40 });
const apiGet = (page, url) => H(page, (u) => fetch(u).then((r) => r.json()), url);
const apiBytes = (page, url) => H(page, (u) => fetch(u).then((r) => r.arrayBuffer())
  .then((b) => Array.from(new Uint8Array(b)).join(',')), url);

async function scenario(context, url) {
  const { page, errors } = await openPage(context, url);
  await page.locator('#panel-remix summary').click();
  await page.fill('#remix-count', '3');
  await page.fill('#remix-seed', '2');
  const started = page.waitForRequest((r) => r.method() === 'POST' && /\/api\/jobs$/.test(r.url()));
  await page.locator('#remix-run').click();
  const body = JSON.parse((await started).postData());
  check(body.kind === 'remix' && body.count === 3 && body.seed === 2, `Remix starts a remix job (${JSON.stringify(body)})`);
  await poll(() => H(page, () => document.querySelectorAll('#remix-grid .remix-card').length === 3),
    { what: 'three remixed shapes in the grid', timeoutMs: 120000 });
  await poll(() => H(page, () => [...document.querySelectorAll('#remix-grid img')].every((i) => i.complete && i.naturalWidth === 160)),
    { what: 'the thumbnails to load' });
  const seen = await H(page, () => window.partsynth.jobProgress.filter((j) => /remix/.test(j.message || '')));
  check(seen.length > 0, `the job's progress was shown (${seen.map((s) => s.message).slice(-1)})`);
  const card = await H(page, () => { const c = document.querySelector('#remix-grid .remix-card'); return { name: c.dataset.name, text: c.textContent }; });
  check(/chairs_\d{4}, chairs_\d{4}/.test(card.text), `the card names its sources: ${card.text}`);
  await page.locator('#remix-grid').scrollIntoViewIfNeeded();
  await shot(page, 'remix-grid');

  await page.locator('#remix-grid .remix-card .remix-open').first().click();
  await poll(() => H(page, (n) => document.getElementById('status').textContent.includes(n), card.name), { what: `${card.name} opened` });
  await idle(page);
  const sid = await H(page, () => window.partsynth.sessionId || localStorage.getItem('partsynth.session'));
  const job = await H(page, () => window.partsynth.remix.job);
  const remixGlb = await apiBytes(page, `/api/remix/${job}/${card.name}.glb`);
  const sessionGlb = await apiBytes(page, `/api/sessions/${sid}/export?format=glb`);
  check(remixGlb.length > 1000 && remixGlb === sessionGlb, `the session now holds ${card.name}: its export is the remix's GLB`);
  const state = await apiGet(page, `/api/sessions/${sid}`);
  check(state.can_undo && state.shape.parts.some((p) => p.origin.exchanged),
    `the opened shape is a session shape with exchanged parts (history ${state.history})`);
  await shot(page, 'remix-opened');

  // A long remix, cancelled from the panel: the job ends "cancelled", the grid keeps the last
  // remix's shapes, Remix can run again.
  await page.fill('#remix-count', '500');
  const longJob = page.waitForResponse((r) => r.request().method() === 'POST' && /\/api\/jobs$/.test(r.url()));
  await page.locator('#remix-run').click();
  const { job: longId } = await (await longJob).json();
  await poll(() => page.locator('#remix-cancel').isVisible(), { what: 'the Cancel button while the remix runs' });
  check(await page.locator('#remix-run').isDisabled(), 'Remix is disabled while a remix runs; Cancel is shown');
  const cancelled = page.waitForRequest((r) => r.method() === 'DELETE' && r.url().endsWith(`/api/jobs/${longId}`));
  await page.locator('#remix-cancel').click();
  await cancelled;
  await poll(() => H(page, () => /cancelled/.test(document.getElementById('remix-message').textContent)),
    { what: 'the panel to report the cancel', timeoutMs: 60000 });
  const ended = await apiGet(page, `/api/jobs/${longId}`);
  check(ended.state === 'cancelled', `Cancel sent DELETE /api/jobs/${longId}: the job is ${ended.state} (${ended.message})`);
  check(!(await page.locator('#remix-cancel').isVisible()) && !(await page.locator('#remix-run').isDisabled()) &&
    await H(page, () => document.querySelectorAll('#remix-grid .remix-card').length) === 3,
    'after the cancel: Cancel hidden, Remix enabled, the previous grid kept');
  await shot(page, 'remix-cancelled');
  check(errors.length === 0, `no page errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
}

start(scenario);
