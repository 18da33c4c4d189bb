// Placements between two exported steps: positions interpolated linearly, orientations by
// slerp, into a buffer laid out as one step of the scene's arrays.

import { Quaternion } from 'three';

/**
 * Into `out` (7 per item): the placements of steps i and j of `data` ([x y z qx qy qz qw] per
 * (step, item), n items a step) blended by a ∈ [0, 1].
 */
export function blendPlacements(data, n, i, j, a, out) {
  const oi = 7 * i * n, oj = 7 * j * n;
  for (let k = 0; k < n; k++) {
    const o = 7 * k;
    for (let c = 0; c < 3; c++) out[o + c] = data[oi + o + c] + a * (data[oj + o + c] - data[oi + o + c]);
    Quaternion.slerpFlat(out, o + 3, data, oi + o + 3, data, oj + o + 3, a);
  }
  return out;
}

/** Into `out`: the 3-vectors of steps i and j of `data` (one a step) blended by a. */
export function blendPoint(data, i, j, a, out) {
  for (let c = 0; c < 3; c++) out[c] = data[3 * i + c] + a * (data[3 * j + c] - data[3 * i + c]);
  return out;
}
