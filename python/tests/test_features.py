"""The k-strongest filter and the surface features as arrays: the odometry's own kernels."""

import numpy as np
import pytest

import cfear
from conftest import data_path


@pytest.fixture(scope="module")
def oxford_scan():
    return cfear.open_dataset(str(data_path("oxford_tiny")))[0]


def test_k_strongest_points_follow_the_filter(oxford_scan):
    points = cfear.k_strongest_points(oxford_scan, k=12, z_min=60, min_distance_m=2.5)
    assert points.dtype == np.float32 and points.shape[1] == 4
    assert 0 < len(points) <= 12 * 400
    assert points[:, 2].min() >= 60
    assert np.hypot(points[:, 0], points[:, 1]).min() >= 2.5 - 0.05
    # Time offsets lie within the sweep, around mid-sweep (0).
    assert abs(points[:, 3]).max() <= oxford_scan.sweep_duration_s
    # A lower threshold keeps at least as many; k=1 at most one per azimuth.
    assert len(cfear.k_strongest_points(oxford_scan, z_min=40)) >= len(points)
    assert len(cfear.k_strongest_points(oxford_scan, k=1)) <= 400
    with pytest.raises(ValueError):
        cfear.k_strongest_points(oxford_scan, k=0)


def test_first_scan_equals_the_odometry(oxford_scan):
    # The first scan has no motion to compensate, so the pipeline's points are the filter's
    # and its surface points those of surface_features with the preset's grid.
    odometry = cfear.RadarOdometry()
    odometry.process(oxford_scan)
    points = cfear.k_strongest_points(oxford_scan)
    assert np.array_equal(odometry.last_scan_points(), points)
    features = cfear.surface_features(points)
    pipeline = odometry.last_scan_features()
    assert len(features["means"]) > 50
    for key in ("means", "normals", "covariances", "num_points", "planarity"):
        assert np.array_equal(features[key], pipeline[key]), key
    # Normals are unit vectors facing the sensor; covariances symmetric (to rounding).
    assert np.allclose(np.linalg.norm(features["normals"], axis=1), 1.0)
    assert (np.einsum("ij,ij->i", features["normals"], features["means"]) <= 1e-9).all()
    assert np.allclose(features["covariances"], features["covariances"].transpose(0, 2, 1))
    assert (features["num_points"] >= 6).all()


def test_surface_features_inputs():
    line = np.zeros((40, 3))
    line[:, 0] = 10.0
    line[:, 1] = np.linspace(-1, 1, 40)
    line[:, 2] = 100.0
    line[::2, 0] += 0.1  # thick enough to pass the condition test (lambda_max/min <= 1e4)
    wall = cfear.surface_features(line)
    assert len(wall["means"]) >= 1
    assert abs(wall["normals"][0][0]) == pytest.approx(1.0, abs=1e-3)  # faces the sensor along x
    with pytest.raises(TypeError, match=r"^points: dtype int64, expected float32 or float64$"):
        cfear.surface_features(np.zeros((5, 4), dtype=np.int64))
    with pytest.raises(ValueError, match=r"^points: shape \(5, 2\)"):
        cfear.surface_features(np.zeros((5, 2)))
