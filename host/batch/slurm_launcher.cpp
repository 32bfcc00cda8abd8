// Slurm without accounting storage keeps no history (sacct is empty), so the launcher relies on
// what a task leaves behind: its marker and exit code in the case directory, and the case's
// result.json. squeue tells only which tasks are still queued or running; a task it no longer
// lists has ended, and the files say how.

#include "batch/slurm_launcher.h"

#include <pwd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "common/exit_codes.h"
#include "common/files.h"
#include "common/input_error.h"
#include "common/text_format.h"

namespace repose {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// How long a task's marker may take to appear after the task ended (a shared file system's
/// attribute cache delays what other hosts wrote) before the launcher says it is not shared (unit: s).
constexpr double cMarkerGraceSeconds = 30.0;

/// An ended task still unreported, waiting for its files.
struct Tracked {
  std::size_t index = 0;     ///< into the plan
  std::string job;           ///< Slurm array job id
  int task = 0;              ///< array task id
  bool seenRunning = false;  ///< squeue once said RUNNING
  bool live = true;          ///< still listed by squeue
  std::optional<Clock::time_point> endedAt;
  Clock::time_point start = Clock::now();
};

struct Output {
  int status = -1;
  std::string text;
};

/// Runs a shell command, its stdout captured (stderr too, so that an error can be shown).
Output Shell(const std::string& command) {
  Output out;
  std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.text.append(buffer, n);
  const int status = pclose(pipe);
  out.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

std::string Trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '\r')) text.pop_back();
  return text;
}

std::string FirstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

/// 8 hex digits of FNV-1a over the absolute DIR: job names say which DIR an array belongs to.
std::string DirTag(const fs::path& dir) {
  std::uint64_t hash = 1469598103934665603ull;
  for (const char c : fs::absolute(dir).lexically_normal().string()) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%08llx", static_cast<unsigned long long>(hash & 0xffffffffull));
  return text;
}

std::string UserName() {
  const passwd* entry = getpwuid(getuid());
  return entry != nullptr ? entry->pw_name : std::to_string(getuid());
}

/// One line of squeue -r: "<job>_<task>|<state>|<name>".
struct QueueLine {
  std::string job;
  int task = 0;
  std::string state;
  std::string name;
};

/// The tasks squeue lists for this user; empty optional when squeue itself fails.
std::optional<std::vector<QueueLine>> Queue() {
  const Output out = Shell("squeue -h -r -u " + ShellQuote(UserName()) + " -o '%i|%T|%j'");
  if (out.status != 0) return std::nullopt;
  std::vector<QueueLine> lines;
  std::istringstream text(out.text);
  std::string line;
  while (std::getline(text, line)) {
    const std::size_t bar1 = line.find('|'), bar2 = line.find('|', bar1 + 1);
    if (bar1 == std::string::npos || bar2 == std::string::npos) continue;
    const std::string id = line.substr(0, bar1);
    const std::size_t underscore = id.find('_');
    if (underscore == std::string::npos) continue;  // not an array task
    QueueLine q;
    q.job = id.substr(0, underscore);
    q.task = std::atoi(id.c_str() + underscore + 1);
    q.state = line.substr(bar1 + 1, bar2 - bar1 - 1);
    q.name = line.substr(bar2 + 1);
    lines.push_back(q);
  }
  return lines;
}

std::vector<std::string> ReadLines(const fs::path& path) {
  std::vector<std::string> lines;
  std::istringstream text(ReadWholeFile(path));
  std::string line;
  while (std::getline(text, line)) lines.push_back(line);
  return lines;
}

/// The tasks of this DIR's arrays that squeue still lists, for the cases of `queue`: followed
/// rather than submitted again. --no-submit may write a script where no Slurm answers (to copy to
/// the cluster); then nothing is queued.
std::vector<Tracked> FollowQueued(const std::vector<BatchCase>& plan, const std::vector<std::size_t>& queue,
                                  const fs::path& slurmDir, const std::string& prefix, bool noSubmit,
                                  std::FILE* progress) {
  std::map<std::string, std::size_t> byName;
  for (const std::size_t i : queue) byName[plan[i].name] = i;
  std::optional<std::vector<QueueLine>> live = Queue();
  if (!live && !noSubmit) throw InputError("squeue failed: is this a Slurm cluster (and SLURM_CONF set)? Use --launcher local");
  if (!live) live.emplace();
  std::vector<Tracked> tracked;
  std::set<std::size_t> followed;
  std::set<std::string> jobs;
  for (const QueueLine& q : *live) {
    if (q.name.rfind(prefix, 0) != 0) continue;
    const std::vector<std::string> names = ReadLines(slurmDir / ("array_" + q.name.substr(prefix.size()) + ".cases"));
    if (q.task < 0 || static_cast<std::size_t>(q.task) >= names.size()) continue;
    const auto found = byName.find(names[static_cast<std::size_t>(q.task)]);
    if (found == byName.end() || !followed.insert(found->second).second) continue;
    Tracked t;
    t.index = found->second;
    t.job = q.job;
    t.task = q.task;
    tracked.push_back(t);
    jobs.insert(q.job);
  }
  if (!tracked.empty()) {
    std::string list;
    for (const std::string& id : jobs) list += (list.empty() ? "" : ", ") + id;
    SayLine(progress, "slurm: following " + std::to_string(tracked.size()) + " case(s) still queued or running in job(s) " + list);
  }
  return tracked;
}

/// How the task `t` of case `c` ended, once squeue no longer lists it, from the files it left in
/// the case's directory; empty while its marker may still be on its way.
std::optional<ChildExit> EndOfTask(const Tracked& t, const BatchCase& c, const fs::path& outDir) {
  std::error_code error;
  const std::string exitText = Trimmed(ReadWholeFile(c.dir / "slurm_exit"));
  const bool marker = fs::exists(c.dir / "slurm_task", error);
  const double waited = std::chrono::duration<double>(Clock::now() - *t.endedAt).count();
  const std::string task = "task " + t.job + "_" + std::to_string(t.task);
  ChildExit exit;
  if (!exitText.empty()) {
    exit.exited = true;
    exit.code = std::atoi(exitText.c_str());
  } else if (marker) {
    exit.note = task + " ended without an exit status (cancelled, out of time, or its node failed)";
  } else if (!t.seenRunning) {
    exit.note = task + " left the queue without running (cancelled)";
  } else if (waited < cMarkerGraceSeconds) {
    return std::nullopt;
  } else {
    exit.note = task + " ran, but its marker " + (c.dir / "slurm_task").string() + " is not visible here: is " +
                outDir.string() + " on a file system the nodes share?";
  }
  return exit;
}

/// Writes the array script of `cases` into DIR/slurm/ and submits it: the array's job id; empty
/// with --no-submit, which writes the script alone.
std::optional<std::string> SubmitArray(const std::vector<BatchCase>& plan, const std::vector<std::size_t>& cases,
                                       const fs::path& slurmDir, const std::string& prefix,
                                       const SlurmSettings& settings, const std::string& program, std::FILE* progress) {
  std::error_code error;
  std::vector<const BatchCase*> toSubmit;
  for (const std::size_t i : cases) {
    toSubmit.push_back(&plan[i]);
    fs::create_directories(plan[i].dir, error);
    fs::remove(plan[i].dir / "slurm_task", error);
    fs::remove(plan[i].dir / "slurm_exit", error);
  }
  int number = 1;
  while (fs::exists(slurmDir / ("array_" + std::to_string(number) + ".sh"))) ++number;
  const std::string stem = "array_" + std::to_string(number);
  const fs::path script = fs::absolute(slurmDir / (stem + ".sh"));
  std::string names;
  for (const BatchCase* c : toSubmit) names += c->name + "\n";
  WriteFileAtomically(slurmDir / (stem + ".cases"), names);
  WriteFileAtomically(script, SlurmArrayScript(settings, prefix + std::to_string(number), program, fs::current_path(),
                                               fs::absolute(slurmDir / (stem + "_task_%a.txt")), toSubmit));
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add, error);
  if (settings.noSubmit) {
    SayLine(progress, "slurm: wrote " + script.string() + " (" + std::to_string(toSubmit.size()) +
                           " tasks); submit it with `sbatch " + script.string() +
                           "`, then run this command again to follow and collect it");
    return std::nullopt;
  }
  const Output submitted = Shell("sbatch --parsable " + ShellQuote(script.string()));
  const std::string job = Trimmed(FirstLine(submitted.text)).substr(0, FirstLine(submitted.text).find(';'));
  if (submitted.status != 0 || job.empty() || job.find_first_not_of("0123456789") != std::string::npos) {
    throw InputError("sbatch failed for " + script.string() + ": " + Trimmed(submitted.text));
  }
  SayLine(progress, "slurm: submitted job " + job + " (" + std::to_string(toSubmit.size()) + " tasks): " +
                         script.string());
  return job;
}

/// Follows the tasks with squeue until each has ended and been reported to `events`; a signal
/// stops the following (the tasks keep running) and is returned.
int FollowToEnd(const std::vector<BatchCase>& plan, std::vector<Tracked>& tracked, LaunchEvents& events,
                const SlurmSettings& settings, const fs::path& outDir, std::FILE* progress) {
  StopSignals signals;
  std::string lastCounts;
  std::size_t done = 0, failed = 0;
  while (done < tracked.size()) {
    if (signals.First() != 0) {
      std::string ids;
      for (const Tracked& t : tracked) {
        if (t.live && ids.find(t.job) == std::string::npos) ids += (ids.empty() ? "" : " ") + t.job;
      }
      SayLine(progress, "slurm: stopped following; job(s) " + ids + " keep running on the cluster: run the same command "
                             "again to collect them, or scancel " + ids);
      return signals.First();
    }
    const std::optional<std::vector<QueueLine>> now = Queue();
    if (!now) {
      SayLine(progress, "slurm: warning: squeue failed; trying again");
      NapSeconds(settings.pollSeconds);
      continue;
    }
    std::map<std::pair<std::string, int>, std::string> state;
    for (const QueueLine& q : *now) state[{q.job, q.task}] = q.state;
    std::size_t pending = 0, running = 0;
    for (Tracked& t : tracked) {
      if (!t.live && !t.endedAt) continue;  // reported already
      const auto s = state.find({t.job, t.task});
      if (s != state.end()) {
        (s->second == "PENDING" || s->second == "CONFIGURING" ? pending : running) += 1;
        if (s->second == "RUNNING" && !t.seenRunning) {
          t.seenRunning = true;
          t.start = Clock::now();
        }
        continue;
      }
      if (t.live) {
        t.live = false;
        t.endedAt = Clock::now();
      }
      const std::optional<ChildExit> exit = EndOfTask(t, plan[t.index], outDir);
      if (!exit) continue;  // the marker may still be on its way through the shared file system
      t.endedAt.reset();
      ++done;
      if (!(exit->exited && exit->code == cExitOk)) ++failed;
      events.OnCaseEnded(t.index, *exit, std::chrono::duration<double>(Clock::now() - t.start).count(), false);
    }
    const std::string counts = std::to_string(pending) + " pending, " + std::to_string(running) + " running, " +
                               std::to_string(done) + " ended (" + std::to_string(failed) + " not cleanly)";
    if (counts != lastCounts) {
      SayLine(progress, "slurm: " + counts);
      lastCounts = counts;
    }
    if (done < tracked.size()) NapSeconds(settings.pollSeconds);
  }
  return 0;
}

}  // namespace

std::string ShellQuote(const std::string& text) {
  std::string quoted(1, '\'');
  for (const char c : text) {
    if (c == '\'') quoted += "'\\''";
    else quoted += c;
  }
  quoted += '\'';
  return quoted;
}

std::string SlurmArrayScript(const SlurmSettings& settings, const std::string& jobName, const std::string& program,
                             const fs::path& workDir, const fs::path& logPattern,
                             const std::vector<const BatchCase*>& cases) {
  std::string s = "#!/bin/bash\n";
  s += "# Written by repose: task i of this array runs case i as one `repose run` on one thread.\n";
  s += "# The case's own files (result.json, log.txt) are the results; slurm_task and slurm_exit in the\n";
  s += "# case directory tell the submitting host that the task ran and how it ended.\n";
  s += "#SBATCH --job-name=" + jobName + "\n";
  s += "#SBATCH --array=0-" + std::to_string(cases.size() - 1) + "\n";
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(settings.cpus) + "\n";
  s += "#SBATCH --output=" + logPattern.string() + "\n";
  if (!settings.partition.empty()) s += "#SBATCH --partition=" + settings.partition + "\n";
  if (!settings.time.empty()) s += "#SBATCH --time=" + settings.time + "\n";
  if (!settings.extra.empty()) {
    std::istringstream words(settings.extra);
    std::string word;
    while (words >> word) s += "#SBATCH " + word + "\n";
  }
  s += "set -u\n";
  s += "cd " + ShellQuote(workDir.string()) + " || exit 1\n";
  s += "case \"$SLURM_ARRAY_TASK_ID\" in\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const BatchCase& c = *cases[i];
    s += "  " + std::to_string(i) + ") dir=" + ShellQuote(c.dir.string()) + "; set --";
    for (const std::string& arg : c.args) {
      s += ' ';
      s += ShellQuote(arg);
    }
    s += " ;;\n";
  }
  s += "  *) echo \"no case for task $SLURM_ARRAY_TASK_ID\" >&2; exit 1 ;;\n";
  s += "esac\n";
  s += "mkdir -p \"$dir\" || exit 1\n";
  s += "echo \"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID} $(hostname)\" > \"$dir/slurm_task\"\n";
  s += "# A handler, not an ignore: Slurm's SIGTERM (time limit, scancel) still reaches repose, and the\n";
  s += "# shell lives on to record how it ended.\n";
  s += "trap 'echo \"slurm: task got SIGTERM\" >&2' TERM\n";
  s += ShellQuote(program) + " \"$@\" > \"$dir/log.txt\" 2>&1 &\n";
  s += "pid=$!\n";
  s += "# wait returns early (143) when the trapped SIGTERM arrives while repose still runs: wait again.\n";
  s += "while :; do\n";
  s += "  wait \"$pid\"; code=$?\n";
  s += "  kill -0 \"$pid\" 2>/dev/null || break\n";
  s += "done\n";
  s += "echo \"$code\" > \"$dir/slurm_exit\"\n";
  s += "exit \"$code\"\n";
  return s;
}

SlurmLauncher::SlurmLauncher(SlurmSettings settings, std::string program, fs::path outDir, std::string noun,
                             std::FILE* progress)
    : mSettings(std::move(settings)), mOutDir(std::move(outDir)), mNoun(std::move(noun)), mProgress(progress) {
  std::error_code error;
  const fs::path resolved = program == "/proc/self/exe" ? fs::read_symlink(program, error) : fs::absolute(program, error);
  mProgram = error ? program : resolved.string();
  if (mSettings.cpus < 1) throw InputError("--slurm-cpus: must be >= 1, got " + std::to_string(mSettings.cpus));
  if (!mSettings.time.empty() && mSettings.time.find_first_not_of("0123456789:-") != std::string::npos) {
    throw InputError("--slurm-time: expected [D-]HH:MM:SS, got \"" + mSettings.time + "\"");
  }
}

std::size_t SlurmLauncher::Slots() const { return 1000000; }  // the cluster decides; all tasks are submitted

int SlurmLauncher::Run(const std::vector<BatchCase>& plan, const std::vector<std::size_t>& queue, LaunchEvents& events) {
  const fs::path slurmDir = mOutDir / "slurm";
  std::error_code error;
  fs::create_directories(slurmDir, error);
  if (error) throw InputError(slurmDir.string() + ": cannot create (" + error.message() + ")");
  const std::string prefix = "repose-" + mNoun + "-" + DirTag(mOutDir) + "-";
  std::vector<Tracked> tracked = FollowQueued(plan, queue, slurmDir, prefix, mSettings.noSubmit, mProgress);

  // The rest: one new array.
  std::vector<std::size_t> rest;
  for (const std::size_t i : queue) {
    const bool followed =
        std::any_of(tracked.begin(), tracked.end(), [&](const Tracked& t) { return t.index == i; });
    if (!followed) rest.push_back(i);
  }
  if (!rest.empty()) {
    const std::optional<std::string> job = SubmitArray(plan, rest, slurmDir, prefix, mSettings, mProgram, mProgress);
    if (!job) return 0;  // --no-submit: the script is written, and the user submits it
    for (std::size_t k = 0; k < rest.size(); ++k) {
      Tracked t;
      t.index = rest[k];
      t.job = *job;
      t.task = static_cast<int>(k);
      tracked.push_back(t);
    }
  }
  return FollowToEnd(plan, tracked, events, mSettings, mOutDir, mProgress);
}

}  // namespace repose
