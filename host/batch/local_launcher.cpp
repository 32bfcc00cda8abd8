// At most `jobs` children, polled every cPollSeconds; a stop signal is forwarded to every running
// case, which then writes an "interrupted" result and exits, and the launcher waits for them all,
// so a batch never loses a case that did finish.

#include "batch/local_launcher.h"

#include <signal.h>

#include <chrono>
#include <deque>

#include "common/input_error.h"

namespace repose {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double cPollSeconds = 0.05;  ///< how often the launcher looks at its children (unit: s)

struct Running {
  std::size_t index = 0;  ///< into the plan
  pid_t pid = 0;
  Clock::time_point start;
};

}  // namespace

LocalLauncher::LocalLauncher(int jobs, std::string program) : mJobs(jobs), mProgram(std::move(program)) {
  if (jobs < 1) throw InputError("--jobs: must be >= 1, got " + std::to_string(jobs));
}

int LocalLauncher::Run(const std::vector<BatchCase>& plan, const std::vector<std::size_t>& queue, LaunchEvents& events) {
  std::deque<std::size_t> waiting(queue.begin(), queue.end());
  std::vector<Running> running;
  int forwardedInterrupts = 0, forwardedTerminations = 0;
  StopSignals signals;
  while (!running.empty() || (!waiting.empty() && signals.First() == 0)) {
    // Each stop signal goes once to every running case. A second Ctrl-C reaches the cases as their
    // second SIGINT, which kills them at once; from the third on they get SIGKILL.
    while (forwardedInterrupts < signals.Interrupts()) {
      ++forwardedInterrupts;
      for (const Running& r : running) kill(r.pid, forwardedInterrupts >= 3 ? SIGKILL : SIGINT);
    }
    while (forwardedTerminations < signals.Terminations()) {
      ++forwardedTerminations;
      for (const Running& r : running) kill(r.pid, SIGTERM);
    }
    while (signals.First() == 0 && !waiting.empty() && running.size() < static_cast<std::size_t>(mJobs)) {
      const std::size_t index = waiting.front();
      waiting.pop_front();
      const BatchCase& c = plan[index];
      std::error_code ignored;  // a directory that cannot be made shows as a log that cannot be opened
      fs::create_directories(c.dir, ignored);
      try {
        running.push_back({index, SpawnLogged(mProgram, c.args, c.dir / "log.txt"), Clock::now()});
      } catch (const InputError& e) {
        events.OnCaseNotStarted(index, e.what());
      }
    }
    bool any = false;
    for (std::size_t r = 0; r < running.size();) {
      const std::optional<ChildExit> exit = TryReap(running[r].pid);
      if (!exit) {
        ++r;
        continue;
      }
      any = true;
      const Running ended = running[r];
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(r));
      const double seconds = std::chrono::duration<double>(Clock::now() - ended.start).count();
      events.OnCaseEnded(ended.index, *exit, seconds, signals.First() != 0);
    }
    if (!any) NapSeconds(cPollSeconds);
  }
  return signals.First();
}

}  // namespace repose
