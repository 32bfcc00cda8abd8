#pragma once
/// The repose test's front spread (repose/front_spread.h) as an observer of the run loop. When: at
/// the lift's start (settle_time) and every interval after it, the interval 0.05 s, or longer
/// when the lift's time would take more samples than a checkpoint holds (cFrontSamples less one,
/// which the end takes). What: the front radius R_f at each, and at the run's end R_f again and
/// the half time (report.front). Saved in a checkpoint: the samples so far.

#include <cstdint>
#include <vector>

#include "repose/front_spread.h"
#include "run/run_observer.h"

namespace repose {

class FrontReading final : public RunObserver {
 public:
  /// `run.file` must have a [repose] section.
  explicit FrontReading(const RunContext& run);

  void Start(const RunLoopState* resumed) override;
  std::int64_t NextStep(std::int64_t done) const override;
  bool Act(std::int64_t done, bool stateWritten) override;
  void Save(RunLoopState& out) override;
  void Finish() override;

 private:
  /// The step of sample k; cNever past the run's planned end.
  std::int64_t SampleStep(std::size_t k) const;
  void SampleIfDue(std::int64_t done);
  void Sample(std::int64_t done);

  const RunContext& mRun;
  double mLiftStart = 0.0;  ///< (unit: s)
  double mInterval = 0.0;   ///< (unit: s)
  std::vector<FrontSample> mSamples;
};

}  // namespace repose
