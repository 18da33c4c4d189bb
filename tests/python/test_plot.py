"""python -m nspg.plot on results read by the C++ reader: every figure as PNG and SVG."""

import subprocess
import sys

import pytest

import nspg
from conftest import WALK_SCENARIO


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    d = tmp_path_factory.mktemp("results")
    sc = nspg.load_scenario(WALK_SCENARIO, limit=4)
    paths = []
    for T in (0.02, 0.5):
        r = nspg.run_scenario(sc, repetitions=2, seed=1, timeout=T, max_iterations=300)
        paths.append(str(d / f"result_T{T}.json"))
        nspg.write_result(r, paths[-1])
    return paths


def test_plot_writes_every_figure(results, tmp_path):
    out = tmp_path / "plots"
    done = subprocess.run([sys.executable, "-m", "nspg.plot", *results, "--out", str(out)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    stems = ["table3", "call_times", "iterations", "failures_talos_corridor_T0.02",
             "failures_talos_corridor_T0.5"]
    for stem in stems:
        png = (out / f"{stem}.png").read_bytes()
        assert png.startswith(b"\x89PNG\r\n\x1a\n") and len(png) > 5000, stem
        svg = (out / f"{stem}.svg").read_text()
        assert "<svg" in svg and "</svg>" in svg, stem
    assert sorted(p.name for p in out.iterdir()) == sorted(f"{s}.{f}" for s in stems for f in ("png", "svg"))


def test_plot_of_a_bad_file_is_an_error(tmp_path):
    bad = tmp_path / "result.json"
    bad.write_text('{"format_version": 1}')
    done = subprocess.run([sys.executable, "-m", "nspg.plot", str(bad), "--out", str(tmp_path / "p")],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 1
    assert "result.json" in done.stderr and "Traceback" not in done.stderr
