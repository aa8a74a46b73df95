#!/usr/bin/env python3
"""One scan's k-strongest points and CFEAR surface points (with their normals), plotted with
matplotlib when it is installed; without it the arrays are still computed and summarised.

    plot_scan.py ../shared/data/oxford_tiny --index 5 --out scan.png
    plot_scan.py --simulate forest --out scan.png
"""

import argparse
import sys

import numpy as np

import cfear


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", nargs="?", help="dataset folder")
    parser.add_argument("--simulate", metavar="SCENE")
    parser.add_argument("--index", type=int, default=0, help="which scan")
    parser.add_argument("--k", type=int, default=12)
    parser.add_argument("--z-min", type=float, default=60.0)
    parser.add_argument("--grid-m", type=float, default=3.0, help="surface point grid size r")
    parser.add_argument("--out", default="scan.png")
    args = parser.parse_args()
    if (args.folder is None) == (args.simulate is None):
        parser.error("give a dataset folder or --simulate SCENE")
    try:
        scans = (cfear.simulate(args.simulate, length_m=100.0) if args.simulate
                 else cfear.open_dataset(args.folder))
        scan = scans[args.index]
    except (cfear.Error, IndexError) as error:
        sys.exit(f"plot_scan: error: {error}")
    points = cfear.k_strongest_points(scan, k=args.k, z_min=args.z_min)
    features = cfear.surface_features(points, grid_resolution_m=args.grid_m)
    means, normals = features["means"], features["normals"]
    reach = np.hypot(points[:, 0], points[:, 1]).max() if len(points) else 0.0
    print(f"plot_scan: {scans.name} scan {scan.name}: {len(points)} points (out to {reach:.0f} m), "
          f"{len(means)} surface points, median planarity "
          f"{np.median(features['planarity']) if len(means) else 0:.2f}")
    try:
        import matplotlib
    except ImportError:
        print("plot_scan: matplotlib is not installed: no figure (pip install matplotlib)")
        return
    matplotlib.use("Agg")  # files only, no display needed
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(8, 8))
    axes.scatter(points[:, 0], points[:, 1], s=1, c=points[:, 2], cmap="viridis", label="points")
    axes.quiver(means[:, 0], means[:, 1], normals[:, 0], normals[:, 1], color="red",
                scale=40, width=0.002, label="surface normals")
    axes.set_aspect("equal")
    axes.set_xlabel("x (m, forward)")
    axes.set_ylabel("y (m, left)")
    axes.set_title(f"{scans.name} {scan.name}")
    axes.legend(loc="upper right")
    figure.savefig(args.out, dpi=120)
    print(f"plot_scan: wrote {args.out}")


if __name__ == "__main__":
    main()
