"""pytest set-up: the package `sedrock` from the build tree (PYTHONPATH=build/python, set by ctest)."""
import os
import pathlib
import re

import pytest


@pytest.fixture(scope="session")
def project_version():
    """The version in the project's CMakeLists.txt (what the module must report)."""
    root = pathlib.Path(os.environ.get("SEDROCK_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
    text = (root / "CMakeLists.txt").read_text()
    return re.search(r"project\(sedrock VERSION ([0-9.]+)", text).group(1)
