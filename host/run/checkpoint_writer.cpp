#include "run/checkpoint_writer.h"

#include <filesystem>

namespace repose {

CheckpointWriter::CheckpointWriter(const RunContext& run, Checkpoint& checkpoint,
                                   std::function<RunLoopState()> loopState)
    : mRun(run), mLoopState(std::move(loopState)), mCheckpoint(checkpoint) {
  if (run.file.output.checkpointInterval) mSchedule.emplace(*run.file.output.checkpointInterval, run.report.dt);
}

void CheckpointWriter::Start(const RunLoopState* /*resumed*/) {
  if (mSchedule) mSchedule->Advance(mRun.Done());
  mLastWrite = std::chrono::steady_clock::now();
}

std::int64_t CheckpointWriter::NextStep(std::int64_t /*done*/) const { return mSchedule ? mSchedule->Next() : cNever; }

bool CheckpointWriter::Act(std::int64_t done, bool /*stateWritten*/) {
  const bool due = mSchedule && done == mSchedule->Next();
  if (due) mSchedule->Advance(done);
  const std::optional<double>& wallInterval = mRun.file.output.checkpointWallInterval;
  const bool wallDue =
      wallInterval && std::chrono::duration<double>(std::chrono::steady_clock::now() - mLastWrite).count() >= *wallInterval;
  if (done < mRun.report.plannedSteps && (due || wallDue)) Write();
  return false;
}

void CheckpointWriter::Interrupted() { Write(); }

void CheckpointWriter::Finish() {
  // Only a stopped run can be continued; a finished or failed one leaves no checkpoint behind.
  if (mRun.report.end != ERunEnd::Interrupted) {
    std::error_code ignored;
    std::filesystem::remove(mRun.dir / "checkpoint.bin", ignored);
  } else {
    mRun.report.files.push_back("checkpoint.bin");
  }
  mRun.report.checkpointBytes = mCheckpoint.Bytes();
}

void CheckpointWriter::Write() {
  mCheckpoint.Write(mRun.dir, mRun.world, mLoopState());
  ++mRun.report.checkpointsWritten;
  mRun.report.checkpointSeconds += mCheckpoint.LastWriteSeconds();
  mLastWrite = std::chrono::steady_clock::now();
}

}  // namespace repose
