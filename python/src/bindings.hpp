#pragma once
// The nanobind module nspg._nspg, one file per layer of the library: robot and scene
// (bind_robot.cpp), the generator and problem files (bind_generator.cpp), the run layer
// (bind_run.cpp), the transitions' records and the trajectory (bind_trajectory.cpp). Only this
// folder sees nanobind.

#include <nanobind/nanobind.h>

namespace nspg::python {

void bindRobot(nanobind::module_& m);
void bindGenerator(nanobind::module_& m);
void bindRun(nanobind::module_& m);
void bindTransitions(nanobind::module_& m);  ///< the record types, before bindRun
void bindTrajectory(nanobind::module_& m);

}  // namespace nspg::python
