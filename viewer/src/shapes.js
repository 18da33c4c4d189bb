// three.js geometry of the shapes nspg exports (scene_export.hpp: mesh, hull, box, cylinder,
// sphere, capsule). Cylinders and capsules run along z, as in URDF and Coal.

import * as THREE from 'three';
import { ConvexGeometry } from 'three/addons/geometries/ConvexGeometry.js';
import { f32, u32 } from './scene-data.js';

/** A BufferGeometry of a shape, or null when it has nothing to draw. */
export function shapeGeometry(shape) {
  const s = shape.size || [0, 0, 0];
  switch (shape.type) {
    case 'mesh': {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(f32(shape.vertices), 3));
      const idx = u32(shape.triangles);
      if (idx.length === 0) return null;
      g.setIndex(new THREE.BufferAttribute(idx, 1));
      g.computeVertexNormals();
      return g;
    }
    case 'hull': {
      const p = f32(shape.vertices);
      const pts = [];
      for (let i = 0; i + 2 < p.length; i += 3) pts.push(new THREE.Vector3(p[i], p[i + 1], p[i + 2]));
      if (pts.length < 4) return null;
      return new ConvexGeometry(pts);
    }
    case 'box':
      return new THREE.BoxGeometry(s[0], s[1], s[2]);
    case 'cylinder':
      return new THREE.CylinderGeometry(s[0], s[0], s[2], 32).rotateX(Math.PI / 2);
    case 'capsule':
      return new THREE.CapsuleGeometry(s[0], s[2], 8, 24).rotateX(Math.PI / 2);
    case 'sphere':
      return new THREE.SphereGeometry(s[0], 24, 16);
    default:
      return null;
  }
}

/** Triangles of a geometry (for the page's statistics). */
export function triangleCount(g) {
  if (!g) return 0;
  return (g.index ? g.index.count : g.attributes.position.count) / 3;
}
