#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Draws a slice of a reachability map and a base placement with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/map_and_placement.py \
        ../shared/robots/ur5/ur5.urdf --base base_link --tip tool0 -o ur5.png

Builds the arm's map (or reads one with --map), finds the best bases for three task poses on a
table in front of the robot, and writes one figure: the slice y = 0 of the map coloured by the
reachability index D in the paper's five classes, and a top view of the tasks and the bases.
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import BoundaryNorm, ListedColormap  # noqa: E402

import reuleaux  # noqa: E402

# red < 20 <= yellow < 40 <= green < 60 <= sky blue < 80 <= blue
CLASSES = ListedColormap(["#d62728", "#f2c200", "#2ca02c", "#56b4e9", "#1f3fbf"])
CLASS_NORM = BoundaryNorm([0, 20, 40, 60, 80, 100], CLASSES.N, clip=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("urdf")
    parser.add_argument("--base")
    parser.add_argument("--tip")
    parser.add_argument("--map", help="a reachability map file (default: build one)")
    parser.add_argument("--resolution", type=float, default=0.1)
    parser.add_argument("-o", "--output", default="map_and_placement.png")
    args = parser.parse_args()

    arm = reuleaux.Robot.from_urdf(args.urdf).chain(args.base, args.tip)
    if args.map:
        fmap = reuleaux.Map.load(args.map)
    else:
        fmap = reuleaux.build_map(
            arm, resolution=args.resolution,
            progress=lambda p: print(f"\r{p.voxels_done}/{p.voxels_total} voxels", end="",
                                     flush=True))
        print()

    # Three tool poses pointing down, 0.6 m in front of the world origin.
    down = np.pi
    tasks = np.stack([reuleaux.pose_rpy(0.6, y, 0.1, down, 0, 0) for y in (-0.2, 0.0, 0.2)])
    result = reuleaux.place(arm, fmap.inverse(), tasks, method="pca", count=3)
    print(result)

    fig, (ax_map, ax_top) = plt.subplots(1, 2, figsize=(12, 5.5))
    centres, d = fmap.centres, fmap.d
    in_slice = np.abs(centres[:, 1]) <= fmap.resolution / 2
    size = fmap.resolution
    for (x, _, z), value in zip(centres[in_slice], d[in_slice]):
        ax_map.add_patch(plt.Rectangle((x - size / 2, z - size / 2), size, size,
                                       color=CLASSES(CLASS_NORM(value))))
    ax_map.set_xlim(centres[:, 0].min() - size, centres[:, 0].max() + size)
    ax_map.set_ylim(centres[:, 2].min() - size, centres[:, 2].max() + size)
    ax_map.set_aspect("equal")
    ax_map.set(title=f"{arm.robot_name}: slice y = 0 of the reachability map", xlabel="x (m)",
               ylabel="z (m)")
    fig.colorbar(plt.cm.ScalarMappable(norm=CLASS_NORM, cmap=CLASSES), ax=ax_map,
                 boundaries=[0, 20, 40, 60, 80, 100], label="reachability index D (%)")

    ax_top.scatter(tasks[:, 0, 3], tasks[:, 1, 3], marker="x", color="k", label="tasks")
    for rank, base in enumerate(result.bases, 1):
        x, y, _ = base.position
        yaw = np.arctan2(base.pose[1, 0], base.pose[0, 0])
        ax_top.arrow(x, y, 0.1 * np.cos(yaw), 0.1 * np.sin(yaw), width=0.01,
                     color=plt.cm.viridis(rank / (len(result.bases) + 1)))
        ax_top.annotate(str(rank), (x, y), textcoords="offset points", xytext=(4, -12))
        print(f"base {rank}: ({x:.3f}, {y:.3f}) m, yaw {np.degrees(yaw):.1f} deg, "
              f"{base.reached}/{len(tasks)} tasks, score {base.score:.1f}")
    ax_top.set_aspect("equal")
    ax_top.margins(0.25)
    ax_top.set(title="base placement, top view (arrows: base x axis, by rank)", xlabel="x (m)",
               ylabel="y (m)")
    ax_top.legend(loc="best")
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
