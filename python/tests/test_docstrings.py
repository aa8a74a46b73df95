"""The module's front door: every class, method, property and function `import cfear` reaches
says what it is (a docstring beyond the signature pybind11 prints), every signature names real
types (numpy.ndarray[numpy.float64], not pybind11's `handle` or a C++ name), and the stubs
(cfear/__init__.pyi) take the same parameters as the compiled functions."""

import ast
import inspect
import pathlib
import pydoc
import re

import pytest

import cfear
from cfear import _cfear

# A pybind11 docstring opens with the signature line: "name(params) -> result".
SIGNATURE = re.compile(r"^[A-Za-z_]\w*\((.*)\)(?: -> (.+))?$")
# What a type annotation must not be: pybind11's name for an untyped argument, a bare
# `object`, or a C++ type pybind11 did not know the Python name of.
UNTYPED = re.compile(r"\bhandle\b|(?::|->)\s*object\b|::")
# Python's own slot wrappers (a class without a constructor inherits object's __init__) and
# the attributes every class has.
PYTHON_OWN = (type(object.__init__), type(object().__str__))
PLAIN_ATTRIBUTES = {"__module__", "__dict__", "__weakref__", "__doc__"}


def split_doc(doc):
    """(signature lines, the rest) of a docstring; pybind11 puts the signature first."""
    lines = (doc or "").strip().splitlines()
    signatures = []
    while lines and SIGNATURE.match(lines[0].strip()):
        signatures.append(lines.pop(0).strip())
    return signatures, "\n".join(lines).strip()


def exported():
    """(qualified name, object) for everything public that `import cfear` reaches: the package's
    names and the extension's, the classes' own attributes, the properties' getters."""
    found = {"cfear": cfear, "cfear._cfear": _cfear}
    for module, prefix in ((cfear, "cfear."), (_cfear, "cfear._cfear.")):
        for name in sorted(set(dir(module)) | set(getattr(module, "__all__", []))):
            value = getattr(module, name)
            if name.startswith("_") or inspect.ismodule(value):
                continue
            found[prefix + name] = value
            if inspect.isclass(value):
                for attribute, member in vars(value).items():
                    if attribute in PLAIN_ATTRIBUTES or isinstance(member, PYTHON_OWN):
                        continue
                    found[f"{prefix}{name}.{attribute}"] = member
    return found


def undocumented(name, value):
    """Why `value` lacks a docstring, or None: the docstring without its signature lines must
    say something (at least two words)."""
    if isinstance(value, (str, int, float)):  # __version__
        return None
    if isinstance(value, property):
        doc = value.__doc__
    else:
        doc = split_doc(getattr(value, "__doc__", None))[1]
    if not doc or len(doc.split()) < 2:
        return f"{name}: no docstring ({getattr(value, '__doc__', None)!r})"
    return None


def signatures_of(value):
    """The signature texts help() shows for `value`: pybind11's first docstring lines, a
    __text_signature__, and for a property its getter's."""
    texts = []
    if isinstance(value, property):  # the getter's docstring is its signature, nameless
        return (value.fget.__doc__ or "").strip().splitlines()[:1]
    if callable(value):
        texts += split_doc(getattr(value, "__doc__", None))[0]
        if getattr(value, "__text_signature__", None):
            texts.append(value.__text_signature__)
    return texts


def test_the_walk_reaches_every_class_and_function():
    names = exported()
    for expected in ("cfear.DriftResult", "cfear.TrajectoryErrors", "cfear.SequenceIterator",
                     "cfear.SequenceIterator.__next__", "cfear.Sequence.__getitem__",
                     "cfear.PolarScan.__init__", "cfear.PolarScan.num_bins",
                     "cfear.ScanReport.filter_ms", "cfear.write_trajectory", "cfear.Error",
                     "cfear._cfear.surface_features"):
        assert expected in names
    assert len(names) > 200


def test_the_checks_catch_what_they_are_for():
    # The checks below can fail: they find a missing docstring and a `handle` in a signature.
    def bare():
        pass
    assert undocumented("bare", bare) is not None
    assert undocumented("sig only", type("F", (), {"__doc__": "f(x: int) -> int\n"})) is not None
    assert undocumented("prop", property(lambda self: 1)) is not None
    assert undocumented("good", type("G", (), {"__doc__": "f(x: int) -> int\n\nDoubles x."})) is None
    for bad in ("f(points: handle) -> dict", "f(x: object) -> None", "f() -> object",
                "f() -> cfear::python::(anonymous namespace)::SequenceIterator"):
        assert UNTYPED.search(bad), bad
    assert not UNTYPED.search("f(points: numpy.ndarray[numpy.float64], **kwargs) -> dict")


def test_every_exported_object_has_a_docstring():
    missing = [why for name, value in exported().items() if (why := undocumented(name, value))]
    assert not missing, "\n".join(missing)


def test_no_signature_shows_handle_object_or_a_cpp_type():
    bad, checked = [], 0
    for name, value in exported().items():
        for text in signatures_of(value):
            checked += 1
            if UNTYPED.search(text):
                bad.append(f"{name}: {text}")
    assert not bad, "\n".join(bad)
    assert checked > 150  # every method and property getter, not just a few


def test_signatures_name_the_array_types():
    first = lambda f: split_doc(f.__doc__)[0][0]  # noqa: E731
    init = first(cfear.PolarScan.__init__)
    for part in ("intensity: numpy.ndarray[numpy.uint8]",
                 "azimuth_time_us: numpy.ndarray[numpy.int64]",
                 "azimuth_rad: numpy.ndarray[numpy.float64]",
                 "valid: Optional[numpy.ndarray[numpy.uint8]] = None",
                 "timestamp_us: Optional[int] = None"):
        assert part in init
    assert first(cfear.surface_features).startswith(
        "surface_features(points: Union[numpy.ndarray[numpy.float32], "
        "numpy.ndarray[numpy.float64]], ")
    assert first(cfear.surface_features).endswith("-> Dict[str, numpy.ndarray]")
    assert first(cfear.write_trajectory) == (
        "write_trajectory(path: str, timestamps_us: Optional[numpy.ndarray[numpy.int64]], "
        "poses: numpy.ndarray[numpy.float64], format: str = 'kitti') -> None")
    assert first(cfear.read_trajectory).endswith(
        "-> Tuple[numpy.ndarray[numpy.int64], numpy.ndarray[numpy.float64]]")
    assert first(cfear.kitti_drift).startswith(
        "kitti_drift(ground_truth: numpy.ndarray[numpy.float64], "
        "estimate: numpy.ndarray[numpy.float64], ")
    assert first(cfear.register_features).startswith(
        "register_features(source: Dict[str, numpy.ndarray], target: Dict[str, numpy.ndarray]")
    assert first(cfear.k_strongest_points).endswith("-> numpy.ndarray[numpy.float32]")
    assert first(cfear.Sequence.__iter__).endswith("-> cfear._cfear.SequenceIterator")
    # help() shows them, with the docstring's units and errors.
    page = pydoc.render_doc(cfear.trajectory_errors, renderer=pydoc.plaintext)
    assert "ground_truth: numpy.ndarray[numpy.float64]" in page
    assert "Raises TypeError or ValueError naming the array" in page
    page = pydoc.render_doc(cfear.DriftResult, renderer=pydoc.plaintext)
    assert "deg per 100 m" in page and "kitti_drift" in page


def stub_parameters(function):
    """A stub's parameter names, '*' where keyword-only ones start, '**' for **kwargs."""
    arguments = function.args
    names = [a.arg for a in arguments.posonlyargs + arguments.args]
    if arguments.kwonlyargs:
        names += ["*"] + [a.arg for a in arguments.kwonlyargs]
    if arguments.kwarg:
        names.append("**")
    return names


def compiled_parameters(function):
    """The same for the signature pybind11 printed."""
    found = SIGNATURE.match(split_doc(function.__doc__)[0][0])
    names = []
    for parameter in cfear._split_parameters(found.group(1)):
        name = parameter.split(":")[0].split("=")[0].strip()
        names.append("**" if name.startswith("**") else name)
    return names


def test_the_stubs_take_the_parameters_the_module_takes():
    stub_file = pathlib.Path(cfear.__file__).with_name("__init__.pyi")
    tree = ast.parse(stub_file.read_text())
    compared = 0
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            assert stub_parameters(node) == compiled_parameters(getattr(cfear, node.name)), node.name
            compared += 1
        elif isinstance(node, ast.ClassDef):
            kind = getattr(cfear, node.name)
            for item in node.body:
                if isinstance(item, ast.FunctionDef) and not item.decorator_list:
                    assert stub_parameters(item) == compiled_parameters(
                        getattr(kind, item.name)), f"{node.name}.{item.name}"
                    compared += 1
                elif isinstance(item, ast.FunctionDef):  # a property: the class has it
                    assert isinstance(vars(kind).get(item.name), property), \
                        f"{node.name}.{item.name}"
    assert compared >= 20


@pytest.mark.parametrize("name", sorted(cfear.__all__))
def test_the_public_names_are_in_the_stubs(name):
    stub_file = pathlib.Path(cfear.__file__).with_name("__init__.pyi")
    tree = ast.parse(stub_file.read_text())
    assert name in {getattr(node, "name", None) for node in tree.body}
