#!/usr/bin/env python3
# (Not beside python/cfear: the script folder comes first on sys.path and the source package,
# which lacks the compiled extension, would shadow the built one.)
"""What calling the odometry from Python costs on top of the C++ call.

The scans of bench_odometry (a simulated 600 m urban drive, its first 300 scans, rendered
before timing) go through cfear.RadarOdometry.process; after a warm-up of 40 scans (the
keyframe FIFO full, as bench_odometry) every call is timed from Python (time.perf_counter
around process(): argument conversion, GIL release, the C++ call, the report object) and
compared with the time the C++ pipeline measured for the same call inside
RadarOdometry::process (ScanReport.process_ms). Both come from the same call, so the machine's
load cancels out; bench_odometry's own median (run it alongside, same scans and preset) gives
the figure of a pure C++ caller.

    PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/bench_overhead.py [--preset cfear-3-p2d]
    build/tests/benchmarks/bench_odometry --benchmark_filter=ctf_s10
"""

import argparse
import statistics
import time

import cfear


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--preset", default="cfear-ctf-s10")
    parser.add_argument("--scans", type=int, default=300)
    parser.add_argument("--repetitions", type=int, default=3)
    args = parser.parse_args()

    drive = cfear.simulate("urban", length_m=600.0)
    scans = [drive[i] for i in range(min(args.scans, len(drive)))]
    warmup = 40
    python_ms, cpp_ms = [], []
    for _ in range(args.repetitions):
        odometry = cfear.RadarOdometry(args.preset)
        for scan in scans[:warmup]:
            odometry.process(scan)
        for scan in scans[warmup:]:
            start = time.perf_counter()
            report = odometry.process(scan)
            python_ms.append(1e3 * (time.perf_counter() - start))
            cpp_ms.append(report.process_ms)

    overhead_us = [1e3 * (p - c) for p, c in zip(python_ms, cpp_ms)]
    total_ratio = sum(python_ms) / sum(cpp_ms)
    print(f"bench_overhead: {args.preset}, {len(python_ms)} timed scans "
          f"({args.repetitions} x {len(scans) - warmup})")
    print("| | median ms per scan | mean ms per scan |")
    print("| --- | --- | --- |")
    print(f"| from Python (perf_counter around process) | {statistics.median(python_ms):.3f} | "
          f"{statistics.fmean(python_ms):.3f} |")
    print(f"| inside the C++ call (ScanReport.process_ms) | {statistics.median(cpp_ms):.3f} | "
          f"{statistics.fmean(cpp_ms):.3f} |")
    print(f"Python's extra cost per call: median {statistics.median(overhead_us):.1f} us, "
          f"total {100 * (total_ratio - 1):.3f} % of the C++ time")


if __name__ == "__main__":
    main()
