// Static layers of the 3D view, built from the parsed report data (see data.js).
import * as THREE from 'three';
import { Line2 } from 'three/examples/jsm/lines/Line2.js';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineGeometry } from 'three/examples/jsm/lines/LineGeometry.js';
import { BASE_PATH, GUARD, PROCESS_PATH, TRAJECTORY, reachColor, targetColors } from './colors.js';
import { cellColors, cellCorners } from './coverage.js';

/** THREE.Color (linear) of an sRGB triple, so that unlit colours appear as given. */
export function srgb(rgb) {
  return new THREE.Color().setRGB(rgb[0], rgb[1], rgb[2], THREE.SRGBColorSpace);
}

function meshGeometry(m) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(m.vertices, 3));
  g.setIndex(new THREE.BufferAttribute(m.indices, 1));
  g.computeVertexNormals();
  g.computeBoundingBox();
  return g;
}

function environmentLayer(meshes) {
  const group = new THREE.Group();
  const material = new THREE.MeshLambertMaterial({ color: srgb([0.86, 0.83, 0.78]), side: THREE.DoubleSide,
    polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 });
  const edges = new THREE.LineBasicMaterial({ color: srgb([0.45, 0.43, 0.4]) });
  for (const m of meshes) {
    const g = meshGeometry(m);
    const mesh = new THREE.Mesh(g, material);
    mesh.name = m.name;
    group.add(mesh, new THREE.LineSegments(new THREE.EdgesGeometry(g, 25), edges));
  }
  return group;
}

function surfaceLayer(meshes) {
  const group = new THREE.Group();
  const material = new THREE.MeshBasicMaterial({ color: srgb([0.55, 0.7, 0.85]), transparent: true, opacity: 0.25,
    side: THREE.DoubleSide, depthWrite: false });
  for (const m of meshes) group.add(new THREE.Mesh(meshGeometry(m), material));
  return group;
}

/** The swept-coverage cells on the target surfaces, coloured by how many footprints reach them. */
function coverageLayer(map, meshes) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(cellCorners(meshes, map.subdivisions), 3));
  const colors = cellColors(map.hits);
  const lin = new THREE.Color();
  for (let i = 0; i < colors.length; i += 3) {
    lin.setRGB(colors[i], colors[i + 1], colors[i + 2], THREE.SRGBColorSpace);
    colors[i] = lin.r; colors[i + 1] = lin.g; colors[i + 2] = lin.b;
  }
  g.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  g.computeBoundingSphere();
  // Drawn just in front of the surface (polygon offset) so it never fights with the surface layer.
  return new THREE.Mesh(g, new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.DoubleSide,
    polygonOffset: true, polygonOffsetFactor: -1, polygonOffsetUnits: -1 }));
}

function triangleArea(v, idx) {
  let area = 0;
  const a = new THREE.Vector3(), b = new THREE.Vector3(), c = new THREE.Vector3();
  for (let i = 0; i < idx.length; i += 3) {
    a.fromArray(v, 3 * idx[i]);
    b.fromArray(v, 3 * idx[i + 1]).sub(a);
    c.fromArray(v, 3 * idx[i + 2]).sub(a);
    area += 0.5 * b.cross(c).length();
  }
  return area;
}

function discTexture() {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = 64;
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = '#ffffff';
  ctx.beginPath();
  ctx.arc(32, 32, 29, 0, 2 * Math.PI);
  ctx.fill();
  return new THREE.CanvasTexture(canvas);
}

function targetLayer(data) {
  const t = data.targets;
  const area = data.targetSurfaces.reduce((s, m) => s + triangleArea(m.vertices, m.indices), 0);
  const spacing = t.count > 0 && area > 0 ? Math.sqrt(area / t.count) : 0.05;
  const lift = 0.15 * spacing;
  const pos = new Float32Array(3 * t.count);
  for (let i = 0; i < 3 * t.count; ++i) pos[i] = t.positions[i] + lift * t.normals[i];
  const colors = targetColors(t.cover);
  const lin = new THREE.Color();
  for (let i = 0; i < t.count; ++i) {
    lin.setRGB(colors[3 * i], colors[3 * i + 1], colors[3 * i + 2], THREE.SRGBColorSpace);
    colors.set([lin.r, lin.g, lin.b], 3 * i);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  g.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  const m = new THREE.PointsMaterial({ size: 1.3 * spacing, vertexColors: true, map: discTexture(), alphaTest: 0.5 });
  return { object: new THREE.Points(g, m), spacing };
}

/** Median distance from a candidate position to the nearest other distinct position. */
export function candidateSpacing(x, y) {
  const keys = new Map();
  for (let i = 0; i < x.length; ++i) keys.set(`${x[i].toFixed(3)},${y[i].toFixed(3)}`, [x[i], y[i]]);
  const pts = [...keys.values()];
  if (pts.length < 2) return 0;
  const step = Math.max(1, Math.floor(pts.length / 400));
  const nn = [];
  for (let i = 0; i < pts.length; i += step) {
    let best = Infinity;
    for (let j = 0; j < pts.length; ++j) {
      if (j !== i) best = Math.min(best, Math.hypot(pts[i][0] - pts[j][0], pts[i][1] - pts[j][1]));
    }
    nn.push(best);
  }
  nn.sort((a, b) => a - b);
  return nn[nn.length >> 1];
}

function arrowGeometry(length) {
  const w = 0.12 * length, hw = 0.3 * length, hl = 0.38 * length;
  const s = new THREE.Shape();
  s.moveTo(0, -w / 2);
  s.lineTo(length - hl, -w / 2);
  s.lineTo(length - hl, -hw);
  s.lineTo(length, 0);
  s.lineTo(length - hl, hw);
  s.lineTo(length - hl, w / 2);
  s.lineTo(0, w / 2);
  s.closePath();
  return new THREE.ShapeGeometry(s);
}

function candidateLayer(c, sceneSize) {
  const spacing = candidateSpacing(c.x, c.y) || 0.02 * sceneSize;
  const mesh = new THREE.InstancedMesh(arrowGeometry(0.45 * spacing),
    new THREE.MeshBasicMaterial({ side: THREE.DoubleSide }), Math.max(1, c.count));
  mesh.count = c.count;
  const max = Math.max(0, ...c.reach);
  const m = new THREE.Matrix4(), q = new THREE.Quaternion(), z = new THREE.Vector3(0, 0, 1);
  const one = new THREE.Vector3(1, 1, 1);
  for (let i = 0; i < c.count; ++i) {
    q.setFromAxisAngle(z, c.yaw[i]);
    m.compose(new THREE.Vector3(c.x[i], c.y[i], 0.002 * sceneSize), q, one);
    mesh.setMatrixAt(i, m);
    mesh.setColorAt(i, srgb(reachColor(c.reach[i], max)));
  }
  mesh.instanceMatrix.needsUpdate = true;
  if (mesh.instanceColor) mesh.instanceColor.needsUpdate = true;
  mesh.computeBoundingSphere();
  return mesh;
}

function guardLayer(placements, size) {
  const count = placements.reduce((s, p) => s + p.guards.length / 3, 0);
  const mesh = new THREE.InstancedMesh(new THREE.BoxGeometry(size, size, size),
    new THREE.MeshLambertMaterial({ color: srgb(GUARD), emissive: srgb(GUARD), emissiveIntensity: 0.45 }), Math.max(1, count));
  mesh.count = count;
  const m = new THREE.Matrix4();
  let k = 0;
  for (const p of placements) {
    for (let i = 0; i < p.guards.length; i += 3) mesh.setMatrixAt(k++, m.makeTranslation(p.guards[i], p.guards[i + 1], p.guards[i + 2]));
  }
  mesh.instanceMatrix.needsUpdate = true;
  mesh.computeBoundingSphere();
  return mesh;
}

/** A screen-space-width line through flat xyz @p pts (at least two points) in sRGB @p rgb. */
function polyline(pts, rgb, width) {
  const g = new LineGeometry();
  g.setPositions(pts);
  const line = new Line2(g, new LineMaterial({ color: srgb(rgb), linewidth: width }));
  line.computeLineDistances();
  return line;
}

function trajectoryLayer(placements) {
  const group = new THREE.Group();
  const lines = placements.map((p) => {
    const line = polyline(p.focusPath.length >= 6 ? p.focusPath : [...p.focusPath, ...p.focusPath], TRAJECTORY, 2.5);
    group.add(line);
    return line;
  });
  return { group, lines };
}

/** The raster process paths (tool focus along every pass) of every placement; null without any. */
function processLayer(placements) {
  const group = new THREE.Group();
  const lines = [];
  for (const p of placements) {
    for (const seg of p.processPaths) {
      if (seg.length < 6) continue;
      const line = polyline(seg, PROCESS_PATH, 2);
      group.add(line);
      lines.push(line);
    }
  }
  return { group: lines.length ? group : null, lines };
}

/** The mission's base legs as lines just above the floor, and the visiting order at each placement. */
function legLayer(data, labelScale) {
  const group = new THREE.Group();
  const lines = [];
  const m = data.mission;
  if (!m) return { group, lines };
  const lift = 0.05 * labelScale;
  for (const l of m.legs) {
    if (l.path.length < 3) continue;
    const pts = [];
    for (let i = 0; i < l.path.length; i += 3) pts.push(l.path[i], l.path[i + 1], l.z + lift);
    if (pts.length === 3) pts.push(...pts);
    const line = polyline(pts, BASE_PATH, 3);
    group.add(line);
    lines.push(line);
  }
  m.order.forEach((k, visit) => {
    const p = data.placements[k];
    const s = labelSprite(String(visit + 1), 0.8 * labelScale, '#007a7a');
    s.position.set(p.pose.x, p.pose.y, p.pose.z + 0.5 * labelScale);
    group.add(s);
  });
  return { group, lines };
}

function labelSprite(text, scale, background = '#1d2733') {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = 64;
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = background;
  ctx.beginPath();
  ctx.arc(32, 32, 30, 0, 2 * Math.PI);
  ctx.fill();
  ctx.fillStyle = '#ffffff';
  ctx.font = `bold ${text.length > 2 ? 26 : 32}px sans-serif`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, 32, 34);
  const tex = new THREE.CanvasTexture(canvas);
  tex.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: tex, depthTest: false }));
  sprite.scale.set(scale, scale, 1);
  sprite.renderOrder = 10;
  return sprite;
}

/** Bounding box of everything static (environment, targets, candidates, placements). */
export function sceneBounds(data) {
  const box = new THREE.Box3();
  const v = new THREE.Vector3();
  for (const m of [...data.environment, ...data.targetSurfaces]) {
    for (let i = 0; i < m.vertices.length; i += 3) box.expandByPoint(v.fromArray(m.vertices, i));
  }
  for (let i = 0; i < data.targets.positions.length; i += 3) box.expandByPoint(v.fromArray(data.targets.positions, i));
  const c = data.candidates;
  for (let i = 0; i < c.count; ++i) box.expandByPoint(v.set(c.x[i], c.y[i], 0));
  for (const p of data.placements) box.expandByPoint(v.fromArray(p.rootPosition));
  if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, 0), new THREE.Vector3(1, 1, 1));
  return box;
}

/** Every static layer: {environment, surfaces, coverage (null without a coverage map), targets, candidates, guards, trajectories, labels}. */
export function buildLayers(data, bounds) {
  const size = bounds.getSize(new THREE.Vector3()).length();
  const targets = targetLayer(data);
  const traj = trajectoryLayer(data.placements);
  const labels = new THREE.Group();
  const labelScale = 0.025 * size;
  for (const p of data.placements) {
    const s = labelSprite(String(p.index + 1), labelScale);
    s.position.set(p.pose.x, p.pose.y, p.pose.z + 1.2 * labelScale);
    labels.add(s);
  }
  const guardSize = Math.max(0.25 * (data.task.coverage_radius || 0.1), 0.6 * targets.spacing);
  const legs = legLayer(data, labelScale);
  const process = processLayer(data.placements);
  return {
    rasters: process.group,
    processLines: process.lines,
    legs: data.mission ? legs.group : null,
    legLines: legs.lines,
    environment: environmentLayer(data.environment),
    surfaces: surfaceLayer(data.targetSurfaces),
    coverage: data.coverageMap ? coverageLayer(data.coverageMap, data.targetSurfaces) : null,
    targets: targets.object,
    candidates: candidateLayer(data.candidates, size),
    guards: guardLayer(data.placements, Math.min(guardSize, 0.02 * size)),
    trajectories: traj.group,
    trajectoryLines: traj.lines,
    labels,
    labelScale,
  };
}
