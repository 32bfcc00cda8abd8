#pragma once
/// output.vtk_times and output.vtk_interval as an observer of the run loop. When: at the first
/// step at or after each requested time and each multiple of the interval (within the duration).
/// What: a ParaView snapshot and run.pvd (report/vtk_series.h). Nothing is saved in a checkpoint:
/// a resumed run lists the snapshots up to its step again, as the run it continues wrote them.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "report/vtk_series.h"
#include "run/run_observer.h"

namespace repose {

class VtkSnapshots final : public RunObserver {
 public:
  /// `steps`: the snapshots' steps, ascending and distinct (SnapshotSteps); `scene`: the world's.
  VtkSnapshots(const RunContext& run, std::vector<std::int64_t> steps, const dem::SceneDesc& scene);

  void Start(const RunLoopState* resumed) override;
  std::int64_t NextStep(std::int64_t done) const override;
  bool WritesStateAt(std::int64_t done) const override;
  bool Act(std::int64_t done, bool stateWritten) override;

 private:
  /// Writes every snapshot due by step `done`.
  void WriteDue(std::int64_t done);

  const RunContext& mRun;
  std::vector<std::int64_t> mSteps;
  std::size_t mNext = 0;  ///< index of the next snapshot
  VtkSeries mSeries;
};

/// The steps of the snapshots that `output` asks for in a run of `duration` with step `dt`: at or
/// after each requested time and each multiple of the interval, ascending, each once.
std::vector<std::int64_t> SnapshotSteps(const OutputSettings& output, double duration, double dt);

}  // namespace repose
