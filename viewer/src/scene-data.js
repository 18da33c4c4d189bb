// Decoding window.NSPG_SCENE (written by nspg, docs/viewer.md): base64 arrays to typed
// arrays, placements to per-step views, and what a keyframe stands on.

/** The bytes of a base64 string, as an ArrayBuffer. */
function bytes(b64) {
  const s = atob(b64 || '');
  const u = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) u[i] = s.charCodeAt(i);
  return u.buffer;
}

export const f32 = (b64) => new Float32Array(bytes(b64));
export const f64 = (b64) => new Float64Array(bytes(b64));
export const u32 = (b64) => new Uint32Array(bytes(b64));
export const i32 = (b64) => new Int32Array(bytes(b64));

/**
 * The scene with its arrays decoded: the placements as Float32Arrays of 7 numbers
 * [x y z qx qy qz qw] per (step, item), the CoM as 3 per step; a trajectory's steps.time (s)
 * and steps.piece, the posture timeline's steps.keyframe and steps.t.
 */
export function decodeScene(raw) {
  const steps = raw.steps;
  const common = {
    count: steps.count,
    visual: f32(steps.visual),
    collision: f32(steps.collision),
    frames: f32(steps.frames),
    com: f32(steps.com),
  };
  const decoded = raw.trajectory
    ? { ...common, time: f64(steps.time), piece: i32(steps.piece) }
    : { ...common, keyframe: i32(steps.keyframe), t: f32(steps.t) };
  return { ...raw, steps: decoded };
}

/**
 * What keyframe k stands on: a posture's record, a waypoint's stance (no statics), or null
 * for the start.
 */
export function keyframeStance(scene, k) {
  const key = scene.keyframes[k];
  if (!key || key.posture < 0) return null;
  const p = scene.postures[key.posture];
  if (key.waypoint === undefined || key.waypoint < 0) return p;
  const t = scene.trajectory.transitions.find((x) => x.to === key.posture);
  const w = t && t.waypoints[key.waypoint];
  return w ? { stance: w.stance, stability_stance: [], wrenches: [] } : null;
}
