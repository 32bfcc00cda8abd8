// fork + exec rather than posix_spawn: the child needs prctl(PR_SET_PDEATHSIG), which posix_spawn
// cannot do, so that a batch killed with SIGKILL leaves no cases running on. The batch is single
// threaded, so fork is safe; between fork and exec the child calls only async-signal-safe
// functions and touches no memory it would have to allocate (argv is built before the fork).

#include "batch/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>

#include "common/exit_codes.h"
#include "common/input_error.h"

namespace repose {

namespace {

volatile std::sig_atomic_t gInterrupts = 0;
volatile std::sig_atomic_t gTerminations = 0;
volatile std::sig_atomic_t gFirst = 0;

extern "C" void OnStopSignal(int signal) {
  if (gFirst == 0) gFirst = signal;
  if (signal == SIGINT) {
    gInterrupts = gInterrupts + 1;
  } else {
    gTerminations = gTerminations + 1;
  }
}

constexpr int cStopSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction gPrevious[3];

/// Writes a C string to fd 2 in the child (async-signal-safe).
void ChildSay(const char* text) {
  const ssize_t ignored = write(2, text, std::strlen(text));
  (void)ignored;
}

}  // namespace

std::string ChildExit::Describe() const {
  if (!note.empty()) return note;
  return exited ? "exit " + std::to_string(code) : "killed by signal " + std::to_string(signal);
}

pid_t SpawnLogged(const std::string& program, const std::vector<std::string>& args,
                  const std::filesystem::path& logPath) {
  std::vector<std::string> storage;
  storage.reserve(args.size() + 1);
  storage.push_back("repose");  // argv[0]: the program is /proc/self/exe, a name no one wants in ps
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& arg : storage) argv.push_back(arg.data());
  argv.push_back(nullptr);

  // Opened close-on-exec in the batch, so no other case inherits it; dup2 in the child clears the flag.
  const int log = open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) throw InputError(logPath.string() + ": cannot write (" + std::strerror(errno) + ")");
  const int devNull = open("/dev/null", O_RDONLY | O_CLOEXEC);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    const int error = errno;
    close(log);
    if (devNull >= 0) close(devNull);
    throw InputError(std::string("cannot start a case: fork failed (") + std::strerror(error) + ")");
  }
  if (pid == 0) {
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(cExitNotStarted);  // the batch died before prctl took effect
    // Default dispositions and an empty mask, whatever the batch inherited (nohup, a blocked mask).
    for (const int signal : cStopSignals) std::signal(signal, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    if (devNull >= 0) dup2(devNull, 0);
    dup2(log, 1);
    dup2(log, 2);
    execv(program.c_str(), argv.data());
    ChildSay("repose: cannot execute the case program: ");
    ChildSay(std::strerror(errno));
    ChildSay("\n");
    _exit(cExitNotStarted);
  }
  close(log);
  if (devNull >= 0) close(devNull);
  return pid;
}

std::optional<ChildExit> TryReap(pid_t pid) {
  int status = 0;
  pid_t reaped = 0;
  do {
    reaped = waitpid(pid, &status, WNOHANG);
  } while (reaped < 0 && errno == EINTR);
  if (reaped == 0) return std::nullopt;
  ChildExit result;
  if (reaped < 0) {  // not our child any more (cannot happen unless someone else reaped it)
    result.exited = true;
    result.code = cExitNotStarted;
    return result;
  }
  if (WIFEXITED(status)) {
    result.exited = true;
    result.code = WEXITSTATUS(status);
  } else {
    result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  }
  return result;
}

StopSignals::StopSignals() {
  gInterrupts = 0;
  gTerminations = 0;
  gFirst = 0;
  for (int i = 0; i < 3; ++i) {
    struct sigaction action {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // no SA_RESTART: a signal cuts the batch's nap short
    sigaction(cStopSignals[i], &action, &gPrevious[i]);
  }
}

StopSignals::~StopSignals() {
  for (int i = 0; i < 3; ++i) sigaction(cStopSignals[i], &gPrevious[i], nullptr);
}

int StopSignals::Interrupts() const { return gInterrupts; }
int StopSignals::Terminations() const { return gTerminations; }
int StopSignals::First() const { return gFirst; }

void NapSeconds(double seconds) {
  timespec nap{};
  nap.tv_sec = static_cast<time_t>(seconds);
  nap.tv_nsec = static_cast<long>((seconds - std::floor(seconds)) * 1.0e9);
  nanosleep(&nap, nullptr);
}

}  // namespace repose
