"""The monitor and batched sections: the three sections in one windloads-section process (so the
motion node sends them one MotionBatch per step and they answer in one LoadBatch, no per-section
Motion or Load at all); the monitor shows every section's loads and the first section's motion,
and still takes the motion for the span's forced motion.  Domain 93.
"""

from conftest import BIN, LOOPBACK, eventually, node, start_monitor, state, write_span

DOMAIN = 93


def section_status(s, id):
    return next(x for x in s["sections"] if x["id"] == id)


def test_batched_sections_are_shown_like_plain_ones(processes, tmp_path):
    span_file = write_span(tmp_path / "span.yaml", DOMAIN)
    monitor, url = start_monitor(processes, span_file)
    common = ["--span", span_file, "--dds-config", LOOPBACK]
    sections = processes([BIN / "windloads-section", *common, "--section", "1,2,3"], "sections_1_2_3")
    motion = processes([BIN / "windloads-motion", *common, "--quiet"], "motion")

    def every_section_seen():
        s = state(url)
        return all(section_status(s, i)["loads"] > 200 for i in (1, 2, 3)) and section_status(s, 1)["motions"] > 200

    assert eventually(every_section_seen, 120), (state(url), motion.log(), sections.log(), monitor.log())
    s = state(url)
    # Served in batches (their heartbeats name the process's group), and the motion taken from
    # the batches is the span's forced motion: the other sections' is computed, not read.
    assert s["motion_source"] == "span", s
    for i in (1, 2, 3):
        assert node(s, "section", i)["status"] == "alive", s
        assert section_status(s, i)["invalid"] == 0, s
    assert "every section's Motion" not in monitor.log()
