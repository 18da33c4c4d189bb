#!/usr/bin/env python3
"""Simulated Lidar scan of the paper's narrow corridor (Rossini et al. 2021, section 6.2).

Models a spinning multi-beam Lidar (Velodyne-like: RINGS beams evenly spread over
+-ELEVATION degrees, one firing every AZIMUTH_STEP degrees over a full turn, range <= MAX_RANGE)
carried along the corridor's centre line y = 0 at HEIGHT, the scans of every sensor position
aggregated in the world frame, as a robot walking through would. The scene: the floor z = 0
(a FLOOR_X x FLOOR_Y rectangle around the corridor) and two walls 1.8 m high bounding a free
space 0.7 m wide from x = -1 to x = 4 (the boxes of examples/centauro_corridor.yaml, longer):
  wall_left  centre [1.5,  0.45, 0.9], size [5.0, 0.2, 1.8]
  wall_right centre [1.5, -0.45, 0.9], size [5.0, 0.2, 1.8]
Each ray is cast exactly against the boxes and the floor and keeps its first hit, so points lie
only on surfaces a sensor sees (the walls' inner faces and the floor). Gaussian range noise of
sigma NOISE moves each point along its ray; a voxel grid then keeps one point (the centroid) per
VOXEL cube. Output: binary little-endian PLY, vertex properties float x, y, z.

`--scene short` is the authors' setting instead (their scan, issue 25): the same 0.7 m wide,
1.8 m high corridor only 1.05 m long (x from 0 to 1.05) behind a front panel, a wall 0.1 m thick
across x = -0.1..0 with the corridor as its opening (the boxes of
scenarios/*_corridor_short_plan.yaml).

  .venv/bin/python scripts/make_lidar_corridor.py --out scenarios/data/corridor_lidar.ply
  .venv/bin/python scripts/make_lidar_corridor.py --scene short --sensor-x -1.0 0.0 1.0 2.0 \
      --out scenarios/data/corridor_short_lidar.ply
"""
import argparse
import os
import sys

import numpy as np

SCENES = {  # (centre, size) of each box, m
    "long": [
        (np.array([1.5, 0.45, 0.9]), np.array([5.0, 0.2, 1.8])),
        (np.array([1.5, -0.45, 0.9]), np.array([5.0, 0.2, 1.8])),
    ],
    "short": [
        (np.array([0.525, 0.45, 0.9]), np.array([1.05, 0.2, 1.8])),
        (np.array([0.525, -0.45, 0.9]), np.array([1.05, 0.2, 1.8])),
        (np.array([-0.05, 1.175, 0.9]), np.array([0.1, 1.65, 1.8])),
        (np.array([-0.05, -1.175, 0.9]), np.array([0.1, 1.65, 1.8])),
    ],
}
FLOOR_X = (-3.0, 6.0)  # the floor's extent, m
FLOOR_Y = (-3.0, 3.0)


def ray_directions(rings, elevation_deg, azimuth_step_deg):
    el = np.radians(np.linspace(-elevation_deg, elevation_deg, rings))
    az = np.radians(np.arange(0.0, 360.0, azimuth_step_deg))
    el, az = np.meshgrid(el, az, indexing="ij")
    return np.stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)], -1).reshape(-1, 3)


def hit_box(origin, d, centre, size):
    """Distance along each unit ray d from origin to the box's surface (slab method), inf if none."""
    lo, hi = centre - size / 2 - origin, centre + size / 2 - origin
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = lo / d, hi / d
    # a ray parallel to a slab: inside it -> [-inf, inf], outside -> empty
    par = d == 0
    inside = (lo <= 0) & (hi >= 0)
    t1 = np.where(par, np.where(inside, -np.inf, np.inf), t1)
    t2 = np.where(par, np.where(inside, np.inf, -np.inf), t2)
    t_near = np.minimum(t1, t2).max(axis=1)
    t_far = np.maximum(t1, t2).min(axis=1)
    return np.where((t_near <= t_far) & (t_near > 0), t_near, np.inf)


def hit_floor(origin, d):
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(d[:, 2] < 0, -origin[2] / d[:, 2], np.inf)
    p = origin + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    ok = (p[:, 0] >= FLOOR_X[0]) & (p[:, 0] <= FLOOR_X[1]) & (p[:, 1] >= FLOOR_Y[0]) & (p[:, 1] <= FLOOR_Y[1])
    return np.where(ok, t, np.inf)


def scan(origin, d, max_range, noise, rng, walls):
    t = hit_floor(origin, d)
    for centre, size in walls:
        t = np.minimum(t, hit_box(origin, d, centre, size))
    keep = t <= max_range
    r = t[keep] + rng.normal(0.0, noise, keep.sum()) if noise > 0 else t[keep]
    return origin + r[:, None] * d[keep]


def voxel_downsample(points, voxel):
    key = np.floor(points / voxel).astype(np.int64)
    _, inverse, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    sums = np.zeros((counts.size, 3))
    np.add.at(sums, inverse.ravel(), points)
    return sums / counts[:, None]


def write_ply(path, points):
    header = ("ply\nformat binary_little_endian 1.0\n"
              "comment simulated Lidar scan of a corridor (scripts/make_lidar_corridor.py)\n"
              f"element vertex {len(points)}\nproperty float x\nproperty float y\nproperty float z\n"
              "end_header\n")
    with open(path, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(np.ascontiguousarray(points, dtype="<f4").tobytes())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True, help="output PLY file")
    ap.add_argument("--seed", type=int, default=0, help="seed of the range noise")
    ap.add_argument("--scene", choices=sorted(SCENES), default="long",
                    help="long: the 5 m corridor; short: 1.05 m behind a front panel")
    ap.add_argument("--sensor-x", type=float, nargs="+", default=[-0.5, 0.5, 1.5, 2.5, 3.5],
                    help="sensor positions along the centre line, m")
    ap.add_argument("--height", type=float, default=1.0, help="sensor height, m")
    ap.add_argument("--rings", type=int, default=64)
    ap.add_argument("--elevation", type=float, default=30.0, help="beams over +-this, degrees")
    ap.add_argument("--azimuth-step", type=float, default=0.1, help="degrees")
    ap.add_argument("--max-range", type=float, default=10.0, help="m")
    ap.add_argument("--noise", type=float, default=0.005, help="range noise sigma, m (0: none)")
    ap.add_argument("--voxel", type=float, default=0.01, help="voxel size, m (0: no downsampling)")
    a = ap.parse_args()

    rng = np.random.default_rng(a.seed)
    d = ray_directions(a.rings, a.elevation, a.azimuth_step)
    clouds = [scan(np.array([x, 0.0, a.height]), d, a.max_range, a.noise, rng, SCENES[a.scene])
              for x in a.sensor_x]
    points = np.concatenate(clouds)
    raw = len(points)
    if a.voxel > 0:
        points = voxel_downsample(points, a.voxel)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    write_ply(a.out, points)
    print(f"{a.out}: {len(points)} points ({raw} returns from {len(a.sensor_x)} scans of "
          f"{len(d)} rays), {os.path.getsize(a.out)} bytes")
    print("command:", " ".join([sys.executable, *sys.argv]))


if __name__ == "__main__":
    main()
