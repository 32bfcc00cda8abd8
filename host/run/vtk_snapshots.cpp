#include "run/vtk_snapshots.h"

#include <algorithm>

#include "dem/world.h"
#include "run/step_schedule.h"

namespace repose {

VtkSnapshots::VtkSnapshots(const RunContext& run, std::vector<std::int64_t> steps, const dem::SceneDesc& scene)
    : mRun(run), mSteps(std::move(steps)), mSeries(run.dir, scene) {}

void VtkSnapshots::Start(const RunLoopState* resumed) {
  mRun.report.files.push_back("run.pvd");
  const std::int64_t done = mRun.Done();
  if (resumed) {
    // The snapshots up to the checkpoint were written by the run this one continues.
    for (; mNext < mSteps.size() && mSteps[mNext] <= done; ++mNext)
      mSeries.Adopt(static_cast<int>(mNext), static_cast<double>(mRun.firstStep + mSteps[mNext]) * mRun.report.dt);
  }
  WriteDue(done);
}

std::int64_t VtkSnapshots::NextStep(std::int64_t /*done*/) const {
  return mNext < mSteps.size() ? mSteps[mNext] : cNever;
}

bool VtkSnapshots::WritesStateAt(std::int64_t done) const { return mNext < mSteps.size() && done >= mSteps[mNext]; }

bool VtkSnapshots::Act(std::int64_t done, bool /*stateWritten*/) {
  WriteDue(done);
  return false;
}

void VtkSnapshots::WriteDue(std::int64_t done) {
  for (; mNext < mSteps.size() && done >= mSteps[mNext]; ++mNext) {
    for (std::string& name : mSeries.Write(static_cast<int>(mNext), mRun.world))
      mRun.report.files.push_back(std::move(name));
  }
}

std::vector<std::int64_t> SnapshotSteps(const OutputSettings& output, double duration, double dt) {
  std::vector<std::int64_t> steps;
  for (const double t : output.vtkTimes) steps.push_back(StepAtTime(t, dt));
  if (output.vtkInterval) {
    for (std::int64_t k = 0; static_cast<double>(k) * *output.vtkInterval <= duration * (1.0 + 1e-12); ++k)
      steps.push_back(StepAtTime(static_cast<double>(k) * *output.vtkInterval, dt));
  }
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  return steps;
}

}  // namespace repose
