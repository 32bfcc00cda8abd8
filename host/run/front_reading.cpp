#include "run/front_reading.h"

#include <algorithm>

#include "dem/world.h"
#include "repose/repose_protocol.h"
#include "run/step_schedule.h"

namespace repose {

namespace {

constexpr double cFrontInterval = 0.05;  ///< (unit: s): a tenth of the front's time scale here (0.3-0.6 s)

}  // namespace

FrontReading::FrontReading(const RunContext& run) : mRun(run), mLiftStart(run.file.repose->settleTime) {
  const double lift = std::max(0.0, run.file.run.duration - mLiftStart);
  mInterval = std::max(cFrontInterval, lift / static_cast<double>(cFrontSamples - 2));
  mSamples.reserve(cFrontSamples);
}

std::int64_t FrontReading::SampleStep(std::size_t k) const {
  const std::int64_t step = StepAtTime(mLiftStart + static_cast<double>(k) * mInterval, mRun.report.dt);
  return k + 1 < static_cast<std::size_t>(cFrontSamples) && step <= mRun.report.plannedSteps ? step : cNever;
}

void FrontReading::Start(const RunLoopState* resumed) {
  if (resumed) {
    mSamples.clear();
    for (std::int32_t k = 0; k < std::min(resumed->frontCount, cFrontSamples); ++k)
      mSamples.push_back({resumed->frontTimeS[k], resumed->frontRadiusM[k]});
  }
  SampleIfDue(mRun.Done());
}

std::int64_t FrontReading::NextStep(std::int64_t done) const {
  const std::int64_t next = SampleStep(mSamples.size());
  return next > done ? next : cNever;
}

bool FrontReading::Act(std::int64_t done, bool /*stateWritten*/) {
  SampleIfDue(done);
  return false;
}

void FrontReading::SampleIfDue(std::int64_t done) {
  if (SampleStep(mSamples.size()) == done) Sample(done);
}

void FrontReading::Sample(std::int64_t done) {
  const double since = static_cast<double>(done) * mRun.report.dt - mLiftStart;
  mSamples.push_back({since, MeasureFrontRadius(mRun.world)});
}

void FrontReading::Save(RunLoopState& out) {
  out.frontCount = static_cast<std::int32_t>(mSamples.size());
  for (std::size_t k = 0; k < mSamples.size(); ++k) {
    out.frontTimeS[k] = mSamples[k].timeS;
    out.frontRadiusM[k] = mSamples[k].radiusM;
  }
}

void FrontReading::Finish() {
  const std::int64_t done = mRun.Done();
  // The end is a sample of its own unless the last one was taken there (or the lift never began);
  // every sample before the end's was taken at its scheduled step.
  if (!mSamples.empty() && done > SampleStep(mSamples.size() - 1)) Sample(done);
  FrontMeasure& front = mRun.report.front;
  for (const FrontSample& s : mSamples) front.timeS.push_back(s.timeS), front.radiusM.push_back(s.radiusM);
  front.halfTimeS = SpreadHalfTime(mSamples);
}

}  // namespace repose
