import { test } from 'node:test';
import assert from 'node:assert/strict';
import { chartSvg, clipLine, fig7Svg, fig8Svg, linearRegression, niceTicks, speedSvg } from '../../src/charts.js';
import { placementColor, reachColor, targetColors, toHex, UNCOVERED } from '../../src/colors.js';

test('linearRegression fits a line and rejects degenerate input', () => {
  const r = linearRegression([[0, 1], [1, 3], [2, 5]]);
  assert.ok(Math.abs(r.slope - 2) < 1e-12 && Math.abs(r.intercept - 1) < 1e-12 && Math.abs(r.r2 - 1) < 1e-12);
  assert.equal(linearRegression([[1, 1]]), null);
  assert.equal(linearRegression([[1, 1], [1, 2]]), null);
});

test('niceTicks gives round steps covering the range', () => {
  assert.deepEqual(niceTicks(0, 100, 5), [0, 20, 40, 60, 80, 100]);
  assert.deepEqual(niceTicks(0, 1, 4), [0, 0.25, 0.5, 0.75, 1]);
  assert.deepEqual(niceTicks(2, 2), [2]);
});

test('Fig. 7 draws a band only when std is given', () => {
  const single = fig7Svg({ k: [1, 2], mean: [0.5, 1], std: null, runs: 1 });
  assert.match(single, /^<svg/);
  assert.ok(!single.includes('<polygon'));
  const band = fig7Svg({ k: [1, 2], mean: [0.5, 0.9], std: [0.1, 0.2], runs: 5 }, { k: [1, 2], mean: [0.4, 1] });
  assert.ok(band.includes('<polygon'));
  assert.equal((band.match(/<polyline/g) || []).length, 2);
  assert.match(band, /5 runs, mean ± std/);
});

test('Fig. 8 draws the regression line for several runs', () => {
  const pts = [[1, 0.2], [2, 0.5], [3, 0.7]];
  const many = fig8Svg({ points: pts, runs: 3 });
  assert.ok(many.includes('class="regression"'));
  assert.equal((many.match(/class="dot"/g) || []).length, 3);
  const one = fig8Svg({ points: pts, runs: 1 });
  assert.ok(!one.includes('class="regression"'));
});

test('chart text is escaped', () => {
  const svg = chartSvg({ title: 'a<b & c', xLabel: 'x', yLabel: 'y', xDomain: [0, 1], yDomain: [0, 1] });
  assert.ok(svg.includes('a&lt;b &amp; c'));
});

test('colours: blue to red, distinct partial solutions, grey uncovered', () => {
  const lo = reachColor(0, 10), hi = reachColor(10, 10);
  assert.ok(lo[2] > lo[0], 'low is blue');
  assert.ok(hi[0] > hi[2], 'high is red');
  const hexes = new Set(Array.from({ length: 60 }, (_, i) => toHex(placementColor(i))));
  assert.equal(hexes.size, 60);
  const c = targetColors([-1, 0]);
  assert.deepEqual(Array.from(c.slice(0, 3)), UNCOVERED.map(Math.fround));
  assert.deepEqual(Array.from(c.slice(3)), placementColor(0).map(Math.fround));
});

test('clipLine keeps the regression line inside the chart', () => {
  assert.deepEqual(clipLine({ slope: 50, intercept: 0 }, [0, 4], [0, 100]), [0, 0, 2, 100]);
  assert.deepEqual(clipLine({ slope: 0, intercept: 50 }, [0, 4], [0, 100]), [0, 50, 4, 50]);
  assert.equal(clipLine({ slope: 0, intercept: 150 }, [0, 4], [0, 100]), null);
  assert.equal(clipLine({ slope: 1, intercept: 200 }, [0, 4], [0, 100]), null);
});

test('the speed chart draws one line per joint with a legend of the joint names', () => {
  const svg = speedSvg({ t: [0, 1, 2], ratio: [[0, 1, 0], [0, 0.5, 0]] }, ['a', 'b']);
  assert.equal((svg.match(/<polyline/g) || []).length, 2);
  assert.ok(svg.includes('>a</text>') && svg.includes('>b</text>'));
  assert.ok(!speedSvg({ t: [0, 1], ratio: [[0, 0]] }, []).includes('NaN'));
});
