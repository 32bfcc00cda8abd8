#include "run/trace_rows.h"

#include "dem/world.h"
#include "run/watchdog.h"

namespace repose {

TraceRows::TraceRows(const RunContext& run, double interval) : mRun(run), mSchedule(interval, run.report.dt) {}

void TraceRows::Start(const RunLoopState* resumed) {
  mRun.report.files.push_back("trace.csv");
  if (resumed) {
    mTrace.emplace(mRun.dir / "trace.csv", resumed->traceBytes);
    mLastTraced = resumed->lastTraced;
    mSchedule.Advance(mRun.Done());
  } else {
    mTrace.emplace(mRun.dir / "trace.csv");
    Write();  // t = 0
  }
}

std::int64_t TraceRows::NextStep(std::int64_t /*done*/) const { return mSchedule.Next(); }

bool TraceRows::WritesStateAt(std::int64_t done) const { return done == mSchedule.Next(); }

bool TraceRows::Act(std::int64_t done, bool /*stateWritten*/) {
  if (done != mSchedule.Next()) return false;
  Write();
  mSchedule.Advance(done);
  return false;
}

void TraceRows::Save(RunLoopState& out) {
  out.traceBytes = mTrace->FlushedBytes();
  out.lastTraced = mLastTraced;
}

void TraceRows::Finish() {
  // The last state is always traced: the end of the run, the moment of a failure or of Ctrl-C;
  // unless it is not finite (trace.csv holds numbers only).
  if (mLastTraced != mRun.world.StepCount() && Watchdog::StateFinite(mRun.world)) Write();
  mTrace.reset();  // closes and flushes trace.csv before result.json says the run is done
}

void TraceRows::Write() {
  mTrace->Write(mRun.world);
  mLastTraced = mRun.world.StepCount();
}

}  // namespace repose
