#include "nspg/trajectory/contact_projection.hpp"

namespace nspg {
namespace {

IKOptions projectionOptions(const ContactProjectionOptions& o) {
  IKOptions ik;
  ik.max_iterations = o.max_iterations;
  ik.eps_position = o.eps_position;
  ik.eps_orientation = o.eps_orientation;
  ik.settle_postural = false;  // the sample is the reference: only the contacts need meeting
  return ik;
}

}  // namespace

ContactProjection::ContactProjection(const RobotModel& robot,
                                     const ContactProjectionOptions& options)
    : ik_(robot, projectionOptions(options)) {}

ContactProjection::~ContactProjection() = default;

const IKResult& ContactProjection::project(const Stance& stance, const Eigen::VectorXd& q) {
  return ik_.solve(stance, q, q);
}

double ContactProjection::drift(const Stance& stance, const Eigen::VectorXd& q) {
  return ik_.evaluate(stance, q).worst_position;
}

}  // namespace nspg
