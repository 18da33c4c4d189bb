// nspg's result viewer: reads window.NSPG_SCENE (scene.js, written by `nspg run` / `nspg
// view`), draws the robot, the environment and the contacts, and steps through the postures.
// Exposes window.nspgViewer for tests and scripting.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { ContactOverlay } from './contacts.js';
import { decodeScene, nearestKeyframe } from './scene-data.js';
import { injectStyle } from './style.js';
import { buildPage, showError } from './ui.js';
import { applyPlacements, buildEnvironment, buildRobot, setHighlight } from './world.js';

class Viewer {
  constructor(root, scene) {
    this.root = root;
    this.scene = scene;
    this.step = 0;
    this.playing = false;
    this.speed = 2;  // keyframes per second
    this.dirty = true;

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
    const box = this.robotPathBox();
    const size = box.getSize(new THREE.Vector3());
    this.env = buildEnvironment(scene, Math.max(size.x, size.y, size.z, 1));
    this.world.add(this.env.group);
    this.overlayRoot = new THREE.Group();
    this.world.add(this.overlayRoot);
    this.contacts = new ContactOverlay(scene, this.overlayRoot);

    this.camera = new THREE.PerspectiveCamera(45, 1, 0.02, 500);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => { this.dirty = true; });
    this.frameView(box);

    this.page = buildPage(root, scene, {
      onStep: (s) => { this.pause(); this.setStep(s); },
      onPlay: () => (this.playing ? this.pause() : this.play()),
      onKeyframe: (d) => { this.pause(); this.stepKeyframe(d); },
      onSpeed: (s) => { this.speed = s; },
      onToggle: (key, on) => this.setVisible(key, on),
    });
    window.addEventListener('resize', () => this.resize());
    window.addEventListener('keydown', (e) => {
      if (e.target instanceof HTMLInputElement && e.target.type !== 'range') return;
      if (e.key === ' ') { e.preventDefault(); this.playing ? this.pause() : this.play(); }
      if (e.key === 'ArrowRight') { e.preventDefault(); this.pause(); this.stepKeyframe(1); }
      if (e.key === 'ArrowLeft') { e.preventDefault(); this.pause(); this.stepKeyframe(-1); }
    });
    this.resize();
    this.setStep(scene.keyframes.length > 1 ? scene.keyframes[1].step : 0);
    this.last = performance.now();
    this.progress = this.step;
    const loop = (now) => {
      this.tick(now);
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  }

  /** Bounding box of every robot geometry's origin over all steps, and the boxes. */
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
    b.expandByScalar(0.3);
    return b;
  }

  frameView(box) {
    const c = box.getCenter(new THREE.Vector3());
    const r = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1);
    const d = r / Math.tan((this.camera.fov * Math.PI) / 360) * 0.9;
    this.camera.position.set(c.x - 0.55 * d, c.y - 0.6 * d, c.z + 0.62 * d);
    this.controls.target.copy(c);
    this.controls.update();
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

  /** Shows step s: placements, the nearest keyframe's stance and record, collisions. */
  setStep(s) {
    const st = this.scene.steps;
    s = Math.max(0, Math.min(st.count - 1, Math.round(s)));
    this.step = s;
    this.progress = s;
    applyPlacements(this.robot.visual.items, st.visual, s);
    applyPlacements(this.robot.collision.items, st.collision, s);
    const k = nearestKeyframe(this.scene, s);
    if (k !== this.keyframe) {
      this.keyframe = k;
      this.contacts.showKeyframe(k);
      this.page.showRecord(k);
    }
    this.contacts.showStep(s);
    this.highlightCollisions(st.t[s] === 0 ? k : -1);
    this.page.setStep(s, st.keyframe[s], st.t[s]);
    this.dirty = true;
  }

  /** Marks the links and obstacles of keyframe k's colliding pairs (none for k < 0). */
  highlightCollisions(k) {
    const p = k >= 0 && this.scene.keyframes[k].posture >= 0 ? this.scene.postures[this.scene.keyframes[k].posture] : null;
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

  stepKeyframe(d) {
    const keys = this.scene.keyframes;
    // Next: the keyframe after the one shown; previous: the one before it, or the one the
    // interpolation started from.
    const k = this.scene.steps.keyframe[this.step];
    const atKey = this.scene.steps.t[this.step] === 0;
    const target = d > 0 ? this.keyframe + 1 : atKey ? k - 1 : k;
    this.setStep(keys[Math.max(0, Math.min(keys.length - 1, target))].step);
  }

  play() {
    if (this.step >= this.scene.steps.count - 1) this.setStep(0);
    this.playing = true;
    this.page.setPlaying(true);
    this.last = performance.now();
  }

  pause() {
    this.playing = false;
    this.page.setPlaying(false);
  }

  tick(now) {
    const dt = Math.min((now - this.last) / 1000, 0.25);
    this.last = now;
    if (this.playing) {
      // A keyframe and its interpolated steps last 1 / speed s.
      const k = this.scene.steps.keyframe[this.step];
      const span = (this.scene.keyframes[k + 1]?.step ?? this.scene.steps.count) - this.scene.keyframes[k].step;
      this.progress += dt * this.speed * Math.max(span, 1);
      const s = Math.floor(this.progress);
      if (s >= this.scene.steps.count - 1) {
        this.setStep(this.scene.steps.count - 1);
        this.pause();
      } else if (s !== this.step) {
        const p = this.progress;
        this.setStep(s);
        this.progress = p;
      }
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
    return {
      visualMeshes: meshes(this.robot.visual.items),
      visualTriangles: this.robot.visual.triangles,
      collisionMeshes: meshes(this.robot.collision.items),
      missingMeshes: this.scene.missing_meshes.length,
      obstacles: { ...this.env.counts },
      steps: this.scene.steps.count,
      keyframes: this.scene.keyframes.length,
      postures: this.scene.postures.length,
      failedPostures: this.scene.postures.filter((p) => !p.success).length,
      step: this.step,
      keyframe: this.keyframe,
      playing: this.playing,
      contacts: this.contacts.counts.contacts,
      cones: this.contacts.counts.cones,
      wrenchArrows: this.contacts.counts.wrenchArrows,
      contactFrames: this.contacts.counts.frames,
      com: this.contacts.comAt(this.step),
      collisionVisible: this.robot.collision.group.visible,
      highlighted: this.highlighted,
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
      setStep: (s) => viewer.setStep(s),
      setKeyframe: (k) => viewer.setStep(viewer.scene.keyframes[k].step),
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
