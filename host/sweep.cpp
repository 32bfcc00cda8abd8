// The sweep's scheduler and its resume rule (the cases themselves are planned in sweep_plan.cpp).
//
// Resume: a case is done when DIR/cases/<case>/result.json says "completed" and the scene.toml
// beside it is the scene this sweep would run; a completed case with another scene is an error
// rather than a silent mix of two settings in one table. A run removes its old result.json
// before it starts, so a case that died leaves nothing that passes for done.
// Scheduling: at most `jobs` children, polled every cPollSeconds; a stop signal is forwarded to
// every running case, which then writes an "interrupted" result and exits, and the sweep waits for
// them all before it writes its files and exits, so it never loses a case that did finish.

#include "sweep.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <optional>
#include <sstream>

#include "input_error.h"
#include "sweep_outputs.h"
#include "sweep_plan.h"
#include "sweep_process.h"
#include "sweep_report.h"
#include "sweep_text.h"

namespace repose {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double cPollSeconds = 0.05;  ///< how often the sweep looks at its children (unit: s)

struct Running {
  std::size_t index = 0;  ///< into the plan
  pid_t pid = 0;
  Clock::time_point start;
};

double SecondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// Each line goes out at once, even into a pipe or a log: they are the sweep's progress.
void Say(std::FILE* out, const std::string& line) {
  std::fputs(line.c_str(), out);
  std::fputc('\n', out);
  std::fflush(out);
}

/// The last non-empty line of a case's log: usually "repose: run failed: ..." or an error.
std::string LastLogLine(const fs::path& log) {
  std::istringstream lines(ReadWholeFile(log));
  std::string line, last;
  while (std::getline(lines, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

/// An exclusive lock on DIR for the sweep's lifetime: two sweeps in one directory would run the
/// same cases twice and overwrite each other's files.
class DirLock {
 public:
  explicit DirLock(const fs::path& dir) {
    const fs::path path = dir / ".sweep.lock";
    mFd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (mFd < 0) throw InputError(path.string() + ": cannot open (" + std::strerror(errno) + ")");
    if (flock(mFd, LOCK_EX | LOCK_NB) != 0) {
      close(mFd);
      throw InputError(dir.string() + ": another sweep is running in this directory");
    }
  }
  ~DirLock() { close(mFd); }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int mFd = -1;
};

const char* Plural(std::size_t n, const char* one, const char* many) { return n == 1 ? one : many; }

/// One invocation of the sweep: the plan, what is done, what runs, and the loop that drives it.
class SweepRun {
 public:
  explicit SweepRun(const SweepOptions& options)
      : mOptions(options),
        mOutDir(options.outDir),
        mPlan(PlanSweepCases(options, mOutDir / "cases")),  // bad input fails here, before DIR exists
        mRows(mPlan.size()),
        mFailures(mPlan.size()),
        mSettings(SweepSettingsLine(options)),
        mMachine(MachineDescription()) {}

  int Run() {
    std::error_code error;
    fs::create_directories(mOutDir / "cases", error);
    if (error) throw InputError((mOutDir / "cases").string() + ": cannot create (" + error.message() + ")");
    const DirLock lock(mOutDir);
    Resume();
    WriteOutputs();

    SweepSignals signals;
    while (!mRunning.empty() || (!mQueue.empty() && signals.First() == 0)) {
      ForwardSignals(signals);
      if (signals.First() == 0) StartCases();
      if (!ReapCases(signals.First() != 0)) NapSeconds(cPollSeconds);
    }
    WriteOutputs();
    return Summary(signals.First());
  }

 private:
  /// Takes the completed cases as they are and queues the others; refuses cases of another scene.
  void Resume() {
    for (std::size_t i = 0; i < mPlan.size(); ++i) {
      std::string why;
      mRows[i] = ReadCompletedCase(mPlan[i], why);
      if (mRows[i] && ReadWholeFile(mPlan[i].dir / "scene.toml") != mPlan[i].effectiveToml) {
        throw InputError(mPlan[i].dir.string() + ": holds a completed run of another scene (its scene.toml differs "
                         "from this sweep's); use another --out, or delete that directory to run the case again");
      }
      if (!mRows[i]) mQueue.push_back(i);
    }
    const std::size_t done = mPlan.size() - mQueue.size();
    const std::size_t atOnce = std::min(static_cast<std::size_t>(mOptions.jobs), std::max<std::size_t>(mQueue.size(), 1));
    Say(mOptions.progress, "sweep: " + std::to_string(mPlan.size()) + " " + Plural(mPlan.size(), "case", "cases") +
                               " (" + std::to_string(mOptions.dMm.size()) + " d x " +
                               std::to_string(mOptions.seeds.size()) + " " +
                               Plural(mOptions.seeds.size(), "seed", "seeds") + ") in " + mOutDir.string() + ": " +
                               std::to_string(done) + " " + Plural(done, "case", "cases") + " done, " +
                               std::to_string(mQueue.size()) + " to run, " + std::to_string(atOnce) + " at once");
  }

  /// Each stop signal goes once to every running case. A second Ctrl-C reaches the cases as their
  /// second SIGINT, which kills them at once; from the third on they get SIGKILL.
  void ForwardSignals(const SweepSignals& signals) {
    while (mForwardedInterrupts < signals.Interrupts()) {
      ++mForwardedInterrupts;
      for (const Running& r : mRunning) kill(r.pid, mForwardedInterrupts >= 3 ? SIGKILL : SIGINT);
    }
    while (mForwardedTerminations < signals.Terminations()) {
      ++mForwardedTerminations;
      for (const Running& r : mRunning) kill(r.pid, SIGTERM);
    }
  }

  void StartCases() {
    while (!mQueue.empty() && mRunning.size() < static_cast<std::size_t>(mOptions.jobs)) {
      const std::size_t index = mQueue.front();
      mQueue.pop_front();
      const SweepCase& c = mPlan[index];
      std::error_code ignored;  // a directory that cannot be made shows as a log that cannot be opened
      fs::create_directories(c.dir, ignored);
      try {
        mRunning.push_back({index, SpawnLogged(mOptions.program, c.args, c.dir / "log.txt"), Clock::now()});
      } catch (const InputError& e) {
        mFailures[index] = std::string("could not start: ") + e.what();
        ++mFailedNow;
        Say(mOptions.progress, CaseLabel(c) + ": FAILED, " + mFailures[index]);
      }
    }
  }

  /// Handles every case that ended; returns whether any did.
  bool ReapCases(bool stopping) {
    bool any = false;
    for (std::size_t r = 0; r < mRunning.size();) {
      const std::optional<ChildExit> exit = TryReap(mRunning[r].pid);
      if (!exit) {
        ++r;
        continue;
      }
      any = true;
      const Running ended = mRunning[r];
      mRunning.erase(mRunning.begin() + static_cast<std::ptrdiff_t>(r));
      OnCaseEnd(ended, *exit, stopping);
      WriteOutputs();
    }
    return any;
  }

  void OnCaseEnd(const Running& ended, const ChildExit& exit, bool stopping) {
    const SweepCase& c = mPlan[ended.index];
    const double seconds = SecondsBetween(ended.start, Clock::now());
    std::string why;
    std::optional<Table3Row>& row = mRows[ended.index];
    row = exit.exited && exit.code == 0 ? ReadCompletedCase(c, why) : std::nullopt;
    if (row) {
      ++mFinishedNow;
      mCaseSecondsNow += seconds;
      const std::size_t left = mQueue.size() + mRunning.size();
      // Built by appending: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string temporaries.
      std::string line(1, '[');
      line += std::to_string(Done()) + "/" + std::to_string(mPlan.size()) + "] " + CaseLabel(c) + ": alpha " +
              FormatG(row->alphaMeanDeg, 5) + " deg (x " + FormatG(row->alphaXDeg, 5) + ", z " +
              FormatG(row->alphaZDeg, 5) + "), " + FormatDuration(seconds) + "; " + std::to_string(left) + " " +
              Plural(left, "case", "cases") + " left";
      if (left > 0 && !stopping) {
        // Cases of one sweep take about the same time; spread the rest over the job slots.
        const double perCase = mCaseSecondsNow / static_cast<double>(mFinishedNow);
        const double slots = static_cast<double>(std::min(static_cast<std::size_t>(mOptions.jobs), left));
        line += ", about " + FormatDuration(perCase * static_cast<double>(left) / slots) + " to go";
      }
      Say(mOptions.progress, line);
      return;
    }
    // While stopping, a case that answered the signal (exit 130) or died of it was stopped, not failed.
    if (stopping && (!exit.exited || exit.code >= 128)) {
      Say(mOptions.progress, CaseLabel(c) + ": stopped (" + exit.Describe() + "); it runs again when the sweep resumes");
      return;
    }
    ++mFailedNow;
    const fs::path log = c.dir / "log.txt";
    const std::string lastLine = LastLogLine(log);
    const std::string how = exit.Describe() + (exit.exited && exit.code == 0 ? ", but " + why : "");
    mFailures[ended.index] = "failed (" + how + "), log " + log.string() + (lastLine.empty() ? "" : ": " + lastLine);
    Say(mOptions.progress,
        CaseLabel(c) + ": FAILED (" + how + "); see " + log.string() + (lastLine.empty() ? "" : "\n    " + lastLine));
  }

  std::size_t Done() const {
    return static_cast<std::size_t>(std::count_if(mRows.begin(), mRows.end(), [](const auto& r) { return r.has_value(); }));
  }

  /// Rewrites the four files from every finished case. A failed write is a warning: the results
  /// are safe in cases/, and the next write may succeed.
  void WriteOutputs() {
    SweepOutputsInput input;
    input.settings = mSettings;
    input.casesPlanned = static_cast<std::int64_t>(mPlan.size());
    input.sweepSeconds = SecondsBetween(mStart, Clock::now());
    input.machine = mMachine;
    for (std::size_t i = 0; i < mPlan.size(); ++i) {
      if (mRows[i]) {
        input.rows.push_back(*mRows[i]);
      } else {
        input.unfinished.push_back(CaseLabel(mPlan[i]) + ": " + (mFailures[i].empty() ? "not run yet" : mFailures[i]));
      }
    }
    try {
      WriteSweepOutputs(mOutDir, input);
    } catch (const InputError& e) {
      std::fprintf(stderr, "repose: warning: %s\n", e.what());
      mWriteFailed = true;
    }
  }

  /// The closing lines; returns the exit code.
  int Summary(int stopSignal) {
    const std::size_t done = Done();
    Say(mOptions.progress, "sweep: " + std::to_string(done) + " of " + std::to_string(mPlan.size()) + " " +
                               Plural(mPlan.size(), "case", "cases") + " done (" + std::to_string(mFinishedNow) +
                               " run now), " + std::to_string(mFailedNow) + " failed, in " +
                               FormatDuration(SecondsBetween(mStart, Clock::now())));
    std::vector<Table3Row> finished;
    for (const auto& row : mRows) {
      if (row) finished.push_back(*row);
    }
    const QuadraticFit fit = FitRows(finished);
    if (fit.HasCurve()) {
      const auto term = [](double coefficient, const char* suffix) {
        return (coefficient < 0.0 ? " - " : " + ") + FormatG(std::fabs(coefficient), 5) + suffix;
      };
      Say(mOptions.progress, "fit:   alpha = " + FormatG(*fit.a2, 5) + " x^2" + term(*fit.a1, " x") +
                                 term(*fit.a0, "") + (fit.r2 ? ", R^2 = " + FormatG(*fit.r2, 4) : "") +
                                 " (paper: -12.214 x^2 + 28.052 x + 5.7117, R^2 = 0.9928)");
    } else {
      Say(mOptions.progress, "fit:   none: " + fit.reason);
    }
    const std::string dir = mOutDir.string() + "/";
    Say(mOptions.progress, "wrote  " + dir + "table3.csv, " + dir + "fit.json, " + dir + "plot.svg, " + dir + "report.md");

    if (stopSignal != 0) {
      const std::size_t notDone = mPlan.size() - done;
      Say(mOptions.progress, "sweep: stopped; " + std::to_string(notDone) + " " + Plural(notDone, "case", "cases") +
                                 " not done: rerun the same command to continue");
      return 128 + stopSignal;
    }
    if (mFailedNow > 0) {
      std::fprintf(stderr, "repose: %zu of %zu sweep cases failed; see the lines above and their log.txt\n", mFailedNow,
                   mPlan.size());
      return cSweepExitFailed;
    }
    return mWriteFailed ? cSweepExitFailed : 0;
  }

  const SweepOptions& mOptions;
  const Clock::time_point mStart = Clock::now();
  const fs::path mOutDir;
  const std::vector<SweepCase> mPlan;
  std::vector<std::optional<Table3Row>> mRows;  ///< per planned case: its row once it is done
  std::vector<std::string> mFailures;           ///< per planned case: how it failed in this invocation
  std::deque<std::size_t> mQueue;               ///< cases still to start, in plan order
  std::vector<Running> mRunning;
  const std::string mSettings;
  const std::string mMachine;
  int mForwardedInterrupts = 0;
  int mForwardedTerminations = 0;
  std::size_t mFinishedNow = 0;  ///< cases completed in this invocation
  std::size_t mFailedNow = 0;
  double mCaseSecondsNow = 0.0;  ///< their wall-clock time (unit: s)
  bool mWriteFailed = false;
};

}  // namespace

int RunSweep(const SweepOptions& options) {
  CheckSweepInput(options);
  SweepRun run(options);
  return run.Run();
}

}  // namespace repose
