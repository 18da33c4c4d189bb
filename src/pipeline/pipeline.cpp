#include "nspg/pipeline/pipeline.hpp"

#include <filesystem>

#include "nspg/core/error.hpp"
#include "nspg/io/atomic_file.hpp"
#include "nspg/io/result_file.hpp"
#include "nspg/io/trajectory_file.hpp"
#include "nspg/run/problem_run.hpp"
#include "nspg/viewer/viewer_page.hpp"

namespace fs = std::filesystem;

namespace nspg {

struct Pipeline::Impl {
  explicit Impl(LoadedScenario s) : scenario(std::move(s)) {}
  LoadedScenario scenario;
  PipelineOptions options;
  ProgressCallback progress;
  PlanProgressCallback plan_progress;
  TransitionProgress transition_progress;
  const CancellationToken* cancel = nullptr;
  std::optional<RunResult> result;

  /// The transitions of a run or plan checked and repaired; the pipeline's result.
  const RunResult& finish(RunResult r) {
    if (options.transition_repetitions > 0) {
      TransitionRunOptions t;
      t.repetitions = options.transition_repetitions;
      t.jobs = options.run.jobs;
      checkTransitions(scenario, r, t, transition_progress, cancel);
    }
    result = std::move(r);
    return *result;
  }
  void throwIfCancelled() const {
    if (cancel && cancel->cancelled()) throw Cancelled(cancel->signal());
  }
};

Pipeline Pipeline::fromScenario(const std::string& path, const ScenarioReadOptions& read) {
  return Pipeline(loadScenario(path, read));
}

Pipeline Pipeline::fromProblem(const std::string& path) {
  return Pipeline(loadProblemScenario(path));
}

Pipeline::Pipeline(LoadedScenario scenario) : impl_(std::make_unique<Impl>(std::move(scenario))) {}
Pipeline::~Pipeline() = default;
Pipeline::Pipeline(Pipeline&&) noexcept = default;
Pipeline& Pipeline::operator=(Pipeline&&) noexcept = default;

const LoadedScenario& Pipeline::scenario() const { return impl_->scenario; }
PipelineOptions& Pipeline::options() { return impl_->options; }
const PipelineOptions& Pipeline::options() const { return impl_->options; }

std::vector<std::string> Pipeline::warnings() const {
  std::vector<std::string> out = impl_->scenario.robot.warnings();
  out.insert(out.end(), impl_->scenario.warnings.begin(), impl_->scenario.warnings.end());
  return out;
}

bool Pipeline::plans() const { return impl_->scenario.scenario.planner.has_value(); }

NSPGParameters Pipeline::parameters() const {
  return runParameters(impl_->scenario.scenario, impl_->options.run);
}

void Pipeline::setProgress(ProgressCallback progress) { impl_->progress = std::move(progress); }
void Pipeline::setPlanProgress(PlanProgressCallback progress) {
  impl_->plan_progress = std::move(progress);
}
void Pipeline::setTransitionProgress(TransitionProgress progress) {
  impl_->transition_progress = std::move(progress);
}
void Pipeline::setCancel(const CancellationToken* cancel) { impl_->cancel = cancel; }

void Pipeline::validate() const {
  parameters();
  if (plans()) planSpec(impl_->scenario.scenario, impl_->options);
}

const RunResult& Pipeline::generate() {
  Impl& m = *impl_;
  m.result.reset();
  return m.finish(runScenario(m.scenario, m.options.run, m.progress, m.cancel));
}

const RunResult& Pipeline::plan() {
  Impl& m = *impl_;
  m.result.reset();
  return m.finish(planScenario(m.scenario, m.options, m.plan_progress, m.cancel));
}

const RunResult& Pipeline::solve() { return plans() ? plan() : generate(); }

const RunResult& Pipeline::result() const {
  if (!impl_->result) throw Error("pipeline: no result yet (call solve())");
  return *impl_->result;
}

RunTrajectory Pipeline::trajectory(int repetition) const {
  return runTrajectory(impl_->scenario.robot, result(), repetition);
}

PipelineFiles Pipeline::write(const std::string& dir) const {
  const Impl& m = *impl_;
  const RunResult& r = result();
  m.throwIfCancelled();  // a signal after the last call but before the file: nothing written
  const auto absolute = [](const fs::path& p) {
    return fs::absolute(p).lexically_normal().string();
  };
  PipelineFiles files;
  const fs::path out(dir);
  checkWritableFolder(dir);  // made when missing; an error naming it when it can't be
  writeResultFile(r, (out / "result.json").string());
  files.result = absolute(out / "result.json");
  if (r.transition_repetitions > 0) {
    const RunTrajectory t = trajectory(0);
    writeTrajectoryFiles(m.scenario.robot, t, dir);
    files.trajectory_json = absolute(out / "trajectory.json");
    files.trajectory_csv = absolute(out / "trajectory.csv");
    files.trajectory_duration = t.duration();
    for (const auto& piece : t.pieces) files.trajectory_samples += piece.trajectory.times.size();
  }
  if (m.options.write_viewer) {
    try {
      const viewer::ViewerFiles v =
          viewer::writeViewer(r, m.scenario.robot, m.scenario.environment, out);
      for (const auto& mesh : v.missing_meshes)
        files.warnings.push_back("viewer: mesh not found: " + mesh);
      for (const auto& w : v.warnings) files.warnings.push_back("viewer: " + w);
      files.viewer = v.index.string();
      files.viewer_bytes = v.bytes;
    } catch (const std::exception& e) {
      files.warnings.push_back(std::string("the viewer was not written: ") + e.what());
    }
  }
  return files;
}

}  // namespace nspg
