"""nspg: the null-space posture generator (Rossini et al. 2021) from Python.

A thin layer over the C++ library (the compiled module ``nspg._nspg``): q is a numpy array in
Pinocchio's order, errors are ``nspg.Error`` (a ValueError) with the library's message, every
search runs without the GIL and Ctrl-C stops it (KeyboardInterrupt). docs/python.md.

    import nspg
    problem = nspg.load_problem("examples/centauro_corridor.yaml")
    r = nspg.generate(problem, seed=1, max_iterations=2000, timeout=0)
    r.success, r.q            # the q `nspg generate` prints for that seed and budget
"""

from ._nspg import (  # noqa: F401
    __version__,
    Cancelled,
    Clearance,
    Contact,
    ContactResidual,
    ContactType,
    Environment,
    Error,
    FailureCounts,
    Generator,
    IKResult,
    Obstacle,
    ObstacleType,
    Parameters,
    Pipeline,
    PlannerRun,
    PlanTreeState,
    PostureCheck,
    PostureRecord,
    PostureResult,
    Problem,
    Robot,
    RobotDescription,
    RunResult,
    Scenario,
    Stance,
    Stats,
    TransitionRecord,
    Waypoint,
    check,
    check_transitions,
    generate,
    generate_batch,
    load_problem,
    load_problem_scenario,
    load_scenario,
    merge_results,
    plan,
    project,
    read_result,
    result_from_json,
    robot_names,
    run_scenario,
    trajectory,
    write_trajectory,
    write_result,
)
