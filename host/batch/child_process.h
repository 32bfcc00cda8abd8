#pragma once
/// Host-internal, for the batch commands: a child process per case, its output in a log file, and the
/// signals that stop the batch. Linux (POSIX plus prctl).

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace repose {

/// How a child ended.
struct ChildExit {
  bool exited = false;  ///< exited normally; `code` is its exit code
  int code = 0;
  int signal = 0;       ///< the signal that killed it, when !exited
  std::string note;     ///< how it ended when neither is known (a cluster task cancelled), else empty

  /// "exit 3", "killed by signal 9", or the note.
  std::string Describe() const;
};

/// Starts `program` with `args` (argv[1..]) in a process group of its own, stdin from /dev/null
/// and stdout and stderr into `logPath` (truncated). Its own group keeps a Ctrl-C at the terminal
/// from reaching it directly: the batch forwards it once, and a second Ctrl-C twice would kill a
/// case before it writes its result. The child gets SIGTERM if the batch dies first. Throws
/// InputError when the log cannot be opened or fork fails.
pid_t SpawnLogged(const std::string& program, const std::vector<std::string>& args,
                  const std::filesystem::path& logPath);

/// Reaps `pid` if it has ended; never blocks.
std::optional<ChildExit> TryReap(pid_t pid);

/// SIGINT, SIGTERM and SIGHUP during a batch: counted, not acted on, so the batch can forward
/// them to its cases, wait for them and write what it has. Restores the previous handlers after.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// SIGINTs received so far.
  int Interrupts() const;
  /// SIGTERMs and SIGHUPs received so far.
  int Terminations() const;
  /// The first stop signal received (SIGINT, SIGTERM or SIGHUP), or 0.
  int First() const;
};

/// Sleeps up to `seconds`; a signal cuts it short (unit: s).
void NapSeconds(double seconds);

}  // namespace repose
