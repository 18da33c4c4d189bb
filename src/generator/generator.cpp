#include "nspg/generator/generator.hpp"

#include "nspg/core/error.hpp"

namespace nspg {

const char* toString(SearchStrategy strategy) {
  switch (strategy) {
    case SearchStrategy::Paper:
      return "paper";
    case SearchStrategy::Directed:
      return "directed";
    case SearchStrategy::Hybrid:
      return "hybrid";
  }
  return "unknown";
}

SearchStrategy searchStrategyFromString(const std::string& name) {
  if (name == "paper") return SearchStrategy::Paper;
  if (name == "directed") return SearchStrategy::Directed;
  if (name == "hybrid") return SearchStrategy::Hybrid;
  throw Error("unknown search strategy '" + name + "' (expected paper, directed or hybrid)");
}

const char* toString(Method method) {
  switch (method) {
    case Method::NSPG:
      return "nspg";
    case Method::ConstrainedIK:
      return "constrained-ik";
  }
  return "unknown";
}

Method methodFromString(const std::string& name) {
  if (name == "nspg") return Method::NSPG;
  if (name == "constrained-ik") return Method::ConstrainedIK;
  throw Error("'" + name + "' is not a method (nspg, constrained-ik)");
}

}  // namespace nspg
