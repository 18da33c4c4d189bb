#pragma once
// The boundary between the contact planner and OMPL: plain C++ and Eigen only, so that the
// OMPL translation unit (compiled against Debian's Boost 1.74, CMakeLists.txt) and the rest of
// the library (compiled against the wheels' Boost) share no Boost or OMPL type.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace nspg::planning {

/// What a planner asks of the stance space. States are arrays of dimension() doubles.
class StanceSearchProblem {
 public:
  virtual ~StanceSearchProblem() = default;
  virtual int dimension() const = 0;
  virtual Eigen::VectorXd lowerBounds() const = 0;
  virtual Eigen::VectorXd upperBounds() const = 0;
  virtual const Eigen::VectorXd& start() const = 0;
  virtual void sampleUniform(double* state) = 0;
  /// Uniform within `distance` of `near` (per coordinate), within the bounds.
  virtual void sampleNear(double* state, const double* near, double distance) = 0;
  /// Gaussian about `mean`, within the bounds.
  virtual void sampleGaussian(double* state, const double* mean, double std_dev) = 0;
  virtual void sampleGoal(double* state) = 0;
  /// Cheap checks only: every contact on a support, contacts apart.
  virtual bool isValid(const double* state) const = 0;
  /// The motion from a tree state toward `to`, in sub-steps each validated by generator calls
  /// from the previous sub-step's posture, until one fails; the states reached join the tree.
  /// Returns the fraction of the motion reached (1: `to` is now a tree state, 0: nothing);
  /// `reached` (or null) gets the states that joined the tree, in order (none: empty).
  virtual double extend(const double* from, const double* to,
                        std::vector<Eigen::VectorXd>* reached) = 0;
  /// The world (x, y) that stands for a state on a grid (KPIECE1's projection): the stance
  /// frame's origin or the contacts' centroid.
  virtual Eigen::Vector2d origin(const double* state) const = 0;
  /// The distance to the goal region (0: in it).
  virtual double goalDistance(const double* state) const = 0;
  /// The budget spent, the time limit passed or the run cancelled.
  virtual bool exhausted() const = 0;
};

struct SearchSettings {
  std::string planner;  ///< omplPlannerNames()
  double range = 0.2;
  double goal_bias = 0.05;
  std::uint32_t seed = 0;  ///< the planner's local seed (OMPL's global seed is left alone)
};

/// The planners ompl_search.cpp offers.
std::vector<std::string> omplPlannerNames();

/// Runs the planner until the goal is reached or problem.exhausted(); true at the goal.
/// Throws nspg::Error for an unknown planner.
bool omplSearch(StanceSearchProblem& problem, const SearchSettings& settings);

}  // namespace nspg::planning
