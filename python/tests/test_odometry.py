"""cfear.RadarOdometry against cfear_odometry: the same trajectory, bit for bit."""

import numpy as np
import pytest

import cfear
from conftest import data_path, run_tool


def run_python(sequence, **kwargs):
    odometry = cfear.RadarOdometry(dataset=sequence.kind, **kwargs)
    reports = [odometry.process(scan) for scan in sequence]
    return odometry, reports


def test_oxford_trajectory_equals_the_tool_bit_for_bit(tmp_path):
    folder = data_path("oxford_tiny")
    run_tool("cfear_odometry", folder, "--out", tmp_path / "tool", "--quiet")
    odometry, reports = run_python(cfear.open_dataset(str(folder)))
    stamps, poses = odometry.trajectory()
    assert poses.shape == (11, 4, 4) and stamps.dtype == np.int64
    # The tool's file holds 17 significant digits, so reading it back gives its doubles.
    _, tool_poses = cfear.read_trajectory(str(tmp_path / "tool" / "trajectory_kitti.txt"))
    assert np.array_equal(poses[:, :3, :], tool_poses[:, :3, :])
    # And the library's writer, fed from Python, writes the tool's file byte for byte.
    mine = tmp_path / "python_kitti.txt"
    cfear.write_trajectory(str(mine), stamps, poses, "kitti")
    assert mine.read_bytes() == (tmp_path / "tool" / "trajectory_kitti.txt").read_bytes()
    tum = tmp_path / "python.tum"
    cfear.write_trajectory(str(tum), stamps, poses, "tum")
    assert tum.read_bytes() == (tmp_path / "tool" / "trajectory.tum").read_bytes()
    # Each report's pose is the trajectory's.
    for report, pose in zip(reports, poses):
        assert np.array_equal(report.pose, pose)
        assert (report.x, report.y) == (pose[0, 3], pose[1, 3])


def test_simulated_trajectory_equals_the_tool(tmp_path):
    run_tool("cfear_odometry", "--simulate", "urban", "--length-m", 80, "--out", tmp_path / "t",
             "--quiet")
    odometry, _ = run_python(cfear.simulate("urban", length_m=80.0))
    _, poses = odometry.trajectory()
    _, tool_poses = cfear.read_trajectory(str(tmp_path / "t" / "trajectory_kitti.txt"))
    assert np.array_equal(poses[:, :3, :], tool_poses[:, :3, :])


def se2_from(x, y, yaw):
    return np.array([[np.cos(yaw), -np.sin(yaw), x], [np.sin(yaw), np.cos(yaw), y], [0, 0, 1]])


def se2(report):
    return se2_from(report.x, report.y, report.yaw)


def test_report_fields():
    scans = cfear.open_dataset(str(data_path("oxford_tiny")))
    _, reports = run_python(scans)
    first, last = reports[0], reports[-1]
    assert first.keyframe
    assert first.timestamp_us == scans[0].timestamp_us
    assert (first.x, first.y, first.yaw) == (0.0, 0.0, 0.0)
    assert last.stop_reason in ("converged", "iteration_limit") and not last.fallback
    assert last.points > 0 and last.features > 0 and last.correspondences > 0
    assert last.outer_iterations >= 1 and last.inner_iterations >= last.outer_iterations
    for r in reports:
        stages = [r.filter_ms, r.compensation_ms, r.features_ms, r.registration_ms, r.keyframe_ms]
        assert min(stages) >= 0 and r.total_ms == pytest.approx(sum(stages))
        assert r.process_ms >= r.total_ms * 0.999
    # The registration's covariance: none for the first scan; for the others symmetric and
    # positive definite (symmetric to rounding: the inverse of the Hessian), centimetres and
    # fractions of a degree on real scans.
    assert not first.covariance.any()
    for r in reports[1:]:
        c = r.covariance
        assert c.shape == (3, 3) and np.allclose(c, c.T, rtol=1e-9, atol=0)
        assert np.linalg.eigvalsh(c).min() > 0
        assert np.sqrt(c[0, 0]) < 0.1 and np.sqrt(c[2, 2]) < np.radians(1)
    # The guess is the constant-velocity one the registration started from, not its result: no
    # motion yet for the second scan (its pose is metres on), then the last step carried on.
    assert reports[1].guess == (0.0, 0.0, 0.0) and np.hypot(reports[1].x, reports[1].y) > 1
    for prev2, prev, r in zip(reports, reports[1:], reports[2:]):
        step = np.linalg.inv(se2(prev2)) @ se2(prev)
        dt = (r.timestamp_us - prev.timestamp_us) / (prev.timestamp_us - prev2.timestamp_us)
        predicted = se2(prev) @ se2_from(step[0, 2] * dt, step[1, 2] * dt,
                                         np.arctan2(step[1, 0], step[0, 0]) * dt)
        assert np.hypot(r.guess[0] - predicted[0, 2], r.guess[1] - predicted[1, 2]) < 0.05
    # The estimate follows Oxford's ground truth over the 11 scans (some 19 m) within 0.5 m.
    assert np.hypot(last.x - scans.ground_truth[-1][0, 3],
                    last.y - scans.ground_truth[-1][1, 3]) < 0.5


def test_overrides_use_the_set_names():
    odometry = cfear.RadarOdometry("cfear-3-p2d", k=20, motion_compensation=False,
                                   keyframe_distance_m=2.0)
    text = odometry.config_text
    assert "preset = cfear-3-p2d" in text and "k = 20" in text
    assert "motion_compensation = false" in text and "keyframe_distance_m = 2" in text
    assert "cfear-ctf-s10" in cfear.preset_names() and "k" in cfear.config_keys()


def test_configuration_errors_are_the_tools_messages(tmp_path):
    with pytest.raises(cfear.Error) as error:
        cfear.RadarOdometry(no_such_key=1)
    result = run_tool("cfear_odometry", "--simulate", "urban", "--length-m", 10, "--set",
                      "no_such_key=1", "--out", tmp_path / "o", check=False)
    assert result.stderr.strip().splitlines()[-1] == f"cfear_odometry: error: {error.value}"
    with pytest.raises(cfear.Error, match="k"):
        cfear.RadarOdometry(k=0)
    with pytest.raises(cfear.Error):
        cfear.RadarOdometry("cfear-9")


def test_timestamps_must_increase():
    scans = cfear.open_dataset(str(data_path("oxford_tiny")))
    odometry = cfear.RadarOdometry()
    odometry.process(scans[1])
    with pytest.raises(cfear.Error):
        odometry.process(scans[0])
