#!/usr/bin/env node
// Browser test of what a first look at the viewer finds, on a 40-chair sample at 1280×860:
// - the exploration panel and its sliders are on screen without scrolling the panels;
// - one slider drag is one undo step (the drag's moves carry one X-Gesture id), and Undo returns
//   to the state before the drag;
// - the busy status line ("working…") draws no missing-glyph box: every character of it, its CSS
//   ::before content included, renders unlike a code point no font has.
//
// Usage: node tests/e2e/viewer_basics.test.mjs PARTSYNTH_BINARY [ARTIFACT_DIR]
import { browserTest, poll } from './lib.mjs';

const { check, shot, H, idle, openPage, start } =
  browserTest({ name: 'e2e_viewer_basics', artifacts: 'build/e2e-basics-artifacts', count: 40 });

async function scenario(context, url) {
  const { page, errors } = await openPage(context, url);

  // ---------------------------------------------------------------- an edge through the drop-downs
  const shape = await H(page, () => window.partsynth.state.shape);
  const seat = shape.parts.find((p) => p.label_name === 'seat');
  const edge = shape.edges.find((e) => e.relation === 'seat-legs' && [e.p, e.q].includes(seat?.index));
  check(!!edge, `shape ${shape.name}: a seat-legs edge (${edge?.p}:${edge?.q})`);
  const leg = edge.p === seat.index ? edge.q : edge.p;
  await page.selectOption('#part-p', String(leg));
  await page.selectOption('#part-q', String(seat.index));
  await poll(() => H(page, () => document.querySelectorAll('#sliders input[type=range]').length > 0), { what: 'the sliders of the edge' });
  await idle(page);

  // ---------------------------------------------------------------- 1. above the fold at 1280×860
  const fold = await H(page, () => {
    const box = (id) => document.getElementById(id).getBoundingClientRect();
    return { vw: innerWidth, vh: innerHeight, scroll: document.getElementById('panels').scrollTop,
      panel: box('panel-explore').top, slider: box('param-0').bottom, fits: box('fits').top };
  });
  check(fold.vw === 1280 && fold.vh === 860 && fold.scroll === 0, `viewport ${fold.vw}×${fold.vh}, panels not scrolled`);
  check(fold.panel < fold.vh && fold.slider <= fold.vh && fold.fits < fold.vh,
    `the exploration panel (top ${Math.round(fold.panel)}), its slider (bottom ${Math.round(fold.slider)}) and the best fits (top ${Math.round(fold.fits)}) are above the fold (${fold.vh})`);
  await shot(page, 'above-the-fold');

  // ---------------------------------------------------------------- 2. one drag, one undo step
  const before = await H(page, () => ({ history: window.partsynth.state.history, cursor: window.partsynth.state.cursor,
    value: Number(document.getElementById('param-0').value) }));
  const slider = page.locator('#param-0');
  const box = await slider.boundingBox();
  const [min, max] = await slider.evaluate((el) => [Number(el.min), Number(el.max)]);
  const frac = (before.value - min) / (max - min);
  const x0 = box.x + 5 + frac * (box.width - 10), y = box.y + box.height / 2;
  const x1 = box.x + 5 + (frac < 0.5 ? 0.9 : 0.1) * (box.width - 10);
  const sent = [];
  const onRequest = (r) => { if (r.method() === 'POST' && /\/steps$/.test(r.url())) sent.push(r.headers()['x-gesture'] || null); };
  page.on('request', onRequest);
  await page.mouse.move(x0, y);
  await page.mouse.down();
  for (let i = 1; i <= 9; ++i) {
    await page.mouse.move(x0 + ((x1 - x0) * i) / 9, y);
    await page.waitForTimeout(40);
  }
  await page.mouse.up();
  await idle(page);
  page.off('request', onRequest);
  const after = await H(page, () => ({ history: window.partsynth.state.history, cursor: window.partsynth.state.cursor,
    value: Number(document.getElementById('param-0').value), actions: window.partsynth.state.actions }));
  check(Math.abs(after.value - before.value) > (max - min) * 0.3, `the slider moved ${before.value.toFixed(3)} → ${after.value.toFixed(3)}`);
  check(after.history === before.history + 1 && after.cursor === before.cursor + 1,
    `one drag added one undo entry (history ${before.history} → ${after.history}: "${after.actions.at(-1)}")`);
  check(sent.length >= 2 && sent.every((g) => g && g === sent[0]), `the drag sent ${sent.length} step requests, all with X-Gesture ${sent[0]}`);
  await page.locator('#undo').click();
  await poll(() => H(page, (c) => window.partsynth.state.cursor === c, before.cursor), { what: 'Undo to the state before the drag' });
  await idle(page);
  const undone = await H(page, () => window.partsynth.state.shape.selection);
  check(undone && undone.moving === leg, `one Undo returned to the state before the drag (cursor ${before.cursor}, edge ${leg}:${seat.index} still selected)`);

  // ---------------------------------------------------------------- 3. the busy status glyph
  const glyphs = await H(page, () => {
    const el = document.getElementById('status');
    el.textContent = 'working…';
    el.classList.add('busy');
    const cs = getComputedStyle(el);
    const raw = getComputedStyle(el, '::before').content;
    const before = raw && raw !== 'none' && raw !== 'normal' ? JSON.parse(raw) : '';
    const c = document.createElement('canvas');
    c.width = 48; c.height = 48;
    const g = c.getContext('2d', { willReadFrequently: true });
    const draw = (ch) => {
      g.clearRect(0, 0, 48, 48);
      g.font = `32px ${cs.fontFamily}`;
      g.fillStyle = '#000';
      g.fillText(ch, 4, 36);
      return g.getImageData(0, 0, 48, 48).data.join(',');
    };
    const none = draw('\u{10FFFD}'); // a private-use code point: what a missing glyph draws
    const text = before + el.textContent;
    el.classList.remove('busy');
    return { before, text, detectorWorks: draw('w') !== none,
      missing: [...text].filter((ch) => ch.trim() && draw(ch) === none) };
  });
  check(glyphs.detectorWorks, 'the missing-glyph detector tells a drawn letter from a missing glyph');
  check(glyphs.missing.length === 0, `the busy status "${glyphs.text}" has no missing glyph${glyphs.missing.length ? ` (missing: ${glyphs.missing.map((c) => 'U+' + c.codePointAt(0).toString(16).toUpperCase()).join(', ')})` : ''}`);
  check(errors.length === 0, `no page errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
}

start(scenario);
