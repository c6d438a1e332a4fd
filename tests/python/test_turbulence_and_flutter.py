"""The gust field and the flutter speed from Python equal what the shipped executables give:
windloads.turbulence = windloads-gust --csv (%.17g: bit for bit), windloads.flutter =
windloads-flutter (its printed digits)."""

import re

import numpy as np
import pytest

import windloads
from conftest import BIN, CONFIG, read_csv, run_tool


def test_turbulence_equals_the_gust_node_field(tmp_path):
    field = windloads.turbulence("akashi_8_turbulent", duration=30.0, start_time=5.0)
    run_tool([BIN / "windloads-gust", "--span", "akashi_8_turbulent", "--csv", tmp_path, "--duration", 30, "--start-time", 5,
              "--quiet"], cwd=tmp_path)
    span = windloads.Span.load("akashi_8_turbulent")
    assert field.section_ids.tolist() == [s.id for s in span.sections]
    assert field.u.shape == (3000, len(span.sections)) and field.w.shape == field.u.shape
    assert field.time[0] == 5.0 and field.time_step == 0.01
    for i, s in enumerate(span.sections):
        ref, header = read_csv(tmp_path / f"gust_section_{s.id}.csv")
        assert header == ["time", "u", "w"]
        np.testing.assert_array_equal(field.time, ref[:, 0])
        np.testing.assert_array_equal(field.u[:, i], ref[:, 1])
        np.testing.assert_array_equal(field.w[:, i], ref[:, 2])
    # A gust at all (intensities 0.10 and 0.05 of U = 40 m/s).
    assert 2.0 < field.u.std() < 6.0 and 1.0 < field.w.std() < 3.0


def test_gust_at_a_time_pairs_like_a_section_node():
    field = windloads.turbulence("akashi_8_turbulent", duration=2.0)
    u, w = field.at(field.time[7])  # at a sample: the sample
    np.testing.assert_array_equal(u, field.u[7])
    t = 0.5 * (field.time[7] + field.time[8])  # between two: linear interpolation
    u, w = field.at(np.array([t]))
    f = (t - field.time[7]) / (field.time[8] - field.time[7])
    np.testing.assert_array_equal(u[0], field.u[7] + f * (field.u[8] - field.u[7]))
    np.testing.assert_array_equal(w[0], field.w[7] + f * (field.w[8] - field.w[7]))
    with pytest.raises(ValueError, match="outside the record"):
        field.at(10.0)


def flutter_tool(*args):
    out = run_tool([BIN / "windloads-flutter", *args, "--table", 0]).stdout
    return float(re.search(r"flutter_speed=([0-9.]+)", out).group(1)), int(re.search(r"flutter_mode=(\d+)", out).group(1))


def test_flutter_of_a_section_equals_windloads_flutter():
    speed, mode = flutter_tool("--deck", "tsurumi", "--structure", "tsurumi_section")
    f = windloads.flutter("tsurumi_section", deck="tsurumi")
    assert f.found and f.speed == pytest.approx(speed, abs=1e-6) and f.mode + 1 == mode
    assert f.mode_name.endswith("pitch") and f.frequency > 0.0
    assert f.reduced_frequency == pytest.approx(windloads.Deck.load("tsurumi").width * 2 * np.pi * f.frequency / f.speed)
    modes = windloads.aeroelastic_modes("tsurumi_section", [0.97 * f.speed, 1.03 * f.speed], deck="tsurumi")
    assert modes["damping"][0, f.mode] > 0.0 > modes["damping"][1, f.mode]
    assert not windloads.flutter("tsurumi_section", deck="tsurumi", speed_max=100.0).found


def test_flutter_of_a_span_equals_windloads_flutter():
    speed, mode = flutter_tool("--span", "akashi_8", "--structure", "akashi_span_modes")
    f = windloads.flutter("akashi_span_modes", span="akashi_8")
    assert f.speed == pytest.approx(speed, abs=1e-6) and f.mode + 1 == mode


def test_static_divergence_and_unconverged_points_equal_windloads_flutter(tmp_path):
    # The wide plate (B = 38 m, C_M' = pi/2) on a soft torsion: static divergence where
    # I w_a^2 = q B^2 C_M' (Phi_Ma(inf) = 1), before any flutter (tests/unit/test_flutter_search.cpp).
    plate = (CONFIG / "decks" / "flat_plate.yaml").read_text().replace("width: 1.0", "width: 38.0")
    (tmp_path / "plate.yaml").write_text(plate)
    (tmp_path / "soft.yaml").write_text("name: soft torsion\nmass: 20000.0\ninertia: 1.805e6\nheave_frequency: 0.8\n"
                                        "pitch_frequency: 0.3\nheave_damping: 0.005\npitch_damping: 0.005\n")
    f = windloads.flutter(tmp_path / "soft.yaml", deck=tmp_path / "plate.yaml")
    u_div = np.sqrt(2 * 1.805e6 * (2 * np.pi * 0.3) ** 2 / (1.225 * 38.0 ** 2 * np.pi / 2))
    assert f.found and f.kind == "divergence" and f.speed == pytest.approx(u_div, rel=1e-9)
    assert f.frequency == 0.0 and f.mode == 1 and f.mode_name.endswith("pitch") and f.divergence_mode == 1
    out = run_tool([BIN / "windloads-flutter", "--deck", tmp_path / "plate.yaml", "--structure", tmp_path / "soft.yaml",
                    "--table", 0]).stdout
    assert "flutter_speed=" not in out and "static divergence: U = " in out
    assert float(re.search(r"divergence_speed=([0-9.]+)", out).group(1)) == pytest.approx(f.speed, abs=1e-6)
    assert int(re.search(r"divergence_mode=(\d+)", out).group(1)) == f.mode + 1
    # The Tsurumi section diverges above its flutter speed, and the search stops at the flutter
    # speed, below the speeds where its heave branch is overdamped (NaN, not converged).
    f = windloads.flutter("tsurumi_section", deck="tsurumi")
    assert f.kind == "flutter" and f.unconverged == [] and f.divergence_speed > f.speed
    speeds = np.array([250.0, 50.0, 150.0, 50.0])  # any order, repeats allowed: one walk up
    m = windloads.aeroelastic_modes("tsurumi_section", speeds, deck="tsurumi")
    assert not m["converged"][0, 0] and np.isnan(m["damping"][0, 0]) and m["converged"][0, 1]
    assert m["converged"][1:].all()
    np.testing.assert_array_equal(m["damping"][1], m["damping"][3])
    alone = windloads.aeroelastic_modes("tsurumi_section", [150.0], deck="tsurumi")
    np.testing.assert_array_equal(m["damping"][2], alone["damping"][0])
