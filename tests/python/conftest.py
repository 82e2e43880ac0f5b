"""pytest setup for the jianzhi module's tests: the module from the build folder
(JZ_PYTHON_DIR), the command line (JZ_BINARY) and the source tree (JZ_SOURCE_DIR), which
tests/CMakeLists.txt passes in."""
import os
import sys

import pytest

sys.path.insert(0, os.environ.get("JZ_PYTHON_DIR", os.path.join(os.path.dirname(__file__), "../../build/python")))

SOURCE = os.environ.get("JZ_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "../..")))
BINARY = os.environ.get("JZ_BINARY", os.path.join(SOURCE, "build/jianzhi"))


@pytest.fixture
def source():
    return SOURCE


@pytest.fixture
def binary():
    return BINARY
