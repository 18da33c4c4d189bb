#include "nspg/trajectory/trajectory_pieces.hpp"

namespace nspg {

double RunTrajectory::duration() const {
  return pieces.empty() || pieces.back().trajectory.times.empty()
             ? 0.0
             : pieces.back().trajectory.times.back();
}

}  // namespace nspg
