// Collada visuals keep their authored basis and their unit in the viewer (as in the C++ loader):
// three's ColladaLoader and urdf-loader run for real on a small DOM (xml_dom.mjs).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as THREE from 'three';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { colladaInAuthoredBasis, RobotFactory } from '../../src/robot.js';
import { installXmlDom } from './xml_dom.mjs';

installXmlDom();

/** One quad (s x s file units) at height h under a node lifted by `lift`, facing +z. */
function colladaQuad(asset, s, h, lift = 0) {
  return `<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>${asset}</asset>
  <library_geometries>
    <geometry id="quad" name="quad"><mesh>
      <source id="quad-pos">
        <float_array id="quad-pos-array" count="12">0 0 ${h} ${s} 0 ${h} ${s} ${s} ${h} 0 ${s} ${h}</float_array>
        <technique_common><accessor source="#quad-pos-array" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="quad-vtx"><input semantic="POSITION" source="#quad-pos"/></vertices>
      <triangles count="2"><input semantic="VERTEX" source="#quad-vtx" offset="0"/><p>0 1 2 0 2 3</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="part" name="part"><translate>0 0 ${lift}</translate><instance_geometry url="#quad"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
`;
}

const Z_UP = colladaQuad('<unit name="meter" meter="1"/><up_axis>Z_UP</up_axis>', 1, 0.5);
const CM_Z_UP = colladaQuad('<unit name="centimeter" meter="0.01"/><up_axis>Z_UP</up_axis>', 100, 30, 20);
const CM_Y_UP = colladaQuad('<unit name="centimeter" meter="0.01"/><up_axis>Y_UP</up_axis>', 100, 30, 20);

function quietly(fn) {
  const warn = console.warn;
  console.warn = () => {};  // ColladaLoader warns about every Z_UP file
  try { return fn(); } finally { console.warn = warn; }
}

function boxOf(object) {
  object.updateMatrixWorld(true);
  return new THREE.Box3().setFromObject(object);
}

function assertBox(box, min, max, what) {
  for (const [k, i] of [['x', 0], ['y', 1], ['z', 2]]) {
    assert.ok(Math.abs(box.min[k] - min[i]) < 1e-6, `${what}: min.${k} = ${box.min[k]}, expected ${min[i]}`);
    assert.ok(Math.abs(box.max[k] - max[i]) < 1e-6, `${what}: max.${k} = ${box.max[k]}, expected ${max[i]}`);
  }
}

test('a Collada scene keeps its authored basis and its unit scale', () => {
  for (const [text, what] of [[Z_UP, 'Z_UP, m'], [CM_Z_UP, 'Z_UP, cm'], [CM_Y_UP, 'Y_UP, cm']]) {
    const scene = colladaInAuthoredBasis(quietly(() => new ColladaLoader().parse(text, '').scene));
    assertBox(boxOf(scene), [0, 0, 0.5], [1, 1, 0.5], what);
  }
});

test('URDF Collada visuals sit in their link frame, with the unit and a mirroring scale', () => {
  const urdf = `<robot name="dae_arm">
    <link name="base"><visual><geometry><mesh filename="meshes/z_up.dae"/></geometry></visual></link>
    <link name="tip"><visual><geometry><mesh filename="meshes/cm.dae" scale="1 -1 1"/></geometry></visual></link>
    <joint name="j" type="fixed"><parent link="base"/><child link="tip"/><origin xyz="0 0 2"/></joint>
  </robot>`;
  const b64 = (s) => Buffer.from(s, 'utf8').toString('base64');
  const factory = new RobotFactory({ urdf, meshes: { 'z_up.dae': b64(Z_UP), 'cm.dae': b64(CM_Z_UP) }, toolLink: 'tip' });
  const robot = quietly(() => factory.create());
  assert.deepEqual(factory.warnings, []);
  const boxes = {};
  robot.updateMatrixWorld(true);
  robot.traverse((c) => {
    if (!c.isMesh) return;
    let link = c.parent;
    while (link && !link.isURDFLink) link = link.parent;
    boxes[link.name] = (boxes[link.name] || new THREE.Box3()).union(new THREE.Box3().setFromObject(c));
  });
  assertBox(boxes.base, [0, 0, 0.5], [1, 1, 0.5], 'base (Z_UP, m)');
  assertBox(boxes.tip, [0, -1, 2.5], [1, 0, 2.5], 'tip (Z_UP, cm, scale 1 -1 1)');
});
