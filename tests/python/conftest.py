"""What the Python tests share: where the build is, the C++ reference helper, real processes
started and killed by pid, and waiting on conditions (never fixed sleeps) from
tests/real_processes.py.

ctest sets the environment (tests/CMakeLists.txt): PYTHONPATH=<build>/python,
WINDLOADS_BIN_DIR (the executables), WINDLOADS_SOURCE_DIR, WINDLOADS_BUILD_DIR,
WINDLOADS_TEST_REFERENCE (the C++ helper tests/python/reference_main.cpp).
"""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # tests/: real_processes.py
from real_processes import started_processes  # noqa: E402

SOURCE = Path(os.environ.get("WINDLOADS_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BUILD = Path(os.environ.get("WINDLOADS_BUILD_DIR", SOURCE / "build"))
BIN = Path(os.environ.get("WINDLOADS_BIN_DIR", BUILD / "bin"))
CONFIG = SOURCE / "config"
REFERENCE = Path(os.environ.get("WINDLOADS_TEST_REFERENCE", BUILD / "tests" / "python" / "windloads-python-reference"))
LOOPBACK = str(CONFIG / "dds" / "loopback.xml")


def run_tool(argv, timeout=300, **kw):
    """Runs an executable to its end; its output on failure."""
    p = subprocess.run([str(a) for a in argv], capture_output=True, text=True, timeout=timeout, **kw)
    assert p.returncode == 0, f"{argv[0]} exited {p.returncode}:\n{p.stdout}\n{p.stderr}"
    return p


def read_csv(path):
    """The numeric rows of a CSV (comment lines and the header skipped) as an array, and the header."""
    header, rows = None, []
    for line in Path(path).read_text().splitlines():
        if not line or line.startswith("#"):
            continue
        if header is None and not line[0].isdigit() and line[0] not in "-+.":
            header = line.split(",")
            continue
        rows.append([float(c) for c in line.split(",")])
    return np.array(rows), header


@pytest.fixture
def processes(tmp_path):
    """start(argv, name) starts a Process logging to tmp_path/name.log; every one started is
    killed by its pid when the test ends, pass or fail."""
    yield from started_processes(tmp_path)
