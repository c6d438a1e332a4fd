"""The calls that take long release the GIL: SectionModel.run and the client's waits let other
Python threads run meanwhile (a solver's GUI, a monitor, a second model)."""

import threading
import time

import numpy as np

import windloads
from conftest import LOOPBACK


def longest_stall(call):
    """Runs `call` in another thread; returns the longest time the main thread could not run
    meanwhile, and how long the call took.  A call that held the GIL would stall the main thread
    for about its whole duration; one that releases it, for a thread switch at most."""
    worker = threading.Thread(target=call)
    worker.start()
    start = last = time.monotonic()
    stall = 0.0
    while worker.is_alive():
        now = time.monotonic()
        stall = max(stall, now - last)
        last = now
    return stall, time.monotonic() - start


def test_run_releases_the_gil():
    model = windloads.SectionModel("akashi", 40.0)
    n = 2_000_000
    t = np.arange(n) * 0.01
    x = np.zeros(n)
    stall, seconds = longest_stall(lambda: model.run(t, x, x, np.full(n, 0.01), x))
    assert seconds > 0.05 and stall < 0.5 * seconds, (stall, seconds)
    assert model.steps == n


def test_client_waits_release_the_gil():
    # Domain 198: nothing runs there; the wait times out after 1 s.
    with windloads.Client([3], domain=198, dds_config=LOOPBACK, timeout=1.0) as client:
        def wait():
            try:
                client.wait_for_sections(1.0)
            except windloads.ClientTimeout:
                pass
        stall, seconds = longest_stall(wait)
        assert seconds >= 0.9 and stall < 0.5 * seconds, (stall, seconds)
