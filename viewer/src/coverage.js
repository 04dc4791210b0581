// The swept-coverage map (solution.json `coverage_map`, docs/solution-format.md "Swept coverage"):
// the cells of the target surfaces rebuilt from their triangles, and a colour per hit count.
// Pure (no three.js, no DOM) so that node's test runner can check it.

/** Cell never reached by a footprint: the gaps a user must see first. */
export const COVER_NONE = [0.86, 0.27, 0.22];
/** Cell reached once. */
export const COVER_ONCE = [0.35, 0.72, 0.38];
/** Cell reached twice or more (overlap). */
export const COVER_OVERLAP = [0.16, 0.42, 0.78];

/** Colour of a cell reached by @p hits footprints. */
export function coverageColor(hits) {
  if (hits <= 0) return COVER_NONE;
  return hits === 1 ? COVER_ONCE : COVER_OVERLAP;
}

/** Number of cells of triangles cut into n[t]² cells each. */
export function cellCount(subdivisions) {
  return subdivisions.reduce((s, n) => s + n * n, 0);
}

/**
 * Corner positions of every cell (9 floats per cell, flat), in the order of the solution's
 * `hits`: the target surfaces' triangles in order, each cut on the grid
 * P(i, j) = a + i/n (b − a) + j/n (c − a); for i = 0..n−1, j = 0..n−1−i the cell
 * (P(i, j), P(i+1, j), P(i, j+1)), then, when j < n−1−i, (P(i+1, j), P(i+1, j+1), P(i, j+1)).
 * @param meshes [{vertices: Float32Array xyz, indices: Uint32Array}] (report `target_surfaces`)
 * @param subdivisions n per triangle, over all meshes' triangles in order
 */
export function cellCorners(meshes, subdivisions) {
  const triangles = meshes.reduce((s, m) => s + m.indices.length / 3, 0);
  if (triangles !== subdivisions.length) {
    throw new Error(`coverage map: ${subdivisions.length} subdivisions for ${triangles} triangles`);
  }
  const out = new Float32Array(9 * cellCount(subdivisions));
  let t = 0, k = 0;
  const put = (p) => { out[k++] = p[0]; out[k++] = p[1]; out[k++] = p[2]; };
  for (const m of meshes) {
    const v = m.vertices, idx = m.indices;
    for (let f = 0; f < idx.length; f += 3, ++t) {
      const a = [v[3 * idx[f]], v[3 * idx[f] + 1], v[3 * idx[f] + 2]];
      const ab = [0, 1, 2].map((d) => v[3 * idx[f + 1] + d] - a[d]);
      const ac = [0, 1, 2].map((d) => v[3 * idx[f + 2] + d] - a[d]);
      const n = subdivisions[t];
      const P = (i, j) => [0, 1, 2].map((d) => a[d] + (i / n) * ab[d] + (j / n) * ac[d]);
      for (let i = 0; i < n; ++i) {
        for (let j = 0; j < n - i; ++j) {
          put(P(i, j)); put(P(i + 1, j)); put(P(i, j + 1));
          if (j < n - 1 - i) { put(P(i + 1, j)); put(P(i + 1, j + 1)); put(P(i, j + 1)); }
        }
      }
    }
  }
  return out;
}

/** Per-vertex colours (9 floats per cell) of the cells by their hit counts. */
export function cellColors(hits) {
  const out = new Float32Array(9 * hits.length);
  for (let c = 0; c < hits.length; ++c) {
    const rgb = coverageColor(hits[c]);
    for (let v = 0; v < 3; ++v) out.set(rgb, 9 * c + 3 * v);
  }
  return out;
}
