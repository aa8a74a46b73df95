"""Shared helpers of the Python tests: where the real data and the built tools are.

CTest sets CFEAR_DATA_DIR (../shared/data beside the project) and CFEAR_TOOLS_DIR (the build's
tools/); a test that needs either skips with a visible reason when it is absent, as the C++
tests do (tests/test_data.h).
"""

import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]


def data_dir():
    env = os.environ.get("CFEAR_DATA_DIR")
    return pathlib.Path(env) if env else SOURCE_DIR.parent / "shared" / "data"


def data_path(relative):
    """The path of `relative` in the shared data, or a skip naming what is missing."""
    path = data_dir() / relative
    if not path.exists():
        pytest.skip(f"{path} is absent (the real data lives in ../shared/data)")
    return path


def tool(name):
    """The path of a built command-line tool, or a skip."""
    env = os.environ.get("CFEAR_TOOLS_DIR")
    path = pathlib.Path(env) / name if env else None
    if path is None or not path.exists():
        pytest.skip(f"{name} is not built (CFEAR_TOOLS_DIR={env})")
    return path


def run_tool(name, *args, check=True):
    """Runs a tool; returns the CompletedProcess (text output)."""
    result = subprocess.run([str(tool(name)), *map(str, args)], capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError(f"{name} failed ({result.returncode}): {result.stderr}")
    return result
