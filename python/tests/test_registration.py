"""cfear.register_features: two scans' surface points registered as the odometry does."""

import numpy as np
import pytest

import cfear
from conftest import data_path


@pytest.fixture(scope="module")
def oxford():
    scans = cfear.open_dataset(str(data_path("oxford_tiny")))
    features = [cfear.surface_features(cfear.k_strongest_points(scans[i])) for i in range(3)]
    return scans, features


def test_a_scan_registers_back_onto_itself(oxford):
    _, features = oxford
    result = cfear.register_features(features[0], features[0], (0.5, -0.3, 0.02))
    assert result.converged and result.stop_reason == "converged"
    assert abs(result.x) < 1e-6 and abs(result.y) < 1e-6 and abs(result.yaw) < 1e-8
    assert np.allclose(result.pose, np.eye(4), atol=1e-6)


def test_consecutive_scans_follow_the_ground_truth(oxford):
    # Oxford's ground truth from scan 0 to 1: 2.40 m forward, -0.66 deg. Without motion
    # compensation (a quarter-second sweep at ~10 m/s) the estimate is some 0.15 m short.
    # Scan 2, 4.7 m on, starts from the constant-velocity guess, as in the odometry.
    scans, features = oxford
    guess = (0.0, 0.0, 0.0)
    for i, cost in [(1, "p2d"), (2, "p2l")]:
        result = cfear.register_features(features[i], features[0], guess, cost=cost)
        guess = (2 * result.x, 2 * result.y, 2 * result.yaw)
        truth = scans.ground_truth[i]
        assert result.converged and result.correspondences > 50
        assert np.hypot(result.x - truth[0, 3], result.y - truth[1, 3]) < 0.3
        assert abs(result.yaw - np.arctan2(truth[1, 0], truth[0, 0])) < 0.002
        covariance = result.covariance
        assert covariance.shape == (3, 3) and np.allclose(covariance, covariance.T)
        assert (np.linalg.eigvalsh(covariance) > 0).all()


def test_bad_inputs(oxford):
    _, features = oxford
    with pytest.raises(TypeError, match="^source: expected a dict"):
        cfear.register_features([1, 2], features[0])
    broken = dict(features[0], normals=features[0]["normals"][:-1])
    with pytest.raises(ValueError, match="^target: expected means"):
        cfear.register_features(features[0], broken)
    with pytest.raises(cfear.Error):
        cfear.register_features(features[0], features[0], cost="p3x")
