"""examples/python: each runs on the shared real data or the simulator."""

import os
import subprocess
import sys

import numpy as np

import cfear
from conftest import SOURCE_DIR, data_path, run_tool

EXAMPLES = SOURCE_DIR / "examples" / "python"


def example(name, *args):
    result = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)],
                            capture_output=True, text=True, env=os.environ.copy())
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_run_odometry_writes_the_tools_pyboreas_file(tmp_path):
    folder = data_path("oxford_tiny")
    out = example("run_odometry.py", folder, "--out", tmp_path / "py")
    assert "oxford_tiny, 11 scans" in out
    run_tool("cfear_odometry", folder, "--out", tmp_path / "tool", "--quiet")
    mine = (tmp_path / "py" / "oxford_tiny.txt").read_bytes()
    assert mine == (tmp_path / "tool" / "oxford_tiny.txt").read_bytes()
    # The file stamps name the scans (Oxford: the first azimuth's time, the file name).
    assert mine.split(b" ", 1)[0] == b"1547131046353776"


def test_run_odometry_on_a_simulated_drive(tmp_path):
    out = example("run_odometry.py", "--simulate", "urban", "--length-m", 40, "--set", "k=16",
                  "--out", tmp_path)
    stamps, poses = cfear.read_trajectory(str(tmp_path / "sim_urban_40m.txt"), "boreas")
    assert len(poses) == len(cfear.simulate("urban", length_m=40.0)) > 0
    assert "sim_urban_40m" in out and (np.diff(stamps) > 0).all()


def test_plot_scan_computes_points_and_features(tmp_path):
    figure = tmp_path / "scan.png"
    out = example("plot_scan.py", data_path("oxford_tiny"), "--index", 5, "--out", figure)
    assert "surface points" in out
    try:
        import matplotlib  # noqa: F401
        assert figure.exists()
    except ImportError:
        assert "matplotlib is not installed" in out and not figure.exists()


def test_evaluate_reproduces_the_authors_figures():
    # est/result.txt of the authors' Oxford run: 1.17769 % and 0.43857 deg/100m.
    job = data_path("cfear_2024_all_p2d/oxford_cfear-3-p2d_2024-03-25_1333/job_1")
    out = example("evaluate.py", "--gt", job / "gt" / "01.txt", "--est", job / "est" / "01.txt")
    assert out.startswith("drift 1.1777 % 0.4386 deg/100m")


def test_evaluate_against_a_dataset(tmp_path):
    folder = data_path("oxford_tiny")
    run_tool("cfear_odometry", folder, "--out", tmp_path / "run", "--quiet")
    out = example("evaluate.py", "--dataset", folder, "--est",
                  tmp_path / "run" / "trajectory_kitti.txt")
    assert "no segment" in out and "11 poses" in out  # 19 m: shorter than the first 100 m


def test_overhead_benchmark_runs():
    # Timing is not asserted here (a busy CI machine); the figures are in the script's output.
    script = SOURCE_DIR / "python" / "benchmarks" / "bench_overhead.py"
    result = subprocess.run([sys.executable, str(script), "--scans", "45", "--repetitions", "1"],
                            capture_output=True, text=True, env=os.environ.copy())
    assert result.returncode == 0, result.stderr
    assert "5 timed scans" in result.stdout and "% of the C++ time" in result.stdout
