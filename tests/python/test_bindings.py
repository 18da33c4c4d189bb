"""The bindings against the CLI and Pinocchio: same q as `nspg generate` and `nspg run` for a
seed and a budget, numpy shapes and dtypes, contacts checked with the pinocchio package,
exceptions (never a crash) on bad input, GIL released, Ctrl-C stops a search."""

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import nspg
from conftest import CORRIDOR_PROBLEM, CORRIDOR_SCENARIO, WALK_SCENARIO, cli_json, run_cli

BUDGET = dict(max_iterations=400, timeout=0.0)


@pytest.fixture(scope="module")
def problem():
    return nspg.load_problem(CORRIDOR_PROBLEM)


def test_generate_equals_cli(cli, problem):
    for seed in (1, 4):
        r = nspg.generate(problem, seed=seed, **BUDGET)
        j = cli_json(cli, "generate", CORRIDOR_PROBLEM, "--json", "--seed", str(seed),
                     "--max-iterations", "400", "--timeout", "0")
        assert r.success == j["success"]
        assert r.iterations == j["iterations"]
        assert r.iterations > 0, "the problem's q collides: the search must run"
        assert np.array_equal(r.q, np.array(j["q"]))


def test_arrays_shapes_and_dtypes(problem):
    robot = problem.robot
    assert robot.nq == 46 and robot.nv == 45
    r = nspg.generate(problem, seed=1, **BUDGET)
    assert isinstance(r.q, np.ndarray) and r.q.dtype == np.float64 and r.q.shape == (robot.nq,)
    assert problem.q.shape == (robot.nq,)
    home = robot.reference_posture("homing_balanced")
    assert home.dtype == np.float64 and home.shape == (46,)
    assert set(robot.reference_postures) >= {"homing_balanced"}
    c = problem.stance.contacts[0]
    assert c.position.shape == (3,) and c.orientation.shape == (4,)
    assert len(robot.joint_names) > 0 and all(isinstance(n, str) for n in robot.joint_names)


def test_contacts_of_q_with_pinocchio(problem):
    """The returned q, in Pinocchio's order, puts every contact frame where the stance says."""
    import pinocchio as pin  # pinned in requirements.txt (pin)
    robot = problem.robot
    r = nspg.generate(problem, seed=2, **BUDGET)
    assert r.success
    model = pin.buildModelFromUrdf(robot.urdf, pin.JointModelFreeFlyer())
    assert model.nq == robot.nq
    assert list(model.names)[1:] == robot.joint_names, "joint order differs from Pinocchio's"
    data = model.createData()
    pin.framesForwardKinematics(model, data, r.q)
    for c in problem.stance.contacts:
        placed = data.oMf[model.getFrameId(c.frame)].translation
        assert np.linalg.norm(placed - c.position) < 1e-4, c.frame


def test_check_and_project(problem):
    c = nspg.check(problem.robot, problem.environment, problem.stance, problem.q)
    assert not c.feasible and not c.collision_free
    assert "collision" in c.reasons and c.colliding_pairs
    r = nspg.generate(problem, seed=1, **BUDGET)
    assert nspg.check(problem.robot, problem.environment, problem.stance, r.q).feasible
    ik = nspg.project(problem.robot, problem.stance, problem.q)
    assert ik.contacts_met and ik.q.shape == (46,)
    assert max(res.position for res in ik.residuals) < 1e-5


def test_generator_from_parts(problem):
    """The pieces without a problem file: a robot by name, an environment, a stance."""
    robot = nspg.Robot("centauro")
    env = nspg.Environment([nspg.Obstacle("floor", nspg.ObstacleType.HalfSpace)])
    stance = nspg.Stance([nspg.Contact(c.frame, position=c.position, friction=c.friction)
                          for c in problem.stance.contacts])
    params = nspg.Parameters()
    params.timeout, params.max_iterations, params.seed = 0.0, 400, 1
    g = nspg.Generator(robot, env, params)
    r = g.generate(stance, problem.q)  # no walls here: its q is feasible as it is
    assert r.success and r.q.shape == (46,)
    # The collision model's links and pairs: every checked pair between two of its links.
    links = set(robot.collision_links)
    assert "wheel_1" in links and "pelvis" in links
    assert robot.collision_pairs and all(a in links and b in links and a != b
                                         for a, b in robot.collision_pairs)


def test_bad_input_raises(tmp_path, problem):
    with pytest.raises(nspg.Error, match="missing.yaml"):
        nspg.load_problem(str(tmp_path / "missing.yaml"))
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot: centauro\nq: homing_balanced\nstance:\n  - {frame: nowhere, type: point, position: [0, 0, 0], friction: 0.5}\n")
    with pytest.raises(nspg.Error, match=r"bad.yaml:4.*nowhere"):
        nspg.load_problem(str(bad))
    with pytest.raises(nspg.Error, match="max_iterations"):
        nspg.generate(problem, max_iterations=-7)
    with pytest.raises(nspg.Error, match="timeout"):
        nspg.generate(problem, timeout=float("nan"))
    with pytest.raises(nspg.Error, match="not_a_robot"):
        nspg.Robot("not_a_robot")
    g = nspg.Generator(problem.robot, problem.environment)
    with pytest.raises(nspg.Error):
        g.generate(problem.stance, np.zeros(3))  # q of the wrong size
    with pytest.raises(nspg.Error, match="no contact"):
        g.generate(nspg.Stance(), problem.q)
    with pytest.raises(nspg.Error, match="position: must be finite"):
        g.generate(nspg.Stance([nspg.Contact("contact_1", position=[float("nan"), 0, 0])]), problem.q)
    with pytest.raises(nspg.Error, match="no frame 'nowhere'"):
        nspg.project(problem.robot, nspg.Stance([nspg.Contact("nowhere")]), problem.q)
    with pytest.raises(nspg.Error, match="already exists"):
        nspg.Environment([nspg.Obstacle("a", size=[1, 1, 1]), nspg.Obstacle("a", size=[1, 1, 1])])
    with pytest.raises(TypeError):
        nspg.Contact("contact_1", position=[1, 2])  # 2 numbers for a position
    with pytest.raises(TypeError):
        nspg.generate("not a problem")
    with pytest.raises(nspg.Error, match="no result"):
        nspg.merge_results([])
    with pytest.raises(nspg.Error, match="jobs"):
        nspg.run_scenario(nspg.load_scenario(CORRIDOR_SCENARIO, limit=1), jobs=-1)
    with pytest.raises(nspg.Error, match=r"result.json"):
        (tmp_path / "result.json").write_text("{}")
        nspg.read_result(str(tmp_path / "result.json"))


def test_run_scenario_equals_cli_and_round_trips(cli, tmp_path):
    sc = nspg.load_scenario(WALK_SCENARIO, limit=3)
    r = nspg.run_scenario(sc, repetitions=2, seed=5, **BUDGET)
    assert r.q.shape == (6, sc.robot.nq) and r.q.dtype == np.float64
    assert sum(p.result.iterations for p in r.postures) > 0, "no search: a weak comparison"
    assert [p.repetition for p in r.postures] == [0, 0, 0, 1, 1, 1]
    assert [p.seed for p in r.postures] == [5, 5, 5, 6, 6, 6]
    run_cli(cli, "run", WALK_SCENARIO, "--limit", "3", "--repetitions", "2", "--seed", "5",
            "--max-iterations", "400", "--timeout", "0", "--jobs", "2", "--out", str(tmp_path / "cli"),
            "--quiet")
    from_cli = nspg.read_result(str(tmp_path / "cli" / "result.json"))
    assert np.array_equal(r.q, from_cli.q)
    assert r.stats.success_rate == from_cli.stats.success_rate
    nspg.write_result(r, str(tmp_path / "py.json"))
    back = nspg.read_result(str(tmp_path / "py.json"))
    assert np.array_equal(back.q, r.q) and back.stats.calls == 6
    two = nspg.run_scenario(sc, repetitions=2, seed=5, jobs=2, **BUDGET)
    assert np.array_equal(two.q, r.q)


def test_pipeline_is_the_cli(cli, tmp_path):
    """nspg.Pipeline does what `nspg run` does: the same result, trajectory and files."""
    p = nspg.Pipeline(WALK_SCENARIO, limit=3)
    assert not p.plans and p.scenario.name
    r = p.solve(seed=5, **BUDGET)
    assert r.transition_repetitions == 1 and len(r.transitions) == 3
    files = p.write(str(tmp_path / "py"))
    run_cli(cli, "run", WALK_SCENARIO, "--limit", "3", "--seed", "5", "--max-iterations", "400",
            "--timeout", "0", "--out", str(tmp_path / "cli"), "--quiet")
    from_cli = nspg.read_result(str(tmp_path / "cli" / "result.json"))
    assert np.array_equal(r.q, from_cli.q)
    assert (tmp_path / "py" / "trajectory.csv").read_bytes() == \
        (tmp_path / "cli" / "trajectory.csv").read_bytes()
    assert files["result"] == str(tmp_path / "py" / "result.json")
    assert files["viewer"].endswith("index.html") and files["trajectory_csv"].endswith(".csv")
    assert p.solve(seed=5, transitions=0, **BUDGET).transition_repetitions == 0


def test_transitions_and_trajectory_equal_the_clis(cli, tmp_path):
    sc = nspg.load_scenario(WALK_SCENARIO, limit=4)
    r = nspg.run_scenario(sc, seed=5, **BUDGET)
    assert r.transitions == [] and r.transition_repetitions == 0
    assert all(p.clearance is None for p in r.postures)
    # the run began from its start placed on the first stance, a small change of the given one
    assert r.start_placed is not None and r.start_placed.shape == (sc.robot.nq,)
    assert np.array_equal(r.start, sc.q_start)
    assert 0 < np.abs(r.start_placed - r.start).max() < 0.1
    checked = nspg.check_transitions(sc, r)
    assert checked.transition_repetitions == 1
    assert len(checked.transitions) == len(r.postures)
    assert [t.from_posture for t in checked.transitions] == [-1, 0, 1, 2]
    lift = checked.transitions[1]  # double to single stance
    assert lift.feasible, lift.reason
    assert "lift-off" in [w.kind for w in lift.waypoints]
    assert all(w.q.shape == (sc.robot.nq,) for w in lift.waypoints)
    assert all(p.clearance is not None for p in checked.postures)
    pieces = nspg.trajectory(sc.robot, checked)
    assert len(pieces) == 1
    times, q = pieces[0]
    assert times.ndim == 1 and q.shape == (times.size, sc.robot.nq) and q.dtype == np.float64
    assert np.all(np.diff(times) > 0)
    # the CLI's trajectory.csv for the same seed and budget
    run_cli(cli, "run", WALK_SCENARIO, "--limit", "4", "--seed", "5", "--max-iterations", "400",
            "--timeout", "0", "--out", str(tmp_path / "cli"), "--quiet")
    csv = np.loadtxt(tmp_path / "cli" / "trajectory.csv", delimiter=",", skiprows=1)
    assert np.allclose(csv[:, 0], times) and np.allclose(csv[:, 2:], q)
    with pytest.raises(nspg.Error, match="no transitions checked"):
        nspg.trajectory(sc.robot, r)


def test_batch_is_the_same_on_any_thread_count(problem):
    other = nspg.load_problem(CORRIDOR_PROBLEM)
    other.q = other.robot.reference_posture("homing_balanced")
    for p in (problem, other):
        p.parameters.max_iterations, p.parameters.timeout = 400, 0.0
    seeds = [1, 2, 3]
    one = nspg.generate_batch([problem, other], seeds, threads=1)
    two = nspg.generate_batch([problem, other], seeds, threads=2)
    assert len(one) == len(two) == 6
    for a, b in zip(one, two):
        assert a.iterations == b.iterations and np.array_equal(a.q, b.q)
    assert np.array_equal(two[4].q, nspg.generate(other, seed=2).q)  # problem-major order
    assert not np.array_equal(one[0].q, one[1].q)


IMPOSSIBLE = """
import sys, numpy as np, nspg
p = nspg.load_problem(sys.argv[1])
stance = p.stance
contacts = stance.contacts
contacts[0].position = np.array([5.0, 0.0, 0.0])  # 5 m away: the IK never meets it
stance.contacts = contacts
p.stance = stance
p.parameters.max_iterations, p.parameters.timeout = -1, 0.0  # only Ctrl-C stops it
"""


def test_gil_is_released_while_searching(problem):
    script = {}
    exec(IMPOSSIBLE.replace("sys.argv[1]", repr(CORRIDOR_PROBLEM)), script)
    p = script["p"]
    p.parameters.max_iterations = 20  # ~0.4 s of failing IK solves
    done = []
    t = threading.Thread(target=lambda: done.append(nspg.generate(p)))
    ticks = 0
    t.start()
    while t.is_alive():
        ticks += 1
        time.sleep(0.002)
    t.join()
    assert not done[0].success
    # ~200 ticks of 2 ms while the search runs (~0.4 s); a held GIL gives 1 or 2. Load slows the
    # search as much as the ticks, so the count does not fall with it.
    assert ticks > 10, f"the main thread ran only {ticks} times while C++ searched"


def test_ctrl_c_stops_a_search():
    code = textwrap.dedent(IMPOSSIBLE) + textwrap.dedent("""
        print("searching", flush=True)
        try:
            nspg.generate(p)
        except KeyboardInterrupt:
            print("interrupted", flush=True)
    """)
    proc = subprocess.Popen([sys.executable, "-c", code, CORRIDOR_PROBLEM], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "searching"
    time.sleep(1.0)
    sent = time.monotonic()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=30)
    assert proc.returncode == 0, err
    assert "interrupted" in out
    # Served promptly (the signal to the exit in well under 0.5 s, bench_interrupt for the CLI's);
    # 10 s is a safety net at over 20x that, which a loaded machine can't break.
    assert time.monotonic() - sent < 10


def test_plan_repeats_for_a_seed():
    sc = nspg.load_scenario(str(CORRIDOR_SCENARIO).replace("corridor.yaml", "corridor_plan.yaml"))
    assert sc.has_planner
    budget = dict(max_calls=20, time_limit=0.0, seed=1, **BUDGET)
    a, b = nspg.plan(sc, **budget), nspg.plan(sc, **budget)
    assert a.is_plan and a.q.shape == (len(a.postures), sc.robot.nq) and len(a.postures) > 0
    assert np.array_equal(a.q, b.q)
    # the planner's record and its tree: every call counted in the tree, each state's parent
    # before it, the start first
    (run,) = a.planner_runs
    assert run.nspg_calls <= 20 and run.tree_size == len(run.tree) > 0
    assert run.tree[0].parent == -1
    assert all(0 <= s.parent < i for i, s in enumerate(run.tree) if i > 0)
    assert sum(s.calls for s in run.tree) == run.nspg_successes
    assert sum(s.failed_calls for s in run.tree) == run.nspg_calls - run.nspg_successes
    assert len(run.tree[0].centroid) == 2
    assert nspg.run_scenario(sc_walk := nspg.load_scenario(WALK_SCENARIO, limit=1),
                             **BUDGET).planner_runs == []
    with pytest.raises(nspg.Error, match="max_calls|calls"):
        nspg.plan(sc, max_calls=-3)


def test_parameters_are_the_files_record(cli, problem, tmp_path):
    """nspg.Parameters has every key of a file's `parameters` (nspg schema parameters), each
    checked by the file's rule; every call takes any of them as a keyword, as the CLI does."""
    keys = set(cli_json(cli, "schema", "parameters")["properties"])
    p = nspg.Parameters(timeout=0, strategy="directed", torque_limits=True)
    assert set(p.to_dict()) == keys
    assert p.timeout == 0.0 and isinstance(p.timeout, float)
    assert p.strategy == "directed" and p.torque_limits is True
    p.base_velocity_bound = [1, 2, 3]
    assert np.array_equal(p.base_velocity_bound, [1.0, 2.0, 3.0])
    with pytest.raises(nspg.Error, match=r"Parameters.dt: must be > 0"):
        p.dt = -1.0
    with pytest.raises(nspg.Error, match="unknown search strategy 'smart'"):
        p.strategy = "smart"
    with pytest.raises(nspg.Error, match="expected an integer"):
        p.reset_every = 2.5
    with pytest.raises(nspg.Error, match=r"stratgey.*known:.*strategy"):
        nspg.generate(problem, stratgey="directed", **BUDGET)
    # The keywords the CLI takes: a generate with a strategy is `nspg generate --strategy`.
    r = nspg.generate(problem, seed=2, strategy="directed", chains="srdf", **BUDGET)
    j = cli_json(cli, "generate", CORRIDOR_PROBLEM, "--json", "--seed", "2", "--strategy", "directed",
                 "--chains", "srdf", "--max-iterations", "400", "--timeout", "0")
    assert np.array_equal(r.q, np.array(j["q"]))
    sc = nspg.load_scenario(WALK_SCENARIO, limit=1)
    run = nspg.run_scenario(sc, seed=1, chains="srdf", torque_limits=True, **BUDGET)
    assert run.parameters.chains == "srdf" and run.parameters.torque_limits is True
    back = nspg.result_from_json(run.to_json())
    a, b = back.parameters.to_dict(), run.parameters.to_dict()
    assert a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)


def test_ball_feet_found_and_overridden():
    # Go1's foot frames are the centres of 2 cm spheres: ball feet, as `nspg robot info` says.
    go1 = nspg.Robot("go1")
    assert sorted(go1.ball_feet) == ["FL_foot", "FR_foot", "RL_foot", "RR_foot"]
    assert all(abs(r - 0.02) < 1e-9 for r in go1.ball_feet.values())
    points = nspg.Robot("go1", ball_feet={"FL_foot": 0.0})
    assert "FL_foot" not in points.ball_feet and "FR_foot" in points.ball_feet
    with pytest.raises(nspg.Error, match="ball_feet: 'nope' is not a frame"):
        nspg.Robot("go1", ball_feet={"nope": 0.02})
    assert nspg.Robot("talos").ball_feet == {}
