"""What the module refuses, each from an input that once crashed it or gave a plausible wrong
answer: NaN offsets and ranges (a segfault in the k-strongest kernel), azimuths in degrees or
shuffled (the odometry then reported "converged" 20 m off), a drift of 0 % for a path too
short to have one, read errors read as empty trajectories, writes through symbolic links and
to paths with a NUL, a timestamp of the wrong type."""

import math
import os

import numpy as np
import pytest

import cfear


def sweep(azimuths=400, bins=200):
    intensity = np.zeros((azimuths, bins), dtype=np.uint8)
    intensity[:, 120] = 200  # one strong echo per azimuth, at 6 m
    times = 1_547_131_046_000_000 + 625 * np.arange(azimuths, dtype=np.int64)
    angles = 2 * math.pi * (np.arange(azimuths, dtype=np.float64) + 0.5) / azimuths
    return intensity, times, angles


def scan(**kwargs):
    intensity, times, angles = sweep()
    return cfear.PolarScan(intensity, times, angles, 0.05, **kwargs)


def test_nan_offset_and_nan_ranges_are_errors_not_a_crash():
    with pytest.raises(ValueError, match="range offset"):
        scan(range_offset_m=float("nan"))
    with pytest.raises(ValueError, match="range offset"):
        scan(range_offset_m=float("inf"))
    good = scan()
    assert len(cfear.k_strongest_points(good)) == 400
    with pytest.raises(cfear.Error, match="min_distance_m must be within"):
        cfear.k_strongest_points(good, min_distance_m=float("nan"))
    for z_min in (1e10, float("inf"), float("nan"), -1.0):
        with pytest.raises(cfear.Error, match="z_min must be within"):
            cfear.k_strongest_points(good, z_min=z_min)


def test_azimuths_in_degrees_shuffled_or_of_two_sweeps_are_value_errors():
    intensity, times, angles = sweep()
    with pytest.raises(ValueError, match=r"outside \[0, 2pi\] \(degrees given for radians\?\)"):
        cfear.PolarScan(intensity, times, np.degrees(angles), 0.05)
    shuffled = np.random.default_rng(1).permutation(angles)
    with pytest.raises(ValueError, match="do not increase at row"):
        cfear.PolarScan(intensity, times, shuffled, 0.05)
    with pytest.raises(ValueError, match="cover"):
        cfear.PolarScan(intensity, times, angles / (2 * math.pi), 0.05)  # turns, not radians
    # A sweep starting anywhere on the circle, wrapping once, is a sweep.
    assert cfear.PolarScan(intensity, times, np.roll(angles, 57), 0.05).num_azimuths == 400


def test_timestamp_of_the_wrong_type_or_outside_its_sweep_names_the_argument():
    _, times, _ = sweep()
    with pytest.raises(TypeError, match="^timestamp_us: expected an int of microseconds, got float$"):
        scan(timestamp_us=1.5)
    with pytest.raises(ValueError, match="outside its sweep"):
        scan(timestamp_us=int(times[0]) // 1_000_000)  # seconds, not microseconds
    with pytest.raises(ValueError, match="timestamp_us: outside the int64 range"):
        scan(timestamp_us=2**70)
    assert scan(timestamp_us=np.int64(times[200])).timestamp_us == times[200]


def straight(n, step_m):
    poses = np.tile(np.eye(4), (n, 1, 1))
    poses[:, 0, 3] = step_m * np.arange(n)
    return poses


def test_drift_of_a_short_path_is_nan_and_bad_lengths_or_poses_are_errors():
    gt = straight(100, 0.5)  # 49.5 m: no 100 m segment
    short = cfear.kitti_drift(gt, gt)
    assert len(short.segments) == 0
    assert math.isnan(short.translation_percent) and math.isnan(short.rotation_deg_per_100m)
    long_gt = straight(500, 0.5)
    with pytest.raises(cfear.Error, match="segment length 0"):
        cfear.kitti_drift(long_gt, long_gt, lengths_m=[0])
    with pytest.raises(cfear.Error, match="not orthonormal"):
        cfear.kitti_drift(long_gt, np.zeros_like(long_gt))
    far = long_gt.copy()
    far[:, 0, 3] += 1e306
    with pytest.raises(cfear.Error, match="over 1e8 m"):
        cfear.kitti_drift(long_gt, far)
    nan = long_gt.copy()
    nan[10, 1, 3] = float("nan")
    with pytest.raises((cfear.Error, ValueError), match="(?i)nan|finite"):
        cfear.trajectory_errors(long_gt, nan)


def test_read_errors_are_errors_not_empty_trajectories(tmp_path):
    with pytest.raises(cfear.Error, match="a folder, not a file"):
        cfear.read_trajectory(str(tmp_path), "kitti")
    with pytest.raises(cfear.Error, match="a device"):
        cfear.read_trajectory("/dev/zero", "kitti")
    with pytest.raises(cfear.Error, match="a device"):
        cfear.read_trajectory("/dev/zero")


def test_writes_do_not_replace_links_and_paths_with_a_nul_are_refused(tmp_path):
    poses = straight(5, 1.0)
    target = tmp_path / "target.txt"
    target.write_text("kept\n")
    link = tmp_path / "link.txt"
    os.symlink(target, link)
    with pytest.raises(cfear.Error, match="is a symbolic link: not replaced"):
        cfear.write_trajectory(str(link), None, poses)
    assert link.is_symlink() and target.read_text() == "kept\n"
    with pytest.raises(cfear.Error, match="may not hold a NUL"):
        cfear.write_trajectory(str(tmp_path / "t.txt") + "\0.evil", None, poses)
    assert not (tmp_path / "t.txt").exists()
    with pytest.raises(cfear.Error, match="may not hold a NUL"):
        cfear.read_trajectory(str(target) + "\0x", "kitti")


def test_surface_features_of_points_without_intensity_is_a_value_error():
    points = np.zeros((500, 3))
    points[:, 0] = np.linspace(-10, 10, 500)
    points[:, 1] = 5.0 + np.random.default_rng(2).normal(0, 0.05, 500)  # a wall, 10 cm thick
    with pytest.raises(ValueError, match=r"every intensity \(column 2\) is at most intensity_offset"):
        cfear.surface_features(points)
    assert len(cfear.surface_features(points, intensity_weighting=False)["means"]) > 0


def test_second_round_found_by_a_systematic_attack(tmp_path):
    # Each from a case of the attack (docs/reliability.md, "The attack, continued").
    bad_utf8 = tmp_path / "utf16.txt"
    bad_utf8.write_bytes(b"\xff\xfe1\x00 \x000\x00\n")
    with pytest.raises(cfear.Error) as error:  # not a UnicodeDecodeError without the file
        cfear.read_trajectory(str(bad_utf8), "kitti")
    assert str(bad_utf8) in str(error.value)
    poses = straight(5, 1.0)
    stamps = 1_000_000 * np.arange(5, dtype=np.int64)
    with pytest.raises(cfear.Error, match="does not increase: not written"):
        cfear.write_trajectory(str(tmp_path / "t.tum"), stamps[::-1].copy(), poses, "tum")
    scaled = poses.copy()
    scaled[2, :3, :3] *= 5
    with pytest.raises(cfear.Error, match="not orthonormal"):
        cfear.write_trajectory(str(tmp_path / "s.txt"), None, scaled)
    assert not any(tmp_path.glob("[ts].*"))
    bottom = straight(500, 0.5)
    wrong = bottom.copy()
    wrong[3, 3] = [1, 2, 3, 4]
    with pytest.raises(cfear.Error, match="bottom row is not 0 0 0 1"):
        cfear.trajectory_errors(bottom, wrong)
    with pytest.raises(cfear.Error, match="over 100 segment lengths"):
        cfear.kitti_drift(bottom, bottom, lengths_m=[100.0] * 1000)
    points = np.zeros((500, 3))
    points[:, 0] = np.linspace(-10, 10, 500)
    points[:, 1] = 5.0 + np.random.default_rng(2).normal(0, 0.05, 500)
    points[:, 2] = 100
    with pytest.raises(cfear.Error, match="max_condition must be within"):
        cfear.surface_features(points, max_condition=float("nan"))
    features = cfear.surface_features(points)
    broken = {key: value.copy() for key, value in features.items()}
    broken["normals"][0, 0] = float("nan")
    with pytest.raises(ValueError, match=r"source: surface point 0 has a NaN"):
        cfear.register_features(broken, features)
    with pytest.raises(ValueError, match="guess: .* must be finite"):
        cfear.register_features(features, features, (float("nan"), 0.0, 0.0))
    with pytest.raises(ValueError) as error:
        scan(spin="a\nb")
    assert "\n" not in str(error.value)
    intensity, times, angles = sweep()
    with pytest.raises(ValueError, match="over the 60 s a sweep can take"):
        cfear.PolarScan(intensity, times[0] + 200_000 * np.arange(400), angles, 0.05)  # 80 s


def test_datasets_refuse_what_they_cannot_use(tmp_path):
    with pytest.raises(cfear.Error, match="empty path"):
        cfear.open_dataset("")
    folder = tmp_path / "oxford"
    (folder / "radar").mkdir(parents=True)
    (folder / "radar.timestamps").write_text("")
    for resolution in (-1.0, float("nan"), float("inf"), 1e308):
        with pytest.raises(cfear.Error, match="range resolution"):
            cfear.open_dataset(str(folder), range_resolution_m=resolution)


def test_a_ground_truth_folder_where_the_file_should_be_is_an_error(tmp_path):
    from conftest import data_path
    real = data_path("oxford_tiny")
    folder = tmp_path / "seq"
    folder.mkdir()
    os.symlink(real / "radar", folder / "radar")
    os.symlink(real / "radar.timestamps", folder / "radar.timestamps")
    (folder / "gt" / "radar_odometry.csv").mkdir(parents=True)  # was: opened without truth
    with pytest.raises(cfear.Error, match="radar_odometry.csv: is a folder or device, not a file"):
        cfear.open_dataset(str(folder))


def test_an_argument_of_the_wrong_type_is_named_in_one_line():
    # pybind11's own message was several lines, listed the whole call and named no argument.
    good = scan()
    cases = [
        (lambda: cfear.k_strongest_points(good, k=1.5),
         "k_strongest_points(): argument k must be int, not float"),
        (lambda: cfear.k_strongest_points(good, k=2**31),
         "k_strongest_points(): argument k = 2147483648 is outside what it can hold"),
        (lambda: cfear.simulate("urban", "far"), "simulate(): argument length_m must be float, not str"),
        (lambda: cfear.open_dataset(3), "open_dataset(): argument path must be str, not int"),
        (lambda: cfear.register_features({}, {}, (1.0, 2.0)),
         "register_features(): argument guess must be Tuple[float, float, float], not tuple"),
        (lambda: cfear.PolarScan(1, 2, 3, "x"),
         "PolarScan(): argument range_resolution_m must be float, not str"),
        (lambda: cfear.RadarOdometry(preset=3), "RadarOdometry(): argument preset must be str, not int"),
        (lambda: cfear.RadarOdometry().process(3),
         "RadarOdometry.process(): argument scan must be cfear._cfear.PolarScan, not int"),
        (lambda: cfear.simulate("urban", 100, max_scans=2)["a"],
         "Sequence.__getitem__(): argument index must be int, not str"),
    ]
    for call, message in cases:
        with pytest.raises(TypeError) as error:
            call()
        assert str(error.value) == message


def test_a_bool_argument_of_another_type_is_named_not_read_by_its_truth():
    # pybind11 read None (and 0, 2.5, an array) as a bool by its truth: intensity_weighting=None
    # silently meant False. Only True, False and numpy.bool_ are bools now.
    points = np.array([[10.0, 0.0, 200.0], [10.0, 0.5, 200.0], [10.0, 1.0, 200.0],
                       [10.2, 0.2, 200.0], [10.2, 0.7, 200.0], [10.1, 1.2, 200.0]])
    gt = np.tile(np.eye(4), (3, 1, 1))
    cases = [
        (lambda: cfear.surface_features(points, intensity_weighting=None),
         "surface_features(): argument intensity_weighting must be bool, not NoneType"),
        (lambda: cfear.surface_features(points, 3.0, 6, 0),
         "surface_features(): argument intensity_weighting must be bool, not int"),
        (lambda: cfear.kitti_drift(gt, gt, planar=None),
         "kitti_drift(): argument planar must be bool, not NoneType"),
        (lambda: cfear.open_dataset("nowhere", load_ground_truth=None),
         "open_dataset(): argument load_ground_truth must be bool, not NoneType"),
        (lambda: cfear.open_dataset("nowhere", load_ground_truth=np.array([1])),
         "open_dataset(): argument load_ground_truth must be bool, not ndarray"),
    ]
    for call, message in cases:
        with pytest.raises(TypeError) as error:
            call()
        assert str(error.value) == message
    # numpy's bool is a bool: the same answer as Python's.
    plain = cfear.surface_features(points, min_points_per_cell=6, intensity_weighting=False)
    numpy_bool = cfear.surface_features(points, min_points_per_cell=6,
                                        intensity_weighting=np.bool_(False))
    assert len(plain["means"]) == 1
    assert np.array_equal(plain["means"], numpy_bool["means"])


def test_typed_signatures_still_name_the_argument_of_the_wrong_type():
    # The signatures now print numpy.ndarray[...], Optional[...] and Dict[str, ...] (brackets
    # and commas inside a parameter): python/cfear/__init__.py still finds the argument.
    poses = np.tile(np.eye(4), (2, 1, 1))
    intensity, times, angles = sweep()
    cases = [
        (lambda: cfear.write_trajectory("x.txt", None, poses, format=3),
         "write_trajectory(): argument format must be str, not int"),
        (lambda: cfear.kitti_drift(poses, poses, step=1.5),
         "kitti_drift(): argument step must be int, not float"),
        (lambda: cfear.PolarScan(intensity, times, angles, 0.05, valid=None, spin=3),
         "PolarScan(): argument spin must be str, not int"),
        (lambda: cfear.surface_features(np.zeros((3, 3)), grid_resolution_m="3"),
         "surface_features(): argument grid_resolution_m must be float, not str"),
        (lambda: cfear.register_features({}, {}, preset=3),
         "register_features(): argument preset must be str, not int"),
    ]
    for call, message in cases:
        with pytest.raises(TypeError) as error:
            call()
        assert str(error.value) == message
    # The arrays are still checked by the module itself, with its own one-line messages.
    with pytest.raises(TypeError, match=r"^intensity: dtype float64, expected uint8$"):
        cfear.PolarScan(intensity.astype(np.float64), times, angles, 0.05)
    with pytest.raises(TypeError, match=r"^points: expected a numpy array, got list$"):
        cfear.surface_features([[1.0, 2.0, 3.0]])
    with pytest.raises(TypeError, match=r"^poses timestamps: dtype float64, expected int64$"):
        cfear.write_trajectory("x.txt", np.zeros(2), poses)
    with pytest.raises(TypeError, match=r"^timestamp_us: expected an int of microseconds"):
        cfear.PolarScan(intensity, times, angles, 0.05, timestamp_us=1.5)
