#pragma once
/// The batch engine every batch command configures (sweep, fidelity, calibration): it takes a plan
/// of cases, keeps the ones DIR/cases already holds, has a launcher run the rest, collects each
/// result as it ends and has the command rewrite its report after every case, so an interrupted
/// batch still leaves a consistent set of files. Resume: a case is done when its result.json counts
/// (ReadCaseResult) and the scene.toml beside it is the scene the case would run; a finished case
/// of another scene is an error rather than a silent mix of two settings in one report.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "batch/batch_case.h"
#include "batch/batch_options.h"
#include "batch/finished_runs.h"
#include "batch/launcher.h"

namespace repose {

/// Where a batch stands: the plan, the result of every finished case, why the others are not.
struct BatchState {
  const std::vector<BatchCase>* plan = nullptr;
  std::vector<std::optional<CaseResult>> results;  ///< per planned case
  std::vector<std::string> failures;               ///< per planned case: how it failed in this invocation
  double seconds = 0.0;                            ///< wall time of this invocation so far (unit: s)

  std::size_t Done() const;
  /// CPU seconds of the runs made (not taken from finished runs) so far (unit: s).
  double CpuSecondsMade() const;
  /// "<label>: not run yet" or "<label>: failed (exit 3), log ..." for each case not done.
  std::vector<std::string> Unfinished() const;
};

/// What a batch command supplies: its files and the words of its progress lines.
class BatchReport {
 public:
  virtual ~BatchReport() = default;
  /// Rewrites the command's files from `state`. Throws InputError when one cannot be written.
  virtual void Write(const BatchState& state) = 0;
  /// A finished case's progress text after its label; by default "alpha A deg (x X, z Z)".
  virtual std::string Describe(const CaseResult& result) const;
};

/// How one Run ended.
struct BatchOutcome {
  int stopSignal = 0;          ///< the first stop signal, or 0
  std::size_t finishedNow = 0; ///< cases finished in this invocation
  std::size_t failedNow = 0;
  bool writeFailed = false;
};

class BatchRunner {
 public:
  /// `noun` names the command in its lines ("sweep"); `failedRunsCount`: a run whose physics
  /// failed is a result (a fidelity variant that breaks), not a case to run again. Creates
  /// DIR/cases and locks DIR for the runner's lifetime. Throws InputError.
  BatchRunner(std::filesystem::path outDir, Launcher& launcher, std::string noun, std::FILE* progress,
              bool failedRunsCount = false);
  /// The runner of a batch command: in options.outDir, on the launcher its options choose (owned),
  /// taking the finished runs under options.reuse.
  BatchRunner(const BatchOptions& options, std::string noun, bool failedRunsCount = false);
  ~BatchRunner();
  BatchRunner(const BatchRunner&) = delete;
  BatchRunner& operator=(const BatchRunner&) = delete;

  /// Runs the cases of `plan` not done yet (`what`: the plan in words, "2 d x 3 seeds"), writing
  /// `report` after every case; `state` gets every result. Throws InputError when DIR holds a
  /// finished case of another scene.
  BatchOutcome Run(const std::vector<BatchCase>& plan, const std::string& what, BatchReport& report, BatchState& state);

  /// The closing lines after the command's own ("sweep: stopped; ..."); returns the exit code
  /// (common/exit_codes.h): cExitOk every case done, cExitRunFailed some failed, the signal's when stopped.
  int Finish(const BatchOutcome& outcome, const BatchState& state) const;

  /// "sweep: 2 of 2 cases done (0 run now), 1 failed, in 3.2 s".
  std::string DoneLine(const BatchOutcome& outcome, const BatchState& state) const;

  std::FILE* Progress() const { return mProgress; }

  /// Also take finished runs of the same scenes from under `dirs` (--reuse) instead of running
  /// them; the batch's own finished cases are always taken. The directories are read again at
  /// every Run, so runs another batch finishes meanwhile count too. Throws InputError for a
  /// missing DIR.
  void ReuseFrom(const std::vector<std::string>& dirs);

 private:
  class Lock;
  /// Creates DIR/cases and takes DIR's lock.
  void OpenOutDir();
  std::filesystem::path mOutDir;
  std::unique_ptr<Launcher> mOwnedLauncher;  ///< the launcher of the BatchOptions constructor
  Launcher& mLauncher;
  std::string mNoun;
  std::FILE* mProgress;
  bool mFailedRunsCount;
  std::vector<std::filesystem::path> mReuseDirs;  ///< --reuse
  std::unique_ptr<Lock> mLock;
};

}  // namespace repose
