#include "nspg/generator/make_generator.hpp"

namespace nspg {

std::unique_ptr<Generator> makeGenerator(Method method, const Robot& robot,
                                         const Environment* environment,
                                         const NSPGParameters& parameters,
                                         const ConstrainedIKOptions& constrained_ik) {
  if (method == Method::ConstrainedIK)
    return std::make_unique<ConstrainedIKGenerator>(robot, environment, parameters, constrained_ik);
  return std::make_unique<PostureGenerator>(robot, environment, parameters);
}

}  // namespace nspg
