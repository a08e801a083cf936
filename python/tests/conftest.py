# Where the tests find the tool and the source tree: ctest sets MPTEB_TOOL
# and MPTEB_SOURCE_DIR (python/CMakeLists.txt); by hand, the defaults are
# this checkout and its build/ folder.
import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(
    os.environ.get("MPTEB_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
TOOL = pathlib.Path(
    os.environ.get("MPTEB_TOOL", SOURCE_DIR / "build" / "experiments" / "mpteb"))


@pytest.fixture
def source_dir():
    return SOURCE_DIR


@pytest.fixture
def tool():
    if not TOOL.exists():
        pytest.fail(f"the mpteb tool is not built: {TOOL}")
    return TOOL


@pytest.fixture
def oncoming():
    # A short scenario without sensors (16 s, one person).
    return SOURCE_DIR / "tests" / "experiments" / "fixtures" / "oncoming.yaml"
