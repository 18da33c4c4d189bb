#!/usr/bin/env python3
"""Fingerprint of what nspg computes, to show that a refactoring changed nothing.

Runs every shipped scenario (`nspg run`), every planner scenario (`nspg plan`) and every
examples/hard problem (`nspg generate --json`) with a fixed seed and iteration budgets and no
time limit, so that the outputs depend on the code alone, then prints one line per output file:
its SHA-256 after the fields that measure time (durations, rates, dates) and the version are
dropped. Two builds compute the same when their fingerprints are the same:

  scripts/output_fingerprint.py build > before.txt
  ... change, rebuild ...
  scripts/output_fingerprint.py build > after.txt && diff before.txt after.txt
"""

import argparse
import hashlib
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# Keys whose value is a measurement of time (or made of one: Eq. 23's iteration estimate), or
# which name the program that wrote the file.
TIMING = re.compile(r"(_s|_ms|_per_s|^timing|^created|^nspg_version|^iterations_eq23)$")


def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if not TIMING.search(k)}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v


def digest(path: Path) -> str:
    data = path.read_bytes()
    if path.suffix == ".json":
        try:
            data = json.dumps(strip(json.loads(data)), sort_keys=True).encode()
        except ValueError:
            pass
    return hashlib.sha256(data).hexdigest()[:16]


def run(cmd, out: Path):
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    (out / "exit.txt").write_text(f"{p.returncode}\n")
    if cmd[1] == "generate":
        (out / "generate.json").write_text(p.stdout)
    if p.returncode not in (0, 1):
        sys.stderr.write(f"{' '.join(map(str, cmd))}: exit {p.returncode}\n{p.stderr}\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build", type=Path, help="build folder with the nspg program")
    ap.add_argument("--iterations", type=int, default=300, help="iteration budget per call")
    ap.add_argument("--calls", type=int, default=20, help="NSPG calls per plan")
    ap.add_argument("--keep", type=Path, help="keep the outputs in this folder")
    a = ap.parse_args()
    nspg = str(a.build.resolve() / "nspg")
    budget = ["--timeout", "0", "--max-iterations", str(a.iterations)]
    tmp = tempfile.TemporaryDirectory()
    top = a.keep.resolve() if a.keep else Path(tmp.name)
    jobs = []
    for s in sorted((ROOT / "scenarios").glob("*.yaml")):
        plan = "planner:" in s.read_text()
        out = top / s.stem
        if plan:
            cmd = [nspg, "plan", s, "--out", out, "--quiet", "--seed", "1", "--repetitions", "1",
                   "--time-limit", "0", "--max-calls", str(a.calls)] + budget
        else:
            cmd = [nspg, "run", s, "--out", out, "--quiet", "--seed", "1", "--repetitions", "2"] + budget
        jobs.append((out, cmd))
    for s in sorted((ROOT / "examples" / "hard").glob("*.yaml")):
        jobs.append((top / ("hard_" + s.stem), [nspg, "generate", s, "--json", "--seed", "1"] + budget))
    for out, cmd in jobs:
        out.mkdir(parents=True, exist_ok=True)
        run([str(c) for c in cmd], out)
    for f in sorted(top.rglob("*")):
        if f.is_file() and f.suffix in (".json", ".csv", ".txt"):
            print(f"{digest(f)}  {f.relative_to(top)}")


if __name__ == "__main__":
    main()
