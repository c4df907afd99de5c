import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("VSGRASP_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
PAPER = str(SOURCE / "assets" / "scenarios" / "paper.yaml")


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: batch runs and long loops (ctest label slow)")


@pytest.fixture
def paper():
    return PAPER


@pytest.fixture
def source():
    return SOURCE
