// nspg's result viewer: reads window.NSPG_SCENE (scene.js, written by `nspg run` / `nspg
// view`), draws the robot, the environment and the contacts, and steps through the postures
// or plays the run's trajectory in real time.
// Exposes window.nspgViewer for tests and scripting.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { blendPlacements, blendPoint } from './blend.js';
import { ContactOverlay } from './contacts.js';
import { decodeScene } from './scene-data.js';
import { injectStyle } from './style.js';
import { timelineOf } from './timeline.js';
import { buildPage, showError } from './ui.js';
import { applyPlacements, buildEnvironment, buildRobot, setHighlight } from './world.js';

const VIEW_DIRECTION = new THREE.Vector3(-0.55, -0.6, 0.62).normalize();

class Viewer {
  constructor(root, scene) {
    this.root = root;
    this.scene = scene;
    this.timeline = timelineOf(scene);
    this.pos = 0;  // a step (posture timeline) or a time in s (trajectory)
    this.playing = false;
    this.dirty = true;
    this.pose = {
      visual: new Float32Array(7 * scene.visual.length),
      collision: new Float32Array(7 * scene.collision.length),
      frames: new Float32Array(7 * scene.frames.length),
      com: new Float32Array(3),
    };
    this.counts = { visual: scene.visual.length, collision: scene.collision.length, frames: scene.frames.length };

    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0xeef0f3);
    root.appendChild(this.renderer.domElement);

    this.world = new THREE.Scene();
    this.world.add(new THREE.HemisphereLight(0xffffff, 0x8d8577, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, -4, 6);
    this.world.add(sun);

    this.robot = buildRobot(scene);
    this.world.add(this.robot.visual.group, this.robot.collision.group);
    const size = this.robotPathBox().getSize(new THREE.Vector3());
    this.env = buildEnvironment(scene, Math.max(size.x, size.y, size.z, 1));
    this.world.add(this.env.group);
    this.overlayRoot = new THREE.Group();
    this.world.add(this.overlayRoot);
    this.contacts = new ContactOverlay(scene, this.overlayRoot);

    this.camera = new THREE.PerspectiveCamera(45, 1, 0.02, 500);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => { this.dirty = true; });

    this.page = buildPage(root, scene, this.timeline, {
      onSeek: (p) => { this.pause(); this.setPos(p); },
      onPlay: () => (this.playing ? this.pause() : this.play()),
      onKeyframe: (k) => { this.pause(); this.setKeyframe(k); },
      onStepKeyframe: (d) => { this.pause(); this.setKeyframe(this.timeline.neighbourKeyframe(this.pos, d, this.keyframe)); },
      onSpeed: (s) => this.setSpeed(s),
      onToggle: (key, on) => this.setVisible(key, on),
      onFrame: () => this.frameRobot(),
      onFollow: (on) => { this.follow = on; this.followFrom = on ? this.robotBox().getCenter(new THREE.Vector3()) : null; },
    });
    this.speed = this.page.speed;
    window.addEventListener('resize', () => this.resize());
    // Back on a hidden tab, playing goes on from where it was rather than jumping ahead.
    document.addEventListener('visibilitychange', () => {
      if (!document.hidden && this.playing) { this.anchor(performance.now()); this.last = performance.now(); }
    });
    window.addEventListener('keydown', (e) => {
      if (e.target instanceof HTMLInputElement && e.target.type !== 'range') return;
      if (e.target instanceof HTMLSelectElement) return;
      if (e.key === ' ') { e.preventDefault(); this.playing ? this.pause() : this.play(); }
      if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') {
        e.preventDefault();
        this.pause();
        this.setKeyframe(this.timeline.neighbourKeyframe(this.pos, e.key === 'ArrowRight' ? 1 : -1, this.keyframe));
      }
      if (e.key === 'f') this.frameRobot();
      if (e.key === 'i') this.page.toggleFolded();
    });
    this.resize();
    this.setPos(0);  // the start posture
    this.frameRobot();
    const loop = (now) => {
      this.tick(now);
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  }

  /** Bounding box of every robot geometry's origin over all steps (the floor's extent). */
  robotPathBox() {
    const b = new THREE.Box3();
    const st = this.scene.steps;
    const n = this.scene.visual.length;
    for (let s = 0; s < st.count; s++)
      for (let i = 0; i < n; i++) {
        const o = 7 * (s * n + i);
        b.expandByPoint(new THREE.Vector3(st.visual[o], st.visual[o + 1], st.visual[o + 2]));
      }
    if (b.isEmpty()) b.set(new THREE.Vector3(-1, -1, 0), new THREE.Vector3(1, 1, 1));
    return b;
  }

  /** World bounding box of the robot's visual meshes as shown. */
  robotBox() {
    const b = new THREE.Box3().setFromObject(this.robot.visual.group);
    if (b.isEmpty()) b.setFromObject(this.robot.collision.group);
    if (b.isEmpty()) b.set(new THREE.Vector3(-0.5, -0.5, 0), new THREE.Vector3(0.5, 0.5, 1));
    return b;
  }

  /** Points the camera at the robot as shown, from far enough to see all of it. */
  frameRobot() {
    const box = this.robotBox();
    const c = box.getCenter(new THREE.Vector3());
    const r = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.1);
    const half = (this.camera.fov * Math.PI) / 360;
    const fit = Math.min(half, Math.atan(Math.tan(half) * this.camera.aspect));
    const d = (1.2 * r) / Math.sin(fit);
    this.camera.position.copy(c).addScaledVector(VIEW_DIRECTION, d);
    this.controls.target.copy(c);
    this.controls.update();
    this.dirty = true;
  }

  /** Moves the camera and its target by what the robot's box centre moved since last time. */
  followRobot() {
    const c = this.robotBox().getCenter(new THREE.Vector3());
    if (this.followFrom) {
      const d = c.clone().sub(this.followFrom);
      this.camera.position.add(d);
      this.controls.target.add(d);
      this.controls.update();
    }
    this.followFrom = c;
  }

  /** The robot's box on the screen, as fractions of the viewport (for tests). */
  robotOnScreen() {
    const b = this.robotBox();
    this.camera.updateMatrixWorld();
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (let i = 0; i < 8; i++) {
      const p = new THREE.Vector3(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z).project(this.camera);
      x0 = Math.min(x0, p.x); x1 = Math.max(x1, p.x); y0 = Math.min(y0, p.y); y1 = Math.max(y1, p.y);
    }
    return { width: (x1 - x0) / 2, height: (y1 - y0) / 2, center: [(x0 + x1) / 2, (y0 + y1) / 2] };
  }

  resize() {
    const w = this.root.clientWidth || window.innerWidth, h = this.root.clientHeight || window.innerHeight;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / Math.max(h, 1);
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  setVisible(key, on) {
    const groups = {
      visual: [this.robot.visual.group], collision: [this.robot.collision.group],
      environment: [this.env.group], contacts: [this.contacts.stance, this.contacts.fk],
      wrenches: [this.contacts.wrenches], com: [this.contacts.com],
    };
    for (const g of groups[key] || []) g.visible = on;
    if (this.page.toggles[key]) this.page.toggles[key].checked = on;
    this.dirty = true;
  }

  /** Shows a position: placements (blended between steps), the keyframe's stance and record,
   * the transition it is in, collisions at a posture. */
  setPos(pos) {
    const tl = this.timeline, st = this.scene.steps, pose = this.pose;
    pos = tl.clamp(pos);
    this.pos = pos;
    const { i, j, a } = tl.blendAt(pos);
    blendPlacements(st.visual, this.counts.visual, i, j, a, pose.visual);
    blendPlacements(st.collision, this.counts.collision, i, j, a, pose.collision);
    blendPlacements(st.frames, this.counts.frames, i, j, a, pose.frames);
    blendPoint(st.com, i, j, a, pose.com);
    applyPlacements(this.robot.visual.items, pose.visual, 0);
    applyPlacements(this.robot.collision.items, pose.collision, 0);
    if (this.follow) this.followRobot();
    const k = tl.keyframeAt(pos);
    if (k !== this.keyframe) {
      this.keyframe = k;
      this.contacts.showKeyframe(k);
      this.page.showRecord(k);
    }
    this.contacts.showPose(pose.frames, pose.com);
    this.highlightCollisions(tl.atKeyframe(pos) ? k : -1);
    if (tl.kind === 'trajectory') {
      this.transition = tl.transitionAt(pos);
      // Playing, an interval shorter than a frame still shows, for a while after.
      let bad = tl.infeasibleAt(pos);
      if (!bad && this.playing && this.flash && performance.now() < this.flash.until) bad = this.flash.interval;
      if (bad && !this.infeasible && this.playing) this.bannersWhilePlaying = (this.bannersWhilePlaying || 0) + 1;
      this.infeasible = bad;
      this.page.showTransition(this.transition, bad, bad && tl.transitionOf(bad));
    }
    this.page.show(pos, k, tl.label(pos));
    this.dirty = true;
  }

  setKeyframe(k) {
    this.setPos(this.timeline.keyframePos(Math.max(0, Math.min(this.scene.keyframes.length - 1, k))));
  }

  /** Marks the links and obstacles of keyframe k's colliding pairs (none for k < 0). */
  highlightCollisions(k) {
    const key = k >= 0 ? this.scene.keyframes[k] : null;
    const p = key && key.posture >= 0 && !(key.waypoint >= 0) ? this.scene.postures[key.posture] : null;
    const names = new Set();
    for (const c of p ? p.collisions : []) { names.add(c.first); names.add(c.second); }
    let n = 0;
    for (const item of [...this.robot.visual.items, ...this.robot.collision.items]) {
      const on = names.has(item.userData.link);
      if (on || item.userData.highlighted) setHighlight(item, on);
      if (on) n++;
    }
    for (const [name, obj] of this.env.byName) {
      const on = names.has(name);
      if (on || obj.userData.highlighted) setHighlight(obj, on);
      if (on) n++;
    }
    this.highlighted = n;
  }

  setSpeed(s) {
    if (this.playing) this.anchor(performance.now());
    this.speed = s;
  }

  /** Where real-time playing counts from. */
  anchor(now) {
    this.playStart = now;
    this.playFrom = this.pos;
  }

  play() {
    if (this.pos >= this.timeline.end) this.setPos(0);
    this.playing = true;
    this.page.setPlaying(true);
    this.last = performance.now();
    this.anchor(this.last);
  }

  pause() {
    this.playing = false;
    this.page.setPlaying(false);
  }

  tick(now) {
    if (this.playing) {
      const tl = this.timeline;
      let p;
      if (tl.kind === 'trajectory') {
        // Wall-clock time: 1 s of trajectory a second at 1×, however fast frames come.
        p = this.playFrom + Math.max(now - this.playStart, 0) / 1000 * this.speed;
        const crossed = tl.infeasibleBetween(this.pos, Math.min(p, tl.end));
        if (crossed) this.flash = { interval: crossed, until: performance.now() + 1500 };
      } else {
        // A keyframe and its interpolated steps last 1 / speed s.
        const dt = Math.min(Math.max(now - this.last, 0) / 1000, 0.25);
        this.progress = (this.progress ?? this.pos) + dt * tl.stepsPerSecond(this.progress ?? this.pos, this.speed);
        p = Math.floor(this.progress);
      }
      this.last = now;
      this.shownAt = now;
      if (p >= tl.end) {
        this.setPos(tl.end);
        this.pause();
      } else if (p !== this.pos) {
        this.setPos(p);
      }
    } else {
      this.progress = undefined;
    }
    if (this.dirty) {
      this.renderer.render(this.world, this.camera);
      this.dirty = false;
      this.frames = (this.frames || 0) + 1;
    }
  }

  /** Counts of what is in the scene, for tests. */
  stats() {
    const meshes = (items) => items.filter((o) => o.isMesh).length;
    const info = this.renderer.info.render;
    const traj = this.scene.trajectory;
    const key = this.scene.keyframes[this.keyframe];
    return {
      mode: this.timeline.kind,
      visualMeshes: meshes(this.robot.visual.items),
      visualTriangles: this.robot.visual.triangles,
      collisionMeshes: meshes(this.robot.collision.items),
      missingMeshes: this.scene.missing_meshes.length,
      obstacles: { ...this.env.counts },
      steps: this.scene.steps.count,
      keyframes: this.scene.keyframes.length,
      postures: this.scene.postures.length,
      failedPostures: this.scene.postures.filter((p) => !p.success).length,
      position: this.pos,
      end: this.timeline.end,
      step: this.timeline.blendAt(this.pos).i,
      keyframe: this.keyframe,
      keyframeLabel: key.label,
      label: document.getElementById('nspg-step-label').textContent,
      record: document.getElementById('nspg-record').textContent,
      playing: this.playing,
      speed: this.speed,
      playStart: this.playStart,  // performance.now() when play() was pressed (or the speed set)
      shownAt: this.shownAt,      // performance.now() of the frame that placed the position shown
      contacts: this.contacts.counts.contacts,
      cones: this.contacts.counts.cones,
      wrenchArrows: this.contacts.counts.wrenchArrows,
      contactFrames: this.contacts.counts.frames,
      com: [...this.pose.com],
      collisionVisible: this.robot.collision.group.visible,
      highlighted: this.highlighted,
      infoFolded: this.page.folded(),
      following: !!this.follow,
      robotOnScreen: this.robotOnScreen(),
      transition: this.transition ? this.transition.label : null,
      infeasibleShown: this.page.bannerShown(),
      bannersWhilePlaying: this.bannersWhilePlaying || 0,  // times the banner came up while playing
      infeasibleIntervals: traj ? traj.infeasible.length : 0,
      splits: traj ? traj.splits.length : 0,
      framesRendered: this.frames || 0,
      drawCalls: info.calls,
      trianglesDrawn: info.triangles,
    };
  }
}

function start() {
  injectStyle();
  const root = document.getElementById('nspg-viewer') || document.body;
  document.getElementById('nspg-loading')?.remove();
  const raw = window.NSPG_SCENE;
  if (!raw) {
    showError(root, 'scene.js did not load: it must sit next to index.html (written by `nspg run` or `nspg view`).');
    return;
  }
  try {
    const viewer = new Viewer(root, decodeScene(raw));
    window.nspgViewer = {
      ready: true,
      stats: () => viewer.stats(),
      setPosition: (p) => { viewer.pause(); viewer.setPos(p); },
      setKeyframe: (k) => { viewer.pause(); viewer.setKeyframe(k); },
      setSpeed: (s) => viewer.setSpeed(s),
      frameRobot: () => viewer.frameRobot(),
      setFollow: (on) => { const b = document.getElementById('nspg-follow'); if (b.checked !== on) b.click(); },
      play: () => viewer.play(),
      pause: () => viewer.pause(),
      setVisible: (key, on) => viewer.setVisible(key, on),
      render: () => { viewer.dirty = true; viewer.tick(performance.now()); },
    };
  } catch (e) {
    showError(root, 'The nspg viewer failed: ' + (e && e.message ? e.message : e));
    throw e;
  }
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
else start();
