"""Shared fixtures: the default model, and the built `sinew` command line the binding's numbers
are compared with (SINEW_CLI, set by ctest; else build/cli/sinew)."""

import os
import pathlib

import pytest

import sinew

SOURCE = pathlib.Path(os.environ.get("SINEW_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def model():
    return sinew.default_model()


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("SINEW_CLI", str(SOURCE / "build" / "cli" / "sinew"))
    if not os.path.exists(path):
        pytest.skip(f"the sinew command line is not built ({path})")
    return path


@pytest.fixture(scope="session")
def examples():
    return SOURCE / "examples"
