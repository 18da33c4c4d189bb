// The stance of the posture shown: each contact's target frame and friction cone (half-angle
// atan μ, along the contact normal), the contact frames where the robot has them (forward
// kinematics at the step), the statics' wrenches as arrows, and the CoM with its vertical
// projection.

import * as THREE from 'three';
import { keyframeStance } from './scene-data.js';

const CONE_HEIGHT = 0.18;     // m
const FORCE_SCALE = 1.0;      // m of arrow per m·g of force
const MOMENT_SCALE = 10.0;    // m of arrow per m·g·m of moment
const G = 9.81;

function disposeTree(obj) {
  obj.traverse((o) => {
    if (o.geometry) o.geometry.dispose();
    if (o.material) o.material.dispose();
  });
}

function contactFrame(c) {
  const f = new THREE.Object3D();
  f.position.set(...c.position);
  f.quaternion.set(...c.quaternion);
  return f;
}

/** A friction cone with its apex at the contact, opening along +z, half-angle atan μ. */
function frictionCone(mu) {
  const h = CONE_HEIGHT;
  const g = new THREE.ConeGeometry(mu * h, h, 32, 1, true)
    .translate(0, -h / 2, 0)  // apex at the origin, base at y = −h
    .rotateX(-Math.PI / 2);   // base at z = +h
  const m = new THREE.MeshBasicMaterial({
    color: 0x20c060, transparent: true, opacity: 0.28, side: THREE.DoubleSide, depthWrite: false,
  });
  const cone = new THREE.Mesh(g, m);
  const rim = new THREE.LineSegments(new THREE.EdgesGeometry(g, 30),
    new THREE.LineBasicMaterial({ color: 0x108040 }));
  cone.add(rim);
  return cone;
}

function rectangle(hx, hy) {
  const pts = [[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy], [-hx, -hy]]
    .map(([x, y]) => new THREE.Vector3(x, y, 0.002));
  return new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts),
    new THREE.LineBasicMaterial({ color: 0x108040 }));
}

/** Drawn over the robot: overlays must not hide inside the meshes they describe. */
function onTop(obj) {
  obj.traverse((o) => {
    o.renderOrder = 10;
    if (o.material) { o.material.depthTest = false; o.material.transparent = true; }
  });
  return obj;
}

function arrow(origin, vec, length, color) {
  const dir = vec.clone().normalize();
  const head = Math.min(0.06, 0.35 * length);
  return onTop(new THREE.ArrowHelper(dir, origin, length, color, head, 0.5 * head));
}

export class ContactOverlay {
  constructor(scene, root) {
    this.scene = scene;
    this.root = root;
    this.stance = new THREE.Group();     // targets, cones, wrench arrows: per keyframe
    this.fk = new THREE.Group();         // the robot's contact frames: per step
    this.com = new THREE.Group();        // CoM and its projection: per step
    this.wrenches = new THREE.Group();
    root.add(this.stance, this.fk, this.com);
    this.stance.add(this.wrenches);
    this.keyframe = -1;
    this.counts = { contacts: 0, cones: 0, wrenchArrows: 0, frames: 0 };
    this.weight = Math.max(scene.result.robot.mass * G, 1e-9);
    this.groundZ = 0;
    this.frameIndex = new Map(scene.frames.map((f, i) => [f, i]));

    const comBall = new THREE.Mesh(new THREE.SphereGeometry(0.035, 20, 14),
      new THREE.MeshStandardMaterial({ color: 0xffd400, emissive: 0x554400 }));
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(
      [new THREE.Vector3(), new THREE.Vector3(0, 0, -1)]),
      new THREE.LineDashedMaterial({ color: 0xb89a00, dashSize: 0.03, gapSize: 0.02 }));
    const foot = new THREE.Mesh(new THREE.RingGeometry(0.02, 0.045, 24),
      new THREE.MeshBasicMaterial({ color: 0xb89a00, side: THREE.DoubleSide }));
    this.comBall = comBall; this.comLine = line; this.comFoot = foot;
    this.com.add(comBall, onTop(line), onTop(foot));
  }

  /** The stance of keyframe k (targets, cones, wrenches); the start has none, a waypoint no wrenches. */
  showKeyframe(k) {
    if (k === this.keyframe) return;
    this.keyframe = k;
    for (const child of [...this.stance.children]) {
      if (child === this.wrenches) continue;
      this.stance.remove(child);
      disposeTree(child);
    }
    for (const child of [...this.wrenches.children]) { this.wrenches.remove(child); disposeTree(child); }
    this.counts = { contacts: 0, cones: 0, wrenchArrows: 0, frames: 0 };
    const p = keyframeStance(this.scene, k);
    this.current = p;
    if (!p) { this.groundZ = 0; return; }
    this.groundZ = p.stance.length ? Math.min(...p.stance.map((c) => c.position[2])) : 0;
    for (const c of p.stance) {
      const f = contactFrame(c);
      f.add(new THREE.AxesHelper(0.1));
      f.add(frictionCone(c.friction));
      if (c.type === 'surface') f.add(rectangle(c.half_size[0], c.half_size[1]));
      f.name = 'contact:' + c.frame;
      this.stance.add(f);
      this.counts.contacts += 1;
      this.counts.cones += 1;
    }
    (p.wrenches || []).forEach((w, i) => {
      const c = p.stability_stance[i];
      if (!c || !w || w.length < 3) return;
      const origin = new THREE.Vector3(...c.position);
      const force = new THREE.Vector3(w[0], w[1], w[2]);
      if (force.length() > 1e-9) {
        this.wrenches.add(arrow(origin, force, FORCE_SCALE * force.length() / this.weight, 0xe03030));
        this.counts.wrenchArrows += 1;
      }
      if (w.length === 6) {
        const moment = new THREE.Vector3(w[3], w[4], w[5]);
        const len = MOMENT_SCALE * moment.length() / this.weight;
        if (len > 1e-3) { this.wrenches.add(arrow(origin, moment, len, 0x8040e0)); this.counts.wrenchArrows += 1; }
      }
    });
  }

  /**
   * The contact frames of the shown stance where the robot has them, and the CoM, from one
   * step's frame placements (7 numbers a frame) and CoM.
   */
  showPose(frames, com) {
    for (const child of [...this.fk.children]) { this.fk.remove(child); disposeTree(child); }
    const p = this.current;
    if (p) {
      for (const c of p.stance) {
        const i = this.frameIndex.get(c.frame);
        if (i === undefined) continue;
        const o = 7 * i;
        const axes = onTop(new THREE.AxesHelper(0.16));
        axes.position.set(frames[o], frames[o + 1], frames[o + 2]);
        axes.quaternion.set(frames[o + 3], frames[o + 4], frames[o + 5], frames[o + 6]);
        axes.name = 'frame:' + c.frame;
        this.fk.add(axes);
      }
    }
    this.counts.frames = this.fk.children.length;
    const [x, y, z] = com;
    this.comPosition = [x, y, z];
    this.comBall.position.set(x, y, z);
    const drop = Math.max(z - this.groundZ, 1e-3);
    this.comLine.position.set(x, y, z);
    this.comLine.scale.set(1, 1, drop);
    this.comLine.computeLineDistances();
    this.comLine.material.dashSize = 0.03 / drop;
    this.comLine.material.gapSize = 0.02 / drop;
    this.comFoot.position.set(x, y, this.groundZ + 0.003);
  }
}
