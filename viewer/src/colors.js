// Colours of the report (pure; tested by node --test). RGB components in [0, 1].

export const UNCOVERED = [0.62, 0.62, 0.62];
export const GUARD = [1.0, 0.86, 0.0];
export const TRAJECTORY = [1.0, 0.0, 1.0];
export const BACKGROUND = [0.965, 0.969, 0.976];
/** Raster process paths (task.process raster): the tool focus along each pass. */
export const PROCESS_PATH = [0.95, 0.45, 0.05];
/** Base legs of the mission (paths on the floor) and the visiting-order labels. */
export const BASE_PATH = [0.0, 0.72, 0.72];

/** HSV (h in [0, 1)) to RGB. */
export function hsvToRgb(h, s, v) {
  const i = Math.floor(h * 6);
  const f = h * 6 - i;
  const p = v * (1 - s);
  const q = v * (1 - f * s);
  const t = v * (1 - (1 - f) * s);
  switch (((i % 6) + 6) % 6) {
    case 0: return [v, t, p];
    case 1: return [q, v, p];
    case 2: return [p, v, t];
    case 3: return [p, q, v];
    case 4: return [t, p, v];
    default: return [v, p, q];
  }
}

/** Blue (low) to red (high) through cyan, green and yellow, as in the paper's Figs. 5c, 6b. */
export function reachColor(value, max) {
  const x = max > 0 ? Math.min(Math.max(value / max, 0), 1) : 0;
  return hsvToRgb((2 / 3) * (1 - x), 0.9, 0.95);
}

/**
 * Colour of partial solution i: hues spread by the golden ratio, skipping the bands of the
 * guard yellow and the trajectory magenta so covered points never look like either.
 */
export function placementColor(i) {
  let h = (0.58 + i * 0.6180339887) % 1;
  const near = (a, b) => Math.min(Math.abs(a - b), 1 - Math.abs(a - b)) < 0.05;
  if (near(h, 1 / 6)) h = (h + 0.1) % 1;     // yellow
  if (near(h, 5 / 6)) h = (h + 0.1) % 1;     // magenta
  const s = i % 2 === 0 ? 0.75 : 0.6;
  const v = i % 3 === 2 ? 0.7 : 0.88;
  return hsvToRgb(h, s, v);
}

/** "#rrggbb" of an RGB triple. */
export function toHex(rgb) {
  return '#' + rgb.map((c) => Math.round(Math.min(Math.max(c, 0), 1) * 255).toString(16).padStart(2, '0')).join('');
}

/** Per-point colours (flat RGB) of the target points: covering partial solution or grey. */
export function targetColors(cover) {
  const out = new Float32Array(3 * cover.length);
  cover.forEach((c, i) => out.set(c < 0 ? UNCOVERED : placementColor(c), 3 * i));
  return out;
}
