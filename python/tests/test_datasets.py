"""cfear.open_dataset and cfear.simulate as Python sequences, and cfear.Error."""

import numpy as np
import pytest

import cfear
from conftest import data_path, run_tool


def test_oxford_tiny_as_a_sequence():
    # ../shared/data/README.md: 11 consecutive scans with Oxford's relative ground truth.
    scans = cfear.open_dataset(str(data_path("oxford_tiny")))
    assert len(scans) == 11
    assert scans.kind == "oxford" and scans.name == "oxford_tiny"
    assert scans.scan_names[0] == "1547131046353776"
    stamps = [scan.timestamp_us for scan in scans]
    assert len(stamps) == 11 and stamps == sorted(stamps)
    assert scans[-1].name == scans[10].name
    with pytest.raises(IndexError):
        scans[11]
    # One ground-truth pose per scan, at the scan timestamp, relative to the first.
    assert scans.ground_truth.shape == (11, 4, 4)
    assert np.array_equal(scans.ground_truth[0], np.eye(4))
    assert list(scans.ground_truth_timestamps_us) == stamps
    assert scans.ground_truth_path.endswith("gt/radar_odometry.csv")


def test_a_ros_bag_reads_as_the_folder(tmp_path):
    # cfear_convert --bag writes the folder's scans on /Navtech/Polar and its ground truth on
    # /gt; the bag then reads back the very scans, and a wrong topic is cfear.Error naming it.
    folder = data_path("oxford_tiny")
    bag = tmp_path / "tiny.db3"
    run_tool("cfear_convert", folder, "--bag", bag)
    from_bag = cfear.open_dataset(str(bag))
    from_folder = cfear.open_dataset(str(folder))
    assert from_bag.kind == "bag" and len(from_bag) == 11
    for a, b in zip(from_bag, from_folder):
        assert a.timestamp_us == b.timestamp_us
        assert np.array_equal(a.intensity, b.intensity)
        assert np.array_equal(a.azimuth_rad, b.azimuth_rad)
    assert np.allclose(from_bag.ground_truth, from_folder.ground_truth, atol=1e-9)
    with pytest.raises(cfear.Error) as error:
        cfear.open_dataset(str(bag), topic="/radar/polar")
    assert "/radar/polar" in str(error.value)


def test_without_ground_truth():
    scans = cfear.open_dataset(str(data_path("oxford_tiny")), load_ground_truth=False)
    assert scans.ground_truth is None and not scans.has_ground_truth


def test_radiate_is_detected():
    scans = cfear.open_dataset(str(data_path("radiate_tiny_foggy")))
    assert scans.kind == "radiate" and len(scans) == 18 and scans.ground_truth is None
    assert scans[0].intensity.shape == (400, 576)


def test_error_carries_the_tools_message(tmp_path):
    with pytest.raises(cfear.Error) as error:
        cfear.open_dataset(str(tmp_path))
    assert isinstance(error.value, RuntimeError)
    assert error.value.where == str(tmp_path)
    assert str(error.value).startswith(f"{tmp_path}: not a radar dataset folder")
    # The very line cfear_odometry prints after its "<tool>: error: " prefix.
    result = run_tool("cfear_odometry", tmp_path, "--out", tmp_path / "out", check=False)
    assert result.returncode == 1
    assert result.stderr.strip().splitlines()[-1] == f"cfear_odometry: error: {error.value}"
    with pytest.raises(cfear.Error, match="^unknown dataset"):
        cfear.open_dataset(str(tmp_path), dataset="kitti")


def test_simulated_drive():
    drive = cfear.simulate("urban", length_m=60.0, seed=7)
    assert drive.name == "sim_urban_60m"
    assert len(drive) > 0 and drive.ground_truth.shape == (len(drive), 4, 4)
    first = drive[0]
    assert first.intensity.dtype == np.uint8 and first.num_azimuths > 0
    # Rendering is deterministic for a seed.
    assert np.array_equal(cfear.simulate("urban", length_m=60.0, seed=7)[0].intensity,
                          first.intensity)
    assert cfear.simulate("urban", length_m=60.0, seed=8).name == "sim_urban_60m_seed8"
    with pytest.raises(cfear.Error):
        cfear.simulate("moon")
    with pytest.raises(ValueError):
        cfear.simulate(length_m=-1)
