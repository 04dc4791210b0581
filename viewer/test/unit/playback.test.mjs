import { test } from 'node:test';
import assert from 'node:assert/strict';
import { autoSpeed, interpolatePath, interpolateRow, Playback, segmentAt } from '../../src/playback.js';

test('segmentAt clamps and finds the segment', () => {
  const t = [0, 1, 1, 3];
  assert.deepEqual(segmentAt(t, -1), { i: 0, f: 0 });
  assert.deepEqual(segmentAt(t, 0.5), { i: 0, f: 0.5 });
  assert.deepEqual(segmentAt(t, 2), { i: 2, f: 0.5 });  // zero-length segment 1..1 skipped
  assert.deepEqual(segmentAt(t, 5), { i: 3, f: 0 });
  assert.deepEqual(segmentAt([], 1), { i: 0, f: 0 });
  assert.deepEqual(segmentAt([0], 1), { i: 0, f: 0 });
});

test('interpolateRow is linear between waypoints', () => {
  const rows = [[0, 0], [1, -2], [1, 2]];
  const times = [0, 2, 4];
  assert.deepEqual(interpolateRow(rows, times, 1), [0.5, -1]);
  assert.deepEqual(interpolateRow(rows, times, 3), [1, 0]);
  assert.deepEqual(interpolateRow(rows, times, 10), [1, 2]);
});

test('interpolatePath returns the point and the travelled vertex count', () => {
  const path = [0, 0, 0, 1, 0, 0, 1, 1, 0];
  const r = interpolatePath(path, [0, 1, 2], 1.5);
  assert.deepEqual(r.point, [1, 0.5, 0]);
  assert.equal(r.count, 2);
});

test('Playback advances with its speed, loops and seeks within the duration', () => {
  const p = new Playback();
  p.reset(60);
  assert.equal(p.speed, autoSpeed(60));
  assert.equal(p.speed, 5);
  assert.equal(p.advance(1), false);  // paused
  p.playing = true;
  assert.equal(p.advance(1), true);
  assert.equal(p.time, 5);
  p.advance(12);
  assert.equal(p.time, 5);  // 65 wraps to 5
  p.setFactor(2);
  assert.equal(p.speed, 10);
  assert.equal(p.seek(100), 60);
  assert.equal(p.seek(-3), 0);
  assert.equal(autoSpeed(3), 1);
  assert.equal(autoSpeed(0), 1);
});

test('the mission timeline drives each leg, sets up, then plays the arm', async () => {
  const { parseReportData } = await import('../../src/data.js');
  const { makeMissionDoc } = await import('./fixture.mjs');
  const { legPoseAt, missionSegmentAt, missionTimeline } = await import('../../src/playback.js');
  const d = parseReportData(makeMissionDoc());
  const tl = missionTimeline(d.mission, d.placements);
  assert.deepEqual(tl.segments.map((s) => [s.kind, s.placement, s.t0, s.duration]),
    [['leg', 1, 0, 3], ['setup', 1, 3, 5], ['arm', 1, 8, 4], ['leg', 0, 12, 2], ['setup', 0, 14, 5], ['arm', 0, 19, 4]]);
  assert.equal(tl.duration, 23);  // = total_time_s
  const at = missionSegmentAt(tl, 13);
  assert.equal(at.segment.kind, 'leg');
  assert.equal(at.local, 1);
  assert.equal(missionSegmentAt(tl, 99).segment.kind, 'arm');
  assert.deepEqual(legPoseAt(d.mission.legs[0], 0.75), [-0.5, -1, 0]);
  const half = legPoseAt(d.mission.legs[1], 1);
  assert.ok(Math.abs(half[0] - 0.5) < 1e-12 && Math.abs(half[2] - Math.PI / 2) < 1e-12);
});
