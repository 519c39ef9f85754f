"""Shared fixtures: the source tree, the CLI binary (from ctest's environment) and scenarios."""

import os
import pathlib
import sys

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("AEROWRENCH_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
sys.path.insert(0, str(SOURCE_DIR / "examples" / "python"))  # pd_controller


@pytest.fixture
def source_dir():
    return SOURCE_DIR


@pytest.fixture
def cli():
    binary = os.environ.get("AEROWRENCH_BINARY")
    if not binary:
        pytest.skip("AEROWRENCH_BINARY not set (ctest sets it)")
    return binary


@pytest.fixture
def case_b():
    return str(SOURCE_DIR / "experiments" / "paper" / "case_b_pendulum.yaml")


@pytest.fixture
def case_a():
    return str(SOURCE_DIR / "experiments" / "paper" / "case_a_circle.yaml")
