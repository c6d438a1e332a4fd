"""The monitor's page in a real browser: headless Chromium (Debian's chromium, chromium-driver)
driven by Selenium (python3-selenium).  A 3-section span (recorder, sections, forced motion at a
fixed rate) and the monitor; the page fills every section's plots and lists every node alive; a
section stopped with SIGSTOP is marked lost within the lease plus 2 s, and alive again once it
continues; the page loads nothing but from the monitor; the browser's console holds no error.
Screenshots (monitor.png, and monitor_lost.png with the section stopped) and the console are
written to the test's output folder.  Domain 90.
"""

import json
import re
import signal
import tempfile
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By

from conftest import Span, eventually, start_monitor, state, write_span

DOMAIN = 90
LEASE = 3.0  # [s] the heartbeat lease the monitor judges by
SECTIONS = (1, 2, 3)
PLOTS = ("lift", "moment", "drag", "motion")


def chromium(profile):
    """Headless Chromium for a machine without network: no background traffic at all."""
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", f"--user-data-dir={profile}", "--window-size=1500,1900"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(executable_path="/usr/bin/chromedriver"), options=options)


def points(driver):
    """{(section, plot): points it holds} of every plot, in one round trip to the browser."""
    got = driver.execute_script(
        "return Array.from(document.querySelectorAll('canvas[data-plot]'))"
        ".map(c => [Number(c.dataset.section), c.dataset.plot, Number(c.dataset.points)]);")
    return {(s, p): n for s, p, n in got}


def screenshot(driver, path):
    """The whole page: the window as tall as the document, then back."""
    height = driver.execute_script("return document.documentElement.scrollHeight")
    driver.set_window_size(1500, height + 20)
    driver.save_screenshot(str(path))
    driver.set_window_size(1500, 1900)


def rows(driver):
    """{node key: (status, when the page showed that status [s since the epoch])} of the page's
    node table, in one round trip to the browser (WebDriver calls are slow on a loaded machine:
    the times are the page's own)."""
    got = driver.execute_script(
        "return Array.from(document.querySelectorAll('#nodes tbody tr'))"
        ".map(r => [r.dataset.node, r.dataset.status, Number(r.dataset.changedAt)]);")
    return {k: (s, t / 1000.0) for k, s, t in got}


def statuses(driver):
    return {k: s for k, (s, _) in rows(driver).items()}


def test_page_plots_every_section_and_marks_a_stopped_section_lost_then_alive(processes, outdir, tmp_path):
    span_file = write_span(tmp_path / "span.yaml", DOMAIN, pacing="fixed_rate", rate_hz=250, steps=250 * 600)
    span = Span(processes, span_file, record_dir=tmp_path / "rec")
    monitor, url = start_monitor(processes, span_file)
    with tempfile.TemporaryDirectory(prefix="windloads_chromium_") as profile:
        driver = chromium(profile)
        try:
            driver.get(url)
            assert "windloads monitor" in driver.title
            # Every section's plots fill (30 points a second), every node is listed alive.
            every_node = {f"section-{i}" for i in SECTIONS} | {"motion", "recorder"}

            def filled():
                n, s = points(driver), statuses(driver)
                return (all(n.get((i, p), 0) >= 100 for i in SECTIONS for p in PLOTS) and
                        every_node <= set(s) and all(s[k] == "alive" for k in every_node))

            assert eventually(filled, 180, interval=0.2), (points(driver), statuses(driver), monitor.log())
            assert int(driver.find_element(By.TAG_NAME, "body").get_attribute("data-frames")) > 100
            # The span from the side and the real-time panel were drawn from the data.
            assert driver.find_element(By.ID, "span-scales").text.startswith("y to scale")
            assert int(driver.find_element(By.ID, "latency-histogram").get_attribute("data-bins")) > 0
            # Each section's counts: its committed loads, none invalid and no trials (status bits may
            # show: on a busy machine a section at a fixed rate can miss a step, 0x100).
            for i in SECTIONS:
                counts = driver.find_element(By.CSS_SELECTOR, f'.section-row[data-section="{i}"] .counts').text
                assert re.fullmatch(r"[1-9]\d* loads(, status 0x[0-9a-f]+)?", counts), (i, counts)

            # A stopped section: lost within the lease plus 2 s; the others stay alive.
            stopped = time.time()
            span.sections[1].signal(signal.SIGSTOP)
            assert eventually(lambda: statuses(driver).get("section-2") == "lost", 30, interval=0.05), statuses(driver)
            noticed = rows(driver)["section-2"][1] - stopped
            assert noticed <= LEASE + 2.0, f"marked lost {noticed:.2f} s after SIGSTOP"
            # Not sooner than a lease of silence: the last beat came at most a beat (1 s) before the stop.
            assert noticed > LEASE - 1.5, f"marked lost after {noticed:.2f} s: sooner than a silent lease"
            s = statuses(driver)
            assert all(s[k] == "alive" for k in every_node - {"section-2"}), s
            screenshot(driver, outdir / "monitor_lost.png")

            # Continued: alive again (its next heartbeat, within a second, and a frame).
            continued = time.time()
            span.sections[1].signal(signal.SIGCONT)
            assert eventually(lambda: statuses(driver).get("section-2") == "alive", 30, interval=0.05), statuses(driver)
            back = rows(driver)["section-2"][1] - continued
            draw_ms = driver.find_element(By.TAG_NAME, "body").get_attribute("data-draw-ms")
            assert back <= 1.0 + 2.0, f"alive again {back:.2f} s after SIGCONT (a redraw takes {draw_ms} ms)"
            lost_row = driver.find_element(By.CSS_SELECTOR, 'tr[data-node="section-2"]')
            assert lost_row.find_elements(By.TAG_NAME, "td")[6].text == "1", "times lost"
            # The monitor's log says so too: lost, then alive again.
            log = monitor.log()
            assert "windloads-monitor: section 2 lost" in log, log
            assert log.index("windloads-monitor: section 2 lost") < log.rindex("windloads-monitor: section 2 alive"), log
            # The plots go on after the stop; then the picture for the docs.
            before = state(url)["last_step"]
            assert eventually(lambda: state(url)["last_step"] > before + 250, 60), state(url)
            screenshot(driver, outdir / "monitor.png")

            # Nothing loaded from anywhere but the monitor.
            loaded = driver.execute_script("return performance.getEntriesByType('resource').map(e => e.name)")
            assert loaded and all(r.startswith(url) for r in loaded), loaded
            console = driver.get_log("browser")
            (outdir / "console.json").write_text(json.dumps(console, indent=1))
            errors = [e for e in console if e.get("level") == "SEVERE"]
            assert not errors, errors
        finally:
            driver.quit()
    assert span.motion.popen.poll() is None, span.motion.log()
    assert monitor.popen.poll() is None, monitor.log()
