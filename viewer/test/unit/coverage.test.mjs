import { test } from 'node:test';
import assert from 'node:assert/strict';
import { cellColors, cellCorners, cellCount, COVER_NONE, COVER_ONCE, COVER_OVERLAP, coverageColor } from '../../src/coverage.js';
import { parseReportData } from '../../src/data.js';
import { makeDoc } from './fixture.mjs';

const tri = (a, b, c) => ({ vertices: new Float32Array([...a, ...b, ...c]), indices: new Uint32Array([0, 1, 2]) });

function area(c, k) {
  const u = [0, 1, 2].map((d) => c[9 * k + 3 + d] - c[9 * k + d]);
  const v = [0, 1, 2].map((d) => c[9 * k + 6 + d] - c[9 * k + d]);
  const x = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
  return 0.5 * Math.hypot(...x);
}

test('cells of a triangle follow the documented grid order and tile it', () => {
  const m = tri([0, 0, 0], [2, 0, 0], [0, 2, 0]);
  const c = cellCorners([m], [2]);
  assert.equal(c.length, 9 * 4);
  // i = 0, j = 0: (P00, P10, P01), then (P10, P11, P01); i = 0, j = 1: (P01, P11, P02); i = 1: (P10, P20, P11).
  assert.deepEqual(Array.from(c.slice(0, 9)), [0, 0, 0, 1, 0, 0, 0, 1, 0]);
  assert.deepEqual(Array.from(c.slice(9, 18)), [1, 0, 0, 1, 1, 0, 0, 1, 0]);
  assert.deepEqual(Array.from(c.slice(18, 27)), [0, 1, 0, 1, 1, 0, 0, 2, 0]);
  assert.deepEqual(Array.from(c.slice(27, 36)), [1, 0, 0, 2, 0, 0, 1, 1, 0]);
  let sum = 0;
  for (let k = 0; k < 4; ++k) sum += area(c, k);
  assert.ok(Math.abs(sum - 2) < 1e-6, `cells cover the triangle: ${sum}`);
});

test('cells of several meshes and triangles come in order, n squared each', () => {
  const a = tri([0, 0, 0], [1, 0, 0], [0, 1, 0]);
  const b = { vertices: new Float32Array([0, 0, 1, 3, 0, 1, 3, 3, 1, 0, 3, 1]), indices: new Uint32Array([0, 1, 2, 0, 2, 3]) };
  const subs = [1, 3, 2];
  assert.equal(cellCount(subs), 1 + 9 + 4);
  const c = cellCorners([a, b], subs);
  assert.equal(c.length, 9 * 14);
  let second = 0, third = 0;
  for (let k = 1; k < 10; ++k) second += area(c, k);
  for (let k = 10; k < 14; ++k) third += area(c, k);
  assert.ok(Math.abs(second - 4.5) < 1e-5 && Math.abs(third - 4.5) < 1e-5, `${second} ${third}`);
  assert.ok(c.slice(9).every((v, i) => i % 3 !== 2 || v === 1), 'the second mesh lies at z = 1');
  assert.throws(() => cellCorners([a, b], [1, 1]), /2 subdivisions for 3 triangles/);
});

test('a cell is red unreached, green once, blue overlapped', () => {
  assert.deepEqual(coverageColor(0), COVER_NONE);
  assert.deepEqual(coverageColor(1), COVER_ONCE);
  assert.deepEqual(coverageColor(5), COVER_OVERLAP);
  const col = cellColors([0, 2]);
  assert.equal(col.length, 18);
  assert.deepEqual(Array.from(col.slice(6, 9)), Array.from(new Float32Array(COVER_NONE)));
  assert.deepEqual(Array.from(col.slice(9, 12)), Array.from(new Float32Array(COVER_OVERLAP)));
});

test('the report data carries the coverage map and rejects one that does not fit the surfaces', () => {
  const doc = makeDoc();
  assert.equal(parseReportData(doc).coverageMap, null);
  const subs = new Array(12).fill(1);
  subs[0] = 2;
  doc.coverage_map = { footprint: 'guards', width_m: 0.2, subdivisions: subs, hits: new Array(15).fill(1), swept_coverage: 0.9, overlap: 0.1 };
  const m = parseReportData(doc).coverageMap;
  assert.equal(m.hits.length, 15);
  assert.equal(m.swept, 0.9);
  assert.equal(m.uncoveredArea, null);
  doc.coverage_map.hits.pop();
  assert.throws(() => parseReportData(doc), /coverage_map\.hits: expected 15 entries/);
  doc.coverage_map.hits.push(0);
  doc.coverage_map.subdivisions = [1, 1];
  assert.throws(() => parseReportData(doc), /coverage_map\.subdivisions: expected 12 entries/);
  doc.coverage_map.subdivisions = subs.map((n, i) => (i === 3 ? 0.5 : n));
  assert.throws(() => parseReportData(doc), /coverage_map\.subdivisions\[3\]: expected an integer >= 1/);
});

test('raster process paths are parsed per placement and checked', () => {
  const doc = makeDoc();
  assert.deepEqual(parseReportData(doc).placements[0].processPaths, []);
  doc.placements[1].process_paths = [[0, 0, 1, 0.5, 0, 1], [1, 1, 1, 1, 1.5, 1, 1, 2, 1]];
  const p = parseReportData(doc).placements[1];
  assert.equal(p.processPaths.length, 2);
  assert.equal(p.processPaths[1].length, 9);
  doc.placements[1].process_paths[0].pop();
  assert.throws(() => parseReportData(doc), /placements\[1\]\.process_paths\[0\]: length 5 is not a multiple of 3/);
});
