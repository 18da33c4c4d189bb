#include "nspg/planning/contact_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "nspg/core/error.hpp"
#include "nspg/robot/kinematics.hpp"
#include "planning/stance_search.hpp"

namespace nspg {
namespace {

using Clock = std::chrono::steady_clock;

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

Eigen::Vector2d rotate(double psi, const Eigen::Vector2d& v) {
  return {std::cos(psi) * v.x() - std::sin(psi) * v.y(),
          std::sin(psi) * v.x() + std::cos(psi) * v.y()};
}

}  // namespace

struct ContactPlanner::Impl {
  const Robot& robot;
  const Environment* environment;
  PlannerSpec spec;
  NSPGParameters parameters;
  Method method;
  ConstrainedIKOptions constrained_ik;
  mutable RobotData data;
};

namespace {

/// The contacts' centroid, world (x, y) (0 for no contact).
Eigen::Vector2d centroid(const Stance& s) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& contact : s.contacts) c += contact.position.head<2>();
  return s.contacts.empty() ? c : Eigen::Vector2d(c / s.size());
}

/// A tree state: its stance, the posture found for it, and the calls of its transition.
struct Node {
  Eigen::VectorXd v;
  int parent = -1;
  Stance stance;
  Eigen::VectorXd q;
  std::vector<PlanStep> steps;
  double goal_distance = 0;
  long failed_calls = 0;  ///< calls of motions from it that found no posture
};

/// The stance space (docs/planning.md) and the tree the planner grows in it. Rolling contacts
/// search the frame space s = (x, y, w·ψ, d_1, …, d_K); stepping contacts the foot space
/// f = (x_1, y_1, w·ψ_1, …, x_K, y_K, w·ψ_K), one contact's SE(2) placement moving per sub-step.
class Search final : public planning::StanceSearchProblem {
 public:
  Search(const Robot& robot, const PlannerSpec& spec, Generator& generator,
         const Stance& start_stance, double start_heading, std::uint64_t seed,
         const CancellationToken* cancel, const PlanProgress& progress, PlanResult& out)
      : robot_(robot),
        spec_(spec),
        generator_(generator),
        rng_(seed ^ 0x9e3779b97f4a7c15ULL),
        cancel_(cancel),
        progress_(progress),
        out_(out),
        started_(Clock::now()),
        partner_(mirrorPartners(spec)),
        feet_(spec.motion == ContactMotion::Step) {
    const int K = static_cast<int>(spec.contacts.size());
    const Eigen::Vector2d c = centroid(start_stance);
    start_.setZero(3 + 2 * K);
    start_ << c, spec.heading_weight * start_heading, Eigen::VectorXd::Zero(2 * K);
    lo_.resize(start_.size());
    hi_.resize(start_.size());
    const bool fixed = std::isnan(spec.heading_min);
    lo_.head<3>() << spec.bounds_min,
        spec.heading_weight * (fixed ? start_heading : spec.heading_min);
    hi_.head<3>() << spec.bounds_max,
        spec.heading_weight * (fixed ? start_heading : spec.heading_max);
    for (int k = 0; k < K; ++k) {
      const Contact& s = start_stance.contacts[k];
      offsets_.push_back(rotate(-start_heading, s.position.head<2>() - c));
      headings_.push_back(yawOf(s.rotation()) - start_heading);
      lo_.segment<2>(3 + 2 * k) = spec.contacts[k].reach_min;
      hi_.segment<2>(3 + 2 * k) = spec.contacts[k].reach_max;
    }
    for (int i = 0; i < 3; ++i)
      if (start_[i] < lo_[i] - 1e-9 || start_[i] > hi_[i] + 1e-9)
        throw Error(
            std::string("planner: the start stance's ") +
            (i < 2 ? "origin (" + std::to_string(start_[0]) + ", " + std::to_string(start_[1]) +
                         ") is outside 'bounds'"
                   : "heading " + std::to_string(start_heading) + " rad is outside 'heading'"));
    start_ = start_.cwiseMax(lo_).cwiseMin(hi_);
    u_.resize(start_.size());
    frame_buffer_.resize(start_.size());
    if (feet_) footSpace(start_stance);
  }

  // --- the search's calls ---
  int dimension() const override {
    return static_cast<int>(feet_ ? foot_start_.size() : start_.size());
  }
  Eigen::VectorXd lowerBounds() const override { return low(); }
  Eigen::VectorXd upperBounds() const override { return high(); }
  const Eigen::VectorXd& start() const override { return feet_ ? foot_start_ : start_; }

  // A foot-space sample is a frame-space one placed (frameToFeet), each sole turned by up to
  // yaw_reach; near a state, the foot space's own box about it.
  void sampleUniform(double* v) override {
    ++out_.stats.states_sampled;
    double* u = feet_ ? u_.data() : v;
    for (int i = 0; i < frameDimension(); ++i) u[i] = uniform(lo_[i], hi_[i]);
    mirror(u);
    if (feet_) frameToFeet(u, v, /*turn=*/true);
  }
  void sampleNear(double* v, const double* near, double d) override {
    ++out_.stats.states_sampled;
    const Eigen::VectorXd &lo = low(), &hi = high();
    for (int i = 0; i < dimension(); ++i)
      v[i] = uniform(std::max(lo[i], near[i] - d), std::min(hi[i], near[i] + d));
    if (!feet_) mirror(v);
  }
  void sampleGaussian(double* v, const double* mean, double sd) override {
    ++out_.stats.states_sampled;
    const Eigen::VectorXd &lo = low(), &hi = high();
    for (int i = 0; i < dimension(); ++i)
      v[i] = std::clamp(std::normal_distribution<double>(mean[i], sd)(rng_), lo[i], hi[i]);
    if (!feet_) mirror(v);
  }
  void sampleGoal(double* v) override {
    ++out_.stats.states_sampled;
    double* u = feet_ ? u_.data() : v;
    for (int i = 0; i < 2; ++i)
      u[i] = uniform(std::max(lo_[i], spec_.goal.min[i]), std::min(hi_[i], spec_.goal.max[i]));
    u[2] = start_[2];
    const bool nearest = spec_.goal_offsets == PlannerSpec::GoalOffsets::Nearest && best_ >= 0;
    Eigen::VectorXd best = Eigen::VectorXd::Zero(frameDimension());
    if (nearest && feet_)
      feetToFrame(nodes_[static_cast<std::size_t>(best_)].v.data(), best.data());
    else if (nearest)
      best = nodes_[static_cast<std::size_t>(best_)].v;
    for (int i = 3; i < frameDimension(); ++i) u[i] = best[i];
    if (feet_) frameToFeet(u, v, /*turn=*/false);
  }

  bool isValid(const double* v) const override {
    Stance s;
    if (!stanceAt(v, s)) return false;
    const double d2 = spec_.min_contact_distance * spec_.min_contact_distance;
    for (int a = 0; a < s.size(); ++a)
      for (int b = a + 1; b < s.size(); ++b)
        if ((s.contacts[a].position - s.contacts[b].position).head<2>().squaredNorm() < d2)
          return false;
    return !feet_ || withinReach(v);
  }

  Eigen::Vector2d origin(const double* v) const override {
    if (!feet_) return {v[0], v[1]};
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (std::size_t k = 0; k < offsets_.size(); ++k) c += Eigen::Vector2d(v[3 * k], v[3 * k + 1]);
    return c / static_cast<double>(offsets_.size());
  }

  double extend(const double* from, const double* to,
                std::vector<Eigen::VectorXd>* reached) override {
    const int n = dimension();
    const Eigen::Map<const Eigen::VectorXd> a(from, n), b(to, n);
    if (reached) reached->clear();
    subStates(a, b, sub_);
    const int steps = static_cast<int>(sub_.size());
    if (steps == 0) return 0;
    if (steps == 1 && !isValid(b.data())) return 0;  // one call per motion: as before sub-steps
    ++out_.stats.motions_checked;
    const auto parent = index_.find(key(a.data()));
    if (parent == index_.end() || index_.count(key(b.data())) || exhausted()) return 0;
    int parent_index = parent->second;
    for (int i = 1; i <= steps; ++i) {
      const Eigen::VectorXd& v = sub_[static_cast<std::size_t>(i - 1)];
      if ((steps > 1 && !isValid(v.data())) || index_.count(key(v.data())))
        return double(i - 1) / steps;
      Node node;
      const long failed = out_.stats.nspg_calls - out_.stats.nspg_successes;
      if (!subStep(nodes_[static_cast<std::size_t>(parent_index)], v, node)) {
        nodes_[static_cast<std::size_t>(parent_index)].failed_calls +=
            out_.stats.nspg_calls - out_.stats.nspg_successes - failed;
        return double(i - 1) / steps;
      }
      node.parent = parent_index;
      add(std::move(node));
      parent_index = static_cast<int>(nodes_.size()) - 1;
      if (reached) reached->push_back(v);
    }
    return 1;
  }

  /// The sub-step states of the motion a → b, b last. Frame space: sub-steps of at most
  /// `substep` in the metric along the segment (one when it is 0). Foot space: one contact's
  /// placement at a time, the one with the furthest to go first (none moved: no sub-step).
  void subStates(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                 std::vector<Eigen::VectorXd>& out) const {
    out.clear();
    if (!feet_) {
      const int steps =
          spec_.substep > 0
              ? std::max(1, static_cast<int>(std::ceil((b - a).norm() / spec_.substep)))
              : 1;
      for (int i = 1; i <= steps; ++i)
        out.push_back(i == steps ? Eigen::VectorXd(b)
                                 : Eigen::VectorXd(a + (b - a) * (double(i) / steps)));
      return;
    }
    std::vector<std::pair<double, int>> order;
    for (int k = 0; k < static_cast<int>(offsets_.size()); ++k) {
      const double d = (b.segment<3>(3 * k) - a.segment<3>(3 * k)).norm();
      if (d > 1e-9) order.emplace_back(-d, k);
    }
    std::sort(order.begin(), order.end());
    Eigen::VectorXd v = a;
    for (const auto& [d, k] : order) {
      v.segment<3>(3 * k) = b.segment<3>(3 * k);
      out.push_back(v);
    }
    if (!out.empty()) out.back() = b;
  }

  /// The generator calls from `p`'s posture to the stance at `v`: one call on the new stance
  /// (roll), or a swing and a placement per moved contact (step); false at the first failure.
  bool subStep(const Node& p, const Eigen::VectorXd& v, Node& node) {
    node.v = v;
    if (!stanceAt(v.data(), node.stance)) return false;
    Eigen::VectorXd q = p.q;
    if (spec_.motion == ContactMotion::Roll) {
      if (!call(node.stance, q, node.stance, node.steps)) return false;
    } else {
      Stance current = p.stance;
      for (int k = 0; k < current.size(); ++k) {
        const Contact& a = current.contacts[k];
        const Contact& b = node.stance.contacts[k];
        if ((a.position - b.position).norm() < 1e-3 &&
            a.orientation.angularDistance(b.orientation) < 1e-3)
          continue;
        Stance swing = current;  // σ without contact k: the swing
        swing.contacts.erase(swing.contacts.begin() + k);
        if (!call(swing, q, swing, node.steps)) return false;
        current.contacts[k] = b;
        if (!call(current, q, swing, node.steps)) return false;
      }
      if (node.steps.empty()) return false;  // no contact moved: the same stance
    }
    node.q = node.steps.back().result.q;
    return true;
  }

  double goalDistance(const double* v) const override {
    const auto it = index_.find(key(v));
    if (it != index_.end()) return nodes_[static_cast<std::size_t>(it->second)].goal_distance;
    Stance s;
    stanceAt(v, s, /*require_support=*/false);
    return spec_.goal.distance(centroid(s));
  }

  bool exhausted() const override {
    if (out_.cancelled || (cancel_ && cancel_->cancelled())) return true;
    if (out_.stats.nspg_calls >= spec_.max_calls) return true;
    return spec_.time_limit > 0 && elapsed() >= spec_.time_limit;
  }

  // --- for ContactPlanner::plan ---
  /// The start stance's posture (the first call); false when the NSPG found none.
  bool addStart(const Stance& stance, const Eigen::VectorXd& q_start) {
    Node node;
    node.v = start();
    node.stance = stance;
    Eigen::VectorXd q = q_start;
    const bool ok = call(stance, q, stance, node.steps);
    if (!ok) return false;
    node.q = node.steps.back().result.q;
    add(std::move(node));
    return true;
  }
  /// The stance frame's heading ψ of a state, rad.
  double heading(const double* v) const {
    if (!feet_) return v[2] / spec_.heading_weight;
    feetToFrame(v, frame_buffer_.data());
    return frame_buffer_[2] / spec_.heading_weight;
  }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - started_).count(); }
  int best() const { return best_; }
  const std::vector<Node>& nodes() const { return nodes_; }

 private:
  static std::vector<double> key(const double* v, int n) { return {v, v + n}; }
  /// d_b = (d_a.x, −d_a.y) for each mirror pair (a the first of the two).
  void mirror(double* v) const {
    for (std::size_t b = 0; b < partner_.size(); ++b) {
      const int a = partner_[b];
      if (a < 0 || static_cast<std::size_t>(a) > b) continue;
      v[3 + 2 * b] = v[3 + 2 * a];
      v[4 + 2 * b] = -v[4 + 2 * a];
    }
  }
  std::vector<double> key(const double* v) const { return key(v, dimension()); }
  int frameDimension() const { return static_cast<int>(start_.size()); }
  /// The box of the space searched (the foot space's or the frame space's).
  const Eigen::VectorXd& low() const { return feet_ ? foot_lo_ : lo_; }
  const Eigen::VectorXd& high() const { return feet_ ? foot_hi_ : hi_; }

  /// The foot space's start and box: each contact's (x, y) within the frame's bounds grown by
  /// its furthest reach, its yaw ψ_k within the heading's bounds ± yaw_reach about h_k.
  void footSpace(const Stance& start_stance) {
    const int K = static_cast<int>(offsets_.size());
    const double w = spec_.heading_weight;
    foot_start_.resize(3 * K);
    foot_lo_.resize(3 * K);
    foot_hi_.resize(3 * K);
    for (int k = 0; k < K; ++k) {
      const Contact& c = start_stance.contacts[static_cast<std::size_t>(k)];
      const PlannerContact& pc = spec_.contacts[static_cast<std::size_t>(k)];
      const double grow = offsets_[static_cast<std::size_t>(k)].norm() +
                          pc.reach_min.cwiseAbs().cwiseMax(pc.reach_max.cwiseAbs()).norm();
      foot_start_.segment<3>(3 * k) << c.position.head<2>(), w * yawOf(c.rotation());
      foot_lo_.segment<2>(3 * k) = spec_.bounds_min.array() - grow;
      foot_hi_.segment<2>(3 * k) = spec_.bounds_max.array() + grow;
      const double h = headings_[static_cast<std::size_t>(k)];
      foot_lo_[3 * k + 2] = lo_[2] + w * (h - spec_.yaw_reach);
      foot_hi_[3 * k + 2] = hi_[2] + w * (h + spec_.yaw_reach);
    }
    foot_start_ = foot_start_.cwiseMax(foot_lo_).cwiseMin(foot_hi_);
  }

  /// Frame space → foot space: p_k = (x, y) + R(ψ)(o_k + d_k), ψ_k = ψ + h_k (+ a turn drawn
  /// in ±yaw_reach).
  void frameToFeet(const double* u, double* v, bool turn) {
    const double w = spec_.heading_weight, psi = u[2] / w;
    for (std::size_t k = 0; k < offsets_.size(); ++k) {
      const Eigen::Vector2d xy =
          Eigen::Vector2d(u[0], u[1]) +
          rotate(psi, offsets_[k] + Eigen::Vector2d(u[3 + 2 * k], u[4 + 2 * k]));
      const double yaw =
          psi + headings_[k] + (turn ? uniform(-spec_.yaw_reach, spec_.yaw_reach) : 0.0);
      v[3 * k] = xy.x();
      v[3 * k + 1] = xy.y();
      v[3 * k + 2] = std::clamp(w * yaw, foot_lo_[3 * k + 2], foot_hi_[3 * k + 2]);
    }
  }

  /// Foot space → frame space: (x, y) the contacts' centroid, ψ the mean of ψ_k − h_k,
  /// d_k = R(−ψ)(p_k − (x, y)) − o_k.
  void feetToFrame(const double* v, double* u) const {
    const double w = spec_.heading_weight;
    const Eigen::Vector2d c = origin(v);
    double psi = 0;
    for (std::size_t k = 0; k < offsets_.size(); ++k) psi += v[3 * k + 2] / w - headings_[k];
    psi /= static_cast<double>(offsets_.size());
    u[0] = c.x();
    u[1] = c.y();
    u[2] = w * psi;
    for (std::size_t k = 0; k < offsets_.size(); ++k) {
      const Eigen::Vector2d d =
          rotate(-psi, Eigen::Vector2d(v[3 * k], v[3 * k + 1]) - c) - offsets_[k];
      u[3 + 2 * k] = d.x();
      u[4 + 2 * k] = d.y();
    }
  }

  /// A foot-space state's frame within the bounds, each offset within its reach box and each
  /// contact's yaw within yaw_reach of the frame's heading.
  bool withinReach(const double* v) const {
    Eigen::VectorXd& u = frame_buffer_;
    feetToFrame(v, u.data());
    const double tol = 1e-9;
    for (int i = 0; i < 2; ++i)
      if (u[i] < lo_[i] - tol || u[i] > hi_[i] + tol) return false;
    for (std::size_t k = 0; k < offsets_.size(); ++k) {
      const PlannerContact& pc = spec_.contacts[k];
      const Eigen::Vector2d d(u[3 + 2 * k], u[4 + 2 * k]);
      if ((d.array() < pc.reach_min.array() - tol).any() ||
          (d.array() > pc.reach_max.array() + tol).any())
        return false;
      const double turn =
          v[3 * k + 2] / spec_.heading_weight - headings_[k] - u[2] / spec_.heading_weight;
      if (std::abs(turn) > spec_.yaw_reach + tol) return false;
    }
    return true;
  }
  double uniform(double a, double b) {
    return a >= b ? a : std::uniform_real_distribution<double>(a, b)(rng_);
  }

  /// p_k = (x, y) + R(ψ)(o_k + d_k), yawed ψ + h_k (frame space), or (x_k, y_k), yawed ψ_k
  /// (foot space), on the support below; false when one is over none.
  bool stanceAt(const double* v, Stance& out, bool require_support = true) const {
    const double psi = v[2] / spec_.heading_weight;
    out.contacts.clear();
    for (std::size_t k = 0; k < spec_.contacts.size(); ++k) {
      Contact c = spec_.contacts[k].contact;
      const Eigen::Vector2d xy =
          feet_ ? Eigen::Vector2d(v[3 * k], v[3 * k + 1])
                : Eigen::Vector2d(
                      Eigen::Vector2d(v[0], v[1]) +
                      rotate(psi, offsets_[k] + Eigen::Vector2d(v[3 + 2 * k], v[4 + 2 * k])));
      const double yaw = feet_ ? v[3 * k + 2] / spec_.heading_weight : psi + headings_[k];
      Eigen::Vector3d p;
      const int s = supportAt(spec_.supports, xy.x(), xy.y(), &p);
      if (s < 0) {
        if (require_support) return false;
        p << xy, 0;
      } else {
        c.orientation = supportOrientation(spec_.supports[static_cast<std::size_t>(s)], yaw);
      }
      c.position = p;
      out.contacts.push_back(std::move(c));
    }
    return true;
  }

  /// One NSPG call, recorded; false when it found no posture (or the budget is spent).
  bool call(const Stance& stance, Eigen::VectorXd& q, const Stance& stability,
            std::vector<PlanStep>& steps) {
    if (out_.stats.nspg_calls > 0 && exhausted()) return false;
    PlanStep step{stance, stability, generator_.generate(stance, q, &stability, cancel_)};
    ++out_.stats.nspg_calls;
    if (step.result.cancelled) out_.cancelled = true;
    const bool ok = step.result.success;
    if (ok) {
      ++out_.stats.nspg_successes;
      q = step.result.q;
    }
    out_.calls.push_back(step.result);
    if (progress_) {
      out_.stats.planning_time_s = elapsed();
      progress_(out_.stats, step.result);
    }
    steps.push_back(std::move(step));
    return ok;
  }

  void add(Node node) {
    if (spec_.goal.of == PlanGoal::Of::Base)
      node.goal_distance = spec_.goal.distance(node.q.head<2>());
    else
      node.goal_distance = spec_.goal.distance(centroid(node.stance));
    const int i = static_cast<int>(nodes_.size());
    index_.emplace(key(node.v.data()), i);
    if (best_ < 0 || node.goal_distance < nodes_[static_cast<std::size_t>(best_)].goal_distance)
      best_ = i;
    nodes_.push_back(std::move(node));
    out_.stats.tree_size = static_cast<long>(nodes_.size());
  }

  const Robot& robot_;
  const PlannerSpec& spec_;
  Generator& generator_;
  std::mt19937_64 rng_;
  const CancellationToken* cancel_;
  const PlanProgress& progress_;
  PlanResult& out_;
  Clock::time_point started_;
  Eigen::VectorXd start_, lo_, hi_;
  std::vector<Eigen::Vector2d> offsets_;  ///< o_k, the start placements in the stance frame
  std::vector<double> headings_;          ///< each contact's heading relative to the frame's
  std::vector<Node> nodes_;
  std::map<std::vector<double>, int> index_;  ///< a state's values → its node
  int best_ = -1;                             ///< the node nearest to the goal
  std::vector<int> partner_;                  ///< each contact's mirror partner (−1: none)
  bool feet_;                                 ///< the foot space (step), else the frame space
  Eigen::VectorXd u_;                         ///< a frame-space state, for the foot space's samples
  mutable Eigen::VectorXd frame_buffer_;      ///< the same, for the const checks
  Eigen::VectorXd foot_start_, foot_lo_, foot_hi_;
  std::vector<Eigen::VectorXd> sub_;  ///< the sub-step states of the motion being extended
};

}  // namespace

ContactPlanner::ContactPlanner(const Robot& robot, const Environment* environment, PlannerSpec spec,
                               const NSPGParameters& parameters, Method method,
                               const ConstrainedIKOptions& constrained_ik)
    : impl_(new Impl{robot, environment, std::move(spec), parameters, method, constrained_ik,
                     RobotData(robot)}) {
  validatePlannerSpec(impl_->spec, robot);
}

ContactPlanner::~ContactPlanner() = default;

const PlannerSpec& ContactPlanner::spec() const { return impl_->spec; }

Stance ContactPlanner::startStance(const Eigen::VectorXd& q) const {
  const Impl& m = *impl_;
  forwardKinematics(m.robot, m.data, q);
  Stance s;
  for (const auto& pc : m.spec.contacts) {
    const Eigen::Isometry3d T = framePlacement(m.robot, m.data, m.robot.frameId(pc.contact.frame));
    Contact c = pc.contact;
    Eigen::Vector3d p;
    const int i = supportAt(m.spec.supports, T.translation().x(), T.translation().y(), &p);
    if (i < 0)
      throw Error("planner: contact '" + c.frame + "' at the start posture, (x, y) = (" +
                  std::to_string(T.translation().x()) + ", " + std::to_string(T.translation().y()) +
                  "), is over no support surface");
    c.position = p;
    c.orientation =
        supportOrientation(m.spec.supports[static_cast<std::size_t>(i)], yawOf(T.linear()));
    s.contacts.push_back(std::move(c));
  }
  return s;
}

PlanResult ContactPlanner::plan(const Eigen::VectorXd& q_start, std::uint64_t seed,
                                const CancellationToken* cancel, const PlanProgress& progress) {
  const Impl& m = *impl_;
  PlanResult out;
  const Stance start = startStance(q_start);
  double heading = 0;
  if (m.robot.rootJoint() == RootJoint::FreeFlyer)
    heading = yawOf(Eigen::Quaterniond(q_start.segment<4>(3)).normalized().toRotationMatrix());
  NSPGParameters p = m.parameters;
  p.seed = seed;
  if (m.spec.call_iterations >= 0)
    p.max_iterations = p.max_iterations < 0 ? m.spec.call_iterations
                                            : std::min(p.max_iterations, m.spec.call_iterations);
  const auto generator = makeGenerator(m.method, m.robot, m.environment, p, m.constrained_ik);
  Search search(m.robot, m.spec, *generator, start, heading, seed, cancel, progress, out);

  if (!search.addStart(start, q_start)) {
    out.path.push_back({start, start, out.calls.back()});
    out.stats.message = "the start stance has no posture: " + out.calls.back().message;
  } else {
    if (search.nodes()[0].goal_distance > 0) {
      planning::SearchSettings settings;
      settings.planner = m.spec.planner;
      settings.range = m.spec.range;
      settings.goal_bias = m.spec.goal_bias;
      settings.seed = static_cast<std::uint32_t>((seed * 0x9e3779b97f4a7c15ULL) >> 32) | 1u;
      planning::omplSearch(search, settings);
    }
    // the path to the state nearest to the goal (at the goal when its distance is 0)
    std::vector<int> chain;
    for (int i = search.best(); i >= 0; i = search.nodes()[static_cast<std::size_t>(i)].parent)
      chain.push_back(i);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
      for (const auto& step : search.nodes()[static_cast<std::size_t>(*it)].steps)
        out.path.push_back(step);
    for (const Node& n : search.nodes()) {
      PlanTreeState t;
      t.parent = n.parent;
      t.centroid = centroid(n.stance);
      t.heading = search.heading(n.v.data());
      t.calls = static_cast<long>(n.steps.size());
      t.failed_calls = n.failed_calls;
      t.goal_distance = n.goal_distance;
      out.tree.push_back(t);
    }
    const double d = search.nodes()[static_cast<std::size_t>(search.best())].goal_distance;
    out.stats.goal_distance = d;
    out.stats.goal_reached = d <= 0;
    if (!out.stats.goal_reached) {
      std::string why;
      if (out.cancelled || (cancel && cancel->cancelled()))
        why = "cancelled";
      else if (out.stats.nspg_calls >= m.spec.max_calls)
        why = "the budget of " + std::to_string(m.spec.max_calls) + " NSPG calls was spent";
      else if (m.spec.time_limit > 0 && search.elapsed() >= m.spec.time_limit)
        why = "the time limit of " + std::to_string(m.spec.time_limit) + " s passed";
      else
        why = "the planner stopped";
      out.stats.message = "goal not reached: " + why + "; the nearest state is " +
                          std::to_string(d) + " m from the goal region";
    }
  }
  out.stats.planning_time_s = search.elapsed();
  if (cancel && cancel->cancelled()) out.cancelled = true;
  return out;
}

}  // namespace nspg
