import { test } from 'node:test';
import assert from 'node:assert/strict';
import { base64ToBytes, decodeTyped, parseReportData, parseReportText, ReportDataError } from '../../src/data.js';
import { makeDoc } from './fixture.mjs';

test('a valid document parses into typed arrays and placements', () => {
  const d = parseReportData(makeDoc());
  assert.equal(d.kind, 'solution');
  assert.equal(d.environment.length, 1);
  assert.ok(d.environment[0].vertices instanceof Float32Array);
  assert.equal(d.environment[0].vertices.length, 24);
  assert.ok(d.environment[0].indices instanceof Uint32Array);
  assert.deepEqual(Array.from(d.environment[0].indices.slice(0, 3)), [0, 2, 1]);
  assert.equal(d.placements.length, 2);
  assert.equal(d.placements[1].duration, 4);
  assert.deepEqual(d.placements[0].rootQuaternion, [0, 0, 0, 1]);
  assert.deepEqual(d.robot.jointNames, ['j1', 'j2']);
  assert.equal(d.charts.fig7.std, null);
  assert.equal(d.charts.run, null);
});

test('JSON text with escaped < parses (the C++ side writes \\u003c)', () => {
  const text = JSON.stringify(makeDoc()).replace(/</g, '\\u003c');
  assert.ok(!text.includes('<'));
  const d = parseReportText(text);
  assert.match(d.robot.urdf, /^<robot name="two_link">/);
});

test('wrong format or version is rejected naming the key', () => {
  const doc = makeDoc();
  doc.format = 'placecover-solution';
  assert.throws(() => parseReportData(doc), (e) => e instanceof ReportDataError && /format/.test(e.message));
  const v = makeDoc();
  v.version = 2;
  assert.throws(() => parseReportData(v), /version: expected 1, got 2/);
});

test('malformed JSON gives a ReportDataError', () => {
  assert.throws(() => parseReportText('{"format":'), (e) => e instanceof ReportDataError && /malformed JSON/.test(e.message));
});

test('missing keys and inconsistent lengths are named', () => {
  const a = makeDoc();
  delete a.placements[1].focus_times;
  assert.throws(() => parseReportData(a), /placements\[1\]\.focus_times: missing/);
  const b = makeDoc();
  b.targets.cover.pop();
  assert.throws(() => parseReportData(b), /targets: expected 4 positions/);
  const c = makeDoc();
  c.placements[0].waypoints[1] = [0.5];
  assert.throws(() => parseReportData(c), /placements\[0\]\.waypoints\[1\]: expected 2 joint values, got 1/);
  const d = makeDoc();
  d.placements[0].times = [0, 3, 2];
  assert.throws(() => parseReportData(d), /times must not decrease/);
  const e = makeDoc();
  e.targets.cover[0] = 7;
  assert.throws(() => parseReportData(e), /targets\.cover\[0\]: no partial solution 7/);
  const f = makeDoc();
  f.candidates.reach = [1, 2];
  assert.throws(() => parseReportData(f), /candidates\.reach: expected 3 values/);
});

test('mesh arrays are checked against their counts and vertex range', () => {
  const a = makeDoc();
  a.environment[0].vertex_count = 9;
  assert.throws(() => parseReportData(a), /environment\[0\]\.vertices: expected 27 values, got 24/);
  const b = makeDoc();
  b.environment[0].vertex_count = 8;
  b.environment[0].vertices = Buffer.from(new Float32Array(24).buffer).toString('base64');
  b.environment[0].indices = Buffer.from(new Uint32Array(36).fill(8).buffer).toString('base64');
  assert.throws(() => parseReportData(b), /vertex index out of range/);
});

test('evaluation charts keep the band and the single run series', () => {
  const doc = makeDoc();
  doc.kind = 'evaluation';
  doc.evaluation = { runs: 3, metrics: { coverage: { mean: 0.9, std: 0.05 } }, solution: 'run_000/solution.json' };
  doc.charts = { fig7: { k: [1, 2], mean: [0.4, 0.9], std: [0.1, 0.05], runs: 3 }, fig8: { points: [[1, 0.4], [2, 0.9], [1.5, 0.5]], runs: 3 }, run: doc.charts };
  const d = parseReportData(doc);
  assert.deepEqual(d.charts.fig7.std, [0.1, 0.05]);
  assert.equal(d.charts.fig8.runs, 3);
  assert.deepEqual(d.charts.run.fig7.mean, [0.5, 1]);
  doc.charts.fig7.std = [0.1];
  assert.throws(() => parseReportData(doc), /charts\.fig7: k, mean and std differ in length/);
});

test('base64 helpers decode little-endian typed arrays', () => {
  assert.deepEqual(Array.from(base64ToBytes('AQID')), [1, 2, 3]);
  const f = decodeTyped(Buffer.from(new Float32Array([1.5, -2]).buffer).toString('base64'), Float32Array, 2, 'x');
  assert.deepEqual(Array.from(f), [1.5, -2]);
  assert.throws(() => decodeTyped('AQID', Float32Array, 1, 'x'), /multiple of 4/);
});

test('the speed chart data is optional and checked per joint', () => {
  const a = makeDoc();
  assert.equal(parseReportData(a).placements[0].speed, null);
  a.placements[0].speed = { t: [0, 1, 2], ratio: [[0, 1, 0], [0, 0.5, 0]] };
  assert.deepEqual(parseReportData(a).placements[0].speed.ratio[1], [0, 0.5, 0]);
  a.placements[0].speed.ratio[1].pop();
  assert.throws(() => parseReportData(a), /placements\[0\]\.speed\.ratio\[1\]: expected one value per time/);
});

test('the mission block is optional and checked', async () => {
  const { makeMissionDoc } = await import('./fixture.mjs');
  assert.equal(parseReportData(makeDoc()).mission, null);
  const d = parseReportData(makeMissionDoc());
  assert.deepEqual(d.mission.order, [1, 0]);
  assert.equal(d.mission.legs.length, 2);
  assert.equal(d.mission.legs[0].from, -1);
  assert.equal(d.mission.total, 23);
  const a = makeMissionDoc();
  a.mission.order = [2, 0];
  assert.throws(() => parseReportData(a), /mission\.order\[0\]: no partial solution 2/);
  const b = makeMissionDoc();
  b.mission.legs[1].times = [0];
  assert.throws(() => parseReportData(b), /mission\.legs\[1\]\.times: expected one time per path pose/);
  const c = makeMissionDoc();
  c.mission.legs[0].to = 5;
  assert.throws(() => parseReportData(c), /mission\.legs\[0\]\.to: no partial solution 5/);
});
