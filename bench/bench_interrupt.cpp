// How promptly the command line serves Ctrl-C and SIGTERM: `nspg run` and `nspg generate` of a
// search that only a signal ends (no timeout, no budget), the signal sent once the search has
// begun; the time from the signal to the process's exit, over repetitions. The tests
// (test_hostile_cli) keep the property with a bound load can't break; the figure is here.
//
//   build/bench/bench_interrupt [--repetitions N]      (docs/benchmarks.md)

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

const char* const kStance =
    R"(  - {frame: contact_1, type: point, position: [3.0, 0.366, 0.0], friction: 0.7}
  - {frame: contact_2, type: point, position: [0.467, -0.354, 0.0], friction: 0.7}
  - {frame: contact_3, type: point, position: [-0.5, 0.35, 0.0], friction: 0.7}
  - {frame: contact_4, type: point, position: [-0.5, -0.35, 0.0], friction: 0.7}
)";

/// Starts `args` with its output in `log`, waits for its "Ctrl-C stops it" line and 0.3 s more,
/// sends `sig` and returns the seconds from the signal to the exit (negative on failure).
double latency(const std::vector<std::string>& args, const fs::path& log, int sig) {
  fs::remove(log);  // not the last run's line
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  for (int i = 0; i < 6000; ++i) {
    std::ifstream in(log);
    if (!in) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    if (text.find("Ctrl-C stops it") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto t0 = Clock::now();
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  // Ended by its handler (exit status 128 + signal) or by the signal's default action.
  if ((WIFEXITED(status) && WEXITSTATUS(status) == 128 + sig) ||
      (WIFSIGNALED(status) && WTERMSIG(status) == sig))
    return s;
  std::cerr << "exit status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1) << ", signal "
            << (WIFSIGNALED(status) ? WTERMSIG(status) : 0) << "\n";
  return -1;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  int repetitions = 10;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--repetitions") == 0 && i + 1 < argc)
      repetitions = std::max(1, std::atoi(argv[++i]));
  const std::string cli = std::string(NSPG_BINARY_DIR) + "/nspg";
  const fs::path tmp =
      fs::temp_directory_path() / ("nspg-bench-interrupt-" + std::to_string(getpid()));
  fs::create_directories(tmp);
  std::string nested = kStance;  // one stance of the list: "  - - {...}\n    - {...}"
  for (size_t at = 0; (at = nested.find("  - ", at)) != std::string::npos; at += 6)
    nested.replace(at, 4, "    - ");
  nested.replace(0, 6, "  - - ");
  std::ofstream(tmp / "endless_run.yaml")
      << "robot: centauro\nstart: homing_balanced\nstances:\n"
      << nested << "parameters: {timeout: 0, max_iterations: -1}\n";
  std::ofstream(tmp / "endless_problem.yaml")
      << "robot: centauro\nq: homing_balanced\nstance:\n"
      << kStance << "parameters: {timeout: 0, max_iterations: -1}\n";
  struct Case {
    const char* name;
    std::vector<std::string> args;
    int sig;
  };
  const std::vector<Case> cases{
      {"nspg run, SIGINT",
       {cli, "run", (tmp / "endless_run.yaml").string(), "--out", (tmp / "out").string()},
       SIGINT},
      {"nspg generate, SIGTERM",
       {cli, "generate", (tmp / "endless_problem.yaml").string()},
       SIGTERM},
  };
  std::cout << "| command, signal | repetitions | median (ms) | max (ms) |\n|---|---|---|---|\n";
  int status = 0;
  for (const auto& c : cases) {
    std::vector<double> t;
    for (int r = 0; r < repetitions; ++r) {
      const double s = latency(c.args, tmp / "log", c.sig);
      if (s < 0) {
        std::cerr << c.name << ": the process did not end with the signal's status; its log:\n"
                  << std::ifstream(tmp / "log").rdbuf() << "\n";
        status = 1;
        break;
      }
      t.push_back(1e3 * s);
    }
    if (t.empty()) continue;
    std::printf("| %s | %zu | %.1f | %.1f |\n", c.name, t.size(), median(t),
                *std::max_element(t.begin(), t.end()));
  }
  fs::remove_all(tmp);
  return status;
}
