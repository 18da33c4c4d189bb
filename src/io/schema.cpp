#include "nspg/io/schema.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "nspg/core/error.hpp"
#include "nspg/core/input_limits.hpp"
#include "nspg/qp/qp_solver.hpp"
#include "util/json.hpp"

namespace nspg::schema {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw Error(where.empty() ? what : where + ": " + what);
}

/// A number held in any of the Value's numeric alternatives, as T.
template <class T>
T numeric(const Value& v) {
  return std::visit(
      [](const auto& x) -> T {
        using X = std::decay_t<decltype(x)>;
        if constexpr (std::is_arithmetic_v<X>)
          return static_cast<T>(x);
        else
          throw Error("a number was expected");
      },
      v);
}

// A member's type as a Value, and back (the value already checked by its field).
template <class T, class = void>
struct Convert;

template <>
struct Convert<bool> {
  static Value to(bool v) { return v; }
  static bool from(const Value& v) { return std::get<bool>(v); }
};
template <class T>
struct Convert<T, std::enable_if_t<std::is_integral_v<T> && std::is_signed_v<T>>> {
  static Value to(T v) { return static_cast<long long>(v); }
  static T from(const Value& v) { return numeric<T>(v); }
};
template <>
struct Convert<std::uint64_t> {
  static Value to(std::uint64_t v) { return v; }
  static std::uint64_t from(const Value& v) { return numeric<std::uint64_t>(v); }
};
template <>
struct Convert<double> {
  static Value to(double v) { return v; }
  static double from(const Value& v) { return numeric<double>(v); }
};
template <>
struct Convert<std::string> {
  static Value to(const std::string& v) { return v; }
  static std::string from(const Value& v) { return std::get<std::string>(v); }
};
template <int N>
struct Convert<Eigen::Matrix<double, N, 1>> {
  static Value to(const Eigen::Matrix<double, N, 1>& v) { return Eigen::VectorXd(v); }
  static Eigen::Matrix<double, N, 1> from(const Value& v) { return std::get<Eigen::VectorXd>(v); }
};
template <>
struct Convert<Eigen::Quaterniond> {  // [x, y, z, w]
  static Value to(const Eigen::Quaterniond& q) { return Eigen::VectorXd(q.coeffs()); }
  static Eigen::Quaterniond from(const Value& v) {
    const auto& x = std::get<Eigen::VectorXd>(v);
    return Eigen::Quaterniond(x[3], x[0], x[1], x[2]);
  }
};
template <class Enum, Enum (*fromString)(const std::string&)>
struct ConvertEnum {
  static Value to(Enum v) { return std::string(toString(v)); }
  static Enum from(const Value& v) { return fromString(std::get<std::string>(v)); }
};
template <>
struct Convert<SearchStrategy> : ConvertEnum<SearchStrategy, searchStrategyFromString> {};
template <>
struct Convert<ChainReading> : ConvertEnum<ChainReading, chainReadingFromString> {};
template <>
struct Convert<QpBackend> : ConvertEnum<QpBackend, qpBackendFromString> {};
template <>
struct Convert<ContactMotion> : ConvertEnum<ContactMotion, contactMotionFromString> {};
template <>
struct Convert<PlannerSpec::GoalOffsets>
    : ConvertEnum<PlannerSpec::GoalOffsets, goalOffsetsFromString> {};

ContactType contactTypeFromString(const std::string& name) {
  if (name == "point") return ContactType::Point;
  if (name == "surface") return ContactType::Surface;
  throw Error("'" + name + "' is not a contact type (point or surface)");
}
template <>
struct Convert<ContactType> : ConvertEnum<ContactType, contactTypeFromString> {};

/// A field's description, built in steps: `info("dt", Type::Number, "...").rule(...)`.
struct Info : FieldInfo {
  Info(const char* k, Type t, const char* d) {
    key = k;
    type = t;
    doc = d;
  }
  Info& by(Rule r) {
    rule = r;
    return *this;
  }
  Info& range(long long lo, long long hi) {
    min = lo;
    max = hi;
    return *this;
  }
  Info& items(int n) {
    size = n;
    return *this;
  }
  Info& among(std::vector<std::string> c) {
    choices = std::move(c);
    return *this;
  }
  Info& needed() {
    required = true;
    return *this;
  }
  Info& orNull() {
    nullable = true;
    return *this;
  }
  Info& notEmpty() {
    min_length = true;
    return *this;
  }
  Info& added() {
    in_old_results = false;
    return *this;
  }
  Info& whenTrue() {
    written_when_true_only = true;
    return *this;
  }
  Info& fixed() {
    overridable = false;
    return *this;
  }
  Info& count() {  // an integer ≥ 0
    min = 0;
    return *this;
  }
  Info& as(const char* name) {
    option = name;
    return *this;
  }
  Info& in(const char* object) {
    group = object;
    return *this;
  }
};

/// A field reading and writing `access(record)` (a generic lambda returning a reference).
template <class Record, class Access>
Field<Record> field(const Info& info, Access access) {
  using T = std::decay_t<decltype(access(std::declval<Record&>()))>;
  Field<Record> f;
  static_cast<FieldInfo&>(f) = info;
  f.get = [access](const Record& r) { return Convert<T>::to(access(r)); };
  f.set = [access](Record& r, const Value& v) { access(r) = Convert<T>::from(v); };
  return f;
}

/// A field computed from the record's others (`compute(record)` gives its value).
template <class Record, class Compute>
Field<Record> derived(const Info& info, Compute compute) {
  Field<Record> f;
  static_cast<FieldInfo&>(f) = info;
  f.derived = true;
  f.get = [compute](const Record& r) { return Value(compute(r)); };
  f.set = [](Record&, const Value&) {};
  return f;
}

/// A field read by `get` and written by `set` (a value kept in another form).
template <class Record, class Get, class Set>
Field<Record> property(const Info& info, Get get, Set set) {
  Field<Record> f;
  static_cast<FieldInfo&>(f) = info;
  f.get = [get](const Record& r) { return Value(get(r)); };
  f.set = set;
  return f;
}

// clang-format off
#define NSPG_ACCESS(path) [](auto& r) -> auto& { return r.path; }
// clang-format on

const std::vector<std::string> kBackends = {"qpoases", "proxqp", "eiquadprog"};

RecordSchema<NSPGParameters> makeParameters() {
  using P = NSPGParameters;
  RecordSchema<P> s;
  s.name = "parameters";
  s.noun = "parameter";
  s.doc = "The NSPG's parameters (Algorithm 1, Section 6.1); keys absent keep their defaults.";
  s.fields = {
      field<P>(Info("dt", Type::Number, "s, integration step of the null-space velocity (line 25)")
                   .by(Rule::Positive),
               NSPG_ACCESS(dt)),
      field<P>(Info("reset_every", Type::Integer,
                    "N: q_old reset to the previous posture every N iterations")
                   .range(1, INT_MAX),
               NSPG_ACCESS(reset_every)),
      field<P>(Info("timeout", Type::Number, "T, s, per call (0: none)").by(Rule::Timeout),
               NSPG_ACCESS(timeout)),
      field<P>(Info("max_iterations", Type::Integer,
                    "iteration budget per call (-1: none); with it, runs repeat bit for bit")
                   .by(Rule::IterationBudget)
                   .range(-1, std::numeric_limits<long>::max()),
               NSPG_ACCESS(max_iterations)),
      field<P>(Info("base_velocity_bound", Type::Vector,
                    "m/s, bounds of the random base linear velocity, world frame (the paper's "
                    "±50)")
                   .by(Rule::NonNegative)
                   .items(3),
               NSPG_ACCESS(base_velocity_bound)),
      field<P>(Info("seed", Type::Unsigned,
                    "of the random generator (a scenario's top-level `seed` sets it; repetition "
                    "r runs seed + r)")
                   .added()
                   .fixed(),
               NSPG_ACCESS(seed)),
      field<P>(
          Info("ik_backend", Type::Choice, "QP solver of the hierarchical IK").among(kBackends),
          NSPG_ACCESS(ik.backend)),
      field<P>(Info("statics_backend", Type::Choice, "QP solver of the centroidal statics")
                   .among(kBackends),
               NSPG_ACCESS(check.statics.backend)),
      field<P>(Info("eps_ik_position", Type::Number, "m, ε_IK on a contact's position")
                   .by(Rule::Positive),
               NSPG_ACCESS(check.eps_position)),
      field<P>(Info("eps_ik_orientation", Type::Number, "rad, ε_IK on a contact's orientation")
                   .by(Rule::Positive),
               NSPG_ACCESS(check.eps_orientation)),
      field<P>(
          Info("eps_cs_force", Type::Number, "ε_CS on the force balance, relative to m·g (Eq. 12)")
              .by(Rule::Positive),
          NSPG_ACCESS(check.statics.eps_force)),
      field<P>(Info("eps_cs_moment", Type::Number,
                    "ε_CS on the moment balance, relative to m·g, in m (Eq. 12)")
                   .by(Rule::Positive),
               NSPG_ACCESS(check.statics.eps_moment)),
      field<P>(Info("touch_tolerance", Type::Number,
                    "m, ε_touch of the contact exemption: a contact link this close to the "
                    "environment touches it rather than collides")
                   .by(Rule::PositiveLength),
               NSPG_ACCESS(check.collision.touch_tolerance)),
      field<P>(Info("ik_max_iterations", Type::Integer, "steps of one IK solve").range(1, INT_MAX),
               NSPG_ACCESS(ik.max_iterations)),
      field<P>(Info("torque_limits", Type::Boolean,
                    "the statics also bound each joint's torque by the URDF's effort limit")
                   .added(),
               NSPG_ACCESS(check.statics.torque_limits)),
      field<P>(Info("strategy", Type::Choice,
                    "paper (Algorithm 1), directed, or hybrid: the paper's, and the directed "
                    "pushes once stuck (docs/design.md)")
                   .among({"hybrid", "paper", "directed"})
                   .added(),
               NSPG_ACCESS(strategy)),
      field<P>(Info("stuck_after", Type::Integer,
                    "hybrid strategy: IK steps of the paper's search before the directed "
                    "pushes may join (an iteration takes 2-4)")
                   .range(0, INT_MAX)
                   .added(),
               NSPG_ACCESS(stuck_after)),
      field<P>(Info("chains", Type::Choice,
                    "the joints a colliding chain's random velocity moves: tip_to_base (the "
                    "paper's, Section 5.2.1: the torso joints between the base and an arm "
                    "included) or srdf (the SRDF's chains as written); docs/design.md")
                   .among({"tip_to_base", "srdf"})
                   .added(),
               NSPG_ACCESS(chains)),
      field<P>(Info("reshape_constrained", Type::Boolean,
                    "a colliding chain in contact also gets random joint velocities, the IK "
                    "keeping them in the contacts' null space (the authors' code); false: only "
                    "the base moves (Section 5.2.1 as written); docs/design.md")
                   .added(),
               NSPG_ACCESS(reshape_constrained)),
      field<P>(Info("torso_gain", Type::Number,
                    "under tip_to_base chains, a colliding arm's torso joints move in +-this "
                    "multiple of their velocity limits (1: as every other joint)")
                   .by(Rule::Positive)
                   .added(),
               NSPG_ACCESS(torso_gain)),
  };
  return s;
}

RecordSchema<Contact> makeContact() {
  using C = Contact;
  RecordSchema<C> s;
  s.name = "contact";
  s.doc = "One contact of a stance: a frame of the robot held at a pose (Section 3).";
  s.fields = {
      field<C>(Info("frame", Type::String, "the robot's frame in contact").needed().notEmpty(),
               NSPG_ACCESS(frame)),
      field<C>(Info("type", Type::Choice,
                    "point (3 force components) or surface (a rectangle: 6 wrench components)")
                   .among({"point", "surface"})
                   .needed(),
               NSPG_ACCESS(type)),
      field<C>(Info("position", Type::Vector, "m, world frame").by(Rule::Length).items(3).needed(),
               NSPG_ACCESS(position)),
      field<C>(Info("quaternion", Type::Quaternion,
                    "[x, y, z, w], the contact frame in the world, z the surface normal "
                    "(default: identity)"),
               NSPG_ACCESS(orientation)),
      field<C>(Info("friction", Type::Number, "μ").by(Rule::Friction).needed(),
               NSPG_ACCESS(friction)),
      field<C>(Info("half_size", Type::Vector,
                    "m, [X, Y] > 0 of a surface contact's rectangle; [0, 0] for a point contact")
                   .by(Rule::NonNegativeLength)
                   .items(2),
               NSPG_ACCESS(half_size)),
      field<C>(Info("min_normal_force", Type::Number, "N, lower bound of the normal force"),
               NSPG_ACCESS(min_normal_force)),
      field<C>(Info("max_normal_force", Type::Number,
                    "N, upper bound of the normal force (null: unbounded)")
                   .by(Rule::Positive)
                   .orNull(),
               NSPG_ACCESS(max_normal_force)),
      field<C>(Info("upright", Type::Boolean,
                    "a point contact only: the frame's z axis held along the normal (a wheel); "
                    "default false")
                   .whenTrue(),
               NSPG_ACCESS(upright)),
  };
  return s;
}

RecordSchema<SequenceStats> makeStats() {
  using S = SequenceStats;
  RecordSchema<S> s;
  s.name = "stats";
  s.doc = "The paper's statistics over the NSPG calls (Eqs. 22-23, Tables 2-3).";
  const auto time = [](const char* key, const char* doc) {
    return Info(key, Type::Number, doc).by(Rule::NonNegative);
  };
  const auto percent = [](const char* key, const char* doc) {
    return Info(key, Type::Number, doc).by(Rule::Percent);
  };
  s.fields = {
      field<S>(Info("calls", Type::Integer, "NSPG calls").count().range(0, INT_MAX),
               NSPG_ACCESS(calls)),
      field<S>(time("t_mean_s", "s, t̄ (Eq. 22): mean time per call"), NSPG_ACCESS(t_mean_s)),
      field<S>(time("t_success_mean_s", "s, t̄ over the successful calls only"),
               NSPG_ACCESS(t_success_mean_s)),
      field<S>(time("t_hik_ms", "ms, t̄_HIK: mean time per IK solve"), NSPG_ACCESS(t_hik_ms)),
      field<S>(time("t_cs_ms", "ms, t̄_CS: mean time per statics check"), NSPG_ACCESS(t_cs_ms)),
      field<S>(time("t_cc_ms", "ms, t̄_CC: mean time per collision check"), NSPG_ACCESS(t_cc_ms)),
      field<S>(time("iterations_mean", "ī counted (the nominal projection counts 0)"),
               NSPG_ACCESS(iterations_mean)),
      field<S>(time("iterations_eq23", "ī of Eq. 23: t̄ / (t̄_HIK + t̄_CS + t̄_CC)"),
               NSPG_ACCESS(iterations_eq23)),
      field<S>(time("iterations_per_s", "NSPG iterations per second of NSPG time"),
               NSPG_ACCESS(iterations_per_s)),
      field<S>(percent("success_rate", "%, calls that found a posture"), NSPG_ACCESS(success_rate)),
      field<S>(percent("fail_cc_pct", "%CC: collision failures per failed candidate"),
               NSPG_ACCESS(fail_cc_pct)),
      field<S>(percent("fail_cs_pct", "%CS: stability failures per failed candidate"),
               NSPG_ACCESS(fail_cs_pct)),
  };
  return s;
}

RecordSchema<Clearance> makeClearance() {
  using C = Clearance;
  RecordSchema<C> s;
  s.name = "clearance";
  s.doc =
      "the posture's distance to the nearest obstacle and between the closest checked self pair "
      "(the contacts' exempt pairs aside), m; null: nothing within the range looked at";
  s.fields = {
      field<C>(Info("environment", Type::Number, "m, to the nearest obstacle")
                   .by(Rule::NonNegative)
                   .orNull(),
               NSPG_ACCESS(environment)),
      field<C>(Info("link", Type::String, "the link nearest to it"), NSPG_ACCESS(environment_link)),
      field<C>(Info("obstacle", Type::String, "the nearest obstacle"), NSPG_ACCESS(obstacle)),
      field<C>(Info("self", Type::Number, "m, between the closest checked self pair")
                   .by(Rule::NonNegative)
                   .orNull(),
               NSPG_ACCESS(self)),
      field<C>(Info("self_pair", Type::String, "that pair, link_a/link_b"), NSPG_ACCESS(self_pair)),
  };
  return s;
}

RecordSchema<PlanTreeState> makePlanTreeState() {
  using T = PlanTreeState;
  RecordSchema<T> s;
  s.name = "plan-tree-state";
  s.doc =
      "One state of the planner's tree: its stance's centroid and heading, its parent, its "
      "calls.";
  s.fields = {
      field<T>(Info("parent", Type::Integer, "its parent's index in the tree (-1: the start)")
                   .range(-1, INT_MAX),
               NSPG_ACCESS(parent)),
      field<T>(Info("centroid", Type::Vector, "m, its contacts' centroid, world (x, y)")
                   .by(Rule::Length)
                   .items(2),
               NSPG_ACCESS(centroid)),
      field<T>(
          Info("heading", Type::Number, "rad, the heading of its stance frame").by(Rule::Finite),
          NSPG_ACCESS(heading)),
      field<T>(Info("calls", Type::Integer,
                    "the generator calls of the transition that made it (each found a posture)")
                   .count(),
               NSPG_ACCESS(calls)),
      field<T>(Info("failed_calls", Type::Integer,
                    "the generator calls of motions from it that found no posture")
                   .count(),
               NSPG_ACCESS(failed_calls)),
      field<T>(Info("goal_distance", Type::Number, "m to the goal region (0: in it)")
                   .by(Rule::NonNegative),
               NSPG_ACCESS(goal_distance)),
  };
  return s;
}

RecordSchema<PlannerRun> makePlannerRun() {
  using R = PlannerRun;
  RecordSchema<R> s;
  s.name = "planner-run";
  s.doc = "One plan (repetition r, seed S + r).";
  const auto count = [](const char* key, const char* doc) {
    return Info(key, Type::Integer, doc).count();
  };
  s.fields = {
      field<R>(count("repetition", "r").range(0, INT_MAX), NSPG_ACCESS(repetition)),
      field<R>(Info("seed", Type::Unsigned, "the plan's seed"), NSPG_ACCESS(seed)),
      field<R>(Info("goal_reached", Type::Boolean, "the plan reached the goal region"),
               NSPG_ACCESS(stats.goal_reached)),
      field<R>(Info("message", Type::String, "why the goal was not reached (empty when it was)"),
               NSPG_ACCESS(stats.message)),
      field<R>(count("states_sampled", "states the planner sampled (uniform, near and goal)"),
               NSPG_ACCESS(stats.states_sampled)),
      field<R>(count("motions_checked", "motions tried (each one or more NSPG calls)"),
               NSPG_ACCESS(stats.motions_checked)),
      field<R>(count("nspg_calls", "generator calls"), NSPG_ACCESS(stats.nspg_calls)),
      field<R>(count("nspg_successes", "generator calls that found a posture"),
               NSPG_ACCESS(stats.nspg_successes)),
      derived<R>(Info("nspg_success_rate", Type::Number, "%, nspg_successes / nspg_calls")
                     .by(Rule::Percent),
                 [](const R& r) {
                   return r.stats.nspg_calls ? 100.0 * static_cast<double>(r.stats.nspg_successes) /
                                                   static_cast<double>(r.stats.nspg_calls)
                                             : 0.0;
                 }),
      field<R>(count("tree_size", "states in the tree, the start included"),
               NSPG_ACCESS(stats.tree_size)),
      field<R>(Info("planning_time_s", Type::Number, "s").by(Rule::NonNegative),
               NSPG_ACCESS(stats.planning_time_s)),
      field<R>(Info("goal_distance", Type::Number,
                    "m, the path's last state to the goal region (null: none measured)")
                   .by(Rule::NonNegative)
                   .orNull(),
               NSPG_ACCESS(stats.goal_distance)),
      field<R>(Info("path_postures", Type::Unsigned,
                    "the path's generator calls (postures) in `postures`"),
               NSPG_ACCESS(path_postures)),
  };
  return s;
}

RecordSchema<PlannerSpec> makePlanner() {
  using P = PlannerSpec;
  RecordSchema<P> s;
  s.name = "planner";
  s.noun = "planner option";
  s.doc = "The contact planner (docs/planning.md).";
  s.fields = {
      // The planner's name: one of contactPlannerNames(), checked when set.
      [] {
        Field<P> f = field<P>(Info("name", Type::Choice, "the OMPL planner").as("planner"),
                              NSPG_ACCESS(planner));
        f.choices = contactPlannerNames();
        f.set = [](P& p, const Value& v) {
          const std::string& name = std::get<std::string>(v);
          const auto names = contactPlannerNames();
          if (std::find(names.begin(), names.end(), name) == names.end()) {
            std::string list;
            for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
            throw Error("'" + name + "' is not a contact planner (" + list + ")");
          }
          p.planner = name;
        };
        return f;
      }(),
      field<P>(Info("motion", Type::Choice,
                    "roll (the contacts roll along the ground: one call per sub-step) or step "
                    "(one contact per sub-step, lifted and placed: two calls)")
                   .among({"roll", "step"}),
               NSPG_ACCESS(motion)),
      field<P>(Info("range", Type::Number, "m, the longest motion in the planner's metric")
                   .by(Rule::PositiveLength),
               NSPG_ACCESS(range)),
      field<P>(Info("heading_weight", Type::Number, "w, m per rad of heading in the metric")
                   .by(Rule::Positive),
               NSPG_ACCESS(heading_weight)),
      field<P>(Info("goal_bias", Type::Number, "the share of samples drawn in the goal region")
                   .by(Rule::Fraction),
               NSPG_ACCESS(goal_bias)),
      field<P>(Info("substep", Type::Number,
                    "m, the longest sub-step of a motion in the planner's metric: each validated "
                    "from the previous one's posture, a motion keeping the sub-steps it reached "
                    "(0: the whole motion, all or nothing)")
                   .by(Rule::NonNegativeLength),
               NSPG_ACCESS(substep)),
      field<P>(Info("min_contact_distance", Type::Number,
                    "m, the least distance between two contacts of a stance")
                   .by(Rule::NonNegativeLength),
               NSPG_ACCESS(min_contact_distance)),
      field<P>(Info("yaw_reach", Type::Number,
                    "rad, how far a stepping contact's yaw may turn from the stance heading "
                    "(motion step: each contact's placement its own (x, y, yaw))")
                   .by(Rule::NonNegative),
               NSPG_ACCESS(yaw_reach)),
      field<P>(Info("goal_offsets", Type::Choice,
                    "the contacts' offsets of a goal sample: start (their start placements) or "
                    "nearest (those of the tree state nearest to the goal)")
                   .among({"start", "nearest"}),
               NSPG_ACCESS(goal_offsets)),
      field<P>(Info("call_iterations", Type::Integer,
                    "the iteration budget of each planner call, beside T (-1: the parameters' "
                    "max_iterations alone)")
                   .by(Rule::IterationBudget)
                   .range(-1, std::numeric_limits<long>::max()),
               NSPG_ACCESS(call_iterations)),
      field<P>(Info("max_calls", Type::Integer, "the plan's budget in generator calls")
                   .range(1, 10000000),
               NSPG_ACCESS(max_calls)),
      field<P>(
          Info("time_limit", Type::Number, "s of planning per plan (0: none)").by(Rule::Duration),
          NSPG_ACCESS(time_limit)),
  };
  return s;
}

RecordSchema<PostureRecord> makePosture() {
  using R = PostureRecord;
  RecordSchema<R> s;
  s.name = "posture";
  s.doc = "One generator call: its stance, the posture and every check of it.";
  const auto count = [](const char* key, const char* doc) {
    return Info(key, Type::Integer, doc).count();
  };
  const auto measure = [](const char* key, const char* doc) {
    return Info(key, Type::Number, doc).by(Rule::NonNegative);
  };
  s.fields = {
      field<R>(Info("index", Type::Unsigned, "the stance's index in the sequence"),
               NSPG_ACCESS(index)),
      field<R>(count("repetition", "r").range(0, INT_MAX), NSPG_ACCESS(repetition)),
      field<R>(Info("seed", Type::Unsigned, "the call's seed"), NSPG_ACCESS(seed)),
      field<R>(Info("success", Type::Boolean, "a posture was found (and re-checked)"),
               NSPG_ACCESS(result.success)),
      property<R>(
          Info("message", Type::String, "why the call failed (empty on success)"),
          [](const R& r) { return r.result.success ? std::string() : r.result.message; },
          [](R& r, const Value& v) { r.result.message = std::get<std::string>(v); }),
      field<R>(Info("q", Type::Vector, "the posture (the last candidate on failure), nq values"),
               NSPG_ACCESS(result.q)),
      field<R>(Info("com", Type::Vector, "m, the centre of mass").items(3),
               NSPG_ACCESS(result.check.com)),
      field<R>(measure("time_s", "s, the call's time"), NSPG_ACCESS(result.time_s)),
      field<R>(count("iterations", "NSPG iterations (the nominal projection is iteration 0)"),
               NSPG_ACCESS(result.iterations)),
      field<R>(
          measure("position", "m, the worst contact's position error").orNull().in("ik_residual"),
          NSPG_ACCESS(result.check.worst_position)),
      field<R>(measure("orientation", "rad, the worst contact's orientation error")
                   .orNull()
                   .in("ik_residual"),
               NSPG_ACCESS(result.check.worst_orientation)),
      field<R>(measure("force", "the statics' force residual").orNull().in("statics_residual"),
               NSPG_ACCESS(result.check.statics.force_residual)),
      field<R>(measure("moment", "the statics' moment residual").orNull().in("statics_residual"),
               NSPG_ACCESS(result.check.statics.moment_residual)),
      field<R>(measure("displacement", "the posture's distance to the previous one (null: none)")
                   .orNull(),
               NSPG_ACCESS(displacement)),
      field<R>(count("collision", "candidates in collision").in("failures"),
               NSPG_ACCESS(result.failures.collision)),
      field<R>(count("stability", "candidates not statically stable").in("failures"),
               NSPG_ACCESS(result.failures.stability)),
      field<R>(count("ik", "IK solves that did not meet the contacts").in("failures"),
               NSPG_ACCESS(result.failures.ik)),
      field<R>(count("failed_candidates",
                     "candidates that failed any check (the %CC/%CS "
                     "denominator)")
                   .in("failures"),
               NSPG_ACCESS(result.failures.failed_candidates)),
      field<R>(count("ik_calls", "IK solves").in("timing"), NSPG_ACCESS(result.ik_calls)),
      field<R>(count("cs_calls", "statics checks").in("timing"), NSPG_ACCESS(result.cs_calls)),
      field<R>(count("cc_calls", "collision checks").in("timing"), NSPG_ACCESS(result.cc_calls)),
      field<R>(measure("ik_time_s", "s in IK solves").in("timing"), NSPG_ACCESS(result.ik_time_s)),
      field<R>(measure("cs_time_s", "s in statics checks").in("timing"),
               NSPG_ACCESS(result.cs_time_s)),
      field<R>(measure("cc_time_s", "s in collision checks").in("timing"),
               NSPG_ACCESS(result.cc_time_s)),
  };
  return s;
}

RecordSchema<TransitionRecord> makeTransition() {
  using T = TransitionRecord;
  RecordSchema<T> s;
  s.name = "transition";
  s.doc = "One segment between two consecutive postures (Eq. 17), checked and repaired.";
  s.fields = {
      field<T>(Info("repetition", Type::Integer, "r").count().range(0, INT_MAX),
               NSPG_ACCESS(repetition)),
      field<T>(Info("from", Type::Integer, "the posture it starts from (-1: q_start)")
                   .range(-1, LLONG_MAX),
               NSPG_ACCESS(from)),
      field<T>(Info("to", Type::Integer, "the posture it reaches").count(), NSPG_ACCESS(to)),
      field<T>(Info("interpolated", Type::Boolean, "checked on the interpolated stance (a roll)"),
               NSPG_ACCESS(interpolated)),
      field<T>(Info("feasible", Type::Boolean, "every sample passed the checks"),
               NSPG_ACCESS(feasible)),
      field<T>(Info("duration", Type::Number, "s").by(Rule::NonNegative), NSPG_ACCESS(duration)),
      field<T>(Info("samples", Type::Integer, "samples checked").count().range(0, INT_MAX),
               NSPG_ACCESS(samples)),
      field<T>(Info("worst_drift", Type::Number, "m, the worst held contact's drift")
                   .by(Rule::NonNegative),
               NSPG_ACCESS(worst_drift)),
      field<T>(Info("min_clearance", Type::Number,
                    "m, the segment's least clearance (null: none "
                    "within the range)")
                   .orNull(),
               NSPG_ACCESS(min_clearance)),
      derived<T>(Info("repairs", Type::Unsigned, "postures inserted (the waypoints)"),
                 [](const T& t) { return static_cast<std::uint64_t>(t.waypoints.size()); }),
      field<T>(Info("reason", Type::String, "why it failed (empty when feasible)"),
               NSPG_ACCESS(reason)),
  };
  return s;
}

#undef NSPG_ACCESS

}  // namespace

double checkRule(Rule r, double x, const std::string& where) {
  switch (r) {
    case Rule::Finite:
      return limits::checkFinite(x, where);
    case Rule::Positive:
      return limits::checkPositive(x, where);
    case Rule::NonNegative:
      limits::checkFinite(x, where);
      if (!(x >= 0)) fail(where, "must be >= 0, got " + toText(x));
      return x;
    case Rule::Length:
      return limits::checkLength(x, where);
    case Rule::PositiveLength:
      return limits::checkPositiveLength(x, where);
    case Rule::NonNegativeLength:
      return limits::checkNonNegativeLength(x, where);
    case Rule::Friction:
      return limits::checkFriction(x, where);
    case Rule::Timeout:
      return limits::checkTimeout(x, where);
    case Rule::IterationBudget:
      return static_cast<double>(limits::checkIterationBudget(static_cast<long long>(x), where));
    case Rule::Percent:
      limits::checkFinite(x, where);
      if (!(x >= 0 && x <= 100)) fail(where, "must be a percentage in [0, 100], got " + toText(x));
      return x;
    case Rule::Fraction:
      limits::checkFinite(x, where);
      if (!(x >= 0 && x <= 1)) fail(where, "must be in [0, 1], got " + toText(x));
      return x;
    case Rule::Duration:
      limits::checkFinite(x, where);
      if (!(x >= 0 && x <= 1e7)) fail(where, "must be in [0, 1e7] s (0: none), got " + toText(x));
      return x;
  }
  return x;
}

namespace {

using json::Json;

/// The JSON Schema of a number checked by `r` (bounds that are integers written as such).
void numberSchema(Json& j, Rule r) {
  const auto bound = [](double x) {
    return std::floor(x) == x ? Json(static_cast<long long>(x)) : Json(x);
  };
  const Json L = bound(limits::kMaxLength);
  switch (r) {
    case Rule::Finite:
      break;
    case Rule::Positive:
      j["exclusiveMinimum"] = 0;
      break;
    case Rule::NonNegative:
    case Rule::Timeout:
      j["minimum"] = 0;
      break;
    case Rule::Length:
      j["minimum"] = bound(-limits::kMaxLength);
      j["maximum"] = L;
      break;
    case Rule::PositiveLength:
      j["exclusiveMinimum"] = 0;
      j["maximum"] = L;
      break;
    case Rule::NonNegativeLength:
      j["minimum"] = 0;
      j["maximum"] = L;
      break;
    case Rule::Friction:
      j["exclusiveMinimum"] = 0;
      j["maximum"] = bound(limits::kMaxFriction);
      break;
    case Rule::IterationBudget:
      j["minimum"] = -1;
      break;
    case Rule::Percent:
      j["minimum"] = 0;
      j["maximum"] = 100;
      break;
    case Rule::Fraction:
      j["minimum"] = 0;
      j["maximum"] = 1;
      break;
    case Rule::Duration:
      j["minimum"] = 0;
      j["maximum"] = 10000000;
      break;
  }
}

Json fieldSchema(const FieldInfo& f) {
  Json j = Json::object();
  if (!f.doc.empty()) j["description"] = f.doc;
  switch (f.type) {
    case Type::Boolean:
      j["type"] = "boolean";
      break;
    case Type::Integer:
      j["type"] = "integer";
      j["minimum"] = f.min;
      j["maximum"] = f.max;
      break;
    case Type::Unsigned:
      j["type"] = "integer";
      j["minimum"] = 0;
      j["maximum"] = f.max_unsigned;
      break;
    case Type::Number:
      j["type"] = f.nullable ? Json::array({"number", "null"}) : Json("number");
      numberSchema(j, f.rule);
      break;
    case Type::Vector: {
      Json item = {{"type", "number"}};
      numberSchema(item, f.rule);
      j["type"] = "array";
      j["items"] = item;
      if (f.size >= 0) {
        j["minItems"] = f.size;
        j["maxItems"] = f.size;
      }
      break;
    }
    case Type::Quaternion:
      j["type"] = "array";
      j["items"] = {{"type", "number"}, {"minimum", -1}, {"maximum", 1}};
      j["minItems"] = 4;
      j["maxItems"] = 4;
      break;
    case Type::String:
      j["type"] = "string";
      if (f.min_length) j["minLength"] = 1;
      break;
    case Type::Choice:
      j["enum"] = f.choices;
      break;
  }
  return j;
}

template <class Record>
Json recordSchema(const RecordSchema<Record>& s, bool result) {
  Json properties = Json::object();
  auto required = Json::array();
  for (const auto& f : s.fields) {
    const bool needed = result ? f.in_old_results && !f.written_when_true_only : f.required;
    if (!f.group.empty()) {  // a nested object of its own
      Json& g = properties[f.group];
      if (g.is_null())
        g = {{"type", "object"},
             {"additionalProperties", false},
             {"required", Json::array()},
             {"properties", Json::object()}};
      g["properties"][f.key] = fieldSchema(f);
      if (needed) g["required"].push_back(f.key);
      if (needed && std::find(required.begin(), required.end(), f.group) == required.end())
        required.push_back(f.group);
      continue;
    }
    properties[f.key] = fieldSchema(f);
    if (needed) required.push_back(f.key);
  }
  Json j = {{"description", s.doc}, {"type", "object"}, {"additionalProperties", false}};
  if (!required.empty()) j["required"] = required;
  j["properties"] = properties;
  return j;
}

}  // namespace

const RecordSchema<NSPGParameters>& parameters() {
  static const RecordSchema<NSPGParameters> s = makeParameters();
  return s;
}

const RecordSchema<Contact>& contact() {
  static const RecordSchema<Contact> s = makeContact();
  return s;
}

const RecordSchema<SequenceStats>& stats() {
  static const RecordSchema<SequenceStats> s = makeStats();
  return s;
}

const RecordSchema<Clearance>& clearance() {
  static const RecordSchema<Clearance> s = makeClearance();
  return s;
}

const RecordSchema<PlannerRun>& plannerRun() {
  static const RecordSchema<PlannerRun> s = makePlannerRun();
  return s;
}

const RecordSchema<PlanTreeState>& planTreeState() {
  static const RecordSchema<PlanTreeState> s = makePlanTreeState();
  return s;
}

const RecordSchema<PostureRecord>& posture() {
  static const RecordSchema<PostureRecord> s = makePosture();
  return s;
}

const RecordSchema<TransitionRecord>& transition() {
  static const RecordSchema<TransitionRecord> s = makeTransition();
  return s;
}

const RecordSchema<PlannerSpec>& planner() {
  static const RecordSchema<PlannerSpec> s = makePlanner();
  return s;
}

std::string toText(const Value& value) {
  std::ostringstream out;
  out.precision(17);
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>)
          out << (v ? "true" : "false");
        else if constexpr (std::is_same_v<T, Eigen::VectorXd>)
          for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? "," : "") << v[i];
        else
          out << v;
      },
      value);
  return out.str();
}

std::string describe(const FieldInfo& f) {
  switch (f.type) {
    case Type::Boolean:
      return "true or false";
    case Type::Integer:
    case Type::Unsigned:
      return "an integer";
    case Type::Number:
      return "a number";
    case Type::Vector:
      return f.size >= 0 ? std::to_string(f.size) + " numbers" : "a list of numbers";
    case Type::Quaternion:
      return "a quaternion [x, y, z, w]";
    case Type::String:
      return "a string";
    case Type::Choice: {
      std::string s;
      for (const auto& c : f.choices) s += (s.empty() ? "" : " | ") + c;
      return s;
    }
  }
  return "";
}

Value checked(const FieldInfo& f, const Value& value, const std::string& where) {
  const auto expected = [&]() { fail(where, "expected " + describe(f)); };
  switch (f.type) {
    case Type::Boolean:
      if (!std::holds_alternative<bool>(value)) expected();
      return value;
    case Type::Integer: {
      long long v = 0;
      if (const auto* u = std::get_if<std::uint64_t>(&value)) {
        if (*u > static_cast<std::uint64_t>(f.max))
          fail(where, std::to_string(*u) + " is out of range [" + std::to_string(f.min) + ", " +
                          std::to_string(f.max) + "]");
        v = static_cast<long long>(*u);
      } else if (const auto* i = std::get_if<long long>(&value)) {
        v = *i;
      } else {
        expected();
      }
      if (f.rule == Rule::IterationBudget)
        return static_cast<long long>(limits::checkIterationBudget(v, where));
      return limits::checkRange(v, f.min, f.max, where);
    }
    case Type::Unsigned: {
      std::uint64_t v = 0;
      if (const auto* i = std::get_if<long long>(&value)) {
        if (*i < 0) fail(where, "must be >= 0, got " + std::to_string(*i));
        v = static_cast<std::uint64_t>(*i);
      } else if (const auto* u = std::get_if<std::uint64_t>(&value)) {
        v = *u;
      } else {
        expected();
      }
      if (v > f.max_unsigned)
        fail(where,
             std::to_string(v) + " is out of range [0, " + std::to_string(f.max_unsigned) + "]");
      return v;
    }
    case Type::Number: {
      double x = 0;
      if (const auto* d = std::get_if<double>(&value))
        x = *d;
      else if (const auto* i = std::get_if<long long>(&value))
        x = static_cast<double>(*i);
      else if (const auto* u = std::get_if<std::uint64_t>(&value))
        x = static_cast<double>(*u);
      else
        expected();
      if (f.nullable && x == std::numeric_limits<double>::infinity()) return x;
      return checkRule(f.rule, x, where);
    }
    case Type::Vector:
    case Type::Quaternion: {
      const auto* v = std::get_if<Eigen::VectorXd>(&value);
      if (!v) expected();
      const int n = f.type == Type::Quaternion ? 4 : f.size;
      if (n >= 0 && v->size() != n)
        fail(where, "expected " + std::to_string(n) + " numbers, got " + std::to_string(v->size()));
      if (f.type == Type::Quaternion) {
        for (Eigen::Index i = 0; i < v->size(); ++i) limits::checkFinite((*v)[i], where);
        if (std::abs(v->norm() - 1.0) > 1e-6)
          fail(where,
               "quaternion [x, y, z, w] must have norm 1, has norm " + std::to_string(v->norm()));
      } else {
        for (Eigen::Index i = 0; i < v->size(); ++i) checkRule(f.rule, (*v)[i], where);
      }
      return *v;
    }
    case Type::String:
    case Type::Choice: {
      const auto* s = std::get_if<std::string>(&value);
      if (!s) expected();
      if (f.min_length && s->empty()) fail(where, "must not be empty");
      return *s;
    }
  }
  return value;
}

Value parse(const FieldInfo& f, const std::string& text, const std::string& where) {
  switch (f.type) {
    case Type::Boolean:
      if (text == "true") return true;
      if (text == "false") return false;
      fail(where, "'" + text + "' is not true or false");
    case Type::Integer:
      return checked(f, limits::parseInteger(text, LLONG_MIN, LLONG_MAX, where), where);
    case Type::Unsigned:
      return checked(f, limits::parseUnsigned(text, f.max_unsigned, where), where);
    case Type::Number:
      return checked(f, limits::parseNumber(text, where), where);
    case Type::Vector:
    case Type::Quaternion: {
      std::vector<double> xs;
      std::string item;
      std::istringstream in(text);
      for (char c; in.get(c);) {
        if (c == ',' || c == ' ') {
          if (!item.empty()) xs.push_back(limits::parseNumber(item, where));
          item.clear();
        } else {
          item += c;
        }
      }
      if (!item.empty()) xs.push_back(limits::parseNumber(item, where));
      return checked(f, Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(xs.data(), xs.size())), where);
    }
    case Type::String:
    case Type::Choice:
      return checked(f, text, where);
  }
  return text;
}

namespace {

/// `nspg schema`'s records and their JSON Schemas. `-result`: as result.json writes the record
/// (every key it has always had required); result.json's own records have that form only.
const std::vector<std::pair<std::string, std::function<Json()>>>& schemaTable() {
  static const std::vector<std::pair<std::string, std::function<Json()>>> table = {
      {"parameters", [] { return recordSchema(parameters(), false); }},
      {"parameters-result", [] { return recordSchema(parameters(), true); }},
      {"contact", [] { return recordSchema(contact(), false); }},
      {"contact-result", [] { return recordSchema(contact(), true); }},
      {"stats", [] { return recordSchema(stats(), true); }},
      {"clearance", [] { return recordSchema(clearance(), true); }},
      {"planner-run", [] { return recordSchema(plannerRun(), true); }},
      {"plan-tree-state", [] { return recordSchema(planTreeState(), true); }},
      {"planner", [] { return recordSchema(planner(), false); }},
      {"posture", [] { return recordSchema(posture(), true); }},
      {"transition", [] { return recordSchema(transition(), true); }},
  };
  return table;
}

}  // namespace

std::vector<std::string> records() {
  std::vector<std::string> names;
  for (const auto& entry : schemaTable()) names.push_back(entry.first);
  return names;
}

std::string jsonSchema(const std::string& record) {
  for (const auto& [name, schema] : schemaTable())
    if (name == record) return schema().dump(2);
  std::string known;
  for (const auto& r : records()) known += " " + r;
  throw Error("no record '" + record + "' (known:" + known + ")");
}

namespace {

const RecordSchema<NSPGParameters>& schemaOf(const NSPGParameters*) { return parameters(); }
const RecordSchema<PlannerSpec>& schemaOf(const PlannerSpec*) { return planner(); }

template <class Record>
const RecordSchema<Record>& schemaOf() {
  return schemaOf(static_cast<const Record*>(nullptr));
}

}  // namespace

template <class Record>
void Overrides<Record>::set(const std::string& name, const Value& value, const std::string& where) {
  const RecordSchema<Record>& s = schemaOf<Record>();
  const auto* f = s.findOverride(name);
  const std::string w = where.empty() ? s.noun + " '" + name + "'" : where;
  if (!f) {
    std::string known;
    for (const auto& g : s.fields)
      if (g.overridable) known += " " + overrideName(g);
    fail(w, "no such " + s.noun + " to override (known:" + known + ")");
  }
  Value v = checked(*f, value, w);
  Record scratch;
  try {
    f->set(scratch, v);  // a choice's spelling
  } catch (const Error& e) {
    fail(w, e.what());
  }
  for (auto& kv : values_)
    if (kv.first == name) {
      kv.second = std::move(v);
      return;
    }
  values_.emplace_back(name, std::move(v));
}

template <class Record>
void Overrides<Record>::setText(const std::string& name, const std::string& text,
                                const std::string& where) {
  const RecordSchema<Record>& s = schemaOf<Record>();
  const auto* f = s.findOverride(name);
  if (!f) return set(name, text, where);  // the error of an unknown name
  set(name, parse(*f, text, where.empty() ? s.noun + " '" + name + "'" : where), where);
}

template <class Record>
const Value* Overrides<Record>::find(const std::string& name) const {
  for (const auto& kv : values_)
    if (kv.first == name) return &kv.second;
  return nullptr;
}

template <class Record>
void Overrides<Record>::apply(Record& r) const {
  for (const auto& [name, value] : values_) schemaOf<Record>().findOverride(name)->set(r, value);
}

template class Overrides<NSPGParameters>;
template class Overrides<PlannerSpec>;

}  // namespace nspg::schema
