#pragma once
/// The local launcher: each case a child `repose run` on this machine, at most `jobs` at once.

#include <string>

#include "batch/launcher.h"

namespace repose {

class LocalLauncher final : public Launcher {
 public:
  /// `program`: the repose binary the cases run (by default this one).
  explicit LocalLauncher(int jobs, std::string program = "/proc/self/exe");

  std::size_t Slots() const override { return static_cast<std::size_t>(mJobs); }
  int Run(const std::vector<BatchCase>& plan, const std::vector<std::size_t>& queue, LaunchEvents& events) override;

 private:
  int mJobs;
  std::string mProgram;
};

}  // namespace repose
