// Parsing and validation of the data document the C++ `report` command embeds (docs/report.md).
// Pure functions (no three.js, no DOM) so that node's test runner can check them.

export const FORMAT = 'placecover-report';
export const VERSION = 1;

/** Error thrown for a document the viewer cannot show; the message names the key. */
export class ReportDataError extends Error {}

function fail(path, what) {
  throw new ReportDataError(`report data: ${path}: ${what}`);
}

function need(obj, key, path) {
  if (obj === null || typeof obj !== 'object' || !(key in obj)) fail(path ? `${path}.${key}` : key, 'missing');
  return obj[key];
}

function numberArray(value, path, multipleOf = 1) {
  if (!Array.isArray(value)) fail(path, 'expected an array');
  for (let i = 0; i < value.length; ++i) {
    if (typeof value[i] !== 'number' || !Number.isFinite(value[i])) fail(`${path}[${i}]`, 'expected a finite number');
  }
  if (value.length % multipleOf !== 0) fail(path, `length ${value.length} is not a multiple of ${multipleOf}`);
  return value;
}

/** Decodes standard base64 into bytes (atob exists in browsers and in node >= 16). */
export function base64ToBytes(text) {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

/** Decodes a base64 little-endian array of 32-bit floats or unsigned ints. */
export function decodeTyped(text, Type, expected, path) {
  const bytes = base64ToBytes(text);
  if (bytes.length % 4 !== 0) fail(path, 'byte length is not a multiple of 4');
  const out = new Type(bytes.buffer, bytes.byteOffset, bytes.length / 4);
  if (expected !== undefined && out.length !== expected) fail(path, `expected ${expected} values, got ${out.length}`);
  return out;
}

function parseMesh(m, path) {
  const vertexCount = need(m, 'vertex_count', path);
  const triangleCount = need(m, 'triangle_count', path);
  const vertices = decodeTyped(need(m, 'vertices', path), Float32Array, 3 * vertexCount, `${path}.vertices`);
  const indices = decodeTyped(need(m, 'indices', path), Uint32Array, 3 * triangleCount, `${path}.indices`);
  for (let i = 0; i < indices.length; ++i) {
    if (indices[i] >= vertexCount) fail(`${path}.indices[${i}]`, 'vertex index out of range');
  }
  return { name: String(m.name ?? ''), vertices, indices };
}

function parsePlacement(p, i, dofs) {
  const path = `placements[${i}]`;
  const waypoints = need(p, 'waypoints', path);
  const times = numberArray(need(p, 'times', path), `${path}.times`);
  if (!Array.isArray(waypoints) || waypoints.length !== times.length) fail(`${path}.waypoints`, 'expected one row per time');
  waypoints.forEach((row, k) => {
    numberArray(row, `${path}.waypoints[${k}]`);
    if (row.length !== dofs) fail(`${path}.waypoints[${k}]`, `expected ${dofs} joint values, got ${row.length}`);
  });
  for (let k = 1; k < times.length; ++k) {
    if (times[k] < times[k - 1]) fail(`${path}.times[${k}]`, 'times must not decrease');
  }
  const focusPath = numberArray(need(p, 'focus_path', path), `${path}.focus_path`, 3);
  const focusTimes = numberArray(need(p, 'focus_times', path), `${path}.focus_times`);
  if (focusTimes.length * 3 !== focusPath.length) fail(`${path}.focus_times`, 'expected one time per path vertex');
  const root = need(p, 'root', path);
  return {
    index: i,
    poseIndex: need(p, 'pose_index', path),
    pose: need(p, 'pose', path),
    rootPosition: numberArray(need(root, 'position', `${path}.root`), `${path}.root.position`),
    rootQuaternion: numberArray(need(root, 'quaternion_xyzw', `${path}.root`), `${path}.root.quaternion_xyzw`),
    guards: numberArray(need(p, 'guards', path), `${path}.guards`, 3),
    guardCount: need(p, 'guard_count', path),
    waypoints,
    times,
    duration: times.length ? times[times.length - 1] : 0,
    focusPath,
    focusTimes,
    reachable: need(p, 'reachable_points', path),
    coveredPoints: need(p, 'covered_points', path),
    coveredNew: need(p, 'covered_new', path),
    coveredTotal: need(p, 'covered_total', path),
    coverageAfter: need(p, 'coverage_after', path),
    pathLength: need(p, 'path_length_m', path),
    elapsed: need(p, 'elapsed_s', path),
    runtime: need(p, 'runtime_s', path),
    executionTime: typeof p.execution_time_s === 'number' ? p.execution_time_s : null,
    processPaths: p.process_paths == null ? []
      : (Array.isArray(p.process_paths) ? p.process_paths : fail(`${path}.process_paths`, 'expected an array'))
        .map((seg, k) => numberArray(seg, `${path}.process_paths[${k}]`, 3)),
    speed: parseSpeed(p.speed, `${path}.speed`),
  };
}

function parseSpeed(s, path) {
  if (s === undefined || s === null) return null;
  const t = numberArray(need(s, 't', path), `${path}.t`);
  const ratio = need(s, 'ratio', path);
  if (!Array.isArray(ratio)) fail(`${path}.ratio`, 'expected one array per joint');
  ratio.forEach((r, j) => {
    numberArray(r, `${path}.ratio[${j}]`);
    if (r.length !== t.length) fail(`${path}.ratio[${j}]`, 'expected one value per time');
  });
  return { t, ratio };
}

function parseTargets(t, placementCount) {
  const count = need(t, 'count', 'targets');
  const positions = numberArray(need(t, 'positions', 'targets'), 'targets.positions', 3);
  const normals = numberArray(need(t, 'normals', 'targets'), 'targets.normals', 3);
  const cover = numberArray(need(t, 'cover', 'targets'), 'targets.cover');
  if (positions.length !== 3 * count || normals.length !== 3 * count || cover.length !== count) {
    fail('targets', `expected ${count} positions, normals and cover entries`);
  }
  cover.forEach((c, i) => {
    if (!Number.isInteger(c) || c < -1 || c >= placementCount) fail(`targets.cover[${i}]`, `no partial solution ${c}`);
  });
  return { count, positions, normals, cover };
}

function parseCandidates(c) {
  const count = need(c, 'count', 'candidates');
  const out = { count };
  for (const key of ['x', 'y', 'yaw', 'reach']) {
    out[key] = numberArray(need(c, key, 'candidates'), `candidates.${key}`);
    if (out[key].length !== count) fail(`candidates.${key}`, `expected ${count} values`);
  }
  return out;
}

function parseCharts(c) {
  const fig7 = need(c, 'fig7', 'charts');
  const k = numberArray(need(fig7, 'k', 'charts.fig7'), 'charts.fig7.k');
  const mean = numberArray(need(fig7, 'mean', 'charts.fig7'), 'charts.fig7.mean');
  const std = fig7.std == null ? null : numberArray(fig7.std, 'charts.fig7.std');
  if (mean.length !== k.length || (std && std.length !== k.length)) fail('charts.fig7', 'k, mean and std differ in length');
  const fig8 = need(c, 'fig8', 'charts');
  const points = need(fig8, 'points', 'charts.fig8');
  if (!Array.isArray(points)) fail('charts.fig8.points', 'expected an array');
  points.forEach((p, i) => {
    numberArray(p, `charts.fig8.points[${i}]`);
    if (p.length !== 2) fail(`charts.fig8.points[${i}]`, 'expected [runtime_s, coverage]');
  });
  return {
    fig7: { k, mean, std, runs: fig7.runs ?? 1 },
    fig8: { points, runs: fig8.runs ?? 1 },
    run: c.run ? parseCharts(c.run) : null,
  };
}

function parseCoverageMap(c, surfaces) {
  if (c === undefined || c === null) return null;
  const subdivisions = numberArray(need(c, 'subdivisions', 'coverage_map'), 'coverage_map.subdivisions');
  subdivisions.forEach((n, i) => {
    if (!Number.isInteger(n) || n < 1) fail(`coverage_map.subdivisions[${i}]`, 'expected an integer >= 1');
  });
  const triangles = surfaces.reduce((s, m) => s + m.indices.length / 3, 0);
  if (subdivisions.length !== triangles) fail('coverage_map.subdivisions', `expected ${triangles} entries (one per target-surface triangle)`);
  const hits = numberArray(need(c, 'hits', 'coverage_map'), 'coverage_map.hits');
  const cells = subdivisions.reduce((s, n) => s + n * n, 0);
  if (hits.length !== cells) fail('coverage_map.hits', `expected ${cells} entries (one per cell)`);
  const figure = (k) => (typeof c[k] === 'number' ? c[k] : null);
  return {
    footprint: String(need(c, 'footprint', 'coverage_map')), width: need(c, 'width_m', 'coverage_map'), subdivisions, hits,
    swept: figure('swept_coverage'), overlap: figure('overlap'), uncoveredArea: figure('uncovered_area_m2'), area: figure('target_area_m2'),
  };
}

function parseMission(m, placementCount) {
  if (m === undefined || m === null) return null;
  const order = numberArray(need(m, 'order', 'mission'), 'mission.order');
  order.forEach((k, i) => {
    if (!Number.isInteger(k) || k < 0 || k >= placementCount) fail(`mission.order[${i}]`, `no partial solution ${k}`);
  });
  const legs = need(m, 'legs', 'mission');
  if (!Array.isArray(legs)) fail('mission.legs', 'expected an array');
  const end = (v, path) => {
    if (!Number.isInteger(v) || v < -1 || v >= placementCount) fail(path, `no partial solution ${v}`);
    return v;
  };
  const parsedLegs = legs.map((l, i) => {
    const path = `mission.legs[${i}]`;
    const poses = numberArray(need(l, 'path', path), `${path}.path`, 3);
    const times = numberArray(need(l, 'times', path), `${path}.times`);
    if (times.length !== 0 && times.length * 3 !== poses.length) fail(`${path}.times`, 'expected one time per path pose');
    for (let k = 1; k < times.length; ++k) {
      if (times[k] < times[k - 1]) fail(`${path}.times[${k}]`, 'times must not decrease');
    }
    const time = l.time_s === null ? null : need(l, 'time_s', path);
    return {
      index: i, from: end(need(l, 'from', path), `${path}.from`), to: end(need(l, 'to', path), `${path}.to`),
      status: String(need(l, 'status', path)), length: need(l, 'length_m', path), time,
      z: typeof l.z === 'number' ? l.z : 0, path: poses,
      // A leg without path times (older solutions) runs at constant speed over its time_s.
      times: times.length || poses.length === 0 ? times
        : poses.filter((_, k) => k % 3 === 0).map((_, k, all) => (all.length > 1 ? ((time ?? 0) * k) / (all.length - 1) : 0)),
    };
  });
  const root = need(m, 'base_to_root', 'mission');
  return {
    objective: need(m, 'objective', 'mission'), motion: need(m, 'motion', 'mission'), order, legs: parsedLegs,
    complete: m.complete !== false, setup: need(m, 'setup_time_s', 'mission'),
    setupPerPlacement: typeof m.setup_per_placement_s === 'number' ? m.setup_per_placement_s : 0,
    travel: need(m, 'base_travel_time_s', 'mission'), arm: need(m, 'arm_time_s', 'mission'),
    total: need(m, 'total_time_s', 'mission'), travelLowerBound: m.travel_lower_bound_s ?? null,
    baseToRoot: { position: numberArray(need(root, 'position', 'mission.base_to_root'), 'mission.base_to_root.position'),
      quaternion: numberArray(need(root, 'quaternion_xyzw', 'mission.base_to_root'), 'mission.base_to_root.quaternion_xyzw') },
  };
}

/**
 * Validates the embedded document and returns the viewer's model: typed arrays decoded, every
 * array length checked against its count. Throws ReportDataError naming the bad key.
 */
export function parseReportData(doc) {
  if (doc === null || typeof doc !== 'object') fail('document', 'expected an object');
  if (need(doc, 'format') !== FORMAT) fail('format', `expected "${FORMAT}", got ${JSON.stringify(doc.format)}`);
  if (need(doc, 'version') !== VERSION) fail('version', `expected ${VERSION}, got ${JSON.stringify(doc.version)}`);
  const robot = need(doc, 'robot');
  const dofs = need(robot, 'joint_names', 'robot').length;
  const placements = need(doc, 'placements');
  if (!Array.isArray(placements)) fail('placements', 'expected an array');
  const targetSurfaces = need(doc, 'target_surfaces').map((m, i) => parseMesh(m, `target_surfaces[${i}]`));
  return {
    kind: need(doc, 'kind'),
    source: doc.source ?? '',
    scenario: need(doc, 'scenario'),
    task: need(doc, 'task'),
    metrics: need(doc, 'metrics'),
    jointNames: need(doc, 'joint_names'),
    robot: {
      name: need(robot, 'name', 'robot'),
      urdf: need(robot, 'urdf', 'robot'),
      meshes: need(robot, 'meshes', 'robot'),
      jointNames: robot.joint_names,
      rootLink: need(robot, 'root_link', 'robot'),
      toolLink: need(robot, 'tool_link', 'robot'),
    },
    environment: need(doc, 'environment').map((m, i) => parseMesh(m, `environment[${i}]`)),
    targetSurfaces,
    coverageMap: parseCoverageMap(doc.coverage_map, targetSurfaces),
    targets: parseTargets(need(doc, 'targets'), placements.length),
    candidates: parseCandidates(need(doc, 'candidates')),
    placements: placements.map((p, i) => parsePlacement(p, i, dofs)),
    charts: parseCharts(need(doc, 'charts')),
    mission: parseMission(doc.mission, placements.length),
    evaluation: doc.evaluation ?? null,
  };
}

/** Reads and parses the JSON text of the `<script id="placecover-data">` element. */
export function parseReportText(text) {
  let doc;
  try {
    doc = JSON.parse(text);
  } catch (e) {
    throw new ReportDataError(`report data: malformed JSON: ${e.message}`);
  }
  return parseReportData(doc);
}
