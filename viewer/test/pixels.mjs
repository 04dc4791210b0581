// Pixel statistics of a decoded screenshot (RGBA bytes), for the browser tests.

const near = (d, i, rgb, tol) => Math.abs(d[i] - rgb[0]) <= tol && Math.abs(d[i + 1] - rgb[1]) <= tol && Math.abs(d[i + 2] - rgb[2]) <= tol;

/**
 * Counts of background, magenta (trajectory), guard-yellow pixels, pixels within tol of any of
 * `palette` (0..255 RGB triples), and the number of distinct colours.
 */
export function pixelStats(img, { background, palette = [], tol = 10 }) {
  const d = img.data;
  const distinct = new Set();
  let bg = 0, magenta = 0, yellow = 0, paletteHits = 0;
  for (let i = 0; i < d.length; i += 4) {
    const r = d[i], g = d[i + 1], b = d[i + 2];
    distinct.add((r << 16) | (g << 8) | b);
    if (near(d, i, background, 6)) bg++;
    if (r > 190 && g < 90 && b > 190) magenta++;
    if (r > 200 && g > 160 && b < 70 && r - g < 60) yellow++;
    if (palette.some((p) => near(d, i, p, tol))) paletteHits++;
  }
  return { total: d.length / 4, background: bg, magenta, yellow, palette: paletteHits, distinct: distinct.size };
}

/** Number of pixels whose RGB differ by more than tol in any channel. */
export function pixelDiff(a, b, tol = 8) {
  if (a.width !== b.width || a.height !== b.height) throw new Error('screenshot sizes differ');
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (Math.abs(a.data[i] - b.data[i]) > tol || Math.abs(a.data[i + 1] - b.data[i + 1]) > tol || Math.abs(a.data[i + 2] - b.data[i + 2]) > tol) n++;
  }
  return n;
}
