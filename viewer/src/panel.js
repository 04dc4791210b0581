// The side panel: summary, layer toggles, playback controls, Tables I/II and the charts.
import { fig7Svg, fig8Svg, speedSvg } from './charts.js';
import { placementColor, toHex } from './colors.js';
import { LAYERS, MISSION } from './viewer.js';

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}

const f = (v, d = 2) => (typeof v === 'number' && Number.isFinite(v) ? v.toFixed(d) : '–');

function table(head, rows, cls = '') {
  return el('table', { class: cls },
    el('thead', {}, el('tr', {}, ...head.map((h) => el('th', {}, h)))),
    el('tbody', {}, ...rows));
}

function section(title, ...content) {
  return el('section', {}, el('h2', {}, title), ...content);
}

/** Table I: one row per partial solution (click selects it), plus the totals. */
function placementTable(data, viewer) {
  const rows = data.placements.map((p) => {
    const t = p.runtime.guard_sampling + p.runtime.trajectory_planning + p.runtime.tsp;
    const swatch = el('span', { class: 'swatch' });
    swatch.style.background = toHex(placementColor(p.index));
    const tr = el('tr', { 'data-index': p.index, onclick: () => viewer.select(p.index) },
      el('td', {}, swatch, String(p.index + 1)),
      el('td', {}, `${f(p.pose.x, 1)}, ${f(p.pose.y, 1)}, ${f((p.pose.yaw * 180) / Math.PI, 0)}°`), el('td', {}, p.guardCount),
      el('td', {}, p.coveredNew), el('td', {}, f(100 * p.coverageAfter, 1)),
      el('td', {}, f(p.pathLength)), el('td', {}, f(t)), el('td', {}, f(p.executionTime)));
    return tr;
  });
  const m = data.metrics;
  rows.push(el('tr', { class: 'total' }, el('td', {}, 'total'), el('td', {}, ''),
    el('td', {}, m.guards), el('td', {}, m.covered_points), el('td', {}, f(100 * m.coverage, 1)),
    el('td', {}, f(m.path_length_m)), el('td', {}, f(m.runtime_s.total)), el('td', {}, f(m.execution_time_s))));
  return table(['#', 'x, y [m], yaw', 'guards', 'points', 'cov. %', 'path m', 'time s', 'exec. s'], rows, 'placements');
}

/** Table II: runtime per phase, and the execution time of the timed trajectories (total row). */
function runtimeTable(rt, execution) {
  const phases = [['reachability', 'reachability'], ['verification', 'verification (IK checks)'], ['guard_sampling', 'guard sampling'],
    ['trajectory_planning', 'trajectory planning'], ['tsp', 'TSP'], ['total', 'total (planning)'],
    ['timing', 'trajectory timing'], ['map_load_or_build', 'map load / build'], ['setup', 'set-up']];
  const outside = new Set(['total', 'timing', 'map_load_or_build', 'setup']);
  const rows = phases.filter(([k]) => k in rt).map(([k, label]) => el('tr', k === 'total' ? { class: 'total' } : {},
    el('td', {}, label), el('td', {}, f(rt[k], 3)), el('td', {}, outside.has(k) || !(rt.total > 0) ? '' : f((100 * rt[k]) / rt.total, 1)),
    el('td', {}, k === 'total' ? f(execution, 2) : '')));
  return table(['phase', 'time [s]', 'share [%]', 'execution [s]'], rows, 'runtime');
}

/** The mission: order, and setup, base travel, arm and total time. */
function missionSection(m, viewer) {
  const ok = m.legs.filter((l) => l.time !== null).length;
  const rows = [['setup', m.setup, `${f(m.setupPerPlacement, 1)} s × ${m.order.length} placements`],
    ['base travel', m.travel, `${ok} of ${m.legs.length} legs${m.complete ? '' : ' (some not found)'}` +
      (m.travelLowerBound !== null ? `, bound ≥ ${f(m.travelLowerBound, 1)} s` : '')],
    ['arm', m.arm, 'timed trajectories'], ['total', m.total, '']].map(([k, v, note], i) =>
    el('tr', i === 3 ? { class: 'total' } : {}, el('td', {}, k), el('td', {}, f(v, 1)), el('td', {}, note)));
  const play = el('button', { id: 'play-mission', onclick: () => {
    viewer.select(MISSION);
    viewer.playback.playing = true;
    viewer.lastFrame = performance.now();
    viewer.emit();
  } }, 'play the mission');
  return [el('p', { class: 'meta' }, `objective ${m.objective} · base ${m.motion} · order ${m.order.map((k) => `#${k + 1}`).join(' → ')}`),
    table(['time', '[s]', ''], rows, 'mission'), el('div', { class: 'playback' }, el('div', { class: 'row' }, play))];
}

function evaluationTable(ev) {
  const rows = Object.entries(ev.metrics).map(([k, v]) => el('tr', {}, el('td', {}, k.replace(/_/g, ' ')),
    el('td', {}, f(v.mean, 3)), el('td', {}, f(v.std, 3))));
  return table(['metric', 'mean', 'std'], rows, 'evaluation');
}

function layerToggles(viewer) {
  return el('div', { class: 'layers' }, ...LAYERS.map(([name, label]) => {
    const box = el('input', { type: 'checkbox', 'data-layer': name, onchange: (e) => viewer.setLayer(name, e.target.checked) });
    box.checked = viewer.layers[name] ? viewer.layers[name].visible !== false : false;
    return el('label', {}, box, ' ', label);
  }));
}

function playbackControls(viewer, data) {
  const options = data.placements.map((p) => el('option', { value: p.index }, `#${p.index + 1}: ${p.guardCount} guards, ${p.coveredNew} points`));
  if (viewer.timeline) options.push(el('option', { value: MISSION }, `whole mission: legs, setup, arm (${f(viewer.timeline.duration, 0)} s)`));
  const select = el('select', { id: 'placement-select', onchange: (e) => viewer.select(Number(e.target.value)) }, ...options);
  const play = el('button', { id: 'play', onclick: () => {
    viewer.playback.playing = !viewer.playback.playing;
    viewer.lastFrame = performance.now();
    viewer.emit();
  } }, 'play');
  const scrub = el('input', { id: 'scrub', type: 'range', min: 0, max: 1000, value: 0, oninput: (e) => {
    viewer.playback.playing = false;
    viewer.setTime((Number(e.target.value) / 1000) * viewer.playback.duration);
  } });
  const speed = el('select', { id: 'speed', onchange: (e) => viewer.playback.setFactor(Number(e.target.value)) },
    ...[0.25, 0.5, 1, 2, 4].map((s) => el('option', s === 1 ? { value: s, selected: '' } : { value: s }, `${s}×`)));
  const time = el('span', { class: 'time' });
  viewer.onChange((v) => {
    const pb = v.playback;
    play.textContent = pb.playing ? 'pause' : 'play';
    if (document.activeElement !== scrub) scrub.value = pb.duration > 0 ? Math.round((1000 * pb.time) / pb.duration) : 0;
    const seg = v.missionMode ? v.segment : null;
    const what = !seg ? '' : seg.kind === 'leg' ? ` · base leg to ${seg.placement >= 0 ? `#${seg.placement + 1}` : 'the start'}`
      : ` · ${seg.kind === 'setup' ? 'setup' : 'arm'} at #${seg.placement + 1}`;
    time.textContent = `${f(pb.time, 1)} / ${f(pb.duration, 1)} s${what}`;
    if (v.missionMode) select.value = MISSION;
    else if (Number(select.value) !== v.selected && v.selected >= 0) select.value = v.selected;
    document.querySelectorAll('table.placements tr[data-index]').forEach((tr) =>
      tr.classList.toggle('selected', Number(tr.dataset.index) === v.selected));
  });
  const controls = el('div', { class: 'playback' }, select, el('div', { class: 'row' }, play, scrub), el('div', { class: 'row' }, time, ' speed ', speed));
  return controls;
}

/** Fills the panel element. */
export function buildPanel(panel, data, viewer) {
  const m = data.metrics;
  const ev = data.evaluation;
  const title = el('h1', {}, `placecover: ${data.scenario.name}`);
  const meta = el('p', { class: 'meta' }, `robot ${data.robot.name} · seed ${data.scenario.seed} · ${data.kind === 'evaluation' ? `evaluation of ${ev.runs} runs (3D view: ${ev.solution})` : 'single run'}`);
  const summary = el('div', { class: 'summary' }, ...[
    ['coverage', `${f(100 * m.coverage, 1)} %`],
    ['partial solutions', m.optimum_placements != null ? `${m.partial_solutions} (optimum ${m.optimum_placements})`
      : m.lower_bound != null ? `${m.partial_solutions} (bound ≥ ${m.lower_bound})` : m.partial_solutions], ['guards', m.guards],
    ['path length', `${f(m.path_length_m, 1)} m`], ['runtime', `${f(m.runtime_s.total, 2)} s`],
    ['targets', `${m.covered_points} / ${m.target_points}`],
    ...(data.coverageMap && data.coverageMap.swept !== null ? [['swept area', `${f(100 * data.coverageMap.swept, 1)} %`],
      ['overlap', `${f(100 * data.coverageMap.overlap, 1)} %`]] : [])].map(([k, v]) => el('div', {}, el('b', {}, String(v)), el('span', {}, k))));
  const speed = el('div', { class: 'charts speed' });
  let shown = null;
  viewer.onChange((v) => {
    if (v.selected === shown) return;
    shown = v.selected;
    const p = data.placements[v.selected];
    speed.innerHTML = p && p.speed ? speedSvg(p.speed, data.jointNames ?? [], `Joint speed / limit, #${p.index + 1}`)
      : '<p class="legend">No timed trajectory in this solution.</p>';
  });
  const charts = el('div', { class: 'charts' });
  charts.innerHTML = fig7Svg(data.charts.fig7, data.charts.run ? data.charts.run.fig7 : null) + fig8Svg(data.charts.fig8);
  panel.append(title, meta, summary,
    section('Layers', layerToggles(viewer)),
    section('Playback', playbackControls(viewer, data)),
    section('Partial solutions (Table I)', placementTable(data, viewer)),
    ...(data.mission ? [section('Mission (base legs between the placements)', ...missionSection(data.mission, viewer))] : []),
    section('Runtime per phase (Table II)', runtimeTable(m.runtime_s, m.execution_time_s)),
    ...(ev ? [section(`Mean ± std over ${ev.runs} runs`, evaluationTable(ev))] : []),
    section('Charts (Figs. 7 and 8)', charts),
    section('Joint speed of the selected partial solution', speed),
    el('p', { class: 'legend' }, 'Target points: colour of the partial solution that covers them, grey uncovered. ' +
      'Candidate poses: arrows, blue (few) to red (many initially reachable points). Guards: yellow boxes. ' +
      'Tool-focus trajectories: magenta.' + (data.coverageMap ? ` Swept coverage map (footprint ${data.coverageMap.footprint}, ` +
      `${f(100 * data.coverageMap.width, 0)} cm wide): cells on the target surfaces red where no footprint reaches, green once, blue twice or more.` : '') +
      (data.placements.some((p) => p.processPaths.length) ? ' Raster passes: orange lines, the tool focus along each process segment.' : '') +
      (data.mission ? ' Base legs: teal lines on the floor, teal numbers the visiting order.' : '')));
  viewer.emit();
}
