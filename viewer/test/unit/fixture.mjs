// A small, valid report data document (the shape the C++ report command writes).

function b64(typed) {
  return Buffer.from(typed.buffer, typed.byteOffset, typed.byteLength).toString('base64');
}

/** Unit box mesh: 8 vertices, 12 triangles. */
export function boxMesh(name = 'box') {
  const v = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1]);
  const i = new Uint32Array([0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7]);
  return { name, vertex_count: 8, triangle_count: 12, vertices: b64(v), indices: b64(i) };
}

function placement(index, x) {
  return {
    index, pose_index: index, pose: { x, y: -1, z: 0, yaw: 0.5 },
    root: { position: [x, -1, 0], quaternion_xyzw: [0, 0, 0, 1] },
    reachable_points: 3, guard_count: 1, guards: [x, 0, 1.2], covered_points: 2, covered_new: 2,
    covered_total: 2 * (index + 1), coverage_after: (2 * (index + 1)) / 4, path_length_m: 1.5, elapsed_s: 0.5 * (index + 1),
    runtime_s: { guard_sampling: 0.1, trajectory_planning: 0.3, tsp: 0.01 },
    waypoints: [[0, 0], [0.5, 1], [0, 0]], times: [0, 2, 4], duration_s: 4,
    focus_path: [x, 0, 1, x, 0.5, 1.2, x, 0, 1], focus_times: [0, 2, 4],
  };
}

export function makeDoc() {
  return {
    format: 'placecover-report', version: 1, kind: 'solution', source: 'out/x/solution.json',
    scenario: { name: 'fixture', file: 'scenario.yaml', robot: 'two_link', seed: 1 },
    task: { coverage_radius: 0.1, standoff: 0 },
    metrics: { partial_solutions: 2, guards: 2, path_length_m: 3, coverage: 1, target_points: 4, covered_points: 4,
      runtime_s: { total: 1, reachability: 0.1, guard_sampling: 0.2, trajectory_planning: 0.6, tsp: 0.02 } },
    joint_names: ['j1'],
    robot: { name: 'two_link', urdf: '<robot name="two_link"><link name="a"/></robot>', meshes: {},
      joint_names: ['j1', 'j2'], root_link: 'a', base_link: 'a', tool_link: 'a' },
    environment: [boxMesh('table')],
    target_surfaces: [boxMesh('top')],
    targets: { count: 4, positions: [0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1], normals: [0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1], cover: [0, 0, 1, 1] },
    candidates: { count: 3, x: [0, 1, 2], y: [-1, -1, -1], yaw: [0, 1, 2], reach: [0, 3, 5] },
    placements: [placement(0, 0), placement(1, 1)],
    charts: {
      fig7: { k: [1, 2], mean: [0.5, 1], std: null, runs: 1 },
      fig8: { points: [[0.5, 0.5], [1, 1]], runs: 1 },
    },
    evaluation: null,
  };
}

/** makeDoc() with a mission: start -> #2 -> #1 (the second placement first). */
export function makeMissionDoc() {
  const doc = makeDoc();
  doc.mission = {
    objective: 'placements', motion: 'diff_drive', order: [1, 0], complete: true,
    legs: [
      { from: -1, to: 1, status: 'direct', length_m: 2, time_s: 3, z: 0, path: [-1, -1, 0, 0, -1, 0, 1, -1, 0], times: [0, 1.5, 3] },
      { from: 1, to: 0, status: 'direct', length_m: 1, time_s: 2, z: 0, path: [1, -1, 0, 0, -1, Math.PI], times: [0, 2] },
    ],
    setup_time_s: 10, setup_per_placement_s: 5, base_travel_time_s: 5, arm_time_s: 8, total_time_s: 23,
    travel_lower_bound_s: 4, base_to_root: { position: [0, 0, 0.1], quaternion_xyzw: [0, 0, 0, 1] },
  };
  return doc;
}
