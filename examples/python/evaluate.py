#!/usr/bin/env python3
"""KITTI drift, ATE and RPE of an estimated trajectory against ground truth, from Python: the
figures cfear_eval prints. Either two trajectory files (KITTI, TUM or Boreas benchmark format,
paired by line), or a dataset folder whose ground truth is taken per scan.

    evaluate.py --gt gt/01.txt --est est/01.txt
    evaluate.py --dataset ../shared/data/oxford_tiny --est results/oxford_tiny/trajectory_kitti.txt
    evaluate.py --gt gt.txt --est est.txt --protocol boreas   # pyboreas 2-D: every 4th frame
"""

import argparse
import sys

import cfear


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--gt", help="ground-truth trajectory file")
    source.add_argument("--dataset", help="dataset folder with ground truth")
    parser.add_argument("--est", required=True, help="estimated trajectory file")
    parser.add_argument("--protocol", choices=["kitti", "boreas"], default="kitti")
    args = parser.parse_args()
    try:
        if args.dataset:
            scans = cfear.open_dataset(args.dataset)
            if scans.ground_truth is None:
                sys.exit(f"evaluate: error: {args.dataset}: no ground truth")
            gt = scans.ground_truth
        else:
            _, gt = cfear.read_trajectory(args.gt)
        _, est = cfear.read_trajectory(args.est)
        gt = gt[:len(est)]  # a run may cover the first scans only
        if args.protocol == "kitti":
            drift = cfear.kitti_drift(gt, est, step=10)
        else:
            drift = cfear.kitti_drift(gt, est, step=4, planar=True)
        errors = cfear.trajectory_errors(gt, est)
    except cfear.Error as error:
        sys.exit(f"evaluate: error: {error}")
    if len(drift.segments):
        print(f"drift {drift.translation_percent:.4f} % {drift.rotation_deg_per_100m:.4f} "
              f"deg/100m over {len(drift.segments)} segments")
    else:
        print("drift: the path is shorter than 100 m: no segment")
    print(f"ATE {errors.ate_rmse_m:.3f} m, RPE {errors.rpe_mean_m:.4f} m "
          f"{errors.rpe_mean_deg:.4f} deg, {len(est)} poses")


if __name__ == "__main__":
    main()
