"""What the Python tests share: where the build is, the C++ reference helper, real processes
started and killed by pid, and waiting on conditions (never fixed sleeps).

ctest sets the environment (tests/CMakeLists.txt): PYTHONPATH=<build>/python,
WINDLOADS_BIN_DIR (the executables), WINDLOADS_SOURCE_DIR, WINDLOADS_BUILD_DIR,
WINDLOADS_TEST_REFERENCE (the C++ helper tests/python/reference_main.cpp).
"""

import os
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

SOURCE = Path(os.environ.get("WINDLOADS_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BUILD = Path(os.environ.get("WINDLOADS_BUILD_DIR", SOURCE / "build"))
BIN = Path(os.environ.get("WINDLOADS_BIN_DIR", BUILD / "bin"))
CONFIG = SOURCE / "config"
REFERENCE = Path(os.environ.get("WINDLOADS_TEST_REFERENCE", BUILD / "tests" / "python" / "windloads-python-reference"))
LOOPBACK = str(CONFIG / "dds" / "loopback.xml")


def eventually(condition, timeout):
    """True as soon as condition() holds, polling every 20 ms; condition()'s value at the end."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.02)
    return condition()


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


class Process:
    """A real process, output to a log file; killed by pid (SIGKILL) when the test ends unless it
    exited by itself."""

    def __init__(self, argv, log):
        self.argv = [str(a) for a in argv]
        self.log_path = Path(log)
        self._log = open(self.log_path, "w")
        self.popen = subprocess.Popen(self.argv, stdout=self._log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)

    @property
    def pid(self):
        return self.popen.pid

    def wait(self, timeout):
        """The exit code once it has exited within timeout, else None."""
        eventually(lambda: self.popen.poll() is not None, timeout)
        return self.popen.poll()

    def log(self):
        self._log.flush()
        return self.log_path.read_text()

    def kill(self):
        if self.popen.poll() is None:
            os.kill(self.popen.pid, signal.SIGKILL)
            self.popen.wait()
        self._log.close()


@pytest.fixture
def processes(tmp_path):
    """start(argv, name) starts a Process logging to tmp_path/name.log; every one started is
    killed by its pid when the test ends, pass or fail."""
    started = []

    def start(argv, name):
        p = Process(argv, tmp_path / f"{name}.log")
        started.append(p)
        return p

    try:
        yield start
    finally:
        for p in started:
            p.kill()
