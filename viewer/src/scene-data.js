// Decoding window.NSPG_SCENE (written by nspg, docs/viewer.md): base64 arrays to typed
// arrays, placements to per-step views.

/** The bytes of a base64 string, as an ArrayBuffer. */
function bytes(b64) {
  const s = atob(b64 || '');
  const u = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) u[i] = s.charCodeAt(i);
  return u.buffer;
}

export const f32 = (b64) => new Float32Array(bytes(b64));
export const u32 = (b64) => new Uint32Array(bytes(b64));
export const i32 = (b64) => new Int32Array(bytes(b64));

/**
 * The scene with its arrays decoded: steps.keyframe (Int32Array), steps.t, and the
 * placements as Float32Arrays of 7 numbers [x y z qx qy qz qw] per (step, item).
 */
export function decodeScene(raw) {
  const steps = raw.steps;
  return {
    ...raw,
    steps: {
      count: steps.count,
      keyframe: i32(steps.keyframe),
      t: f32(steps.t),
      visual: f32(steps.visual),
      collision: f32(steps.collision),
      frames: f32(steps.frames),
      com: f32(steps.com),
    },
  };
}

/** Keyframe index shown at a step: the nearest one (the step's own, or the next at t ≥ ½). */
export function nearestKeyframe(scene, step) {
  const k = scene.steps.keyframe[step];
  const t = scene.steps.t[step];
  return t >= 0.5 && k + 1 < scene.keyframes.length ? k + 1 : k;
}
