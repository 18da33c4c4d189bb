#pragma once
// The options that override a search's numbers (--seed, --timeout, --max-iterations), taken
// as text and parsed with the input files' rules (core/input_limits.hpp), so that a value the
// files refuse is refused here too, with the option named.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "nspg/core/input_limits.hpp"
#include "nspg/generator/posture_generator.hpp"

namespace nspg::cli {

struct SearchOptions {
  std::string seed, timeout, max_iterations, strategy, chains;

  void add(CLI::App* cmd, const std::string& seed_help) {
    cmd->add_option("--seed", seed, seed_help + " (an integer in [0, 2^64 - 1])");
    cmd->add_option("--strategy", strategy,
                    "search strategy: paper or directed (overrides the file)")
        ->check(CLI::IsMember({"paper", "directed"}));
    cmd->add_option("--chains", chains,
                    "the chains a collision moves: tip_to_base (the paper's) or srdf (overrides "
                    "the file)")
        ->check(CLI::IsMember({"tip_to_base", "srdf"}));
    cmd->add_option("--timeout", timeout, "timeout T in seconds (0: none)");
    cmd->add_option("--max-iterations", max_iterations, "iteration budget per call (-1: none)");
  }

  std::optional<std::uint64_t> seedValue() const {
    if (seed.empty()) return std::nullopt;
    return limits::parseUnsigned(seed, std::numeric_limits<std::uint64_t>::max(), "--seed");
  }
  std::optional<SearchStrategy> strategyValue() const {
    if (strategy.empty()) return std::nullopt;
    return searchStrategyFromString(strategy);
  }
  std::optional<ChainReading> chainsValue() const {
    if (chains.empty()) return std::nullopt;
    return chainReadingFromString(chains);
  }
  std::optional<double> timeoutValue() const {
    if (timeout.empty()) return std::nullopt;
    return limits::checkTimeout(limits::parseNumber(timeout, "--timeout"), "--timeout");
  }
  std::optional<long> maxIterationsValue() const {
    if (max_iterations.empty()) return std::nullopt;
    return limits::checkIterationBudget(
        limits::parseInteger(max_iterations, std::numeric_limits<long>::min(),
                             std::numeric_limits<long>::max(), "--max-iterations"),
        "--max-iterations");
  }
};

/// A positive int option's text, e.g. --repetitions.
inline std::optional<int> positiveInt(const std::string& text, const std::string& what) {
  if (text.empty()) return std::nullopt;
  return static_cast<int>(limits::parseInteger(text, 1, std::numeric_limits<int>::max(), what));
}

}  // namespace nspg::cli
