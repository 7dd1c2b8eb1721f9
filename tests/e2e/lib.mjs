// Helpers of the browser tests: prerequisites, the sample collection, `partsynth serve`, and
// Debian's chromium driven by playwright-core (launched as docs/TOOLCHAIN "Browser tests" says).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { spawn, spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const CHROMIUM = process.env.PARTSYNTH_CHROMIUM || '/usr/bin/chromium';

export class Failure extends Error {}

/** playwright-core from the repository's node_modules, or a clear failure. */
export function loadPlaywright() {
  if (!fs.existsSync(CHROMIUM))
    throw new Failure(`${CHROMIUM} is missing: install Debian's chromium (apt-get install -y chromium, ` +
      'or run `make test`, which installs it through tools/install-deps.sh)');
  const require = createRequire(path.join(ROOT, 'package.json'));
  try {
    return require('playwright-core');
  } catch {
    throw new Failure(`${ROOT}/node_modules/playwright-core is missing: run \`npm ci\` in ${ROOT} ` +
      '(or `make test`, which runs tools/install-deps.sh)');
  }
}

/** Run the CLI; returns stdout, throws with stderr on failure. */
export function run(bin, args, { cwd } = {}) {
  const r = spawnSync(bin, args, { cwd, encoding: 'utf8', maxBuffer: 64 << 20 });
  if (r.error) throw new Failure(`${bin} ${args.join(' ')}: ${r.error.message}`);
  if (r.status !== 0)
    throw new Failure(`${path.basename(bin)} ${args.join(' ')} exited ${r.status}:\n${r.stderr}`);
  return r.stdout;
}

/** The 400-chair sample collection, imported and analyzed, in a fresh temp dir. */
export function makeCollection(bin, { count = 400 } = {}) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'partsynth-e2e-'));
  const t0 = Date.now();
  run(bin, ['-q', 'sample', '--family', 'chairs', '--count', String(count), '--seed', '1', '-o', path.join(dir, 'chairs')]);
  const db = path.join(dir, 'chairs.psdb');
  run(bin, ['-q', 'import', path.join(dir, 'chairs'), '-o', db]);
  run(bin, ['-q', 'analyze', db]);
  return { dir, db, seconds: (Date.now() - t0) / 1000 };
}

/**
 * Start `partsynth serve DB --port 0`; resolves {url, origin, token, proc, log} once it prints its
 * URL ("serving http://HOST:PORT/?token=TOKEN": `url` is that page address with its access token,
 * `origin` http://HOST:PORT; docs/API.md "Trust model").
 */
export function startServer(bin, db, { timeoutMs = 60000 } = {}) {
  return new Promise((resolve, reject) => {
    // PARTSYNTH_E2E_WEB: another viewer folder (e.g. an older web/, to see a test fail before a fix).
    const web = process.env.PARTSYNTH_E2E_WEB ? ['--web', process.env.PARTSYNTH_E2E_WEB] : [];
    const proc = spawn(bin, ['serve', db, '--port', '0', ...web], { stdio: ['ignore', 'pipe', 'pipe'] });
    const log = [];
    let out = '';
    const timer = setTimeout(() => {
      proc.kill('SIGTERM');
      reject(new Failure(`partsynth serve printed no 'serving http://HOST:PORT/?token=TOKEN' line within ${timeoutMs / 1000} s:\n${log.join('')}`));
    }, timeoutMs);
    const onData = (chunk) => {
      const s = chunk.toString();
      log.push(s);
      out += s;
      const m = out.match(/serving ((http:\/\/[^\s/]+)\/\?token=([0-9a-f]+))\n/);
      if (m) {
        clearTimeout(timer);
        proc.stdout.off('data', onData);
        proc.stdout.on('data', (c) => log.push(c.toString()));
        resolve({ url: m[1], origin: m[2], token: m[3], proc, log });
      }
    };
    proc.stdout.on('data', onData);
    proc.stderr.on('data', (c) => log.push(c.toString()));
    proc.on('error', (e) => { clearTimeout(timer); reject(new Failure(`cannot start partsynth serve: ${e.message}`)); });
    proc.on('exit', (code, sig) => {
      clearTimeout(timer);
      reject(new Failure(`partsynth serve exited (${code ?? sig}) before listening:\n${log.join('')}`));
    });
  });
}

/**
 * Whether the browser tests composite the page on the GPU: no by default, as Chromium does on a
 * machine without a usable GPU (software compositing, WebGL on SwiftShader). Headless Chromium
 * otherwise composites through SwiftShader too and reads every frame back, 30–100 ms a frame on
 * this 2-core machine — a cost no user without a GPU pays (docs/BENCHMARKS.md "Browser viewer").
 * PARTSYNTH_E2E_GPU_COMPOSITING=1 measures that configuration instead.
 */
export const GPU_COMPOSITING = process.env.PARTSYNTH_E2E_GPU_COMPOSITING === '1';

/** Debian's chromium, headless, software WebGL (SwiftShader), a fresh profile. */
export async function launchBrowser(playwright) {
  const profile = fs.mkdtempSync('/tmp/udd-');
  const context = await playwright.chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    acceptDownloads: true,
    viewport: { width: 1280, height: 860 },
    args: ['--no-sandbox', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--disable-quic', '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader', ...(GPU_COMPOSITING ? [] : ['--disable-gpu-compositing'])],
  });
  return { context, profile };
}

export function median(xs) {
  const v = xs.filter((x) => typeof x === 'number' && Number.isFinite(x)).sort((a, b) => a - b);
  if (!v.length) return null;
  const m = v.length >> 1;
  return v.length % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

export async function poll(fn, { timeoutMs = 20000, intervalMs = 50, what = 'condition' } = {}) {
  const end = Date.now() + timeoutMs;
  let last;
  for (;;) {
    try {
      last = await fn();
      if (last) return last;
    } catch (e) { last = e; }
    if (Date.now() > end) throw new Failure(`timed out after ${timeoutMs / 1000} s waiting for ${what}${last instanceof Error ? ': ' + last.message : ''}`);
    await new Promise((r) => setTimeout(r, intervalMs));
  }
}

/**
 * The frame every browser test shares. `browserTest({ name, artifacts, count })` reads the
 * arguments (PARTSYNTH_BINARY [ARTIFACT_DIR], or PARTSYNTH_BIN / PARTSYNTH_E2E_ARTIFACTS) and
 * returns the helpers: ok / check (counted; check throws a Failure), shot (numbered screenshot in
 * the artifact folder), H (page.evaluate), idle (waits for window.partsynth ready and not busy),
 * and start(scenario): a `count`-chair sample imported and analyzed, `partsynth serve` on a free
 * port (or the database `collection(bin)` makes: {dir, db, seconds}), headless Chromium, then
 * `scenario(context, url, collection)`; on failure a screenshot and
 * the server log's tail; everything removed afterwards; exit code 0 / 1 with a summary line.
 */
export function browserTest({ name, artifacts: defaultArtifacts, count = 400, collection = null }) {
  const bin = path.resolve(process.argv[2] || process.env.PARTSYNTH_BIN || path.join(ROOT, 'build/apps/partsynth/partsynth'));
  const artifacts = path.resolve(process.argv[3] || process.env.PARTSYNTH_E2E_ARTIFACTS || path.join(ROOT, defaultArtifacts));
  let step = 0;
  const results = [];
  const ok = (what) => { results.push(`ok   ${what}`); console.log(`ok   ${what}`); };
  const check = (cond, what) => {
    if (!cond) throw new Failure(`check failed: ${what}`);
    ok(what);
  };
  const shot = async (page, label) => {
    const file = path.join(artifacts, `${String(++step).padStart(2, '0')}-${label}.png`);
    await page.screenshot({ path: file });
    return file;
  };
  const H = (page, expr, arg) => page.evaluate(expr, arg);
  /** The context's page at `url`, ready and idle; `errors` collects its page and console errors. */
  const openPage = async (context, url) => {
    const page = context.pages()[0] || await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    await page.goto(url);
    await idle(page);
    return { page, errors };
  };
  const idle = (page, what = 'the viewer to be idle') =>
    poll(() => H(page, () => window.partsynth.ready && !window.partsynth.busy), { what, timeoutMs: 30000 });

  async function main(scenario) {
    const playwright = loadPlaywright();
    if (!fs.existsSync(bin)) throw new Failure(`partsynth binary not found: ${bin}`);
    fs.rmSync(artifacts, { recursive: true, force: true });
    fs.mkdirSync(artifacts, { recursive: true });
    const coll = collection ? collection(bin) : makeCollection(bin, { count });
    console.log(`collection: ${coll.db} (sample + import + analyze ${coll.seconds.toFixed(1)} s)`);
    const server = await startServer(bin, coll.db);
    console.log(`server: ${server.url}`);
    const { context, profile } = await launchBrowser(playwright);
    try {
      await scenario(context, server.url, coll);
    } catch (e) {
      const page = context.pages()[0];
      if (page) await page.screenshot({ path: path.join(artifacts, 'failure.png') }).catch(() => {});
      console.error('--- server log ---\n' + server.log.join('').slice(-4000));
      throw e;
    } finally {
      await context.close().catch(() => {});
      server.proc.kill('SIGTERM');
      fs.rmSync(profile, { recursive: true, force: true });
      fs.rmSync(coll.dir, { recursive: true, force: true });
    }
  }

  const start = (scenario) => main(scenario).then(() => {
    console.log(`${name}: all ${results.length} checks passed; screenshots in ${artifacts}`);
    process.exit(0);
  }, (e) => {
    console.error(`${name} FAILED: ${e instanceof Failure ? e.message : e.stack || e}`);
    process.exit(1);
  });
  return { bin, artifacts, ok, check, shot, H, idle, openPage, start };
}
