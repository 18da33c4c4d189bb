// OMPL's single-tree planners on the stance space of the contact planner. Compiled against
// Debian's OMPL 1.5 and its Boost 1.74 (the private include folder of CMakeLists.txt); nothing
// of OMPL or Boost crosses stance_search.hpp.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <algorithm>
#include <boost/version.hpp>
#include <limits>
#include <memory>
#include <vector>

#include "nspg/core/error.hpp"
#include "planning/stance_search.hpp"

#if BOOST_VERSION / 100 != 1074
#error "OMPL 1.5's translation units must see Debian's Boost 1.74 (CMakeLists.txt: NSPG_OMPL_BOOST)"
#endif

namespace nspg::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Vector = ob::RealVectorStateSpace::StateType;

double* values(ob::State* s) { return s->as<Vector>()->values; }
const double* values(const ob::State* s) { return s->as<Vector>()->values; }

class Sampler : public ob::StateSampler {
 public:
  Sampler(const ob::StateSpace* space, StanceSearchProblem& p) : ob::StateSampler(space), p_(p) {}
  void sampleUniform(ob::State* s) override { p_.sampleUniform(values(s)); }
  void sampleUniformNear(ob::State* s, const ob::State* near, double distance) override {
    p_.sampleNear(values(s), values(near), distance);
  }
  void sampleGaussian(ob::State* s, const ob::State* mean, double std_dev) override {
    p_.sampleGaussian(values(s), values(mean), std_dev);
  }

 private:
  StanceSearchProblem& p_;
};

class Validity : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, StanceSearchProblem& p)
      : ob::StateValidityChecker(si), p_(p) {}
  bool isValid(const ob::State* s) const override { return p_.isValid(values(s)); }

 private:
  StanceSearchProblem& p_;
};

/// A motion is valid when the generator finds the postures of its transition. A planner that
/// asks for the last valid state (KPIECE1) gets the sub-step the motion reached and keeps it.
class Motion : public ob::MotionValidator {
 public:
  Motion(const ob::SpaceInformationPtr& si, StanceSearchProblem& p)
      : ob::MotionValidator(si), p_(&p) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    return counted(p_->extend(values(a), values(b), nullptr));
  }
  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& last_valid) const override {
    // last_valid.first may be b itself (KPIECE1's sample): written after the motion.
    const double reached = p_->extend(values(a), values(b), &reached_);
    if (last_valid.first && reached_.empty())
      si_->copyState(last_valid.first, a);
    else if (last_valid.first)
      std::copy(reached_.back().data(), reached_.back().data() + reached_.back().size(),
                values(last_valid.first));
    if (reached < 1) last_valid.second = reached;
    return counted(reached);
  }

 private:
  bool counted(double reached) const {
    (reached >= 1 ? valid_ : invalid_)++;
    return reached >= 1;
  }

  StanceSearchProblem* p_;
  mutable std::vector<Eigen::VectorXd> reached_;
};

/// RRT whose motions keep their valid prefix: a motion toward a sample, at most `range` long,
/// adds to the tree every sub-step state it reached, not only a whole motion (OMPL 1.5's RRT and
/// EST ask a motion for yes or no; docs/design.md, "Contact planner").
class PrefixRRT : public ob::Planner {
 public:
  PrefixRRT(const ob::SpaceInformationPtr& si, StanceSearchProblem& p, double range,
            double goal_bias, std::uint32_t seed)
      : ob::Planner(si, "rrt_prefix"), p_(p), range_(range), goal_bias_(goal_bias) {
    rng_.setLocalSeed(seed);
    nn_.setDistanceFunction(
        [this](const ob::State* a, const ob::State* b) { return si_->distance(a, b); });
  }
  ~PrefixRRT() override { clear(); }

  void clear() override {
    ob::Planner::clear();
    std::vector<ob::State*> states;
    nn_.list(states);
    for (ob::State* s : states) si_->freeState(s);
    nn_.clear();
  }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
    while (const ob::State* st = pis_.nextStart()) nn_.add(si_->cloneState(st));
    if (nn_.size() == 0) return ob::PlannerStatus::INVALID_START;
    if (!sampler_) sampler_ = si_->allocStateSampler();
    const unsigned n = si_->getStateDimension();
    ob::State* x = si_->allocState();
    std::vector<Eigen::VectorXd> reached;
    ob::PlannerStatus status = ob::PlannerStatus::TIMEOUT;
    while (!ptc && status == ob::PlannerStatus::TIMEOUT) {
      if (goal && goal->canSample() && rng_.uniform01() < goal_bias_)
        goal->sampleGoal(x);
      else
        sampler_->sampleUniform(x);
      const ob::State* near = nn_.nearest(x);
      const double d = si_->distance(near, x);
      if (d > range_) si_->getStateSpace()->interpolate(near, x, range_ / d, x);
      p_.extend(values(near), values(x), &reached);
      for (const Eigen::VectorXd& v : reached) {
        ob::State* s = si_->allocState();
        std::copy(v.data(), v.data() + n, values(s));
        nn_.add(s);
        if (goal && goal->isSatisfied(s)) status = ob::PlannerStatus::EXACT_SOLUTION;
      }
    }
    si_->freeState(x);
    return status;
  }

 private:
  StanceSearchProblem& p_;
  double range_, goal_bias_;
  ompl::RNG rng_;
  ob::StateSamplerPtr sampler_;
  ompl::NearestNeighborsLinear<ob::State*> nn_;
};

class Goal : public ob::GoalSampleableRegion {
 public:
  Goal(const ob::SpaceInformationPtr& si, StanceSearchProblem& p)
      : ob::GoalSampleableRegion(si), p_(&p) {}
  double distanceGoal(const ob::State* s) const override { return p_->goalDistance(values(s)); }
  // In the region when its distance is 0 (OMPL's GoalRegion asks d < threshold, strictly: with
  // a threshold of 0 no state would ever satisfy it and a plan would run to its limit).
  bool isSatisfied(const ob::State* s) const override { return isSatisfied(s, nullptr); }
  bool isSatisfied(const ob::State* s, double* distance) const override {
    const double d = distanceGoal(s);
    if (distance) *distance = d;
    return d <= 0;
  }
  void sampleGoal(ob::State* s) const override { p_->sampleGoal(values(s)); }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned>::max(); }

 private:
  StanceSearchProblem* p_;
};

/// KPIECE1's grid: the state's origin (x, y), cells of half the range.
class OriginProjection : public ob::ProjectionEvaluator {
 public:
  OriginProjection(const ob::StateSpace* space, const StanceSearchProblem& p, double cell)
      : ob::ProjectionEvaluator(space), p_(p) {
    cellSizes_ = {cell, cell};
  }
  unsigned int getDimension() const override { return 2; }
  void project(const ob::State* s, Eigen::Ref<Eigen::VectorXd> projection) const override {
    projection = p_.origin(values(s));
  }
  void defaultCellSizes() override {}

 private:
  const StanceSearchProblem& p_;
};

/// A planner whose random generator has a local seed (OMPL's global seed can be set only once
/// per process; repetitions need their own).
template <class P>
class Seeded : public P {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint32_t seed) : P(si) {
    this->rng_.setLocalSeed(seed);
  }
};

}  // namespace

std::vector<std::string> omplPlannerNames() { return {"rrt", "rrt_prefix", "est", "kpiece1"}; }

bool omplSearch(StanceSearchProblem& p, const SearchSettings& settings) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const int n = p.dimension();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  const Eigen::VectorXd lo = p.lowerBounds(), hi = p.upperBounds();
  for (int i = 0; i < n; ++i) {
    bounds.setLow(static_cast<unsigned>(i), lo[i]);
    bounds.setHigh(static_cast<unsigned>(i), hi[i]);
  }
  space->setBounds(bounds);
  space->setStateSamplerAllocator(
      [&p](const ob::StateSpace* s) { return std::make_shared<Sampler>(s, p); });
  space->registerDefaultProjection(
      std::make_shared<OriginProjection>(space.get(), p, settings.range / 2));

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Validity>(si, p));
  si->setMotionValidator(std::make_shared<Motion>(si, p));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::State* start = si->allocState();
  for (int i = 0; i < n; ++i) values(start)[i] = p.start()[i];
  pdef->addStartState(start);
  si->freeState(start);
  pdef->setGoal(std::make_shared<Goal>(si, p));

  ob::PlannerPtr planner;
  if (settings.planner == "rrt") {
    auto rrt = std::make_shared<Seeded<og::RRT>>(si, settings.seed);
    rrt->setRange(settings.range);
    rrt->setGoalBias(settings.goal_bias);
    rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    planner = rrt;
  } else if (settings.planner == "rrt_prefix") {
    planner = std::make_shared<PrefixRRT>(si, p, settings.range, settings.goal_bias, settings.seed);
  } else if (settings.planner == "est") {
    auto est = std::make_shared<Seeded<og::EST>>(si, settings.seed);
    est->setRange(settings.range);
    est->setGoalBias(settings.goal_bias);
    planner = est;
  } else if (settings.planner == "kpiece1") {
    auto kpiece = std::make_shared<Seeded<og::KPIECE1>>(si, settings.seed);
    kpiece->setRange(settings.range);
    kpiece->setGoalBias(settings.goal_bias);
    planner = kpiece;
  } else {
    std::string names;
    for (const auto& name : omplPlannerNames()) names += (names.empty() ? "" : ", ") + name;
    throw Error("'" + settings.planner + "' is not a contact planner (" + names + ")");
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status =
      planner->solve(ob::PlannerTerminationCondition([&p] { return p.exhausted(); }));
  return status == ob::PlannerStatus::EXACT_SOLUTION;
}

}  // namespace nspg::planning
