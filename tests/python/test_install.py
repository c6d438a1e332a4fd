"""The installed package: cmake --install puts windloads into P/lib/python3.X/dist-packages (on
Debian's default path for P = /usr/local), and a prefix moved elsewhere still imports and finds
its shipped configs (the module's RPATH and the data are relative to its own location)."""

import os
import shutil
import site
import subprocess
import sys

from conftest import BUILD, run_tool

RELATIVE = f"lib/python{sys.version_info.major}.{sys.version_info.minor}/dist-packages"


def test_the_install_directory_is_on_debians_path_for_usr_local():
    assert f"/usr/local/{RELATIVE}" in site.getsitepackages()


def test_an_installed_prefix_moved_elsewhere_still_imports(tmp_path):
    prefix = tmp_path / "prefix"
    run_tool(["cmake", "--install", BUILD, "--prefix", prefix])
    package = prefix / RELATIVE / "windloads"
    assert (package / "__init__.py").is_file() and list(package.glob("_core.*.so"))
    moved = tmp_path / "moved"
    shutil.move(prefix, moved)
    env = {k: v for k, v in os.environ.items() if not k.startswith("WINDLOADS_")}
    env["PYTHONPATH"] = str(moved / RELATIVE)  # nothing of the build tree
    script = ("import windloads, numpy as np\n"
              "print(windloads.__file__)\n"
              "m = windloads.SectionModel('akashi', 40.0)\n"
              "l = m.run(np.arange(5) * 0.01, np.zeros(5), np.zeros(5), np.full(5, 0.01), np.zeros(5))\n"
              "print(windloads.Span.load('akashi_8').sections[0].deck_file)\n"
              "print(len(l), bool(l.valid.all()))\n")
    out = subprocess.run([sys.executable, "-c", script], env=env, cwd=tmp_path, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0].startswith(str(moved / RELATIVE / "windloads"))
    assert lines[1].startswith(str(moved / "share" / "windloads" / "config"))
    assert lines[2] == "5 True"
    # The example solver is installed with the data.
    assert (moved / "share" / "windloads" / "examples" / "python" / "coupled_modal_beam.py").is_file()
