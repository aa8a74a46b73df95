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


# pybind11 answers an argument of the wrong type with a multi-line "incompatible function
# arguments" message that lists the signature and the whole call (arrays' reprs included) and
# names no argument. The module's functions say instead, in one line, which argument has the
# wrong type, from the signature pybind11 itself printed.
def _split_parameters(signature):
    parts, depth, current = [], 0, ""
    for ch in signature:
        if ch in "[(":
            depth += 1
        elif ch in "])":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append(current.strip())
            current = ""
        else:
            current += ch
    if current.strip():
        parts.append(current.strip())
    return parts


def _fits(value, annotation):
    import numpy
    if annotation == "int":
        return isinstance(value, (int, numpy.integer)) and not isinstance(value, bool)
    if annotation == "float":
        return isinstance(value, (int, float, numpy.integer, numpy.floating)) and not isinstance(
            value, bool)
    if annotation == "str":
        return isinstance(value, str)
    if annotation == "bool":
        return isinstance(value, (bool, numpy.bool_))
    if annotation.startswith(("Tuple[float", "tuple[float")):
        return (isinstance(value, (tuple, list)) and len(value) == annotation.count("float")
                and all(_fits(v, "float") for v in value))
    if annotation.startswith("cfear._cfear."):
        from . import _cfear
        kind = getattr(_cfear, annotation.split(".")[-1], None)
        return kind is None or isinstance(value, kind)
    if annotation.startswith(("List[float]", "list[float]")):
        return all(_fits(v, "float") for v in value) if hasattr(value, "__iter__") else False
    # numpy.ndarray[...], Optional[...], Union[...], Dict[str, numpy.ndarray], Optional[int]:
    # the function checks those itself and says what is wrong, by name (python/src/arrays.h).
    return True


def _one_line(name, message, args, kwargs):
    import re
    found = re.search(r"1\. [\w.]*\((.*)\)(?: ->|\n|$)", message)
    if not found:
        return f"{name}(): the arguments do not match its signature"
    names, annotations = [], {}
    for parameter in _split_parameters(found.group(1)):
        if parameter in ("*", "**kwargs") or ":" not in parameter:
            continue
        key, annotation = parameter.split(":", 1)
        key = key.strip()
        names.append(key)
        annotations[key] = annotation.split("=")[0].strip()
    if args and names[:1] != ["self"] and hasattr(args[0], "__class__") and name[:1].isupper():
        args = args[1:]  # a constructor's signature leaves out the instance it is given
    given = list(zip(names, args)) + list(kwargs.items())
    for key, value in given:
        annotation = annotations.get(key)
        if annotation and not _fits(value, annotation):
            return f"{name}(): argument {key} must be {annotation}, not {type(value).__name__}"
    for key, value in given:  # of the right type, but too large for the C++ one
        if annotations.get(key) == "int" and not -2**31 <= int(value) < 2**31:
            return f"{name}(): argument {key} = {int(value)} is outside what it can hold"
    return f"{name}(): the arguments do not match its signature ({found.group(1)})"


def _named_type_errors(function, name=None):
    import functools

    @functools.wraps(function)
    def call(*args, **kwargs):
        try:
            return function(*args, **kwargs)
        except TypeError as error:
            if not any(what in str(error) for what in ("incompatible function arguments",
                                                       "incompatible constructor arguments")):
                raise
            raise TypeError(_one_line(name or function.__name__, str(error), args,
                                      kwargs)) from None
    return call


for _name in ("k_strongest_points", "kitti_drift", "open_dataset", "overall_drift",
              "read_trajectory", "register_features", "simulate", "surface_features",
              "trajectory_errors", "write_trajectory"):
    globals()[_name] = _named_type_errors(globals()[_name])
del _name
# The classes' constructors and methods, with `self` as their first argument.
PolarScan.__init__ = _named_type_errors(PolarScan.__init__, "PolarScan")
RadarOdometry.__init__ = _named_type_errors(RadarOdometry.__init__, "RadarOdometry")
RadarOdometry.process = _named_type_errors(RadarOdometry.process, "RadarOdometry.process")
Sequence.__getitem__ = _named_type_errors(Sequence.__getitem__, "Sequence.__getitem__")
