#pragma once
/// \file io/trajectory_file.hpp
/// The trajectory files (docs/result-format.md): trajectory.json and trajectory.csv of a run's
/// trajectory, and the CSV of one trajectory.

#include <string>

#include "nspg/robot/robot_model.hpp"
#include "nspg/trajectory/trajectory.hpp"
#include "nspg/trajectory/trajectory_pieces.hpp"

namespace nspg {

/// The trajectory as CSV: a header `t` and configurationNames(), then one row per sample,
/// numbers in shortest round-trip form.
std::string trajectoryCsv(const RobotModel& robot, const Trajectory& trajectory);
/// trajectoryCsv's rows appended to `out`, with `column` (e.g. a piece's index) as a second
/// column after t when it is not empty.
void appendTrajectoryCsvRows(std::string& out, const Trajectory& trajectory,
                             const std::string& column = "");

/// trajectory.json's text: format_version, the robot, the resolution and timing, one name per q
/// coordinate, and per piece its times, q (Pinocchio's order), keyframes and infeasible
/// intervals.
std::string trajectoryJson(const RobotModel& robot, const RunTrajectory& trajectory);
/// trajectory.csv's text: `t,piece,` then configurationNames(), one row per sample.
std::string trajectoryCsvText(const RobotModel& robot, const RunTrajectory& trajectory);

/// trajectory.json read back (format_version 2); throws nspg::Error naming the file and key.
RunTrajectory readTrajectoryFile(const std::string& path);

/// Writes DIR/trajectory.json and DIR/trajectory.csv, each whole or not at all.
void writeTrajectoryFiles(const RobotModel& robot, const RunTrajectory& trajectory,
                          const std::string& dir);

}  // namespace nspg
