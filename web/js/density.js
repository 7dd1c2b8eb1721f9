// Density strips behind the parameter sliders (thesis §6.3): the relation's histogram of edge
// scores over its score range, drawn as bars whose brightness follows the density.

/** Draw `density` (bins normalized to max 1 over [lo, hi]) into `canvas` for a slider over [min, max]. */
export function drawDensity(canvas, density, lo, hi, min, max) {
  const w = canvas.clientWidth || 300, h = canvas.clientHeight || 20;
  canvas.width = w;
  canvas.height = h;
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = '#1b1e23';
  ctx.fillRect(0, 0, w, h);
  if (!density || !density.length || !(hi > lo) || !(max > min)) return;
  const n = density.length;
  for (let i = 0; i < n; ++i) {
    const a = lo + (i / n) * (hi - lo), b = lo + ((i + 1) / n) * (hi - lo);
    const x0 = ((a - min) / (max - min)) * w, x1 = ((b - min) / (max - min)) * w;
    const d = Math.max(0, Math.min(1, density[i]));
    if (d <= 0) continue;
    ctx.fillStyle = `rgba(79, 156, 249, ${0.15 + 0.75 * d})`;
    const bh = Math.max(2, d * h);
    ctx.fillRect(Math.floor(x0), h - bh, Math.max(1, Math.ceil(x1 - x0)), bh);
  }
}
