#include "run/fill_reading.h"

#include "dem/world.h"
#include "repose/repose_protocol.h"
#include "run/step_schedule.h"

namespace repose {

FillReading::FillReading(const RunContext& run)
    : mRun(run), mStep(StepAtTime(run.file.repose->settleTime, run.report.dt)) {}

void FillReading::Start(const RunLoopState* /*resumed*/) { ReadIfDue(mRun.Done()); }

std::int64_t FillReading::NextStep(std::int64_t done) const { return mStep && *mStep > done ? *mStep : cNever; }

bool FillReading::Act(std::int64_t done, bool /*stateWritten*/) {
  ReadIfDue(done);
  return false;
}

void FillReading::ReadIfDue(std::int64_t done) {
  if (!mStep || done != *mStep) return;
  mRun.report.fill = MeasureFillInTube(mRun.world, *mRun.file.repose);
  mStep.reset();
}

}  // namespace repose
