// The 3D view: renderer, Z-up camera framed on the scene, layers, robots and trajectory playback.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { BACKGROUND, TRAJECTORY } from './colors.js';
import { interpolatePath, interpolateRow, legPoseAt, missionSegmentAt, missionTimeline, Playback } from './playback.js';
import { applyJoints, placeRobot, RobotFactory, setRobotOpacity } from './robot.js';
import { buildLayers, sceneBounds, srgb } from './scene.js';

/** Names of the layer toggles, in panel order, with their labels. */
export const LAYERS = [
  ['environment', 'environment'],
  ['surfaces', 'target surfaces'],
  ['coverage', 'swept coverage map'],
  ['targets', 'target points'],
  ['candidates', 'candidate poses'],
  ['labels', 'placement numbers'],
  ['guards', 'guards'],
  ['trajectories', 'trajectories'],
  ['rasters', 'raster passes'],
  ['legs', 'base legs (mission)'],
  ['robot', 'robot (selected)'],
  ['robots', 'robots (all placements)'],
];

/** Above this many placements the translucent robots at all placements start hidden. */
const GHOSTS_BY_DEFAULT = 12;

/** select() value of the whole-mission playback (legs, setup, arm in driving order). */
export const MISSION = -2;

export class Viewer {
  constructor(container, data) {
    this.data = data;
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.renderer.setClearColor(srgb(BACKGROUND));
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.bounds = sceneBounds(data);
    this.layers = buildLayers(data, this.bounds);
    for (const [name] of LAYERS) if (this.layers[name]) this.scene.add(this.layers[name]);
    // The coverage map colours the target surfaces; their plain translucent layer starts hidden.
    if (this.layers.coverage) this.layers.surfaces.visible = false;
    this.addRobots();
    this.bounds.union(this.robotBounds());
    this.size = this.bounds.getSize(new THREE.Vector3()).length();
    this.camera = new THREE.PerspectiveCamera(45, 1, this.size * 1e-3, this.size * 20);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.requestRender());
    this.addLights();
    this.addGround();
    this.marker = new THREE.Mesh(new THREE.SphereGeometry(0.9 * this.layers.labelScale / 3, 16, 12),
      new THREE.MeshBasicMaterial({ color: srgb(TRAJECTORY) }));
    this.scene.add(this.marker);
    this.playback = new Playback();
    this.timeline = data.mission ? missionTimeline(data.mission, data.placements) : null;
    this.missionMode = false;
    this.segment = null;
    this.selected = -1;
    this.listeners = [];
    this.resize();
    this.frameCamera();
    new ResizeObserver(() => this.resize()).observe(container);
    this.select(data.placements.length ? 0 : -1);
    this.lastFrame = performance.now();
    this.loop = this.loop.bind(this);
    requestAnimationFrame(this.loop);
  }

  addLights() {
    const hemi = new THREE.HemisphereLight(0xffffff, 0x8a8070, 1.6);
    hemi.position.set(0, 0, 1);
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(0.6, -1, 1.6);
    this.scene.add(hemi, sun, new THREE.AmbientLight(0xffffff, 0.35));
  }

  addGround() {
    const s = this.bounds.getSize(new THREE.Vector3());
    const c = this.bounds.getCenter(new THREE.Vector3());
    const extent = 1.3 * Math.max(s.x, s.y, 1e-3);
    const step = 10 ** Math.floor(Math.log10(extent / 4));
    const divisions = Math.max(2, Math.round(extent / step));
    const grid = new THREE.GridHelper(divisions * step, divisions, 0xb8bec6, 0xdde1e6);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(Math.round(c.x / step) * step, Math.round(c.y / step) * step, 0);
    this.scene.add(grid);
  }

  addRobots() {
    const d = this.data;
    this.factory = new RobotFactory(d.robot);
    this.robots = new THREE.Group();
    this.robotsList = [];
    this.robots.visible = d.placements.length <= GHOSTS_BY_DEFAULT;
    if (this.robots.visible) this.createGhosts();
    this.scene.add(this.robots);
    this.layers.robots = this.robots;
    this.active = this.factory.create();
    this.layers.robot = this.active;
    this.scene.add(this.active);
  }

  /** Box around the robot in its first configuration at every placement. */
  robotBounds() {
    const all = new THREE.Box3(), one = new THREE.Box3();
    for (const p of this.data.placements) {
      placeRobot(this.active, p.rootPosition, p.rootQuaternion);
      applyJoints(this.active, this.data.robot.jointNames, p.waypoints[0]);
      this.active.updateMatrixWorld(true);
      all.union(one.setFromObject(this.active));
    }
    return all;
  }

  /** The robot at every placement (transport configuration, translucent); built on first use. */
  createGhosts() {
    if (this.robotsList.length || !this.data.placements.length) return;
    const d = this.data;
    this.robotsList = d.placements.map((p) => {
      const r = this.factory.create();
      placeRobot(r, p.rootPosition, p.rootQuaternion);
      applyJoints(r, d.robot.jointNames, p.waypoints[0]);
      setRobotOpacity(r, 0.35);
      r.visible = p.index !== this.selected;
      this.robots.add(r);
      return r;
    });
  }

  frameCamera() {
    const center = this.bounds.getCenter(new THREE.Vector3());
    const radius = 0.5 * this.size;
    const vfov = THREE.MathUtils.degToRad(this.camera.fov);
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * this.camera.aspect);
    const dist = radius / Math.sin(Math.min(vfov, hfov) / 2);
    const dir = new THREE.Vector3(0.45, -1.0, 0.9).normalize();
    this.camera.position.copy(center).addScaledVector(dir, dist);
    this.controls.target.copy(center);
    this.controls.update();
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = '100%';
    this.renderer.domElement.style.height = '100%';
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    const res = new THREE.Vector2(w, h);
    for (const l of [...this.layers.trajectoryLines, ...this.layers.legLines, ...this.layers.processLines]) l.material.resolution.copy(res);
    this.requestRender();
  }

  /**
   * Selects placement i (-1: none): its robot becomes the animated one, time goes to 0. MISSION
   * (when the solution has a mission): the whole mission, the base driving along each leg.
   */
  select(i) {
    const n = this.data.placements.length;
    this.missionMode = i === MISSION && !!this.timeline;
    if (this.missionMode) {
      this.selected = -1;
      this.robotsList.forEach((r) => { r.visible = true; });
      this.active.visible = this.layers.robot.visible !== false;
      this.playback.reset(this.timeline.duration);
      this.setTime(0);
      return;
    }
    this.segment = null;
    this.selected = n ? Math.min(Math.max(-1, i), n - 1) : -1;
    this.robotsList.forEach((r, k) => { r.visible = k !== this.selected; });
    this.layers.trajectoryLines.forEach((l, k) => { l.material.linewidth = k === this.selected ? 4 : 2; });
    const p = this.data.placements[this.selected];
    this.active.visible = !!p;
    this.marker.visible = !!p;
    if (p) {
      placeRobot(this.active, p.rootPosition, p.rootQuaternion);
      this.playback.reset(p.duration);
    } else {
      this.playback.reset(0);
    }
    this.setTime(0);
  }

  /** The robot at base pose [x, y, yaw] (height z) with the full joint row q. */
  placeBase(pose, z, q) {
    const br = this.data.mission.baseToRoot;
    const yaw = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), pose[2]);
    const position = new THREE.Vector3().fromArray(br.position).applyQuaternion(yaw).add(new THREE.Vector3(pose[0], pose[1], z));
    const rotation = yaw.clone().multiply(new THREE.Quaternion().fromArray(br.quaternion));
    placeRobot(this.active, position.toArray(), rotation.toArray());
    applyJoints(this.active, this.data.robot.jointNames, q);
  }

  /** Whole-mission playback at time t: a leg, a placement's setup or its arm trajectory. */
  setMissionTime(time) {
    const { segment, local } = missionSegmentAt(this.timeline, time);
    this.segment = segment;
    const places = this.data.placements;
    this.marker.visible = false;
    if (!segment) return;
    if (segment.kind === 'leg') {
      const leg = this.data.mission.legs[segment.leg];
      // The arm in its transport configuration: where the next trajectory starts (or the last ended).
      const q = leg.to >= 0 ? places[leg.to].waypoints[0] : places[leg.from].waypoints[places[leg.from].waypoints.length - 1];
      this.placeBase(legPoseAt(leg, local), leg.z, q);
      return;
    }
    const p = places[segment.placement];
    placeRobot(this.active, p.rootPosition, p.rootQuaternion);
    if (segment.kind === 'setup') {
      applyJoints(this.active, this.data.robot.jointNames, p.waypoints[0]);
      return;
    }
    applyJoints(this.active, this.data.robot.jointNames, interpolateRow(p.waypoints, p.times, local));
    this.marker.position.fromArray(interpolatePath(p.focusPath, p.focusTimes, local).point);
    this.marker.visible = this.layers.robot.visible !== false;
  }

  /** Puts the selected robot at trajectory time t (s); renders at the next frame. */
  setTime(t) {
    const p = this.data.placements[this.selected];
    const time = this.playback.seek(t);
    if (this.missionMode) {
      this.setMissionTime(time);
    } else if (p) {
      applyJoints(this.active, this.data.robot.jointNames, interpolateRow(p.waypoints, p.times, time));
      this.marker.position.fromArray(interpolatePath(p.focusPath, p.focusTimes, time).point);
    }
    this.emit();
    this.requestRender();
    return time;
  }

  setLayer(name, visible) {
    const obj = this.layers[name];
    if (!obj) return false;
    if (name === 'robots' && visible) this.createGhosts();
    obj.visible = visible;
    if (name === 'robot') this.marker.visible = visible && this.selected >= 0;
    this.requestRender();
    return true;
  }

  onChange(fn) { this.listeners.push(fn); }

  emit() { for (const fn of this.listeners) fn(this); }

  requestRender() { this.dirty = true; }

  renderNow() {
    this.dirty = false;
    this.renderer.render(this.scene, this.camera);
  }

  loop(now) {
    const dt = Math.min(0.1, (now - this.lastFrame) / 1000);
    this.lastFrame = now;
    if (this.playback.advance(dt)) this.setTime(this.playback.time);
    if (this.dirty) this.renderNow();
    requestAnimationFrame(this.loop);
  }
}
