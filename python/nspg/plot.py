"""Figures of results: python -m nspg.plot RESULT.json... --out DIR

Writes, each as PNG and SVG (matplotlib, no display needed):
- table3.{png,svg}: success (%) and mean time per call t̄ (ms) against the timeout T, one line
  per scenario and method (the paper's Table 3 as figures; one result per T);
- call_times.{png,svg}, iterations.{png,svg}: histograms of the calls' times and NSPG
  iterations, one series per result;
- failures_NAME_TT.{png,svg}: per stance of each result, the failed candidates by cause
  (collision, stability, IK) summed over the repetitions, and the postures not found.
Results are read with nspg.read_result (the C++ reader), never parsed here.
"""

import argparse
import os
import re
import sys
from collections import defaultdict

import numpy as np

import nspg

FORMATS = ("png", "svg")


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def label(result):
    """'NAME (method, T = 0.5 s)'."""
    return f"{result.scenario_name} ({result.method}, T = {result.parameters.timeout:g} s)"


def _save(fig, out_dir, stem):
    paths = []
    for fmt in FORMATS:
        path = os.path.join(out_dir, f"{stem}.{fmt}")
        fig.savefig(path, dpi=120, bbox_inches="tight", metadata={"Date": None} if fmt == "svg" else None)
        paths.append(path)
    return paths


def table3(plt, results, out_dir):
    """Success and t̄ against T, one line per (scenario, method)."""
    series = defaultdict(list)
    for r in results:
        series[(r.scenario_name, r.method)].append(
            (r.parameters.timeout, r.stats.success_rate, 1e3 * r.stats.t_mean_s))
    fig, (ax_s, ax_t) = plt.subplots(1, 2, figsize=(10, 4))
    for (name, method), points in sorted(series.items()):
        points.sort()
        T = [p[0] for p in points]
        ax_s.plot(T, [p[1] for p in points], "o-", label=f"{name} ({method})")
        ax_t.plot(T, [p[2] for p in points], "o-", label=f"{name} ({method})")
    ax_s.set(xlabel="T [s]", ylabel="success [%]", title="success against T", ylim=(-2, 102))
    ax_t.set(xlabel="T [s]", ylabel="t̄ [ms]", title="mean time per call against T")
    for ax in (ax_s, ax_t):
        ax.grid(True, alpha=0.3)
    ax_t.legend(fontsize=8)
    paths = _save(fig, out_dir, "table3")
    plt.close(fig)
    return paths


def histograms(plt, results, out_dir):
    """Histograms of call times (ms) and iterations, one series per result."""
    paths = []
    for stem, what, xlabel in (
        ("call_times", lambda p: 1e3 * p.result.time_s, "time per call [ms]"),
        ("iterations", lambda p: p.result.iterations, "NSPG iterations per call"),
    ):
        fig, ax = plt.subplots(figsize=(6, 4))
        values = [np.array([what(p) for p in r.postures], dtype=float) for r in results]
        everything = np.concatenate(values) if values else np.zeros(0)
        bins = np.histogram_bin_edges(everything, bins=30) if everything.size else 10
        for r, v in zip(results, values):
            ax.hist(v, bins=bins, histtype="step", linewidth=1.5, label=label(r))
        ax.set(xlabel=xlabel, ylabel="calls", title=xlabel, yscale="log")
        ax.legend(fontsize=7)
        ax.grid(True, alpha=0.3)
        paths += _save(fig, out_dir, stem)
        plt.close(fig)
    return paths


def failure_stem(result):
    """failures_NAME_TT: a file name of the result's scenario, method and T."""
    name = re.sub(r"[^A-Za-z0-9_.-]", "_", result.scenario_name)
    method = "" if result.method == "nspg" else "_" + result.method
    return f"failures_{name}{method}_T{result.parameters.timeout:g}"


def failures(plt, result, out_dir):
    """Failed candidates per stance by cause, and postures not found."""
    stances = 1 + max((p.index for p in result.postures), default=-1)
    counts = np.zeros((3, stances))
    missed = np.zeros(stances)
    for p in result.postures:
        f = p.result.failures
        counts[:, p.index] += (f.collision, f.stability, f.ik)
        missed[p.index] += 0 if p.result.success else 1
    fig, (ax, ax_m) = plt.subplots(2, 1, figsize=(max(6, 0.25 * stances), 5), sharex=True,
                                   gridspec_kw={"height_ratios": [3, 1]})
    x = np.arange(stances)
    bottom = np.zeros(stances)
    for row, cause in enumerate(("collision", "stability", "IK")):
        ax.bar(x, counts[row], bottom=bottom, label=cause)
        bottom += counts[row]
    ax.set(ylabel="failed candidates", title=f"failure causes per stance: {label(result)}")
    ax.legend(fontsize=8)
    ax_m.bar(x, missed, color="black")
    ax_m.set(xlabel="stance", ylabel="not found", ylim=(0, max(1, result.repetitions)))
    paths = _save(fig, out_dir, failure_stem(result))
    plt.close(fig)
    return paths


def plot(paths, out_dir):
    """Every figure of the results at `paths` into out_dir; the files written."""
    results = [nspg.read_result(p) for p in paths]
    os.makedirs(out_dir, exist_ok=True)
    plt = _pyplot()
    written = table3(plt, results, out_dir) + histograms(plt, results, out_dir)
    for r in results:
        written += failures(plt, r, out_dir)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m nspg.plot", description=__doc__.split("\n")[0])
    parser.add_argument("results", nargs="+", metavar="RESULT.json")
    parser.add_argument("--out", required=True, help="output folder")
    args = parser.parse_args(argv)
    try:
        written = plot(args.results, args.out)
    except nspg.Error as e:
        print(f"nspg.plot: {e}", file=sys.stderr)
        return 1
    for path in written:
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
