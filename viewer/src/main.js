// Entry point of the report page: reads the embedded data, builds the 3D view and the panel,
// and exposes window.placecoverReport for scripting and the browser tests.
import { parseReportText } from './data.js';
import { buildPanel } from './panel.js';
import { MISSION, Viewer } from './viewer.js';
import css from './style.css';

function showError(root, message) {
  const box = document.createElement('pre');
  box.className = 'placecover-error';
  box.textContent = message;
  root.replaceChildren(box);
}

function start() {
  const style = document.createElement('style');
  style.textContent = css;
  document.head.appendChild(style);
  const root = document.getElementById('placecover-app') ?? document.body;
  const api = { ready: false, error: null };
  window.placecoverReport = api;
  let data;
  try {
    data = parseReportText(document.getElementById('placecover-data')?.textContent ?? '');
  } catch (e) {
    api.error = e.message;
    showError(root, e.message);
    console.error(e.message);
    return;
  }
  const view = document.createElement('div');
  view.className = 'view';
  const panel = document.createElement('aside');
  panel.className = 'panel';
  root.replaceChildren(view, panel);
  const viewer = new Viewer(view, data);
  buildPanel(panel, data, viewer);
  Object.assign(api, {
    data,
    viewer,
    /** Selects partial solution i (0-based). */
    select: (i) => { viewer.select(i); viewer.renderNow(); },
    /** Puts the selected robot at trajectory time t (s); returns the clamped time. */
    setTime: (t) => { const time = viewer.setTime(t); viewer.renderNow(); return time; },
    getDuration: () => viewer.playback.duration,
    /** Selects the whole-mission playback (legs, setup, arm); false without a mission. */
    selectMission: () => { viewer.select(MISSION); viewer.renderNow(); return viewer.missionMode; },
    /** The mission timeline {segments, duration}, or null. */
    missionTimeline: () => viewer.timeline,
    play: () => { viewer.playback.playing = true; viewer.emit(); },
    pause: () => { viewer.playback.playing = false; viewer.emit(); },
    setLayer: (name, visible) => { const ok = viewer.setLayer(name, visible); viewer.renderNow(); return ok; },
    layerNames: () => Object.keys(viewer.layers).filter((k) => viewer.layers[k]?.isObject3D),
    render: () => viewer.renderNow(),
    warnings: viewer.factory.warnings,
    ready: true,
  });
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
else start();
