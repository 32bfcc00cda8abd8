#include "run/fill_reading.h"

#include "dem/world.h"
#include "repose/repose_protocol.h"
#include "run/step_schedule.h"

namespace repose {

FillReading::FillReading(const RunContext& run)
    : mRun(run), mStep(StepAtTime(run.file.repose->settleTime, run.report.dt)) {}

namespace {

enum : std::uint32_t { cMassRead = 1, cHeightRead = 2, cDensityRead = 4 };

}  // namespace

void FillReading::Start(const RunLoopState* resumed) {
  if (resumed && resumed->fillRead != 0) {
    FillMeasure& fill = mRun.report.fill;
    if (resumed->fillRead & cMassRead) fill.massKg = resumed->fillMassKg;
    if (resumed->fillRead & cHeightRead) fill.heightM = resumed->fillHeightM;
    if (resumed->fillRead & cDensityRead) fill.bulkDensity = resumed->fillBulkDensity;
    mStep.reset();
  }
  ReadIfDue(mRun.Done());
}

void FillReading::Save(RunLoopState& out) {
  const FillMeasure& fill = mRun.report.fill;
  out.fillRead = (fill.massKg ? cMassRead : 0u) | (fill.heightM ? cHeightRead : 0u) | (fill.bulkDensity ? cDensityRead : 0u);
  out.fillMassKg = fill.massKg.value_or(0.0);
  out.fillHeightM = fill.heightM.value_or(0.0);
  out.fillBulkDensity = fill.bulkDensity.value_or(0.0);
}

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
