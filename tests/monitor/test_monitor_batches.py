"""The monitor and batched sections: the three sections in one windloads-section process (so the
motion node sends them one MotionBatch per step and they answer in one LoadBatch, no per-section
Motion or Load at all); the monitor shows every section's loads and its own motion, from the
summaries each section sends.  Domain 93.
"""

import json
import urllib.request

from conftest import BIN, LOOPBACK, eventually, frames, node, start_monitor, state, write_span

DOMAIN = 93


def section_status(s, id):
    return next(x for x in s["sections"] if x["id"] == id)


def test_batched_sections_are_shown_like_plain_ones(processes, tmp_path):
    span_file = write_span(tmp_path / "span.yaml", DOMAIN)
    monitor, url = start_monitor(processes, span_file)
    common = ["--span", span_file, "--dds-config", LOOPBACK]
    sections = processes([BIN / "windloads-section", *common, "--section", "1,2,3"], "sections_1_2_3")
    motion = processes([BIN / "windloads-motion", *common, "--quiet"], "motion")

    # Summaries come 30 times a second, heartbeats once: the node table may list a section as
    # not heard yet for a second after its first loads are shown.
    def every_section_seen():
        s = state(url)
        return all(section_status(s, i)["loads"] > 200 and node(s, "section", i)["status"] == "alive" for i in (1, 2, 3))

    assert eventually(every_section_seen, 120), (state(url), motion.log(), sections.log(), monitor.log())
    s = state(url)
    for i in (1, 2, 3):
        assert section_status(s, i)["invalid"] == 0, s
        assert section_status(s, i)["summaries"] > 0, s
    # Each section's own motion (write_span: 1 and 2 pitch, 3 heaves by 0.5 m), not one copied
    # to the others: the range of h and alpha in the points of each section.
    seen = {i: {"h": 0.0, "alpha": 0.0, "points": 0} for i in (1, 2, 3)}
    with urllib.request.urlopen(url + "api/layout", timeout=30) as r:
        columns = json.loads(r.read())["motion_columns"]
    h_max, a_max = columns.index("h_max"), columns.index("alpha_max")

    def enough(frame):
        for p in frame.get("motion", []):
            if p[0] in seen:
                seen[p[0]]["h"] = max(seen[p[0]]["h"], abs(p[h_max]))
                seen[p[0]]["alpha"] = max(seen[p[0]]["alpha"], abs(p[a_max]))
                seen[p[0]]["points"] += 1
        return all(v["points"] >= 60 for v in seen.values())

    assert frames(url, enough, 60), seen
    assert seen[3]["h"] > 0.1 and seen[3]["alpha"] < 1e-9, seen
    for i in (1, 2):
        assert seen[i]["h"] < 1e-9 and seen[i]["alpha"] > 0.005, seen
