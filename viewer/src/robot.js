// Robot models from the embedded URDF (urdf-loader), meshes served from the embedded base64
// files, and the joint values of the report's full joint vector.
import * as THREE from 'three';
import URDFLoader from 'urdf-loader';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { base64ToBytes } from './data.js';

const LINK_COLORS = ['#7f95ab', '#c9d0d8', '#5f7488', '#e2e6ea'];
const TOOL_COLOR = '#f08c2a';

/**
 * three's ColladaLoader turns a Z_UP file into three's y-up convention by rotating its scene by
 * -90 degrees about x, and scales the scene by the file's <unit meter="...">. URDF mesh data is
 * meant in the link frame as authored (MoveIt, RViz and placecover's C++ loader read it so):
 * undo the rotation, keep the unit scale. (urdf-loader also resets the rotation of what a mesh
 * callback returns; this does not rely on it.)
 */
export function colladaInAuthoredBasis(scene) {
  scene.quaternion.identity();
  scene.updateMatrix();
  return scene;
}

/** Parses an embedded mesh file (by extension) into an Object3D; null when unsupported. */
function parseMeshFile(key, base64, material) {
  const bytes = base64ToBytes(base64);
  const ext = key.slice(key.lastIndexOf('.')).toLowerCase();
  if (ext === '.stl') {
    const geometry = new STLLoader().parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length));
    geometry.computeVertexNormals();
    return new THREE.Mesh(geometry, material);
  }
  const text = new TextDecoder().decode(bytes);
  if (ext === '.dae') return colladaInAuthoredBasis(new ColladaLoader().parse(text, '').scene);
  if (ext === '.obj') {
    const obj = new OBJLoader().parse(text);
    obj.traverse((c) => { if (c.isMesh) c.material = material; });
    return obj;
  }
  return null;
}

/** Builds robots from the report's robot block; every call of create() parses a new copy. */
export class RobotFactory {
  constructor(robot) {
    this.robot = robot;
    this.cache = new Map();
    this.warnings = [];
  }

  loadMesh(path, material, done) {
    const key = path.replace(/^.*\//, '');
    const data = this.robot.meshes[key];
    if (data === undefined) {
      this.warnings.push(`mesh ${path} is not embedded`);
      done(null, new Error(`mesh ${path} is not embedded`));
      return;
    }
    if (!this.cache.has(key)) this.cache.set(key, parseMeshFile(key, data, material));
    const proto = this.cache.get(key);
    if (!proto) {
      this.warnings.push(`mesh ${path}: unsupported format`);
      done(null, new Error(`unsupported mesh ${path}`));
      return;
    }
    done(proto.clone());
  }

  /** A new robot object (root link frame = the object's frame). */
  create() {
    const loader = new URDFLoader();
    loader.parseCollision = false;
    loader.loadMeshCb = (path, manager, material, done) => this.loadMesh(path, material, done);
    const robot = loader.parse(this.robot.urdf, '');
    colorize(robot, this.robot.toolLink);
    return robot;
  }
}

/** Gives default-material links a palette colour (the tool link orange). */
function colorize(robot, toolLink) {
  let i = 0;
  for (const [name, link] of Object.entries(robot.links)) {
    const color = name === toolLink ? TOOL_COLOR : LINK_COLORS[i++ % LINK_COLORS.length];
    link.traverse((c) => {
      if (!c.isMesh || nearestLink(c) !== link) return;
      const m = c.material;
      const isDefault = !m || (m.color && m.color.r === 1 && m.color.g === 1 && m.color.b === 1 && !m.map);
      c.material = isDefault ? new THREE.MeshPhongMaterial({ color, shininess: 30 }) : m.clone();
      c.castShadow = false;
    });
  }
}

function nearestLink(obj) {
  let o = obj.parent;
  while (o && !o.isURDFLink) o = o.parent;
  return o;
}

/** Sets the full joint vector (names as in robot.joint_names) on a URDF robot. */
export function applyJoints(robot, names, values) {
  for (let k = 0; k < names.length; ++k) {
    const joint = robot.joints[names[k]];
    if (joint) joint.setJointValue(values[k]);
  }
}

/** Places a robot's root at a world pose (position xyz, quaternion xyzw). */
export function placeRobot(robot, position, quaternion) {
  robot.position.set(position[0], position[1], position[2]);
  robot.quaternion.set(quaternion[0], quaternion[1], quaternion[2], quaternion[3]);
}

/** Opacity of every mesh of a robot (1: opaque). */
export function setRobotOpacity(robot, opacity) {
  robot.traverse((c) => {
    if (!c.isMesh) return;
    const mats = Array.isArray(c.material) ? c.material : [c.material];
    for (const m of mats) {
      m.transparent = opacity < 1;
      m.opacity = opacity;
      m.depthWrite = opacity >= 1;
      m.needsUpdate = true;
    }
  });
}
