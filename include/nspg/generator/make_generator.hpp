#pragma once
/// \file make_generator.hpp
/// A Generator by Method: the NSPG or the constrained-IK baseline, with its options.

#include <memory>

#include "nspg/generator/constrained_ik_generator.hpp"
#include "nspg/generator/posture_generator.hpp"

namespace nspg {

/// `environment` may be null; robot and environment must outlive the generator.
/// `constrained_ik` is read by Method::ConstrainedIK only.
std::unique_ptr<Generator> makeGenerator(Method method, const Robot& robot,
                                         const Environment* environment,
                                         const NSPGParameters& parameters,
                                         const ConstrainedIKOptions& constrained_ik = {});

}  // namespace nspg
