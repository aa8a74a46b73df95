"""cfear.PolarScan from numpy and back, and the errors for arrays that do not fit."""

import math

import numpy as np
import pytest

import cfear
from conftest import data_path


def sweep(azimuths=400, bins=100, start_us=1_000_000, period_us=625):
    rng = np.random.default_rng(3)
    intensity = rng.integers(0, 256, size=(azimuths, bins), dtype=np.uint8)
    times = start_us + period_us * np.arange(azimuths, dtype=np.int64)
    angles = 2 * math.pi * np.arange(azimuths, dtype=np.float64) / azimuths
    return intensity, times, angles


def test_round_trip_keeps_every_value():
    intensity, times, angles = sweep()
    scan = cfear.PolarScan(intensity, times, angles, 0.0438, name="synthetic")
    assert (scan.num_azimuths, scan.num_bins) == intensity.shape
    assert np.array_equal(scan.intensity, intensity)
    assert np.array_equal(scan.azimuth_time_us, times)
    assert np.array_equal(scan.azimuth_rad, angles)
    assert np.array_equal(scan.valid, np.ones(400, np.uint8))
    assert scan.range_resolution_m == 0.0438 and scan.name == "synthetic"
    # Mid-sweep, rounded half up (polar_scan.h): (t_first + t_last) / 2.
    assert scan.timestamp_us == 1_000_000 + (399 * 625 + 1) // 2
    assert scan.ranges_m[0] == pytest.approx(0.0438 * 0.5)
    # A mask of azimuths the sensor interpolated is kept as given.
    valid = np.ones(400, np.uint8)
    valid[[3, 77, 398]] = 0
    masked = cfear.PolarScan(intensity, times, angles, 0.0438, valid=valid)
    assert np.array_equal(masked.valid, valid)


def test_views_are_zero_copy_and_read_only():
    intensity, times, angles = sweep()
    scan = cfear.PolarScan(intensity, times, angles, 0.05)
    view = scan.intensity
    # Two views share the scan's own buffer, which each keeps alive.
    assert np.shares_memory(view, scan.intensity)
    assert not view.flags.writeable
    with pytest.raises(ValueError):
        view[0, 0] = 1
    del scan
    assert np.array_equal(view, intensity)  # still valid: the view holds the scan


def test_real_oxford_scan_facts_and_rebuild():
    # ../shared/data/README.md: 400 azimuths x 3768 bins, row 0 at the file's stamp, row 399 at
    # 1547131046606292, encoder 13, 27, ... (step 14 of 5600), max intensity 136.
    folder = data_path("oxford_tiny")
    scan = cfear.open_dataset(str(folder))[0]
    assert scan.name == "1547131046353776"
    assert scan.intensity.shape == (400, 3768)
    assert scan.azimuth_time_us[0] == 1547131046353776
    assert scan.azimuth_time_us[399] == 1547131046606292
    assert scan.azimuth_rad[0] == pytest.approx(13 / 5600 * 2 * math.pi)
    assert scan.intensity.max() == 136
    assert scan.range_resolution_m == 0.0438
    # The arrays build the same scan again: the filter finds the same points.
    rebuilt = cfear.PolarScan(
        scan.intensity, scan.azimuth_time_us, scan.azimuth_rad, scan.range_resolution_m,
        valid=scan.valid, timestamp_us=scan.timestamp_us)
    assert np.array_equal(cfear.k_strongest_points(rebuilt), cfear.k_strongest_points(scan))


def test_wrong_dtype_is_a_type_error():
    intensity, times, angles = sweep()
    with pytest.raises(TypeError, match=r"^intensity: dtype float64, expected uint8$"):
        cfear.PolarScan(intensity.astype(np.float64), times, angles, 0.05)
    with pytest.raises(TypeError, match=r"^azimuth_time_us: dtype int32, expected int64$"):
        cfear.PolarScan(intensity, times.astype(np.int32), angles, 0.05)
    with pytest.raises(TypeError, match=r"^azimuth_rad: expected a numpy array, got list$"):
        cfear.PolarScan(intensity, times, list(angles), 0.05)


def test_wrong_shape_is_a_value_error():
    intensity, times, angles = sweep()
    with pytest.raises(ValueError, match=r"^intensity: shape \(40000,\), expected 2 dimensions$"):
        cfear.PolarScan(intensity.reshape(-1), times, angles, 0.05)
    with pytest.raises(ValueError,
                       match=r"^azimuth_rad: 399 values for 400 azimuths \(rows of intensity\)$"):
        cfear.PolarScan(intensity, times, angles[:-1], 0.05)


def test_non_contiguous_is_a_value_error():
    intensity, times, angles = sweep(bins=200)
    with pytest.raises(ValueError, match=r"^intensity: not C-contiguous"):
        cfear.PolarScan(intensity[:, ::2], times, angles, 0.05)
    with pytest.raises(ValueError, match=r"^azimuth_time_us: not C-contiguous"):
        cfear.PolarScan(intensity, np.repeat(times, 2)[::2], angles, 0.05)


def test_decreasing_timestamps_and_bad_values_are_value_errors():
    intensity, times, angles = sweep()
    times[5] = times[4] - 1
    with pytest.raises(ValueError) as error:
        cfear.PolarScan(intensity, times, angles, 0.05)
    assert str(error.value) == (
        f"PolarScan: azimuth timestamps not strictly increasing at row 5 "
        f"({times[4]} then {times[5]})")
    _, times, _ = sweep()
    with pytest.raises(ValueError, match=r"^PolarScan: range resolution must be within \[0.001, 100\] m$"):
        cfear.PolarScan(intensity, times, angles, 0.0)
    with pytest.raises(ValueError, match=r"^spin: 'up'"):
        cfear.PolarScan(intensity, times, angles, 0.05, spin="up")
