"""python -m nspg.distributed on a local Ray runtime of 2 workers: the merged result equals
the single-process run over the same seeds (same postures bit for bit with T = 0 and a
budget). Bounded: the driver gets 240 s (ctest: 420 s)."""

import re
import shutil
import signal
import subprocess
import sys
import time

import numpy as np

import nspg
from conftest import CORRIDOR_PROBLEM, WALK_SCENARIO


def test_ray_merge_equals_one_process(tmp_path):
    out = tmp_path / "out"
    done = subprocess.run(
        [sys.executable, "-m", "nspg.distributed", WALK_SCENARIO, "--problems", CORRIDOR_PROBLEM,
         "--seeds", "3-7", "--piece", "2", "--limit", "3", "--timeout", "0", "--max-iterations", "300",
         "--num-cpus", "2", "--out", str(out)],
        capture_output=True, text=True, timeout=240)
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.count("in 3 task(s)") == 2 and "2 worker(s)" in done.stdout
    merged = nspg.read_result(str(out / "talos_corridor" / "result.json"))
    single = nspg.run_scenario(nspg.load_scenario(WALK_SCENARIO, limit=3), seed=3, repetitions=5,
                               timeout=0.0, max_iterations=300)
    assert merged.seed == 3 and merged.repetitions == 5
    assert [(p.repetition, p.index, p.seed) for p in merged.postures] == \
        [(p.repetition, p.index, p.seed) for p in single.postures]
    assert np.array_equal(merged.q, single.q)
    assert merged.stats.calls == single.stats.calls == 15
    assert merged.stats.success_rate == single.stats.success_rate
    assert merged.stats.iterations_mean == single.stats.iterations_mean
    assert merged.success == single.success
    # The problem file: one posture per seed, each what `nspg generate --seed S` finds.
    batch = nspg.read_result(str(out / "centauro_corridor" / "result.json"))
    assert [p.seed for p in batch.postures] == [3, 4, 5, 6, 7]
    problem = nspg.load_problem(CORRIDOR_PROBLEM)
    for p in batch.postures:
        assert np.array_equal(p.result.q, nspg.generate(problem, seed=p.seed, timeout=0.0, max_iterations=300).q)


def test_bad_seeds_are_an_error(tmp_path):
    done = subprocess.run([sys.executable, "-m", "nspg.distributed", WALK_SCENARIO, "--seeds", "9-2",
                           "--out", str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "--seeds" in done.stderr and "Traceback" not in done.stderr


def test_a_tasks_error_is_the_drivers_error(tmp_path):
    done = subprocess.run([sys.executable, "-m", "nspg.distributed", WALK_SCENARIO, "--seeds", "1-2", "--limit", "1",
                           "--max-iterations", "-7", "--num-cpus", "2", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=240)
    assert done.returncode == 1
    assert "max_iterations" in done.stderr and "Traceback" not in done.stderr, done.stderr
    assert not (tmp_path / "talos_corridor" / "result.json").exists()


def descends_from(pid, ancestor):
    """Whether process `pid` is `ancestor` or one of its descendants (read from /proc)."""
    while pid > 1:
        if pid == ancestor:
            return True
        try:
            with open(f"/proc/{pid}/stat") as f:
                pid = int(f.read().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            return False
    return False


def listening_sockets_of(ancestor):
    """(local address, process) of every listening TCP/UDP socket of `ancestor`'s process tree."""
    out = subprocess.run(["ss", "-ltunpH"], capture_output=True, text=True, check=True).stdout
    found = []
    for line in out.splitlines():
        for pid in re.findall(r"pid=(\d+)", line):
            if descends_from(int(pid), ancestor):
                found.append((line.split()[4], line.split()[-1]))
                break
    return found


def test_local_runtime_listens_on_the_loopback_only(tmp_path):
    assert shutil.which("ss"), "ss (iproute2) is needed to see the listening sockets"
    proc = subprocess.Popen(
        [sys.executable, "-m", "nspg.distributed", WALK_SCENARIO, "--seeds", "1-2", "--limit", "2",
         "--timeout", "0", "--max-iterations", "100", "--num-cpus", "2", "--out", str(tmp_path)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    seen = set()
    deadline = time.monotonic() + 240
    try:
        while proc.poll() is None and time.monotonic() < deadline:
            seen.update(listening_sockets_of(proc.pid))
            time.sleep(0.2)
        out, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:  # over its time: stopped as Ctrl-C would (Ray shuts down)
            proc.send_signal(signal.SIGINT)
            proc.wait(timeout=30)
    assert proc.returncode == 0, out + err
    assert any("gcs_server" in s[1] for s in seen), f"Ray's GCS not seen listening: {seen}"
    outside = [s for s in seen if not s[0].startswith(("127.", "[::ffff:127.", "[::1]"))]
    assert not outside, f"listening outside the loopback: {outside}"
