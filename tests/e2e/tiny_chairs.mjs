// A collection folder of tiny labeled chairs for the scale tests: per chair six boxes (a seat,
// four legs under its corners, a back over its rear edge; 72 triangles), their sizes varied with
// the chair's index so the relations have a spread. Written as shapes/*.off, gt/*.seg and a
// manifest.json that `partsynth import` reads (docs/FORMATS.md "Collection folder"). 10,000 chairs
// are written in about a second, where 10,000 sample chairs (~2,800 triangles each) would take
// minutes to import and analyze.
//
// Usage as a module: writeTinyChairs(dir, count) -> manifest path; as a script:
//   node tests/e2e/tiny_chairs.mjs DIR COUNT
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const LABELS = ['back', 'seat', 'legs'];

/** The 8 corners and 12 outward triangles of the box [lo, hi]. */
function box(lo, hi, base) {
  const v = [];
  for (let i = 0; i < 8; ++i) v.push([i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]]);
  const quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
  const f = [];
  for (const [a, b, c, d] of quads) f.push([a + base, b + base, c + base], [a + base, c + base, d + base]);
  return { v, f };
}

/** Boxes of chair `i` as [label, lo, hi]. */
function chairBoxes(i) {
  // Deterministic, well spread variations (golden-ratio sequences).
  const t = (k) => ((i + 1) * [0.618034, 0.414214, 0.732051][k]) % 1;
  const legH = 0.2 + 1.0 * t(0), legW = 0.04 + 0.16 * t(1), backH = 0.3 + 1.2 * t(2);
  const w = 0.6 + 0.8 * t(1) * t(2), seatT = 0.08;
  const boxes = [['seat', [0, legH, 0], [w, legH + seatT, 1]]];
  for (const [x, z] of [[0, 0], [w - legW, 0], [0, 1 - legW], [w - legW, 1 - legW]])
    boxes.push(['legs', [x, 0, z], [x + legW, legH, z + legW]]);
  boxes.push(['back', [0, legH + seatT, 0.9], [w, legH + seatT + backH, 1]]);
  return boxes;
}

export function writeTinyChairs(dir, count) {
  fs.mkdirSync(path.join(dir, 'shapes'), { recursive: true });
  fs.mkdirSync(path.join(dir, 'gt'), { recursive: true });
  const shapes = [];
  for (let i = 0; i < count; ++i) {
    const name = `tiny_${String(i).padStart(5, '0')}`;
    const V = [], F = [], L = [];
    for (const [label, lo, hi] of chairBoxes(i)) {
      const b = box(lo, hi, V.length);
      V.push(...b.v);
      F.push(...b.f);
      for (let k = 0; k < b.f.length; ++k) L.push(LABELS.indexOf(label));
    }
    const off = ['OFF', `${V.length} ${F.length} 0`, ...V.map((p) => p.map((x) => x.toFixed(5)).join(' ')),
      ...F.map((f) => `3 ${f.join(' ')}`)].join('\n') + '\n';
    fs.writeFileSync(path.join(dir, 'shapes', `${name}.off`), off);
    fs.writeFileSync(path.join(dir, 'gt', `${name}.seg`), L.join('\n') + '\n');
    shapes.push({ name, mesh: `shapes/${name}.off`, labels: `gt/${name}.seg` });
  }
  const manifest = path.join(dir, 'manifest.json');
  fs.writeFileSync(manifest, JSON.stringify({ family: 'chairs', labels: LABELS.map((name) => ({ name })), shapes }));
  return manifest;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const [dir, count] = process.argv.slice(2);
  if (!dir || !(Number(count) > 0)) {
    console.error('usage: node tests/e2e/tiny_chairs.mjs DIR COUNT');
    process.exit(2);
  }
  console.log(writeTinyChairs(dir, Number(count)));
}
