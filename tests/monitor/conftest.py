"""What the monitor's tests share: where the build is, real processes started and killed by pid,
a span of real nodes on loopback, the monitor beside it, and waiting on conditions (never fixed
sleeps) from tests/real_processes.py.

ctest sets the environment (tests/CMakeLists.txt): WINDLOADS_BIN_DIR (the executables),
WINDLOADS_SOURCE_DIR, WINDLOADS_TEST_OUTPUT (where a test leaves what a person looks at: the
browser test's screenshots and console log, every process's log).  DDS domains 90-99.
"""

import http.client
import json
import os
import re
import socket
import sys
import time
import urllib.request
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # tests/: real_processes.py
from real_processes import eventually, started_processes  # noqa: E402 (eventually: also for the tests)

SOURCE = Path(os.environ.get("WINDLOADS_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BIN = Path(os.environ.get("WINDLOADS_BIN_DIR", SOURCE / "build" / "bin"))
CONFIG = SOURCE / "config"
LOOPBACK = str(CONFIG / "dds" / "loopback.xml")
OUTPUT = Path(os.environ.get("WINDLOADS_TEST_OUTPUT", SOURCE / "build" / "tests" / "monitor"))


def write_span(path, domain, pacing="lock_step", rate_hz=250, timeout_s=60, steps=100000000):
    """Three sections of different decks and motions, as tests/integration/span_fixture.hpp has;
    more steps than a test needs (it ends by being killed).  A fixed-rate source allocates its
    per-tick records for every step before the first: give it minutes' worth, not 10^8."""
    decks = CONFIG / "decks"
    path.write_text(
        f"name: monitor test\ndds: {{domain_id: {domain}}}\ntime_step: 0.01\nsteps: {steps}\n"
        "motion: {kind: harmonic, dof: alpha, amplitude: 0.02, frequency_hz: 0.3, ramp_periods: 1,\n"
        f"         phase_lag_deg_per_m: 0.1, pacing: {pacing}, rate_hz: {rate_hz}, timeout_s: {timeout_s}}}\n"
        "sections:\n"
        f"  - {{id: 1, y: 0, deck: {decks}/akashi.yaml, influence_length: 50, mean_wind_speed: 40}}\n"
        f"  - {{id: 2, y: 60, deck: {decks}/tsurumi.yaml, influence_length: 60, mean_wind_speed: 35, static_angle_deg: 1.5}}\n"
        f"  - {{id: 3, y: 120, deck: {decks}/flat_plate.yaml, influence_length: 10, mean_wind_speed: 12,\n"
        "     motion: {dof: heave, amplitude: 0.5, phase_deg: -90}}\n")
    return path


class Span:
    """Three section processes, the forced-motion node and, given a folder for its files, the
    recorder (the motion node then --wait-recorder, as span.sh starts them)."""

    def __init__(self, start, span_file, record_dir=None, motion_args=()):
        self.file = span_file
        node = lambda exe, *more: [BIN / exe, "--span", span_file, "--dds-config", LOOPBACK, *more]
        self.recorder = start(node("windloads-record", "--out", record_dir), "record") if record_dir else None
        self.sections = [start(node("windloads-section", "--section", str(i)), f"section_{i}") for i in (1, 2, 3)]
        wait = ["--wait-recorder"] if record_dir else []
        self.motion = start(node("windloads-motion", *wait, "--quiet", *motion_args), "motion")


def start_monitor(start, span_file, *more, name="monitor"):
    """windloads-monitor on 127.0.0.1, any free port; returns (process, base URL)."""
    p = start([BIN / "windloads-monitor", "--span", span_file, "--dds-config", LOOPBACK,
               "--listen", "127.0.0.1:0", *more], name)
    url = []

    def listening():
        m = re.search(r"^windloads-monitor: (http://127\.0\.0\.1:\d+/)", p.log(), re.M)
        if m:
            url.append(m.group(1))
        return bool(url) or p.popen.poll() is not None

    assert eventually(listening, 30), p.log()
    assert url, f"the monitor exited {p.popen.poll()}:\n{p.log()}"
    return p, url[0]


def get(url, timeout=30):
    """(status, body) of a GET; an HTTP error status is returned, not raised."""
    try:
        with urllib.request.urlopen(url, timeout=timeout) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.read()


def state(url):
    status, body = get(url + "api/state")
    assert status == 200
    return json.loads(body)


def frames(url, until, timeout=60):
    """Reads /stream (Server-Sent Events) and gives each frame (after the layout) to until(frame)
    until it returns True; False if the stream ends or `timeout` seconds pass first."""
    host, port = re.match(r"http://([^:/]+):(\d+)/", url).groups()
    conn = http.client.HTTPConnection(host, int(port), timeout=timeout)
    try:
        conn.request("GET", "/stream", headers={"Accept": "text/event-stream"})
        r = conn.getresponse()
        end = time.monotonic() + timeout
        event = None
        while time.monotonic() < end:
            line = r.readline()
            if not line:
                return False
            line = line.decode().rstrip("\n")
            if line.startswith("event: "):
                event = line[7:]
            elif line.startswith("data: "):
                if event is None and until(json.loads(line[6:])):
                    return True
            elif line == "":
                event = None
        return False
    finally:
        conn.close()


def node(state_json, kind, id=-1):
    for n in state_json["nodes"]:
        if n["kind"] == kind and n["id"] == id:
            return n
    return None


def port_of(url):
    return int(re.search(r":(\d+)/$", url).group(1))


def raw_request(port, data, timeout=10):
    """Sends bytes to 127.0.0.1:port and returns what the server answers: up to the end of the
    answer's headers, or all it sent before it closed (the server keeps a connection open for a
    while after an answer)."""
    with socket.create_connection(("127.0.0.1", port), timeout=timeout) as s:
        s.sendall(data)
        answer = b""
        while b"\r\n\r\n" not in answer:
            try:
                c = s.recv(65536)
            except socket.timeout:
                break
            if not c:
                break
            answer += c
        return answer


@pytest.fixture
def outdir(request):
    """This test's output folder (kept: logs, screenshots), emptied first."""
    d = OUTPUT / request.node.name
    d.mkdir(parents=True, exist_ok=True)
    for f in d.iterdir():
        if f.is_file():
            f.unlink()
    return d


@pytest.fixture
def processes(outdir):
    """start(argv, name) starts a Process logging to outdir/name.log; every one started is
    killed by its pid when the test ends, pass or fail."""
    yield from started_processes(outdir)
