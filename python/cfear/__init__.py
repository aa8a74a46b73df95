"""CFEAR radar odometry for Python: numpy polar scans in, poses out.

The compiled extension cfear._cfear binds the C++ core library (cfear::core): the dataset
readers, the simulator, the odometry pipeline, the k-strongest filter and surface features,
and the evaluation. Errors from the library are cfear.Error (a RuntimeError) with the one-line
message the command-line tools print; bad arrays are TypeError or ValueError.
"""

from ._cfear import (  # noqa: F401
    DriftResult,
    Error,
    PolarScan,
    RadarOdometry,
    RegistrationResult,
    ScanReport,
    Sequence,
    SequenceIterator,
    TrajectoryErrors,
    __version__,
    config_keys,
    k_strongest_points,
    kitti_drift,
    open_dataset,
    overall_drift,
    preset_names,
    read_trajectory,
    register_features,
    simulate,
    surface_features,
    trajectory_errors,
    write_trajectory,
)

__all__ = [
    "DriftResult",
    "Error",
    "PolarScan",
    "RadarOdometry",
    "RegistrationResult",
    "ScanReport",
    "Sequence",
    "TrajectoryErrors",
    "config_keys",
    "k_strongest_points",
    "kitti_drift",
    "open_dataset",
    "overall_drift",
    "preset_names",
    "read_trajectory",
    "register_features",
    "simulate",
    "surface_features",
    "trajectory_errors",
    "write_trajectory",
]
