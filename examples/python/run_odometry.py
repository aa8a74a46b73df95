#!/usr/bin/env python3
"""CFEAR odometry over a dataset folder (or a simulated drive) from Python, written in the
pyboreas (Boreas odometry benchmark) format: <out>/<sequence>.txt, one line per scan,
"<file stamp us> T_rk_r0 (3x4, row-major)", which pyboreas' evaluation reads.

    run_odometry.py ../shared/data/oxford_tiny --out results_py
    run_odometry.py --simulate urban --length-m 200 --out results_py --set k=16
"""

import argparse
import pathlib
import sys
import time

import cfear


def override(text):
    key, sep, value = text.partition("=")
    if not sep:
        raise argparse.ArgumentTypeError(f"--set needs key=value, got '{text}'")
    return key, value


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", nargs="?", help="dataset folder (Oxford, Boreas, MulRan, RADIATE)")
    parser.add_argument("--simulate", metavar="SCENE", help="a simulated drive instead")
    parser.add_argument("--length-m", type=float, default=200.0)
    parser.add_argument("--preset", default="cfear-ctf-s10")
    parser.add_argument("--set", type=override, action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--out", required=True, type=pathlib.Path)
    args = parser.parse_args()
    if (args.folder is None) == (args.simulate is None):
        parser.error("give a dataset folder or --simulate SCENE")

    try:
        scans = (cfear.simulate(args.simulate, length_m=args.length_m) if args.simulate
                 else cfear.open_dataset(args.folder))
        odometry = cfear.RadarOdometry(args.preset, dataset=scans.kind, **dict(args.set))
        start = time.perf_counter()
        fallbacks = 0
        for scan in scans:
            fallbacks += odometry.process(scan).fallback
        seconds = time.perf_counter() - start
        _, poses = odometry.trajectory()
        args.out.mkdir(parents=True, exist_ok=True)
        # The benchmark names each scan by its file stamp, not by the mid-sweep time.
        output = args.out / f"{scans.name}.txt"
        cfear.write_trajectory(str(output), scans.scan_stamps_us[:len(poses)], poses, "boreas")
    except cfear.Error as error:  # the tools' one-line message
        sys.exit(f"run_odometry: error: {error}")
    print(f"run_odometry: {scans.name}, {len(poses)} scans in {seconds:.1f} s, "
          f"{fallbacks} fallbacks, wrote {output}")


if __name__ == "__main__":
    main()
