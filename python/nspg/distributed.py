"""Scenario runs spread over a Ray cluster, merged into one result per scenario.

    python -m nspg.distributed SCENARIO... [--problems PROBLEM...] --seeds 1-1000 --out DIR
                               [--address ADDR]

A problem file (docs/problem-format.md) counts as a scenario of one stance
(``nspg.load_problem_scenario``): its result holds one posture per seed, each the one
``nspg generate PROBLEM --seed S`` finds. Each scenario's seeds are cut into pieces (consecutive seeds, one Ray task each: one
``nspg.run_scenario`` with the piece's first seed and its length as repetitions); the pieces
come back as results and ``nspg.merge_results`` (the C++ run layer) makes them the result of
one run over every seed: DIR/NAME/result.json, the same as ``nspg run SCENARIO --seed FIRST
--repetitions COUNT`` (timing fields aside; with --timeout 0 and --max-iterations, the same
postures bit for bit). Without --address a local Ray runtime is started that stays on the
loopback: no dashboard, no usage statistics, every service on 127.0.0.1.
"""

import argparse
import os
import sys
import time

# Before Ray is imported anywhere: Ray would otherwise try to send usage statistics.
os.environ["RAY_USAGE_STATS_ENABLED"] = "0"

import nspg  # noqa: E402


def parse_seeds(text):
    """'A-B' (inclusive) or 'A' as (first seed, count)."""
    try:
        if "-" in text:
            first, last = (int(part) for part in text.split("-", 1))
        else:
            first = last = int(text)
    except ValueError:
        raise nspg.Error(f"--seeds: '{text}' is not A-B or A (non-negative integers)") from None
    if first < 0 or last < first:
        raise nspg.Error(f"--seeds: '{text}': need 0 <= A <= B")
    return first, last - first + 1


def pieces(first, count, size):
    """Consecutive (seed, repetitions) pieces of at most `size` seeds covering first..first+count-1."""
    return [(first + k, min(size, count - k)) for k in range(0, count, size)]


def load(path, problem, limit):
    """A scenario file, or a problem file as a scenario of one stance."""
    return nspg.load_problem_scenario(path) if problem else nspg.load_scenario(path, limit=limit)


def run_piece(path, problem, limit, seed, repetitions, run_options):
    """One Ray task: a scenario run over `repetitions` seeds from `seed` (pickled as result.json)."""
    return nspg.run_scenario(load(path, problem, limit), seed=seed, repetitions=repetitions, **run_options)


def start_ray(address, num_cpus):
    if not address:
        # Ray replaces a loopback node address by the machine's reachable one (and binds its
        # services there) unless it runs as a single-machine runtime: this is that switch.
        os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"
    import ray

    if address:
        ray.init(address=address, include_dashboard=False, log_to_driver=False)
    else:
        ray.init(
            num_cpus=num_cpus,
            include_dashboard=False,
            _node_ip_address="127.0.0.1",
            log_to_driver=False,
            configure_logging=False,
        )
    return ray


def _text_type(default):
    """The argparse type of a parameter whose default is `default` (its rule is checked by the
    task, as nspg.run_scenario checks it)."""
    if isinstance(default, bool):
        return lambda t: {"true": True, "false": False}.get(t, t)
    if isinstance(default, (int, float, str)):
        return type(default)
    return lambda t: [float(x) for x in t.replace(",", " ").split()]


def add_parameter_options(parser):
    """`--timeout`, `--max-iterations`, ...: one option per key of nspg.Parameters but the seed
    (--seeds), as `nspg run` has."""
    for key, default in nspg.Parameters().to_dict().items():
        if key != "seed":
            parser.add_argument("--" + key.replace("_", "-"), dest=key, type=_text_type(default),
                                help=f"overrides parameters.{key} (nspg run --help)")


def parameter_overrides(args):
    keys = nspg.Parameters().to_dict()
    return {k: v for k, v in vars(args).items() if k in keys and v is not None}


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m nspg.distributed", description=__doc__.split("\n")[0])
    parser.add_argument("scenarios", nargs="*", metavar="SCENARIO", help="scenario files (YAML)")
    parser.add_argument("--problems", nargs="+", default=[], metavar="PROBLEM",
                        help="problem files (YAML), each a scenario of one stance")
    parser.add_argument("--seeds", required=True, help="A-B: the seeds A..B (or one seed A)")
    parser.add_argument("--out", required=True, help="output folder: OUT/NAME/result.json")
    parser.add_argument("--address", help="a Ray cluster's address (default: a local runtime)")
    parser.add_argument("--num-cpus", type=int, default=os.cpu_count(), help="local runtime's workers")
    parser.add_argument("--piece", type=int, default=0, help="seeds per task (default: ~4 tasks per worker)")
    parser.add_argument("--method", default="nspg", choices=["nspg", "constrained-ik"])
    add_parameter_options(parser)
    parser.add_argument("--limit", type=int, help="only the first K stances")
    args = parser.parse_args(argv)
    runs = [(path, False) for path in args.scenarios] + [(path, True) for path in args.problems]
    try:
        if not runs:
            raise nspg.Error("no SCENARIO and no --problems: nothing to run")
        first, count = parse_seeds(args.seeds)
        # Every file is read before any task starts: a bad one is an error naming it.
        names = {}
        for path, problem in runs:
            name = load(path, problem, 1).name
            if name in names.values():
                raise nspg.Error(f"{path}: scenario name '{name}' is another file's too (OUT/NAME)")
            names[path] = name
        os.makedirs(args.out, exist_ok=True)
    except nspg.Error as e:
        print(f"nspg.distributed: {e}", file=sys.stderr)
        return 2

    ray = start_ray(args.address, args.num_cpus)
    try:
        workers = max(1, int(ray.cluster_resources().get("CPU", 1)))
        size = args.piece or max(1, -(-count // (4 * workers)))
        options = {"method": args.method, **parameter_overrides(args)}
        task = ray.remote(num_cpus=1, max_retries=0)(run_piece)
        started = time.monotonic()
        futures = {
            path: [task.remote(os.path.abspath(path), problem, args.limit, seed, reps, options)
                   for seed, reps in pieces(first, count, size)]
            for path, problem in runs
        }
        for path, refs in futures.items():
            merged = nspg.merge_results(ray.get(refs))
            out_dir = os.path.join(args.out, names[path])
            os.makedirs(out_dir, exist_ok=True)
            nspg.write_result(merged, os.path.join(out_dir, "result.json"))
            s = merged.stats
            print(f"{names[path]}: seeds {first}-{first + count - 1} in {len(refs)} task(s), "
                  f"{s.calls} calls, {s.success_rate:.1f} % success, t = {1e3 * s.t_mean_s:.2f} ms "
                  f"-> {os.path.join(out_dir, 'result.json')}")
        print(f"{len(runs)} scenario(s) on {workers} worker(s) in {time.monotonic() - started:.1f} s")
    except nspg.Error as e:  # a task's arrives wrapped by Ray: its cause is the library's error
        print(f"nspg.distributed: {getattr(e, 'cause', None) or e}", file=sys.stderr)
        return 1
    finally:
        ray.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
