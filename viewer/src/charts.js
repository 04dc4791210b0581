// SVG charts of the side panel (pure string builders; tested by node --test):
// Fig. 7 coverage vs number of partial solutions (mean +- std band for evaluations) and
// Fig. 8 coverage vs runtime (scatter with a least-squares line for evaluations), and the joint
// speed chart of one timed partial solution (|qd_j| / limit over time).

/** Least-squares line y = intercept + slope * x; null for < 2 points or no spread in x. */
export function linearRegression(points) {
  const n = points.length;
  if (n < 2) return null;
  let sx = 0, sy = 0;
  for (const [x, y] of points) { sx += x; sy += y; }
  const mx = sx / n, my = sy / n;
  let sxx = 0, sxy = 0, syy = 0;
  for (const [x, y] of points) {
    sxx += (x - mx) ** 2;
    sxy += (x - mx) * (y - my);
    syy += (y - my) ** 2;
  }
  if (!(sxx > 1e-15)) return null;
  const slope = sxy / sxx;
  return { slope, intercept: my - slope * mx, r2: syy > 0 ? (sxy * sxy) / (sxx * syy) : 1 };
}

/** The part of y = intercept + slope x inside the domains, [xa, ya, xb, yb], or null. */
export function clipLine({ slope, intercept }, [x0, x1], [y0, y1]) {
  let a = x0, b = x1;
  if (Math.abs(slope) > 1e-15) {
    const xa = (y0 - intercept) / slope, xb = (y1 - intercept) / slope;
    a = Math.max(a, Math.min(xa, xb));
    b = Math.min(b, Math.max(xa, xb));
  } else if (intercept < y0 || intercept > y1) return null;
  if (!(b > a)) return null;
  return [a, intercept + slope * a, b, intercept + slope * b];
}

/** About `count` round tick values covering [min, max]. */
export function niceTicks(min, max, count = 5) {
  if (!(max > min)) return [min];
  const raw = (max - min) / Math.max(1, count);
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= raw) ?? 10 * mag;
  const ticks = [];
  for (let v = Math.ceil(min / step - 1e-9) * step; v <= max + step * 1e-9; v += step) {
    ticks.push(Math.round(v / step) * step + 0);
  }
  return ticks;
}

function fmt(v) {
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 100) return v.toFixed(0);
  if (a >= 1) return String(Math.round(v * 100) / 100);
  return String(Number(v.toPrecision(2)));
}

function esc(s) {
  return String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

/**
 * Generic chart: axes with ticks, optional bands ({x, lo, hi}), lines ({x, y}), scatter points
 * and one straight line ({slope, intercept}). Returns SVG markup.
 */
export function chartSvg(spec) {
  const W = spec.width ?? 340, H = spec.height ?? 220;
  const m = { l: 46, r: 12, t: 22, b: 38 };
  const [x0, x1] = spec.xDomain, [y0, y1] = spec.yDomain;
  const sx = (x) => m.l + ((x - x0) / (x1 - x0 || 1)) * (W - m.l - m.r);
  const sy = (y) => H - m.b - ((y - y0) / (y1 - y0 || 1)) * (H - m.t - m.b);
  const out = [`<svg xmlns="http://www.w3.org/2000/svg" class="chart" viewBox="0 0 ${W} ${H}" width="${W}" height="${H}">`];
  out.push(`<text x="${W / 2}" y="14" text-anchor="middle" class="chart-title">${esc(spec.title)}</text>`);
  for (const t of niceTicks(x0, x1, 6)) {
    out.push(`<line x1="${sx(t)}" y1="${m.t}" x2="${sx(t)}" y2="${H - m.b}" class="grid"/>`);
    out.push(`<text x="${sx(t)}" y="${H - m.b + 14}" text-anchor="middle">${fmt(t)}</text>`);
  }
  for (const t of niceTicks(y0, y1, 5)) {
    out.push(`<line x1="${m.l}" y1="${sy(t)}" x2="${W - m.r}" y2="${sy(t)}" class="grid"/>`);
    out.push(`<text x="${m.l - 5}" y="${sy(t) + 4}" text-anchor="end">${fmt(t)}</text>`);
  }
  out.push(`<rect x="${m.l}" y="${m.t}" width="${W - m.l - m.r}" height="${H - m.t - m.b}" class="frame"/>`);
  out.push(`<text x="${(m.l + W - m.r) / 2}" y="${H - 6}" text-anchor="middle">${esc(spec.xLabel)}</text>`);
  out.push(`<text transform="translate(12 ${(m.t + H - m.b) / 2}) rotate(-90)" text-anchor="middle">${esc(spec.yLabel)}</text>`);
  for (const b of spec.bands ?? []) {
    const up = b.x.map((x, i) => `${sx(x).toFixed(1)},${sy(b.hi[i]).toFixed(1)}`);
    const down = b.x.map((x, i) => `${sx(x).toFixed(1)},${sy(b.lo[i]).toFixed(1)}`).reverse();
    out.push(`<polygon points="${[...up, ...down].join(' ')}" class="band" fill="${b.color}"/>`);
  }
  for (const l of spec.lines ?? []) {
    const pts = l.x.map((x, i) => `${sx(x).toFixed(1)},${sy(l.y[i]).toFixed(1)}`).join(' ');
    out.push(`<polyline points="${pts}" class="series" stroke="${l.color}"/>`);
    if (l.markers) for (let i = 0; i < l.x.length; ++i) out.push(`<circle cx="${sx(l.x[i]).toFixed(1)}" cy="${sy(l.y[i]).toFixed(1)}" r="2.5" fill="${l.color}"/>`);
  }
  for (const s of spec.scatter ?? []) {
    for (const [x, y] of s.points) out.push(`<circle cx="${sx(x).toFixed(1)}" cy="${sy(y).toFixed(1)}" r="2" class="dot" fill="${s.color}"/>`);
  }
  if (spec.regression) {
    const seg = clipLine(spec.regression, spec.xDomain, spec.yDomain);
    if (seg) out.push(`<line x1="${sx(seg[0])}" y1="${sy(seg[1])}" x2="${sx(seg[2])}" y2="${sy(seg[3])}" class="regression"/>`);
  }
  (spec.legend ?? []).forEach((item, i) => {
    const y = H - m.b - 10 - 13 * (spec.legend.length - 1 - i), x = W - m.r - 118;
    const mark = item.kind === 'dashed' ? `<line x1="${x}" y1="${y}" x2="${x + 16}" y2="${y}" class="regression"/>`
      : item.kind === 'dot' ? `<circle cx="${x + 8}" cy="${y}" r="2.5" fill="${item.color}"/>`
      : item.kind === 'band' ? `<rect x="${x}" y="${y - 4}" width="16" height="8" class="band" fill="${item.color}"/>`
        : `<line x1="${x}" y1="${y}" x2="${x + 16}" y2="${y}" class="series" stroke="${item.color}"/>`;
    out.push(`${mark}<text x="${x + 20}" y="${y + 3.5}">${esc(item.label)}</text>`);
  });
  out.push('</svg>');
  return out.join('');
}

/** Fig. 7: coverage (%) after k partial solutions; a mean +- std band when std is given. */
export function fig7Svg(fig7, run = null) {
  const pct = (v) => v.map((c) => 100 * c);
  const kMax = Math.max(1, ...fig7.k, ...(run ? run.k : []));
  const spec = {
    title: fig7.std ? `Coverage vs partial solutions (${fig7.runs} runs, mean ± std)` : 'Coverage vs partial solutions',
    xLabel: 'number of partial solutions', yLabel: 'coverage [%]',
    xDomain: [0, kMax], yDomain: [0, 100],
    lines: [{ x: [0, ...fig7.k], y: [0, ...pct(fig7.mean)], color: '#1f5fbf', markers: fig7.k.length <= 40 }],
    bands: [],
  };
  if (fig7.std) {
    spec.bands.push({ x: fig7.k, lo: fig7.k.map((_, i) => Math.max(0, 100 * (fig7.mean[i] - fig7.std[i]))), hi: fig7.k.map((_, i) => Math.min(100, 100 * (fig7.mean[i] + fig7.std[i]))), color: '#1f5fbf' });
  }
  if (run) {
    spec.lines.push({ x: [0, ...run.k], y: [0, ...pct(run.mean)], color: '#d9731a' });
    spec.legend = [{ label: 'mean', color: '#1f5fbf' }, { label: '± std', color: '#1f5fbf', kind: 'band' },
      { label: 'run in 3D view', color: '#d9731a' }];
  }
  return chartSvg(spec);
}

/** Fig. 8: coverage (%) vs runtime (s); scatter, plus the least-squares line for many runs. */
export function fig8Svg(fig8) {
  const pts = fig8.points.map(([t, c]) => [t, 100 * c]);
  const tMax = Math.max(1e-3, ...pts.map((p) => p[0]));
  const spec = {
    title: fig8.runs > 1 ? `Coverage vs runtime (${fig8.runs} runs)` : 'Coverage vs runtime',
    xLabel: 'runtime [s]', yLabel: 'coverage [%]',
    xDomain: [0, tMax * 1.05], yDomain: [0, 100],
    scatter: [{ points: pts, color: '#1f5fbf' }],
  };
  if (fig8.runs > 1) {
    spec.regression = linearRegression(pts);
    if (spec.regression) spec.legend = [{ label: 'partial solutions', color: '#1f5fbf', kind: 'dot' }, { label: 'least squares', kind: 'dashed' }];
  }
  else spec.lines = [{ x: [0, ...pts.map((p) => p[0])], y: [0, ...pts.map((p) => p[1])], color: '#1f5fbf' }];
  return chartSvg(spec);
}

const JOINT_COLORS = ['#1f5fbf', '#d9731a', '#2a9d4b', '#c0392b', '#8e44ad', '#7f5539', '#e377c2', '#555555', '#17becf', '#bcbd22'];

/** |qd_j| / velocity limit over time of one partial solution (speed: {t, ratio[joint][sample]}). */
export function speedSvg(speed, jointNames = [], title = 'Joint speed / limit') {
  const tMax = speed.t.length ? speed.t[speed.t.length - 1] : 0;
  const spec = {
    title, xLabel: 'time [s]', yLabel: '|q̇| / limit',
    xDomain: [0, tMax > 0 ? tMax : 1], yDomain: [0, 1.05], height: 240,
    lines: speed.ratio.map((r, j) => ({ x: speed.t, y: r, color: JOINT_COLORS[j % JOINT_COLORS.length] })),
  };
  if (jointNames.length === speed.ratio.length && jointNames.length <= 10) {
    spec.legend = jointNames.map((label, j) => ({ label, color: JOINT_COLORS[j % JOINT_COLORS.length] }));
  }
  return chartSvg(spec);
}
