// The sweep's plan, its scheduler and its resume rule.
//
// Plan: every (d, seed) pair becomes a `repose run` command line and the effective scene that
// command will run (parsed here too, so bad input fails before anything starts). Order: seed by
// seed, all d for each, so that a sweep stopped half way already has a whole curve to plot.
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
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "input_error.h"
#include "scene_file.h"
#include "sweep_outputs.h"
#include "sweep_process.h"
#include "sweep_report.h"

namespace repose {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double cPollSeconds = 0.05;  ///< how often the sweep looks at its children (unit: s)

struct SweepCase {
  double dMm = 0.0;                 ///< (unit: mm)
  std::uint64_t seed = 1;
  std::string name;                 ///< directory under DIR/cases
  fs::path dir;
  double dOverDmax = 0.0;           ///< as the case's scene has it: d / (2 sphere_radius)
  std::vector<std::string> args;    ///< `repose run ...` arguments
  std::string effectiveToml;        ///< the scene the case runs, as `repose run` writes scene.toml
};

struct Running {
  std::size_t index = 0;  ///< into the plan
  pid_t pid = 0;
  Clock::time_point start;
};

std::string FormatG(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

std::vector<std::string> SplitList(const std::string& text, const std::string& option, const char* example) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (item.empty()) throw InputError(option + ": empty item in \"" + text + "\"; expected a list like " + example);
    items.push_back(item);
    if (comma == std::string::npos) return items;
    begin = comma + 1;
  }
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Duration(double seconds) {
  const auto total = static_cast<long long>(std::llround(seconds));
  char text[64];
  if (total >= 3600) {
    std::snprintf(text, sizeof text, "%lld h %02lld min", total / 3600, total / 60 % 60);
  } else if (total >= 60) {
    std::snprintf(text, sizeof text, "%lld min %02lld s", total / 60, total % 60);
  } else {
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  }
  return text;
}

double SecondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// Each line goes out at once, even into a pipe or a log: they are the sweep's progress.
void Say(std::FILE* out, const std::string& line) {
  std::fputs(line.c_str(), out);
  std::fputc('\n', out);
  std::fflush(out);
}

std::string DLabel(const SweepCase& c) { return "d = " + FormatG(c.dMm, 6) + " mm, seed " + std::to_string(c.seed); }

/// The keys the sweep sets itself; a --set of one of them would be overridden for every case.
void RejectSweepKeys(const std::vector<std::string>& overrides) {
  for (const std::string& setting : overrides) {
    const std::string key = setting.substr(0, setting.find('='));
    if (key == "repose.d") throw InputError("--set repose.d: the sweep sets d for each case; use --d (in mm)");
    if (key == "simulation.seed") {
      throw InputError("--set simulation.seed: the sweep sets the seed for each case; use --seeds");
    }
  }
}

SceneFile ParseScene(const std::string& scenePath, const std::vector<std::string>& overrides) {
  return scenePath.empty() ? ParseSceneText(DefaultSceneText(), "paper_repose.toml", overrides)
                           : LoadSceneFile(scenePath, overrides);
}

std::vector<SweepCase> PlanCases(const SweepOptions& options, const fs::path& casesDir) {
  std::vector<SweepCase> plan;
  for (const std::uint64_t seed : options.seeds) {
    for (const double dMm : options.dMm) {
      SweepCase c;
      c.dMm = dMm;
      c.seed = seed;
      c.name = CaseDirName(dMm, seed);
      c.dir = casesDir / c.name;
      // Threads first, so that a user's --set simulation.threads=N still wins; d and seed last, so
      // that they are the sweep's. 15 digits print 7.6 mm as 0.0076, the value the scene validates.
      std::vector<std::string> overrides{"simulation.threads=1"};
      overrides.insert(overrides.end(), options.overrides.begin(), options.overrides.end());
      overrides.push_back("repose.d=" + FormatG(dMm / 1000.0, 15));
      overrides.push_back("simulation.seed=" + std::to_string(seed));
      SceneFile file = ParseScene(options.scenePath, overrides);
      c.dOverDmax = file.repose->d / (2.0 * file.repose->sphereRadius);
      c.effectiveToml = std::move(file.effectiveToml);
      c.args.push_back("run");
      if (!options.scenePath.empty()) c.args.push_back(options.scenePath);
      for (const std::string& setting : overrides) {
        c.args.push_back("--set");
        c.args.push_back(setting);
      }
      c.args.insert(c.args.end(), {"--out", c.dir.string(), "--no-progress"});
      plan.push_back(std::move(c));
    }
  }
  return plan;
}

/// The case's row from its result.json, or empty (with `outWhy`) when it is not a completed run.
std::optional<Table3Row> ReadCompleted(const SweepCase& c, std::string& outWhy) {
  const fs::path path = c.dir / "result.json";
  std::error_code error;
  if (!fs::exists(path, error)) {
    outWhy = "no result.json";
    return std::nullopt;
  }
  nlohmann::json result;
  try {
    result = nlohmann::json::parse(ReadText(path));
  } catch (const nlohmann::json::exception&) {
    outWhy = "result.json is not JSON";
    return std::nullopt;
  }
  if (!result.is_object() || result.value("end", std::string()) != "completed") {
    outWhy = "the run did not complete";
    return std::nullopt;
  }
  const auto number = [&](const char* key) -> std::optional<double> {
    const auto found = result.find(key);
    if (found == result.end() || !found->is_number()) return std::nullopt;
    return found->get<double>();
  };
  const std::optional<double> alphaX = number("alpha_x_deg"), alphaZ = number("alpha_z_deg"),
                              alpha = number("alpha_deg");
  if (!alphaX || !alphaZ || !alpha) {
    outWhy = "result.json has no pile angle";
    return std::nullopt;
  }
  Table3Row row;
  row.dMm = c.dMm;
  row.dOverDmax = c.dOverDmax;
  row.alphaXDeg = *alphaX;
  row.alphaZDeg = *alphaZ;
  row.alphaMeanDeg = *alpha;
  row.repetition = static_cast<std::int64_t>(c.seed);
  row.alphaFitDeg = number("alpha_fit_deg");
  if (const std::optional<double> excluded = number("excluded_grains")) {
    row.excludedGrains = static_cast<std::int64_t>(*excluded);
  }
  row.wallSeconds = number("wall_s");
  return row;
}

/// The last non-empty line of a case's log: usually "repose: run failed: ..." or an error.
std::string LastLogLine(const fs::path& log) {
  std::istringstream lines(ReadText(log));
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

std::string JoinList(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ",") + item;
  return text;
}

/// The command that reproduces this sweep's table (--jobs and --out do not change it).
std::string SettingsLine(const SweepOptions& options) {
  std::vector<std::string> d, seeds;
  for (const double v : options.dMm) d.push_back(FormatG(v, 6));
  for (const std::uint64_t s : options.seeds) seeds.push_back(std::to_string(s));
  std::string line = "repose sweep";
  line += options.scenePath.empty() ? "" : " " + options.scenePath;
  line += " --d " + JoinList(d) + " --seeds " + JoinList(seeds);
  for (const std::string& setting : options.overrides) line += " --set " + setting;
  if (options.scenePath.empty()) line += " (the paper's scene)";
  return line;
}

const char* Plural(std::size_t n, const char* one, const char* many) { return n == 1 ? one : many; }

/// One invocation of the sweep: the plan, what is done, what runs, and the loop that drives it.
class SweepRun {
 public:
  explicit SweepRun(const SweepOptions& options)
      : mOptions(options),
        mOutDir(options.outDir),
        mPlan(PlanCases(options, mOutDir / "cases")),  // bad input fails here, before DIR exists
        mRows(mPlan.size()),
        mFailures(mPlan.size()),
        mSettings(SettingsLine(options)),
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
      mRows[i] = ReadCompleted(mPlan[i], why);
      if (mRows[i] && ReadText(mPlan[i].dir / "scene.toml") != mPlan[i].effectiveToml) {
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
        Say(mOptions.progress, DLabel(c) + ": FAILED, " + mFailures[index]);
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
    row = exit.exited && exit.code == 0 ? ReadCompleted(c, why) : std::nullopt;
    if (row) {
      ++mFinishedNow;
      mCaseSecondsNow += seconds;
      const std::size_t left = mQueue.size() + mRunning.size();
      // Built by appending: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string temporaries.
      std::string line(1, '[');
      line += std::to_string(Done()) + "/" + std::to_string(mPlan.size()) + "] " + DLabel(c) + ": alpha " +
              FormatG(row->alphaMeanDeg, 5) + " deg (x " + FormatG(row->alphaXDeg, 5) + ", z " +
              FormatG(row->alphaZDeg, 5) + "), " + Duration(seconds) + "; " + std::to_string(left) + " " +
              Plural(left, "case", "cases") + " left";
      if (left > 0 && !stopping) {
        // Cases of one sweep take about the same time; spread the rest over the job slots.
        const double perCase = mCaseSecondsNow / static_cast<double>(mFinishedNow);
        const double slots = static_cast<double>(std::min(static_cast<std::size_t>(mOptions.jobs), left));
        line += ", about " + Duration(perCase * static_cast<double>(left) / slots) + " to go";
      }
      Say(mOptions.progress, line);
      return;
    }
    // While stopping, a case that answered the signal (exit 130) or died of it was stopped, not failed.
    if (stopping && (!exit.exited || exit.code >= 128)) {
      Say(mOptions.progress, DLabel(c) + ": stopped (" + exit.Describe() + "); it runs again when the sweep resumes");
      return;
    }
    ++mFailedNow;
    const fs::path log = c.dir / "log.txt";
    const std::string lastLine = LastLogLine(log);
    const std::string how = exit.Describe() + (exit.exited && exit.code == 0 ? ", but " + why : "");
    mFailures[ended.index] = "failed (" + how + "), log " + log.string() + (lastLine.empty() ? "" : ": " + lastLine);
    Say(mOptions.progress,
        DLabel(c) + ": FAILED (" + how + "); see " + log.string() + (lastLine.empty() ? "" : "\n    " + lastLine));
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
        input.unfinished.push_back(DLabel(mPlan[i]) + ": " + (mFailures[i].empty() ? "not run yet" : mFailures[i]));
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
                               Duration(SecondsBetween(mStart, Clock::now())));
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

std::vector<double> PaperDValuesMm() { return {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 7.6}; }

std::vector<double> ParseDListMm(const std::string& text, const std::string& option) {
  std::vector<double> values;
  for (const std::string& item : SplitList(text, option, "0,1,7.6 (mm)")) {
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (end != item.c_str() + item.size() || !std::isfinite(value)) {
      throw InputError(option + ": not a number of mm, got \"" + item + "\"");
    }
    if (value < 0.0) throw InputError(option + ": d must be >= 0 mm, got " + item);
    // The case directory and --set repose.d carry 6 significant digits; keep exactly those.
    values.push_back(std::strtod(FormatG(value, 6).c_str(), nullptr));
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

std::vector<std::uint64_t> ParseSeedList(const std::string& text, const std::string& option) {
  std::vector<std::uint64_t> values;
  for (const std::string& item : SplitList(text, option, "1,2,3")) {
    const bool digits = std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; });
    errno = 0;
    const unsigned long long value = digits ? std::strtoull(item.c_str(), nullptr, 10) : 0;
    if (!digits || errno == ERANGE) throw InputError(option + ": not a non-negative integer seed, got \"" + item + "\"");
    values.push_back(value);
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

std::string CaseDirName(double dMm, std::uint64_t seed) { return "d" + FormatG(dMm, 6) + "_s" + std::to_string(seed); }

int RunSweep(const SweepOptions& options) {
  if (options.dMm.empty()) throw InputError("--d: no d values");
  if (options.seeds.empty()) throw InputError("--seeds: no seeds");
  if (options.jobs < 1) throw InputError("--jobs: must be >= 1, got " + std::to_string(options.jobs));
  RejectSweepKeys(options.overrides);
  if (!ParseScene(options.scenePath, options.overrides).repose) {
    throw InputError((options.scenePath.empty() ? std::string("scene") : options.scenePath) +
                     ": has no [repose] table; the sweep runs the repose test");
  }
  SweepRun run(options);
  return run.Run();
}

}  // namespace repose
