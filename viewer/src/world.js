// The robot's meshes (visual and collision) and the environment's obstacles as three.js
// objects, and how a step's placements move the robot.

import * as THREE from 'three';
import { f32, u32 } from './scene-data.js';
import { shapeGeometry, triangleCount } from './shapes.js';

const HIGHLIGHT = new THREE.Color(0xff1a1a);

function colorOf(rgba) {
  return new THREE.Color(rgba[0], rgba[1], rgba[2]);
}

/** One Object3D per geometry of a list (visual or collision), in a group. */
function buildGeometries(list, materialFor) {
  const group = new THREE.Group();
  const items = [];
  let triangles = 0;
  for (const g of list) {
    const geometry = shapeGeometry(g.shape);
    const obj = geometry ? new THREE.Mesh(geometry, materialFor(g)) : new THREE.Object3D();
    obj.name = g.name;
    obj.userData = { link: g.link, missing: g.missing };
    obj.matrixAutoUpdate = true;
    triangles += triangleCount(geometry);
    group.add(obj);
    items.push(obj);
  }
  return { group, items, triangles };
}

/** The robot: visual meshes (URDF colours) and the checker's collision shapes. */
export function buildRobot(scene) {
  const visual = buildGeometries(scene.visual, (g) => {
    if (g.missing)
      return new THREE.MeshBasicMaterial({ color: 0xff00aa, wireframe: true });
    const a = g.color[3];
    return new THREE.MeshStandardMaterial({
      color: colorOf(g.color), roughness: 0.65, metalness: 0.15, flatShading: true,
      transparent: a < 1, opacity: a,
    });
  });
  const collision = buildGeometries(scene.collision, () =>
    new THREE.MeshStandardMaterial({
      color: 0xff9a1f, roughness: 0.8, transparent: true, opacity: 0.38, depthWrite: false,
      side: THREE.DoubleSide,
    }));
  collision.group.visible = false;
  for (const item of [...visual.items, ...collision.items])
    if (item.material) item.userData.baseEmissive = item.material.emissive?.clone();
  return { visual, collision };
}

/** Places the items of a list from the step's [x y z qx qy qz qw] placements. */
export function applyPlacements(items, data, step) {
  const n = items.length;
  for (let i = 0; i < n; i++) {
    const o = 7 * (step * n + i);
    items[i].position.set(data[o], data[o + 1], data[o + 2]);
    items[i].quaternion.set(data[o + 3], data[o + 4], data[o + 5], data[o + 6]);
  }
}

/** Marks (or unmarks) an object as in collision. */
export function setHighlight(obj, on) {
  const m = obj.material;
  if (!m) return;
  if (m.emissive) m.emissive.copy(on ? HIGHLIGHT : obj.userData.baseEmissive || new THREE.Color(0));
  if (m.emissiveIntensity !== undefined) m.emissiveIntensity = on ? 0.9 : 1;
  if (obj.userData.baseOpacity === undefined) obj.userData.baseOpacity = m.opacity;
  if (m.transparent) m.opacity = on ? Math.max(0.75, obj.userData.baseOpacity) : obj.userData.baseOpacity;
  obj.userData.highlighted = on;
}

function placed(obj, pose) {
  obj.position.set(...pose.position);
  obj.quaternion.set(...pose.quaternion);
  return obj;
}

/** Colours a point cloud by height. */
function heightColors(p) {
  let lo = Infinity, hi = -Infinity;
  for (let i = 2; i < p.length; i += 3) { lo = Math.min(lo, p[i]); hi = Math.max(hi, p[i]); }
  const c = new Float32Array(p.length);
  const col = new THREE.Color();
  for (let i = 0; i < p.length; i += 3) {
    const t = hi > lo ? (p[i + 2] - lo) / (hi - lo) : 0.5;
    col.setHSL(0.62 - 0.55 * t, 0.75, 0.5);
    c[i] = col.r; c[i + 1] = col.g; c[i + 2] = col.b;
  }
  return c;
}

/** An obstacle type as one word: box, halfspace, mesh, pointcloud ("half-space" too). */
export function obstacleType(t) {
  return String(t).toLowerCase().replace(/[^a-z]/g, '');
}

/** The obstacles: boxes, half-spaces (a large plane and a grid), meshes, point clouds. */
export function buildEnvironment(scene, extent) {
  const group = new THREE.Group();
  const byName = new Map();
  const counts = { box: 0, halfspace: 0, mesh: 0, pointcloud: 0, points: 0 };
  for (const o of scene.environment) {
    let obj;
    const type = obstacleType(o.type);
    if (type === 'box') {
      const g = new THREE.BoxGeometry(...o.size);
      obj = new THREE.Mesh(g, new THREE.MeshStandardMaterial({
        color: 0x8fa3b8, roughness: 0.9, transparent: true, opacity: 0.3, depthWrite: false,
      }));
      obj.add(new THREE.LineSegments(new THREE.EdgesGeometry(g),
        new THREE.LineBasicMaterial({ color: 0x445566 })));
    } else if (type === 'halfspace') {
      const size = Math.max(20, 4 * extent);
      obj = new THREE.Mesh(new THREE.PlaneGeometry(size, size), new THREE.MeshStandardMaterial({
        color: 0xd9d4c7, roughness: 1, side: THREE.DoubleSide, transparent: true, opacity: 0.85,
        polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
      }));
      const grid = new THREE.GridHelper(size, Math.round(size / 0.5), 0x8a8578, 0xb8b3a6);
      grid.rotation.x = Math.PI / 2;  // three's grid lies in xz; the plane's frame has z up
      obj.add(grid);
    } else if (type === 'mesh') {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(f32(o.mesh.vertices), 3));
      g.setIndex(new THREE.BufferAttribute(u32(o.mesh.triangles), 1));
      g.computeVertexNormals();
      obj = new THREE.Mesh(g, new THREE.MeshStandardMaterial({
        color: 0x9c8f7a, roughness: 0.9, flatShading: true, side: THREE.DoubleSide,
      }));
    } else if (type === 'pointcloud') {
      const p = f32(o.points);
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(p, 3));
      g.setAttribute('color', new THREE.BufferAttribute(heightColors(p), 3));
      obj = new THREE.Points(g, new THREE.PointsMaterial({ size: 0.025, vertexColors: true }));
      counts.points += p.length / 3;
    } else {
      continue;
    }
    // A cloud's points are in the world already; the other shapes sit at their pose.
    if (type !== 'pointcloud') placed(obj, o.pose);
    obj.name = o.name;
    obj.userData = { obstacle: o };
    if (obj.material) obj.userData.baseEmissive = obj.material.emissive?.clone();
    counts[type] += 1;
    group.add(obj);
    byName.set(o.name, obj);
  }
  return { group, byName, counts };
}
