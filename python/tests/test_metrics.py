"""The drift metric, ATE and RPE on arrays: the authors' published figures and cfear_eval's."""

import csv

import numpy as np
import pytest

import cfear
from conftest import data_path, run_tool

RUNS = {
    "oxford": "cfear_2024_all_p2d/oxford_cfear-3-p2d_2024-03-25_1333/job_1",
    "mulran": "cfear_2024_all_p2d/mulran_cfear-3-p2d_2024-03-25_1331/job_1",
    "boreas": "cfear_2024_all_p2d/boreas_cfear-3-p2d_2024-03-25_1229/job_22",
}


def authors_result(path):
    """est/result.txt of a run: {"Trans.err.(%)": 1.17769, ...}."""
    figures = {}
    for line in path.read_text().splitlines():
        key, _, value = line.partition(",")
        figures[key.strip()] = float(value)
    return figures


@pytest.mark.parametrize("dataset", sorted(RUNS))
def test_published_runs_reproduce_result_txt_and_cfear_eval(dataset, tmp_path):
    job = data_path(RUNS[dataset])
    gt_file, est_file = job / "gt" / "01.txt", job / "est" / "01.txt"
    _, gt = cfear.read_trajectory(str(gt_file))
    _, est = cfear.read_trajectory(str(est_file))
    drift = cfear.kitti_drift(gt, est)
    errors = cfear.trajectory_errors(gt, est)
    # Within 0.5 % of the authors' own evaluation, as tests/core/test_drift_metric.cpp.
    authors = authors_result(job / "est" / "result.txt")
    for mine, theirs in [(drift.translation_percent, authors["Trans.err.(%)"]),
                         (drift.rotation_deg_per_100m, authors["Rot.err.(deg/100m)"]),
                         (errors.ate_rmse_m, authors["ATE(m)"]),
                         (errors.rpe_mean_m, authors["RPE(m)"]),
                         (errors.rpe_mean_deg, authors["RPE(deg)"]),
                         (errors.rpe_std_m, authors["RPE-dev(m)"]),
                         (errors.rpe_std_deg, authors["RPE-dev(deg)"])]:
        assert mine == pytest.approx(theirs, rel=0.005)
    # numpy's own reading of the KITTI rows gives the same doubles, hence the same figures.
    gt_np = np.loadtxt(gt_file).reshape(-1, 3, 4)
    est_np = np.loadtxt(est_file).reshape(-1, 3, 4)
    same = cfear.kitti_drift(gt_np, est_np)
    assert (same.translation_percent, same.rotation_deg_per_100m) == (
        drift.translation_percent, drift.rotation_deg_per_100m)
    # cfear_eval's CSV holds the same figures to 10 significant digits (result.txt prints 5
    # decimals; 6 significant digits gave 158.415 for the authors' 158.41470).
    table = tmp_path / "eval.csv"
    run_tool("cfear_eval", "--gt", gt_file, "--est", est_file, "--csv", table)
    row = next(csv.DictReader(table.open()))
    assert int(row["segments"]) == len(drift.segments)
    # The segment columns are what their names say: the headline figures are their means
    # (translation error a fraction per metre, rotation in rad/m), the lengths the KITTI ones,
    # the first frames every 10th.
    seg = drift.segments
    assert 100 * seg[:, 2].mean() == pytest.approx(drift.translation_percent, rel=1e-12)
    assert 100 * np.degrees(seg[:, 3]).mean() == pytest.approx(drift.rotation_deg_per_100m,
                                                                  rel=1e-12)
    assert set(seg[:, 1]) <= {100.0, 200.0, 300.0, 400.0, 500.0, 600.0, 700.0, 800.0}
    assert np.all(seg[:, 0] % 10 == 0) and np.all(np.diff(seg[:, 0]) >= 0)
    for key, value in [("translation_percent", drift.translation_percent),
                       ("rotation_deg_per_100m", drift.rotation_deg_per_100m),
                       ("ate_m", errors.ate_rmse_m), ("rpe_m", errors.rpe_mean_m),
                       ("rpe_deg", errors.rpe_mean_deg), ("rpe_std_m", errors.rpe_std_m),
                       ("rpe_std_deg", errors.rpe_std_deg)]:
        assert row[key] == f"{value:.10g}", key


def test_known_answer_and_errors():
    # A straight 1 km drive every 0.1 m, estimated 1 % too long: 1 % drift (test_drift_metric).
    steps = np.arange(10001)
    gt = np.tile(np.eye(4), (len(steps), 1, 1))
    est = gt.copy()
    gt[:, 0, 3] = 0.1 * steps
    est[:, 0, 3] = 0.101 * steps
    drift = cfear.kitti_drift(gt, est)
    assert drift.translation_percent == pytest.approx(1.0, abs=1e-3)
    assert drift.rotation_deg_per_100m == pytest.approx(0.0, abs=1e-9)
    assert drift.segments.shape[1] == 4
    assert len(cfear.kitti_drift(gt[:500], est[:500]).segments) == 0
    assert cfear.trajectory_errors(gt, gt).ate_rmse_m == 0.0
    planar = cfear.kitti_drift(gt, est, step=4, planar=True)
    pooled = cfear.overall_drift([drift, planar], "sequences")
    assert pooled[0] == pytest.approx(1.0, abs=1e-3)
    with pytest.raises(cfear.Error):
        cfear.kitti_drift(gt, est[:-1])
    with pytest.raises(ValueError, match=r"^estimate: shape \(10001, 4, 3\)"):
        cfear.kitti_drift(gt, np.ascontiguousarray(est[:, :, :3]))
    with pytest.raises(ValueError, match=r"^ground_truth: not C-contiguous"):
        cfear.trajectory_errors(gt[::2], est[::2])
    with pytest.raises(TypeError, match=r"^ground_truth: dtype float32, expected float64$"):
        cfear.trajectory_errors(gt.astype(np.float32), est)


def test_trajectory_files_round_trip(tmp_path):
    stamps = np.array([10, 20, 30], dtype=np.int64)
    poses = np.tile(np.eye(4), (3, 1, 1))
    poses[:, 0, 3] = [0.0, 1.0 / 3.0, 2.0]
    for fmt in ("kitti", "tum", "boreas"):
        path = tmp_path / f"t.{fmt}"
        cfear.write_trajectory(str(path), stamps, poses, fmt)
        back_stamps, back = cfear.read_trajectory(str(path))
        assert np.allclose(back, poses, atol=1e-12), fmt
        if fmt != "kitti":
            assert np.array_equal(back_stamps, stamps), fmt
    with pytest.raises(cfear.Error):
        cfear.write_trajectory(str(tmp_path / "x.txt"), stamps, poses, "csv")
    with pytest.raises(ValueError, match="3 timestamps for 2 poses"):
        cfear.write_trajectory(str(tmp_path / "x.txt"), stamps, poses[:2])


def test_writing_no_poses_is_an_error_naming_the_file_and_writes_nothing(tmp_path):
    # The reader refuses an empty file ("empty trajectory file"); the writer no longer makes one.
    for fmt, stamps in (("kitti", None), ("tum", np.zeros(0, dtype=np.int64)),
                        ("boreas", np.zeros(0, dtype=np.int64))):
        path = tmp_path / f"empty.{fmt}"
        with pytest.raises(cfear.Error) as error:
            cfear.write_trajectory(str(path), stamps, np.zeros((0, 4, 4)), fmt)
        assert str(error.value) == f"{path}: no poses: not written"
        assert error.value.where == str(path)
        assert not path.exists()
    assert list(tmp_path.iterdir()) == []
