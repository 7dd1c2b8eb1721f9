#!/usr/bin/env node
// Benchmark (not a test: it asserts nothing about time) of the viewer's page load on a large
// collection, in the browser tests' setup (headless Chromium, software WebGL, lib.mjs): tiny chairs
// (tiny_chairs.mjs) imported and analyzed, `partsynth serve`, the page loaded LOADS times as a
// returning user (a stored session; one load first to create it, not counted). Per load: the time
// from navigation start to the collection list's first shape row in the page ("list shown") and
// to window.partsynth.ready ("ready"); the medians are what docs/BENCHMARKS.md records.
// With --web DIR (repeatable) each viewer folder gets its own server and the loads alternate
// between them (A/B in one browser, e.g. the viewer of an older commit: `git archive COMMIT web |
// tar -x -C /tmp/old`).
//
// Usage: node tests/e2e/page_load_bench.mjs PARTSYNTH_BINARY [--shapes N] [--loads K]
//          [--db EXISTING.psdb] [--web DIR]...
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ROOT, launchBrowser, loadPlaywright, median, poll, run, startServer } from './lib.mjs';
import { writeTinyChairs } from './tiny_chairs.mjs';

function parseArgs(argv) {
  const o = { bin: null, shapes: 10000, loads: 7, db: null, webs: [] };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    const value = () => {
      if (i + 1 >= argv.length) throw new Error(`${a} needs a value`);
      return argv[++i];
    };
    if (a === '--shapes') o.shapes = Number(value());
    else if (a === '--loads') o.loads = Number(value());
    else if (a === '--db') o.db = path.resolve(value());
    else if (a === '--web') o.webs.push(path.resolve(value()));
    else if (!o.bin && !a.startsWith('--')) o.bin = path.resolve(a);
    else throw new Error(`unknown argument ${a}`);
  }
  o.bin ||= path.join(ROOT, 'build/apps/partsynth/partsynth');
  if (!(o.shapes >= 1) || !(o.loads >= 1)) throw new Error('--shapes and --loads take a positive number');
  if (!o.webs.length) o.webs.push(path.join(ROOT, 'web'));
  return o;
}

/** Record, in the page, when the collection list first shows a shape row. */
function watchList() {
  window.__listShownAt = null;
  new MutationObserver((_, obs) => {
    if (document.querySelector('#shape-list li[data-index]')) {
      window.__listShownAt = performance.now();
      obs.disconnect();
    }
  }).observe(document, { subtree: true, childList: true });
}

async function main() {
  const o = parseArgs(process.argv.slice(2));
  let dir = null;
  let db = o.db;
  if (!db) {
    dir = fs.mkdtempSync(path.join(os.tmpdir(), 'partsynth-pagebench-'));
    const t0 = Date.now();
    const manifest = writeTinyChairs(path.join(dir, 'tiny'), o.shapes);
    db = path.join(dir, 'tiny.psdb');
    run(o.bin, ['-q', 'import', manifest, '-o', db]);
    run(o.bin, ['-q', 'analyze', db]);
    console.log(`collection: ${o.shapes} tiny chairs imported and analyzed in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  }
  const servers = [];
  const playwright = loadPlaywright();
  const { context, profile } = await launchBrowser(playwright);
  try {
    const pages = [];
    for (const web of o.webs) {
      process.env.PARTSYNTH_E2E_WEB = web; // startServer passes it as --web
      const server = await startServer(o.bin, db);
      servers.push(server);
      const page = await context.newPage();
      await page.addInitScript(watchList);
      pages.push({ web, server, page, shown: [], ready: [] });
    }
    const loadOnce = async (p, record) => {
      await p.page.goto(p.server.url);
      await poll(() => p.page.evaluate(() => window.partsynth && window.partsynth.ready),
        { what: 'window.partsynth.ready', timeoutMs: 120000 });
      const t = await p.page.evaluate(() => ({ shown: window.__listShownAt, ready: window.partsynth.readyAt }));
      if (record) {
        p.shown.push(Math.round(t.shown ?? NaN));
        p.ready.push(Math.round(t.ready));
      }
    };
    for (const p of pages) await loadOnce(p, false); // creates the stored session
    for (let i = 0; i < o.loads; ++i)
      for (const p of pages) await loadOnce(p, true);
    const load = fs.readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ');
    console.log(`${o.shapes} shapes, ${o.loads} loads each, load average ${load}, ${os.cpus().length} CPUs (${os.cpus()[0]?.model})`);
    for (const p of pages) {
      console.log(`${p.web}:`);
      console.log(`  list shown (navigation start to the first shape row): ${p.shown.join(', ')} ms; median ${median(p.shown)} ms`);
      console.log(`  ready (navigation start to window.partsynth.ready):   ${p.ready.join(', ')} ms; median ${median(p.ready)} ms`);
    }
  } finally {
    await context.close().catch(() => {});
    for (const s of servers) s.proc.kill('SIGTERM');
    fs.rmSync(profile, { recursive: true, force: true });
    if (dir) fs.rmSync(dir, { recursive: true, force: true });
  }
}

main().catch((e) => {
  console.error(`page_load_bench: ${e.stack || e}`);
  process.exit(1);
});
