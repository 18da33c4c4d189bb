#pragma once
// Private to io/: result.json's pieces as JSON values, one function per object of
// docs/result-format.md (others see them as text: io/result_file.hpp).

#include <Eigen/Geometry>

#include "nspg/io/run_result.hpp"
#include "util/json.hpp"

namespace nspg::result_json {

using json::Json;
using json::number;
using json::vector;

Json pose(const Eigen::Isometry3d& T);
Json stance(const Stance& s);
Json robot(const RobotDescription& r);
Json environment(const std::vector<Obstacle>& obstacles);
Json parameters(const NSPGParameters& p);
Json clearance(const Clearance& c);
Json posture(const PostureRecord& r);  ///< `clearance` null when the run measured none
Json transition(const TransitionRecord& t);
Json stats(const SequenceStats& s);
Json result(const RunResult& r);

}  // namespace nspg::result_json
