// Browser test of report.html files: Debian's chromium (headless, software WebGL) opens each
// report from file://, and the test checks that there are no console errors or outside requests,
// that the 3D view shows the scene (pixel statistics), that playback moves the robot, and that
// the view reacts to the mouse and to the layer toggles.
//   PLACECOVER_REPORTS=a/report.html,b/report.html node --test test/browser.test.mjs
// PLACECOVER_SCREENSHOT_DIR=DIR also saves DIR/<report folder>.png (used for docs/).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { BACKGROUND, placementColor } from '../src/colors.js';
import { CHROMIUM, launch } from './chromium.mjs';
import { decodePng } from './png.mjs';
import { pixelDiff, pixelStats } from './pixels.mjs';

const reports = (process.env.PLACECOVER_REPORTS || '').split(',').filter(Boolean);
const shotDir = process.env.PLACECOVER_SCREENSHOT_DIR;
const to255 = (rgb) => rgb.map((c) => Math.round(255 * c));

async function settle(page) {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

async function shot(page) {
  return decodePng(await page.locator('.view canvas').screenshot());
}

test('reports to test are named and chromium is installed', () => {
  assert.ok(reports.length > 0, 'set PLACECOVER_REPORTS to a comma-separated list of report.html files');
  assert.ok(existsSync(CHROMIUM), `${CHROMIUM} is missing: run scripts/setup.sh (installs Debian's chromium)`);
});

for (const file of reports) {
  const name = path.basename(path.dirname(path.resolve(file)));
  test(`report ${name} opens offline, shows the scene and plays back`, async () => {
    assert.ok(existsSync(file), `${file} does not exist`);
    const browser = await launch();
    try {
      const page = await browser.context.newPage();
      const errors = [];
      const outside = [];
      page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
      page.on('pageerror', (e) => errors.push(e.message));
      page.on('request', (r) => { if (!/^(file|data|blob):/.test(r.url())) outside.push(r.url()); });
      const started = Date.now();
      await page.goto(pathToFileURL(path.resolve(file)).href);
      await page.waitForFunction(() => window.placecoverReport && (window.placecoverReport.ready || window.placecoverReport.error), null, { timeout: 90000 });
      await settle(page);
      const loadMs = Date.now() - started;
      const info = await page.evaluate(() => {
        const api = window.placecoverReport;
        if (api.error) return { error: api.error };
        const d = api.data;
        const cam = api.viewer.camera.position;
        const used = [...new Set(d.targets.cover.filter((c) => c >= 0))];
        // The placement whose robot stands nearest the camera (so its motion is in view).
        let best = 0, bestDist = Infinity;
        d.placements.forEach((p, i) => {
          const dist = Math.hypot(p.rootPosition[0] - cam.x, p.rootPosition[1] - cam.y, p.rootPosition[2] - cam.z);
          if (p.duration > 0 && dist < bestDist) { best = i; bestDist = dist; }
        });
        return { error: null, placements: d.placements.length, targets: d.targets.count, candidates: d.candidates.count,
          used, nearest: best, warnings: api.warnings.slice(), layers: api.layerNames() };
      });
      assert.equal(info.error, null, `viewer error: ${info.error}`);
      assert.deepEqual(info.warnings, [], 'robot meshes all embedded');
      assert.ok(info.placements > 0 && info.targets > 0 && info.candidates > 0, JSON.stringify(info));
      for (const l of ['environment', 'targets', 'candidates', 'labels', 'guards', 'trajectories', 'robot', 'robots']) {
        assert.ok(info.layers.includes(l), `layer ${l}`);
      }

      // The scene, not only the background; candidates hidden so yellow means guards.
      const full = await shot(page);
      const fullStats = pixelStats(full, { background: to255(BACKGROUND) });
      assert.ok(fullStats.background < 0.97 * fullStats.total, `mostly background: ${JSON.stringify(fullStats)}`);
      assert.ok(fullStats.distinct > 150, `few colours: ${JSON.stringify(fullStats)}`);
      // The swept coverage map (reports planned from target surfaces have one): drawn, and
      // hidden for the colour checks below (its cells could match placement colours).
      if (info.layers.includes('coverage')) {
        const cov = await page.evaluate(() => {
          const m = window.placecoverReport.data.coverageMap;
          return { cells: m.hits.length, reached: m.hits.filter((h) => h > 0).length, visible: window.placecoverReport.viewer.layers.coverage.visible };
        });
        assert.ok(cov.cells > 100 && cov.reached > 0 && cov.visible, `coverage map: ${JSON.stringify(cov)}`);
        await page.evaluate(() => window.placecoverReport.setLayer('coverage', false));
        await settle(page);
        const noMap = await shot(page);
        assert.ok(pixelDiff(full, noMap) > 200, 'the coverage map colours the target surfaces');
      }
      await page.evaluate(() => window.placecoverReport.setLayer('candidates', false));
      await settle(page);
      const palette = info.used.map((i) => to255(placementColor(i)));
      const s = pixelStats(await shot(page), { background: to255(BACKGROUND), palette });
      assert.ok(s.magenta > 50, `trajectory magenta pixels: ${JSON.stringify(s)}`);
      assert.ok(s.yellow > 20, `guard yellow pixels: ${JSON.stringify(s)}`);
      assert.ok(s.palette > 30, `target point colours: ${JSON.stringify(s)}`);
      await page.evaluate(() => window.placecoverReport.setLayer('targets', false));
      await settle(page);
      const noTargets = pixelStats(await shot(page), { background: to255(BACKGROUND), palette });
      assert.ok(noTargets.palette < 0.8 * s.palette, `hiding targets removes their colours: ${s.palette} -> ${noTargets.palette}`);
      await page.evaluate(() => { window.placecoverReport.setLayer('targets', true); window.placecoverReport.setLayer('candidates', true); window.placecoverReport.setLayer('coverage', true); });

      // Playback: two times of one trajectory give different pictures; the joints move.
      const duration = await page.evaluate((i) => { window.placecoverReport.select(i); return window.placecoverReport.getDuration(); }, info.nearest);
      assert.ok(duration > 0, 'the selected trajectory has a duration');
      const q0 = await page.evaluate(() => { window.placecoverReport.setTime(0); return Object.values(window.placecoverReport.viewer.active.joints).map((j) => j.jointValue[0] ?? 0); });
      await settle(page);
      const a = await shot(page);
      const q1 = await page.evaluate((t) => { window.placecoverReport.setTime(t); return Object.values(window.placecoverReport.viewer.active.joints).map((j) => j.jointValue[0] ?? 0); }, 0.5 * duration);
      await settle(page);
      const b = await shot(page);
      assert.notDeepEqual(q0, q1, 'joint values change along the trajectory');
      const moved = pixelDiff(a, b);
      assert.ok(moved > 100, `playback changes the picture (${moved} pixels differ)`);
      if (shotDir) {
        mkdirSync(shotDir, { recursive: true });
        writeFileSync(path.join(shotDir, `${name}.png`), await page.screenshot());
      }
      const playing = await page.evaluate(async () => {
        const api = window.placecoverReport;
        api.setTime(0);
        api.play();
        await new Promise((r) => setTimeout(r, 600));
        api.pause();
        return api.viewer.playback.time;
      });
      assert.ok(playing > 0, 'play advances the time');

      // The mission (every planned report but the hand-written mesh_arm fixture has one): its
      // legs are in the data, drawn on the floor, and the whole-mission playback drives the base.
      const mission = await page.evaluate(() => {
        const d = window.placecoverReport.data;
        if (!d.mission) return null;
        return { legs: d.mission.legs.map((l) => ({ from: l.from, to: l.to, poses: l.path.length / 3, time: l.time })),
          order: d.mission.order, total: d.mission.total, complete: d.mission.complete };
      });
      if (name !== 'mesh_arm') {
        assert.ok(mission, 'the report has the mission');
        assert.equal(mission.order.length, info.placements, 'every placement in the order');
        assert.ok(mission.legs.length >= info.placements - 1, `legs: ${JSON.stringify(mission.legs)}`);
        assert.ok(mission.legs.every((l) => l.time === null || l.poses >= 2), 'every found leg has a path');
        assert.ok(info.layers.includes('legs'), 'layer legs');
      }
      if (mission && mission.legs.some((l) => l.time > 0)) {
        await page.evaluate(() => window.placecoverReport.setLayer('legs', false));
        await settle(page);
        const noLegs = await shot(page);
        await page.evaluate(() => window.placecoverReport.setLayer('legs', true));
        await settle(page);
        assert.ok(pixelDiff(noLegs, await shot(page)) > 20, 'the legs are drawn');
        const run = await page.evaluate(() => {
          const api = window.placecoverReport;
          if (!api.selectMission()) return null;
          const tl = api.missionTimeline();
          const seg = tl.segments.find((s) => s.kind === 'leg' && s.duration > 0);
          const root = () => api.viewer.active.position.toArray();
          api.setTime(seg.t0);
          const a = root();
          api.setTime(seg.t0 + 0.5 * seg.duration);
          const mid = root();
          api.setTime(seg.t0 + seg.duration);
          const b = root();
          api.setTime(seg.t0 + 0.5 * seg.duration);
          return { duration: api.getDuration(), total: tl.duration, a, mid, b, kind: seg.kind };
        });
        assert.ok(run, 'the whole-mission playback is there');
        if (mission.complete) assert.ok(Math.abs(run.duration - mission.total) <= 1e-3 * mission.total + 1e-3, `mission ${run.duration} s vs ${mission.total} s`);
        const dist = (p, q) => Math.hypot(p[0] - q[0], p[1] - q[1]);
        assert.ok(dist(run.a, run.b) > 1e-3 && dist(run.mid, run.a) > 1e-4 && dist(run.mid, run.b) > 1e-4,
          `the base drives along the leg: ${JSON.stringify(run)}`);
        await settle(page);
        const midShot = await shot(page);
        await page.evaluate(() => { window.placecoverReport.setTime(0); });
        await settle(page);
        assert.ok(pixelDiff(midShot, await shot(page)) > 50, 'the mission playback changes the picture');
      }

      // Interactive: a mouse drag orbits the camera; a frame renders quickly even in software.
      const box = await page.locator('.view canvas').boundingBox();
      const before = await shot(page);
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 30, { steps: 5 });
      await page.mouse.up();
      await settle(page);
      assert.ok(pixelDiff(before, await shot(page)) > 1000, 'dragging rotates the view');
      const frameMs = await page.evaluate(() => { const t = performance.now(); window.placecoverReport.render(); return performance.now() - t; });
      assert.ok(frameMs < 2000, `a frame takes ${frameMs} ms`);

      assert.deepEqual(errors, [], 'no console errors');
      assert.deepEqual(outside, [], 'no requests outside the file');
      console.log(`# ${name}: ${info.placements} placements, ${info.targets} targets, ${info.candidates} candidates; ` +
        `loaded in ${loadMs} ms, frame ${frameMs.toFixed(0)} ms, playback diff ${moved} px; pixels ${JSON.stringify(s)}`);
    } finally {
      await browser.close();
    }
  });
}
