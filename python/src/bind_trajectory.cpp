// The transitions of a run and its trajectory (run/run_transitions.hpp, run_trajectory.hpp):
// the records and clearances of a result, check_transitions, and the trajectory's pieces as
// numpy arrays (times, and q one row per sample in Pinocchio's order).

#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.hpp"
#include "cancellable.hpp"
#include "nspg/io/trajectory_file.hpp"
#include "nspg/run/run_trajectory.hpp"
#include "nspg/run/run_transitions.hpp"
#include "schema_values.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace nspg::python {
namespace {

Eigen::MatrixXd rows(const std::vector<Eigen::VectorXd>& q) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(q.size()), q.empty() ? 0 : q.front().size());
  for (std::size_t k = 0; k < q.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = q[k];
  return out;
}

Eigen::VectorXd column(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

void bindTransitions(nb::module_& m) {
  nb::class_<Clearance> clearance(m, "Clearance",
                                  "A posture's nearest obstacle and self pair, m (inf: none "
                                  "within the range).");
  defSchemaProperties(clearance, schema::clearance(), "Clearance", false);
  nb::class_<Waypoint>(m, "Waypoint", "A posture a transition's repair inserted.")
      .def_ro("q", &Waypoint::q)
      .def_ro("kind", &Waypoint::kind, "lift-off, swing, midpoint, steer or roll")
      .def_ro("stance", &Waypoint::stance);
  nb::class_<TransitionRecord>(m, "TransitionRecord",
                               "A transition (Eq. 17) from a posture (-1: q_start) to the next.")
      .def_ro("repetition", &TransitionRecord::repetition)
      .def_ro("from_posture", &TransitionRecord::from, "index in postures; -1: the start")
      .def_ro("to_posture", &TransitionRecord::to)
      .def_ro("interpolated", &TransitionRecord::interpolated)
      .def_ro("feasible", &TransitionRecord::feasible)
      .def_ro("duration", &TransitionRecord::duration, "s")
      .def_ro("samples", &TransitionRecord::samples)
      .def_ro("worst_drift", &TransitionRecord::worst_drift, "m")
      .def_ro("min_clearance", &TransitionRecord::min_clearance, "m; inf: none within 2 cm")
      .def_ro("waypoints", &TransitionRecord::waypoints)
      .def_ro("reason", &TransitionRecord::reason);

  m.def(
      "check_transitions",
      [](const LoadedScenario& scenario, const RunResult& result, int repetitions) {
        return cancellable([&](const CancellationToken* cancel) {
          RunResult out = result;
          TransitionRunOptions o;
          o.repetitions = repetitions;
          checkTransitions(scenario, out, o, {}, cancel);
          return out;
        });
      },
      "scenario"_a, "result"_a, "repetitions"_a = 1,
      "The result with the transitions of its first `repetitions` repetitions checked and "
      "repaired, and its postures' clearances (what `nspg run` does before result.json).");
}

void bindTrajectory(nb::module_& m) {
  m.def(
      "trajectory",
      [](const Robot& robot, const RunResult& result, int repetition) {
        nb::gil_scoped_release release;
        const RunTrajectory t = runTrajectory(robot, result, repetition);
        std::vector<std::pair<Eigen::VectorXd, Eigen::MatrixXd>> pieces;
        for (const auto& p : t.pieces)
          pieces.emplace_back(column(p.trajectory.times), rows(p.trajectory.q));
        return pieces;
      },
      "robot"_a, "result"_a, "repetition"_a = 0,
      "A repetition's trajectory: one (times, q) per piece (split where a stance has no "
      "posture), q one row per sample in Pinocchio's order, the samples those the transition "
      "check took (no robot point moving more than its resolution between two).");
  m.def(
      "write_trajectory",
      [](const Robot& robot, const RunResult& result, const std::string& dir, int repetition) {
        nb::gil_scoped_release release;
        writeTrajectoryFiles(robot, runTrajectory(robot, result, repetition), dir);
      },
      "robot"_a, "result"_a, "dir"_a, "repetition"_a = 0,
      "DIR/trajectory.json and DIR/trajectory.csv, each whole or not at all.");
}

}  // namespace nspg::python
