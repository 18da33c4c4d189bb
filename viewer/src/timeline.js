// The two timelines of the page, each mapping a position to the steps to show: the posture
// timeline (a run without transitions: the position is a step, keyframes stepped through) and
// the trajectory timeline (the position is a time in s, placements interpolated between the
// exported steps and played in real time).

/** Index of the last element of a sorted array ≤ x (0 when x is before the first). */
function lastAtOrBefore(a, x) {
  let lo = 0, hi = a.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (a[mid] <= x) lo = mid; else hi = mid - 1;
  }
  return lo;
}

export class PostureTimeline {
  constructor(scene) {
    this.scene = scene;
    this.kind = 'postures';
    this.end = Math.max(scene.steps.count - 1, 0);
  }

  clamp(pos) { return Math.max(0, Math.min(this.end, Math.round(pos))); }

  /** The steps shown at a position: i and j blended by a (here one step, a = 0). */
  blendAt(pos) { const i = this.clamp(pos); return { i, j: i, a: 0 }; }

  /** The keyframe shown: the step's own, or the next at t ≥ ½. */
  keyframeAt(pos) {
    const s = this.clamp(pos), st = this.scene.steps;
    const k = st.keyframe[s];
    return st.t[s] >= 0.5 && k + 1 < this.scene.keyframes.length ? k + 1 : k;
  }

  /** At a keyframe itself (not between two). */
  atKeyframe(pos) { return this.scene.steps.t[this.clamp(pos)] === 0; }

  keyframePos(k) { return this.scene.keyframes[k].step; }

  /** The keyframe before (d < 0) or after (d > 0) the position. */
  neighbourKeyframe(pos, d) {
    const s = this.clamp(pos), st = this.scene.steps;
    const k = st.keyframe[s];
    const target = d > 0 ? this.keyframeAt(pos) + 1 : st.t[s] === 0 ? k - 1 : k;
    return Math.max(0, Math.min(this.scene.keyframes.length - 1, target));
  }

  /** Steps a second at `speed` keyframes a second, at a position. */
  stepsPerSecond(pos, speed) {
    const keys = this.scene.keyframes, k = this.scene.steps.keyframe[this.clamp(pos)];
    const span = (keys[k + 1]?.step ?? this.scene.steps.count) - keys[k].step;
    return speed * Math.max(span, 1);
  }

  label(pos) {
    const s = this.clamp(pos), st = this.scene.steps, keys = this.scene.keyframes;
    const k = st.keyframe[s];
    return st.t[s] > 0 ? `${keys[k].label} → ${keys[k + 1].label} (${Math.round(100 * st.t[s])} %)` : keys[k].label;
  }
}

export class TrajectoryTimeline {
  constructor(scene) {
    this.scene = scene;
    this.kind = 'trajectory';
    this.traj = scene.trajectory;
    this.end = this.traj.duration;
    this.keyTimes = scene.keyframes.map((k) => k.time);
  }

  clamp(pos) { return Math.max(0, Math.min(this.end, pos)); }

  /** Steps i and j around time t and the fraction a between them (none across a split). */
  blendAt(pos) {
    const t = this.clamp(pos), st = this.scene.steps;
    const i = lastAtOrBefore(st.time, t);
    const j = i + 1;
    if (j >= st.count || st.piece[j] !== st.piece[i] || !(st.time[j] > st.time[i])) return { i, j: i, a: 0 };
    return { i, j, a: Math.min(1, Math.max(0, (t - st.time[i]) / (st.time[j] - st.time[i]))) };
  }

  /** The keyframe nearest to t within its piece. */
  keyframeAt(pos) {
    const t = this.clamp(pos), keys = this.scene.keyframes;
    const k = lastAtOrBefore(this.keyTimes, t);
    const n = keys[k + 1];
    return n && n.piece === keys[k].piece && t - keys[k].time >= 0.5 * (n.time - keys[k].time) ? k + 1 : k;
  }

  atKeyframe(pos) {
    const t = this.clamp(pos), k = this.keyframeAt(t);
    return Math.abs(this.keyTimes[k] - t) < 1e-6;
  }

  keyframePos(k) { return this.keyTimes[k]; }

  /** The keyframe before or after the position; at keyframe `current`, the one beside it. */
  neighbourKeyframe(pos, d, current) {
    const t = this.clamp(pos), n = this.keyTimes.length;
    if (current !== undefined && Math.abs(this.keyTimes[current] - t) < 1e-6)
      return Math.max(0, Math.min(n - 1, current + Math.sign(d)));
    if (d > 0) {
      const k = this.keyTimes.findIndex((x) => x > t + 1e-6);
      return k < 0 ? n - 1 : k;
    }
    for (let k = n - 1; k >= 0; k--) if (this.keyTimes[k] < t - 1e-6) return k;
    return 0;
  }

  /** The transition the time is inside (its ends excluded), or null. */
  transitionAt(pos) {
    const t = this.clamp(pos);
    return this.traj.transitions.find((x) => x.interpolated && x.t0 !== null && x.t1 !== null &&
      x.t0 + 1e-6 < t && t < x.t1 - 1e-6) || null;
  }

  /** The infeasible interval [t0, t1] the time is in, or null. */
  infeasibleAt(pos) {
    const t = this.clamp(pos);
    return this.traj.infeasible.find(([a, b]) => a <= t && t <= b) || null;
  }

  /** The first infeasible interval that [a, b] overlaps, or null. */
  infeasibleBetween(a, b) {
    const lo = Math.min(a, b), hi = Math.max(a, b);
    return this.traj.infeasible.find(([x, y]) => x <= hi && lo <= y) || null;
  }

  /** The transition an infeasible interval is of. */
  transitionOf(interval) {
    return this.traj.transitions.find((x) => x.interpolated && x.t0 === interval[0] && x.t1 === interval[1]) || null;
  }

  label(pos) {
    const t = this.clamp(pos), keys = this.scene.keyframes;
    const k = lastAtOrBefore(this.keyTimes, t);
    const at = Math.abs(this.keyTimes[k] - t) < 1e-6;
    const n = keys[k + 1];
    const where = at || !n || n.piece !== keys[k].piece ? keys[k].label : `${keys[k].label} → ${n.label}`;
    return `${t.toFixed(2)} / ${this.end.toFixed(2)} s · ${where}`;
  }
}

/** The timeline of a scene: the trajectory's when it has one. */
export function timelineOf(scene) {
  return scene.trajectory ? new TrajectoryTimeline(scene) : new PostureTimeline(scene);
}
