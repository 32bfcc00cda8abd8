#include "batch/batch_runner.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <functional>
#include <sstream>

#include "batch/launcher_choice.h"
#include "common/exit_codes.h"
#include "common/files.h"
#include "common/input_error.h"
#include "common/text_format.h"

namespace repose {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* Plural(std::size_t n, const char* one, const char* many) { return n == 1 ? one : many; }

/// The last non-empty line of a case's log: usually "repose: run failed: ..." or an error.
std::string LastLogLine(const fs::path& log) {
  std::istringstream lines(ReadWholeFile(log));
  std::string line, last;
  while (std::getline(lines, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

/// The events of one Run: what ended, how, and the files after each.
class RunEvents final : public LaunchEvents {
 public:
  RunEvents(const std::vector<BatchCase>& plan, BatchState& state, BatchReport& report, BatchOutcome& outcome,
            std::FILE* progress, std::size_t toRun, std::size_t slots, bool failedRunsCount,
            std::function<void()> write)
      : mPlan(plan), mState(state), mReport(report), mOutcome(outcome), mProgress(progress), mLeft(toRun),
        mSlots(slots), mFailedRunsCount(failedRunsCount), mWrite(std::move(write)) {}

  void OnCaseNotStarted(std::size_t index, const std::string& why) override {
    --mLeft;
    mState.failures[index] = "could not start: " + why;
    ++mOutcome.failedNow;
    SayLine(mProgress, mPlan[index].label + ": FAILED, " + mState.failures[index]);
    mWrite();
  }

  void OnCaseEnded(std::size_t index, const ChildExit& exit, double seconds, bool stopping) override {
    --mLeft;
    const BatchCase& c = mPlan[index];
    std::string why;
    std::optional<CaseResult>& result = mState.results[index];
    // A run whose physics failed exits 3, one its setup checks refused exits 2 (as for bad input);
    // both write their result.json, and count as results when the command says so.
    const bool exitOk = exit.exited && (exit.code == cExitOk ||
                                        (mFailedRunsCount && (exit.code == cExitRunFailed || exit.code == cExitBadInput)));
    result = exitOk ? ReadCaseResult(c, mFailedRunsCount, why) : std::nullopt;
    if (result) {
      ++mOutcome.finishedNow;
      mSeconds += seconds;
      // Built by appending: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string temporaries.
      std::string line(1, '[');
      line += std::to_string(mState.Done()) + "/" + std::to_string(mPlan.size()) + "] " + c.label + ": " +
              mReport.Describe(*result) + ", " + FormatDuration(seconds) + "; " + std::to_string(mLeft) + " " +
              Plural(mLeft, "case", "cases") + " left";
      if (mLeft > 0 && !stopping) {
        // Cases of one batch take about the same time; spread the rest over the slots.
        const double perCase = mSeconds / static_cast<double>(mOutcome.finishedNow);
        const double slots = static_cast<double>(std::min(mSlots, mLeft));
        line += ", about " + FormatDuration(perCase * static_cast<double>(mLeft) / slots) + " to go";
      }
      SayLine(mProgress, line);
      mWrite();
      return;
    }
    // While stopping, a case that answered the signal (exit 130) or died of it was stopped, not failed.
    if (stopping && (!exit.exited || exit.code >= cExitSignalBase)) {
      SayLine(mProgress, c.label + ": stopped (" + exit.Describe() + "); it runs again when the batch resumes");
      mWrite();
      return;
    }
    ++mOutcome.failedNow;
    const fs::path log = c.dir / "log.txt";
    const std::string lastLine = LastLogLine(log);
    const std::string how = exit.Describe() + (exit.exited && exit.code == cExitOk ? ", but " + why : "");
    mState.failures[index] = "failed (" + how + "), log " + log.string() + (lastLine.empty() ? "" : ": " + lastLine);
    SayLine(mProgress,
            c.label + ": FAILED (" + how + "); see " + log.string() + (lastLine.empty() ? "" : "\n    " + lastLine));
    mWrite();
  }

 private:
  const std::vector<BatchCase>& mPlan;
  BatchState& mState;
  BatchReport& mReport;
  BatchOutcome& mOutcome;
  std::FILE* mProgress;
  std::size_t mLeft;
  std::size_t mSlots;
  bool mFailedRunsCount;
  std::function<void()> mWrite;
  double mSeconds = 0.0;  ///< wall time of the cases finished now (unit: s)
};

}  // namespace

/// An exclusive lock on DIR: two batches in one directory would run the same cases twice and
/// overwrite each other's files.
class BatchRunner::Lock {
 public:
  explicit Lock(const fs::path& dir) {
    const fs::path path = dir / ".batch.lock";
    mFd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (mFd < 0) throw InputError(path.string() + ": cannot open (" + std::strerror(errno) + ")");
    if (flock(mFd, LOCK_EX | LOCK_NB) != 0) {
      close(mFd);
      throw InputError(dir.string() + ": another batch command is running in this directory");
    }
  }
  ~Lock() { close(mFd); }
  Lock(const Lock&) = delete;
  Lock& operator=(const Lock&) = delete;

 private:
  int mFd = -1;
};

std::size_t BatchState::Done() const {
  return static_cast<std::size_t>(std::count_if(results.begin(), results.end(), [](const auto& r) { return r.has_value(); }));
}

double BatchState::CpuSecondsMade() const {
  double s = 0.0;
  for (const std::optional<CaseResult>& r : results)
    if (r && !r->reusedFrom) s += r->cpuSeconds.value_or(0.0);
  return s;
}

std::vector<std::string> BatchState::Unfinished() const {
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (!results[i]) lines.push_back((*plan)[i].label + ": " + (failures[i].empty() ? "not run yet" : failures[i]));
  }
  return lines;
}

std::string BatchReport::Describe(const CaseResult& r) const {
  if (r.failed) return std::string(r.refused ? "refused at setup (" : "run failed (") + r.failure + ")";
  return "alpha " + FormatG(r.alphaDeg, 5) + " deg (x " + FormatG(r.alphaXDeg, 5) + ", z " + FormatG(r.alphaZDeg, 5) + ")";
}

BatchRunner::BatchRunner(fs::path outDir, Launcher& launcher, std::string noun, std::FILE* progress, bool failedRunsCount)
    : mOutDir(std::move(outDir)), mLauncher(launcher), mNoun(std::move(noun)), mProgress(progress),
      mFailedRunsCount(failedRunsCount) {
  OpenOutDir();
}

BatchRunner::BatchRunner(const BatchOptions& options, std::string noun, bool failedRunsCount)
    : mOutDir(options.outDir),
      mOwnedLauncher(MakeLauncher(options.launcher, options.jobs, options.program, options.outDir, noun, options.progress)),
      mLauncher(*mOwnedLauncher), mNoun(std::move(noun)), mProgress(options.progress), mFailedRunsCount(failedRunsCount) {
  OpenOutDir();
  ReuseFrom(options.reuse);
}

void BatchRunner::OpenOutDir() {
  std::error_code error;
  fs::create_directories(mOutDir / "cases", error);
  if (error) throw InputError((mOutDir / "cases").string() + ": cannot create (" + error.message() + ")");
  mLock = std::make_unique<Lock>(mOutDir);
}

BatchRunner::~BatchRunner() = default;

void BatchRunner::ReuseFrom(const std::vector<std::string>& dirs) {
  mReuseDirs.assign(dirs.begin(), dirs.end());
  const FinishedRuns finished(mReuseDirs);
  if (!dirs.empty()) {
    SayLine(mProgress, mNoun + ": " + std::to_string(finished.Size()) + " finished " + Plural(finished.Size(), "run", "runs") +
                           " to reuse under --reuse");
  }
}

BatchOutcome BatchRunner::Run(const std::vector<BatchCase>& plan, const std::string& what, BatchReport& report,
                              BatchState& state) {
  const Clock::time_point start = Clock::now();
  state.plan = &plan;
  state.results.assign(plan.size(), std::nullopt);
  state.failures.assign(plan.size(), std::string());
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    std::string why;
    state.results[i] = ReadCaseResult(plan[i], mFailedRunsCount, why);
    if (state.results[i] && ReadWholeFile(plan[i].dir / "scene.toml") != plan[i].effectiveToml) {
      throw InputError(plan[i].dir.string() + ": holds a completed run of another scene (its scene.toml differs "
                       "from this " + mNoun + "'s); use another --out, or delete that directory to run the case again");
    }
    if (!state.results[i]) queue.push_back(i);
  }
  // A queued case whose scene a finished run has (its own batch's included) takes that run: the
  // same scene and seed give the same bits (finished_runs.h).
  FinishedRuns own(mReuseDirs);
  own.Add(mOutDir / "cases");
  std::size_t reused = 0;
  std::vector<std::size_t> toRun;
  for (const std::size_t i : queue) {
    const std::optional<fs::path> from = own.Find(plan[i].effectiveToml);
    std::string why;
    if (from && fs::absolute(*from).lexically_normal() != fs::absolute(plan[i].dir).lexically_normal()) {
      AdoptFinishedRun(*from, plan[i].dir);
      state.results[i] = ReadCaseResult(plan[i], mFailedRunsCount, why);
    }
    if (state.results[i]) ++reused;
    else toRun.push_back(i);
  }
  queue = std::move(toRun);
  const std::size_t done = plan.size() - queue.size();
  const std::size_t atOnce = std::min(mLauncher.Slots(), std::max<std::size_t>(queue.size(), 1));
  SayLine(mProgress, mNoun + ": " + std::to_string(plan.size()) + " " + Plural(plan.size(), "case", "cases") + " (" +
                         what + ") in " + mOutDir.string() + ": " + std::to_string(done) + " " +
                         Plural(done, "case", "cases") + " done, " + std::to_string(queue.size()) + " to run, " +
                         std::to_string(atOnce) + " at once");
  if (reused > 0) {
    SayLine(mProgress, mNoun + ": " + std::to_string(reused) + " " + Plural(reused, "case", "cases") +
                           " taken from finished runs of the same scene (the same bits; see their reused_from.txt)");
  }

  BatchOutcome outcome;
  const auto write = [&] {
    state.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    try {
      report.Write(state);
    } catch (const InputError& e) {
      // A failed write is a warning: the results are safe in cases/, and the next write may succeed.
      std::fprintf(stderr, "repose: warning: %s\n", e.what());
      outcome.writeFailed = true;
    }
  };
  write();
  // A case stopped part way (a Ctrl-C, a SIGTERM, a Slurm time limit) continues from its checkpoint
  // when that belongs to the case's scene, instead of starting again.
  std::vector<BatchCase> launched = plan;
  std::size_t resumable = 0;
  for (const std::size_t i : queue) {
    BatchCase& c = launched[i];
    if (!fs::exists(c.dir / "checkpoint.bin") || ReadWholeFile(c.dir / "scene.toml") != c.effectiveToml) continue;
    c.args = {"run", "--resume", c.dir.string(), "--no-progress"};
    ++resumable;
  }
  if (resumable > 0) {
    SayLine(mProgress, mNoun + ": " + (resumable == 1 ? std::string("1 case continues from its checkpoint")
                                                      : std::to_string(resumable) + " cases continue from their checkpoints"));
  }
  RunEvents events(plan, state, report, outcome, mProgress, queue.size(), mLauncher.Slots(), mFailedRunsCount, write);
  outcome.stopSignal = queue.empty() ? 0 : mLauncher.Run(launched, queue, events);
  write();
  return outcome;
}

std::string BatchRunner::DoneLine(const BatchOutcome& outcome, const BatchState& state) const {
  const std::size_t planned = state.results.size();
  return mNoun + ": " + std::to_string(state.Done()) + " of " + std::to_string(planned) + " " +
         Plural(planned, "case", "cases") + " done (" + std::to_string(outcome.finishedNow) + " run now), " +
         std::to_string(outcome.failedNow) + " failed, in " + FormatDuration(state.seconds);
}

int BatchRunner::Finish(const BatchOutcome& outcome, const BatchState& state) const {
  if (outcome.stopSignal != 0) {
    const std::size_t notDone = state.results.size() - state.Done();
    SayLine(mProgress, mNoun + ": stopped; " + std::to_string(notDone) + " " + Plural(notDone, "case", "cases") +
                           " not done: rerun the same command to continue");
    return ExitCodeOfSignal(outcome.stopSignal);
  }
  if (outcome.failedNow > 0) {
    std::fprintf(stderr, "repose: %zu of %zu %s cases failed; see the lines above and their log.txt\n", outcome.failedNow,
                 state.results.size(), mNoun.c_str());
    return cExitRunFailed;
  }
  return outcome.writeFailed ? cExitRunFailed : cExitOk;
}

}  // namespace repose
