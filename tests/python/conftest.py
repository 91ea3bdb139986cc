"""Shared fixtures of the Python tests (run from ctest: tests/library_tests.cmake sets PYTHONPATH to the
built module and SHOCKCHAIN_EXE to the built command)."""
import os
import pathlib

import pytest


@pytest.fixture(scope="session")
def exe():
    """The `shockchain` command of the same build."""
    path = os.environ.get("SHOCKCHAIN_EXE")
    if not path:
        pytest.skip("SHOCKCHAIN_EXE is not set (ctest sets it)")
    return path


@pytest.fixture(scope="session")
def repo():
    return pathlib.Path(__file__).resolve().parents[2]
