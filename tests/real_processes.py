"""Real processes for the pytest suites (tests/python, tests/monitor): started with their output
in a log file, killed by pid when the test ends, and waiting on conditions (never fixed sleeps)."""

import os
import signal
import subprocess
import time
from pathlib import Path


def eventually(condition, timeout, interval=0.02):
    """True as soon as condition() holds, polling; condition()'s value at the end."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(interval)
    return condition()


class Process:
    """A real process, output to a log file; killed by pid (SIGKILL, after SIGCONT in case it was
    stopped) when the test ends unless it exited by itself."""

    def __init__(self, argv, log):
        self.argv = [str(a) for a in argv]
        self.log_path = Path(log)
        self._log = open(self.log_path, "w")
        self.popen = subprocess.Popen(self.argv, stdout=self._log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)

    @property
    def pid(self):
        return self.popen.pid

    def signal(self, sig):
        if self.popen.poll() is None:
            os.kill(self.popen.pid, sig)

    def wait(self, timeout):
        """The exit code once it has exited within timeout, else None."""
        eventually(lambda: self.popen.poll() is not None, timeout)
        return self.popen.poll()

    def log(self):
        self._log.flush()
        return self.log_path.read_text()

    def kill(self):
        if self.popen.poll() is None:
            os.kill(self.popen.pid, signal.SIGCONT)
            os.kill(self.popen.pid, signal.SIGKILL)
            self.popen.wait()
        self._log.close()


def started_processes(folder):
    """For a fixture: yields start(argv, name), which starts a Process logging to folder/name.log;
    every one started is killed by its pid when the fixture ends, pass or fail."""
    started = []

    def start(argv, name):
        p = Process(argv, Path(folder) / f"{name}.log")
        started.append(p)
        return p

    try:
        yield start
    finally:
        for p in reversed(started):
            p.kill()
