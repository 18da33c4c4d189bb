#include "nspg/robot/robot_model.hpp"

#include <urdf_model/model.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/model.hpp>
#include <pinocchio/parsers/urdf.hpp>
#include <set>
#include <sstream>

#include "nspg/core/error.hpp"
#include "robot/robot_model_impl.hpp"
#include "robot/srdf.hpp"
#include "util/numeric.hpp"
#include "util/urdf_resources.hpp"

namespace fs = std::filesystem;

namespace nspg {
namespace {

std::string absolutePath(const std::string& p) {
  if (p.empty()) return p;
  return fs::absolute(fs::path(p)).lexically_normal().string();
}

/// Edit distance, for "did you mean" suggestions.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, prev + (a[i - 1] != b[j - 1] ? 1u : 0u)});
      prev = cur;
    }
  }
  return row[b.size()];
}

std::string suggestions(const std::string& name, const std::vector<std::string>& candidates) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& c : candidates) scored.emplace_back(editDistance(name, c), c);
  std::sort(scored.begin(), scored.end());
  std::ostringstream out;
  const std::size_t n = std::min<std::size_t>(3, scored.size());
  for (std::size_t i = 0; i < n; ++i) out << (i ? ", " : "") << "'" << scored[i].second << "'";
  return out.str();
}

bool isBodyFrame(const pinocchio::Model& m, const std::string& link) {
  return m.existFrame(link, pinocchio::BODY);
}

/// Is the root link of the URDF a `world` link whose single child joint is floating?
bool urdfHasFloatingRoot(const urdf::ModelInterface& urdf) {
  const auto root = urdf.getRoot();
  if (!root) return false;
  if (root->child_joints.size() != 1) return false;
  return root->child_joints[0]->type == urdf::Joint::FLOATING;
}

void readJoints(RobotModel::Impl& r) {
  const auto& m = r.model;
  r.lower = Eigen::VectorXd::Constant(m.nq, -kInf);
  r.upper = Eigen::VectorXd::Constant(m.nq, kInf);
  r.vlimit = Eigen::VectorXd::Constant(m.nv, kInf);
  for (pinocchio::JointIndex j = 1; j < m.joints.size(); ++j) {
    const auto& jm = m.joints[j];
    r.joint_names.push_back(m.names[j]);
    r.idx_q.push_back(jm.idx_q());
    r.nq_j.push_back(jm.nq());
    r.idx_v.push_back(jm.idx_v());
    r.nv_j.push_back(jm.nv());
    const std::string type = jm.shortname();
    const bool root = m.parents[j] == 0 && type == "JointModelFreeFlyer";
    if (root) continue;
    for (int k = 0; k < jm.nv(); ++k) r.vlimit[jm.idx_v() + k] = m.velocityLimit[jm.idx_v() + k];
    if (jm.nq() != jm.nv()) continue;  // continuous / spherical / free-flyer: unbounded
    bool no_limits = true;
    for (int k = 0; k < jm.nq(); ++k)
      no_limits =
          no_limits && m.lowerPositionLimit[jm.idx_q() + k] == m.upperPositionLimit[jm.idx_q() + k];
    if (no_limits) {
      if (type.rfind("JointModelR", 0) == 0) r.unbounded_revolute.push_back(m.names[j]);
      continue;
    }
    for (int k = 0; k < jm.nq(); ++k) {
      r.lower[jm.idx_q() + k] = m.lowerPositionLimit[jm.idx_q() + k];
      r.upper[jm.idx_q() + k] = m.upperPositionLimit[jm.idx_q() + k];
    }
  }
}

/// Moving joints from `base` (exclusive) down to `tip` (inclusive), or empty if `base` is
/// not an ancestor of `tip`.
std::vector<int> jointPath(const pinocchio::Model& m, int base_joint, int tip_joint, bool* ok) {
  std::vector<int> path;
  int j = tip_joint;
  while (j != base_joint && j != 0) {
    path.push_back(j);
    j = static_cast<int>(m.parents[j]);
  }
  *ok = (j == base_joint);
  std::reverse(path.begin(), path.end());
  return path;
}

void fillChainDetails(const RobotModel::Impl& r, Chain& c) {
  const auto& m = r.model;
  for (int j : c.joint_ids) {
    c.joints.push_back(m.names[j]);
    for (int k = 0; k < m.joints[j].nv(); ++k) c.v_indices.push_back(m.joints[j].idx_v() + k);
  }
  std::set<int> js(c.joint_ids.begin(), c.joint_ids.end());
  for (const auto& f : m.frames)
    if (f.type == pinocchio::BODY && js.count(static_cast<int>(f.parentJoint)))
      c.links.push_back(f.name);
  // The tip-to-base reading (§5.2.1): every moving joint from the root joint (excluded, joint
  // 1, the free-flyer) down to the tip's joint; the chain's own joints off that path first.
  int tip = 0;
  if (isBodyFrame(m, c.tip))
    tip = jointOfLink(m, c.tip);
  else if (!c.joint_ids.empty())
    tip = c.joint_ids.back();
  std::vector<int> path;
  for (int j = tip; j > 1; j = static_cast<int>(m.parents[j])) path.push_back(j);
  std::reverse(path.begin(), path.end());
  for (int j : c.joint_ids)
    if (std::find(path.begin(), path.end(), j) == path.end()) c.joint_ids_to_base.push_back(j);
  c.joint_ids_to_base.insert(c.joint_ids_to_base.end(), path.begin(), path.end());
  for (int j : c.joint_ids_to_base) {
    c.joints_to_base.push_back(m.names[j]);
    for (int k = 0; k < m.joints[j].nv(); ++k)
      c.v_indices_to_base.push_back(m.joints[j].idx_v() + k);
  }
}

void readSrdfChains(RobotModel::Impl& r, const SrdfDocument& srdf) {
  const auto& m = r.model;
  for (const auto& g : srdf.groups) {
    if (g.chains.size() != 1) continue;
    const auto& sc = g.chains[0];
    bool known = true;
    for (const auto* link : {&sc.base_link, &sc.tip_link}) {
      if (isBodyFrame(m, *link)) continue;
      const std::string msg = srdf.path + ":" + std::to_string(sc.line) + ": group '" + g.name +
                              "': chain link '" + *link + "' is not a link of the URDF " + r.urdf;
      if (!r.lenient_srdf) throw Error(msg);
      r.warnings.push_back(msg + "; chain skipped");
      known = false;
    }
    if (!known) continue;
    Chain c;
    c.name = g.name;
    c.base_link = sc.base_link;
    c.tip = sc.tip_link;
    bool ok = false;
    const int base = jointOfLink(m, sc.base_link), tip = jointOfLink(m, sc.tip_link);
    c.joint_ids = jointPath(m, base, tip, &ok);
    if (!ok) {
      // The base is not an ancestor of the tip: take the tree path through their lowest
      // common ancestor (up from the base, then down to the tip).
      std::vector<int> up;
      for (int j = base; j != 0; j = static_cast<int>(m.parents[j])) up.push_back(j);
      int lca = tip;
      while (lca != 0 && std::find(up.begin(), up.end(), lca) == up.end())
        lca = static_cast<int>(m.parents[lca]);
      bool down_ok = false;
      c.joint_ids = jointPath(m, lca, tip, &down_ok);
      for (int j = base; j != lca; j = static_cast<int>(m.parents[j]))
        c.joint_ids.insert(c.joint_ids.begin(), j);
    }
    const bool root_in_chain =
        std::find(c.joint_ids.begin(), c.joint_ids.end(), 1) != c.joint_ids.end();
    if (root_in_chain) c.joint_ids.erase(std::find(c.joint_ids.begin(), c.joint_ids.end(), 1));
    fillChainDetails(r, c);
    r.chains.push_back(std::move(c));
  }
  r.chains_from_srdf = !r.chains.empty();
}

/// Chains from the tree: the joints are split at every branching, each segment a chain
/// (a leg from the base to its foot, the torso up to where the arms branch, each arm...).
void chainsFromTree(RobotModel::Impl& r) {
  const auto& m = r.model;
  const int nj = static_cast<int>(m.joints.size());
  std::vector<std::vector<int>> children(nj);
  for (int j = 1; j < nj; ++j) children[m.parents[j]].push_back(j);
  const int root = m.parents.size() > 1 && m.joints[1].shortname() == "JointModelFreeFlyer" ? 1 : 0;
  std::vector<int> starts = children[root];
  auto bodyOf = [&](int joint) {
    std::string name;
    for (const auto& f : m.frames)
      if (f.type == pinocchio::BODY && static_cast<int>(f.parentJoint) == joint) name = f.name;
    return name;
  };
  while (!starts.empty()) {
    const int start = starts.back();
    starts.pop_back();
    Chain c;
    int j = start;
    c.joint_ids.push_back(j);
    while (children[j].size() == 1) {
      j = children[j][0];
      c.joint_ids.push_back(j);
    }
    for (int k : children[j]) starts.push_back(k);
    c.base_link = bodyOf(static_cast<int>(m.parents[start]));
    c.tip = bodyOf(j);
    c.name = c.tip;
    fillChainDetails(r, c);
    r.chains.push_back(std::move(c));
  }
  std::sort(r.chains.begin(), r.chains.end(),
            [](const Chain& a, const Chain& b) { return a.joint_ids[0] < b.joint_ids[0]; });
}

void readPostures(RobotModel::Impl& r, const SrdfDocument& srdf) {
  const auto& m = r.model;
  for (const auto& s : srdf.states) {
    Eigen::VectorXd q = pinocchio::neutral(m);
    for (const auto& jv : s.joints) {
      if (!m.existJointName(jv.joint)) {
        if (m.existFrame(jv.joint, pinocchio::FIXED_JOINT)) continue;  // no degree of freedom
        std::ostringstream msg;
        msg << srdf.path << ":" << jv.line << ": group_state '" << s.name << "': joint '"
            << jv.joint << "' is not a joint of the URDF " << r.urdf
            << " (closest: " << suggestions(jv.joint, r.joint_names) << ")";
        if (!r.lenient_srdf) throw Error(msg.str());
        r.warnings.push_back(msg.str() + "; value skipped");
        continue;
      }
      const auto& jm = m.joints[m.getJointId(jv.joint)];
      const auto err = [&](const std::string& what) {
        return Error(srdf.path + ":" + std::to_string(jv.line) + ": group_state '" + s.name +
                     "': joint '" + jv.joint + "': " + what);
      };
      if (jm.nq() == 1) {
        if (jv.values.size() != 1) throw err("expected 1 value");
        q[jm.idx_q()] = jv.values[0];
      } else if (jm.nq() == 2 && jm.nv() == 1) {  // continuous: (cos θ, sin θ)
        if (jv.values.size() != 1) throw err("expected 1 value (an angle)");
        q[jm.idx_q()] = std::cos(jv.values[0]);
        q[jm.idx_q() + 1] = std::sin(jv.values[0]);
      } else if (static_cast<int>(jv.values.size()) == jm.nq()) {
        for (int k = 0; k < jm.nq(); ++k) q[jm.idx_q() + k] = jv.values[k];
      } else {
        throw err("expected " + std::to_string(jm.nq()) + " values");
      }
    }
    r.postures.push_back({s.name, q});
  }
}

/// Links with mass but no collision geometry (in the URDF): the checks can't see them.
/// Records the links that have some (collision_element_links).
void readCollisionElementLinks(RobotModel::Impl& r, const urdf::ModelInterface& urdf) {
  for (const auto& [name, link] : urdf.links_) {
    if (link && (!link->collision_array.empty() || link->collision))
      r.collision_element_links.push_back(name);
    if (link && link->collision_array.empty() && !link->collision && link->inertial &&
        link->inertial->mass > 0)
      r.warnings.push_back(r.urdf + ": link '" + name + "' (" +
                           std::to_string(link->inertial->mass) +
                           " kg) has no collision geometry: the checks don't see it");
  }
}

}  // namespace

const char* toString(RootJoint root) { return root == RootJoint::FreeFlyer ? "freeflyer" : "urdf"; }

const char* toString(ChainReading reading) {
  return reading == ChainReading::TipToBase ? "tip_to_base" : "srdf";
}

ChainReading chainReadingFromString(const std::string& name) {
  if (name == "tip_to_base") return ChainReading::TipToBase;
  if (name == "srdf") return ChainReading::Srdf;
  throw Error("unknown chain reading '" + name + "' (expected tip_to_base or srdf)");
}

/// The source's extra frames, as operational frames on their parent's joint.
void addFrames(RobotModel::Impl& r, const std::vector<FrameSpec>& frames) {
  for (const auto& f : frames) {
    if (f.name.empty()) throw Error(r.urdf + ": an added frame has no name");
    if (r.model.existFrame(f.name))
      throw Error(r.urdf + ": added frame '" + f.name +
                  "': the model already has a frame of that name");
    if (!r.model.existFrame(f.parent))
      throw Error(r.urdf + ": added frame '" + f.name + "': its parent '" + f.parent +
                  "' is not a link or frame of the model");
    if (!f.placement.matrix().allFinite())
      throw Error(r.urdf + ": added frame '" + f.name + "': its placement is not finite");
    const auto parent = r.model.getFrameId(f.parent);
    const auto& pf = r.model.frames[parent];
    const pinocchio::SE3 local(f.placement.linear(), f.placement.translation());
    r.model.addFrame(pinocchio::Frame(f.name, pf.parentJoint, parent, pf.placement * local,
                                      pinocchio::OP_FRAME));
  }
}

RobotModel::RobotModel(const RobotSource& source) : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.source = source;
  if (source.urdf.empty()) throw Error("robot: no URDF file given");
  r.urdf = absolutePath(source.urdf);
  r.srdf = absolutePath(source.srdf);
  r.lenient_srdf = source.lenient_srdf;
  for (const auto& d : source.package_dirs) {
    if (!fs::is_directory(d)) throw Error("package directory '" + d + "' does not exist");
    r.package_dirs.push_back(absolutePath(d));
  }

  const auto urdf = readUrdf(r.urdf);
  r.name = source.name.empty() ? urdf->getName() : source.name;
  const auto meshes = resolveCollisionMeshes(*urdf, r.urdf, r.package_dirs);

  try {
    if (urdfHasFloatingRoot(*urdf)) {
      r.root = RootJoint::Urdf;
      pinocchio::urdf::buildModel(urdf, r.model);
    } else {
      r.root = RootJoint::FreeFlyer;
      pinocchio::urdf::buildModel(urdf, pinocchio::JointModelFreeFlyer(), "root_joint", r.model);
    }
  } catch (const std::exception& e) {
    throw Error(r.urdf + ": Pinocchio could not build the model: " + e.what());
  }
  if (r.model.njoints < 2 || r.model.joints[1].shortname() != "JointModelFreeFlyer")
    throw Error(r.urdf + ": the model has no floating base");
  r.root_link = urdf->getRoot()->name;
  if (r.root == RootJoint::Urdf) r.root_link = urdf->getRoot()->child_links[0]->name;

  addFrames(r, source.frames);
  setBallFeet({});

  r.mass = pinocchio::computeTotalMass(r.model);
  readJoints(r);
  for (const auto& j : r.unbounded_revolute)
    r.warnings.push_back(r.urdf + ": revolute joint '" + j +
                         "' has no position limits (lower = upper): treated as unbounded");
  readCollisionElementLinks(r, *urdf);

  SrdfDocument srdf;
  if (!r.srdf.empty()) {
    srdf = readSrdf(r.srdf);
    reconcileSrdfGroups(srdf, r);  // group <joint>s against <chain>s, shared tips: warnings
    readSrdfChains(r, srdf);
    readPostures(r, srdf);
    for (const auto& d : srdf.disabled) {
      r.srdf_disabled.push_back(
          {{d.link1, d.link2}, "srdf" + (d.reason.empty() ? std::string() : ": " + d.reason)});
      for (const auto* link : {&d.link1, &d.link2})
        if (!isBodyFrame(r.model, *link)) {
          const std::string msg = r.srdf + ":" + std::to_string(d.line) +
                                  ": disable_collisions: '" + *link +
                                  "' is not a link of the URDF " + r.urdf;
          if (!r.lenient_srdf) throw Error(msg);
          r.warnings.push_back(msg + "; pair skipped");
        }
    }
  }
  if (r.chains.empty()) chainsFromTree(r);

  r.model_files.push_back(r.urdf);
  if (!r.srdf.empty()) r.model_files.push_back(r.srdf);
  for (const auto& mesh : meshes) r.model_files.push_back(mesh.path);
}

RobotModel::~RobotModel() = default;
RobotModel::RobotModel(RobotModel&&) noexcept = default;
RobotModel& RobotModel::operator=(RobotModel&&) noexcept = default;

const std::string& RobotModel::name() const { return impl_->name; }
const std::string& RobotModel::urdfPath() const { return impl_->urdf; }
const std::string& RobotModel::srdfPath() const { return impl_->srdf; }
const std::vector<std::string>& RobotModel::packageDirs() const { return impl_->package_dirs; }
RootJoint RobotModel::rootJoint() const { return impl_->root; }
const std::string& RobotModel::rootLink() const { return impl_->root_link; }
const RobotSource& RobotModel::source() const { return impl_->source; }
const std::vector<std::string>& RobotModel::modelFiles() const { return impl_->model_files; }
int RobotModel::nq() const { return impl_->model.nq; }
int RobotModel::nv() const { return impl_->model.nv; }
double RobotModel::mass() const { return impl_->mass; }
const std::vector<std::string>& RobotModel::jointNames() const { return impl_->joint_names; }
const std::vector<int>& RobotModel::jointIdxQ() const { return impl_->idx_q; }
const std::vector<int>& RobotModel::jointNq() const { return impl_->nq_j; }
const std::vector<int>& RobotModel::jointIdxV() const { return impl_->idx_v; }
const std::vector<int>& RobotModel::jointNv() const { return impl_->nv_j; }

int RobotModel::jointIndex(const std::string& joint) const {
  const auto& n = impl_->joint_names;
  const auto it = std::find(n.begin(), n.end(), joint);
  if (it == n.end())
    throw Error("robot '" + impl_->name + "' has no joint '" + joint +
                "' (closest: " + suggestions(joint, n) + ")");
  return static_cast<int>(it - n.begin());
}

const Eigen::VectorXd& RobotModel::lowerPositionLimits() const { return impl_->lower; }
const Eigen::VectorXd& RobotModel::upperPositionLimits() const { return impl_->upper; }
const Eigen::VectorXd& RobotModel::velocityLimits() const { return impl_->vlimit; }
const std::vector<std::string>& RobotModel::unboundedRevoluteJoints() const {
  return impl_->unbounded_revolute;
}

Eigen::VectorXd RobotModel::neutralConfiguration() const {
  return pinocchio::neutral(impl_->model);
}
const std::vector<ReferencePosture>& RobotModel::referencePostures() const {
  return impl_->postures;
}

const Eigen::VectorXd& RobotModel::referencePosture(const std::string& name) const {
  std::vector<std::string> names;
  for (const auto& p : impl_->postures) {
    if (p.name == name) return p.q;
    names.push_back(p.name);
  }
  std::ostringstream msg;
  msg << "robot '" << impl_->name << "' has no reference posture '" << name << "'";
  if (names.empty()) {
    msg << " (its SRDF defines none)";
  } else {
    msg << "; known:";
    for (const auto& n : names) msg << " " << n;
  }
  throw Error(msg.str());
}

Eigen::VectorXd RobotModel::defaultPosture() const {
  return impl_->postures.empty() ? neutralConfiguration() : impl_->postures.front().q;
}

std::string RobotModel::defaultPostureName() const {
  return impl_->postures.empty() ? "neutral" : impl_->postures.front().name;
}

const std::vector<Chain>& RobotModel::chains() const { return impl_->chains; }
bool RobotModel::chainsFromSrdf() const { return impl_->chains_from_srdf; }

bool RobotModel::hasFrame(const std::string& frame) const { return impl_->model.existFrame(frame); }

int RobotModel::frameId(const std::string& frame) const {
  const auto& m = impl_->model;
  if (!m.existFrame(frame)) {
    std::vector<std::string> names;
    for (const auto& f : m.frames) names.push_back(f.name);
    throw Error("robot '" + impl_->name + "' has no frame '" + frame +
                "' (closest: " + suggestions(frame, names) + ")");
  }
  // A link's own frame first: a link and a joint may share a name (ANYmal C's LF_HFE).
  if (m.existFrame(frame, pinocchio::BODY))
    return static_cast<int>(m.getFrameId(frame, pinocchio::BODY));
  return static_cast<int>(m.getFrameId(frame));
}

const std::string& RobotModel::frameName(int frame_id) const {
  return impl_->model.frames.at(static_cast<std::size_t>(frame_id)).name;
}

int RobotModel::numFrames() const { return static_cast<int>(impl_->model.nframes); }

std::string RobotModel::frameLink(int frame_id) const {
  const auto& m = impl_->model;
  std::size_t f = static_cast<std::size_t>(frame_id);
  while (m.frames[f].type != pinocchio::BODY && f != m.frames[f].parentFrame)
    f = m.frames[f].parentFrame;
  return m.frames[f].name;
}

std::string RobotModel::parentLink(int frame_id) const {
  const auto& m = impl_->model;
  const std::size_t start = static_cast<std::size_t>(frame_id);
  std::size_t f = m.frames.at(start).parentFrame;
  while (m.frames[f].type != pinocchio::BODY && f != m.frames[f].parentFrame)
    f = m.frames[f].parentFrame;
  return m.frames[start].type == pinocchio::BODY ? m.frames[f].name : frameLink(frame_id);
}

const std::vector<std::string>& RobotModel::linksWithCollisionElements() const {
  return impl_->collision_element_links;
}
const std::vector<DisabledPair>& RobotModel::srdfDisabledCollisions() const {
  return impl_->srdf_disabled;
}
const std::vector<std::string>& RobotModel::warnings() const { return impl_->warnings; }

const std::vector<BallFoot>& RobotModel::ballFeet() const { return impl_->ball_feet; }

const BallFoot* RobotModel::ballFoot(int frame_id) const {
  const auto& b = impl_->ball_of_frame;
  if (frame_id < 0 || frame_id >= static_cast<int>(b.size()) ||
      b[static_cast<std::size_t>(frame_id)] < 0)
    return nullptr;
  return &impl_->ball_feet[static_cast<std::size_t>(b[static_cast<std::size_t>(frame_id)])];
}

void RobotModel::setBallFeet(std::vector<BallFoot> detected) {
  Impl& r = *impl_;
  for (const auto& [frame, radius] : r.source.ball_feet) {
    if (!r.model.existFrame(frame))
      throw Error(r.urdf + ": ball_feet: '" + frame + "' is not a frame of the model");
    if (!(radius >= 0) || !std::isfinite(radius))
      throw Error(r.urdf + ": ball_feet: '" + frame + "': the radius must be a number >= 0, got " +
                  std::to_string(radius));
    detected.erase(std::remove_if(detected.begin(), detected.end(),
                                  [&](const BallFoot& b) { return b.frame == frame; }),
                   detected.end());
    if (radius > 0) detected.push_back({frame, Eigen::Vector3d::Zero(), radius, "robot mapping"});
  }
  std::sort(detected.begin(), detected.end(), [&](const BallFoot& a, const BallFoot& b) {
    return r.model.getFrameId(a.frame) < r.model.getFrameId(b.frame);
  });
  r.ball_feet = std::move(detected);
  r.ball_of_frame.assign(static_cast<std::size_t>(r.model.nframes), -1);
  for (std::size_t i = 0; i < r.ball_feet.size(); ++i)
    r.ball_of_frame[r.model.getFrameId(r.ball_feet[i].frame)] = static_cast<int>(i);
}

const char* toString(CollisionGeometryKind kind) {
  switch (kind) {
    case CollisionGeometryKind::Primitive:
      return "primitive";
    case CollisionGeometryKind::Hull:
      return "hull";
    case CollisionGeometryKind::Decomposition:
      return "decomposition";
    case CollisionGeometryKind::Mesh:
      return "mesh";
  }
  return "?";
}

CollisionGeometryKind collisionGeometryKindFromString(const std::string& s) {
  if (s == "hull") return CollisionGeometryKind::Hull;
  if (s == "decomposition") return CollisionGeometryKind::Decomposition;
  if (s == "mesh") return CollisionGeometryKind::Mesh;
  throw Error("unknown collision geometry '" + s + "' (expected hull, decomposition or mesh)");
}

}  // namespace nspg
