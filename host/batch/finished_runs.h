#pragma once
/// Finished runs a batch takes instead of running a case again. A run is deterministic: a
/// completed run of the very same scene (its scene.toml byte for byte, which holds the seed), made
/// by a deterministic build of the same physics version, is the run the case would make, to the
/// last bit. So a calibration that asks for a value a sweep or a fidelity map already ran, or a
/// resumed batch that finds its own runs, costs nothing.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace repose {

class FinishedRuns {
 public:
  /// Indexes every scene.toml under each of `dirs` with a result.json beside it that counts
  /// (ReusableRun). Throws InputError naming a directory that does not exist.
  explicit FinishedRuns(const std::vector<std::filesystem::path>& dirs);

  /// Adds the finished runs under `dir` (a batch's own cases, as they finish). Missing: nothing.
  void Add(const std::filesystem::path& dir);

  /// The directory of a finished run of exactly this scene, or empty.
  std::optional<std::filesystem::path> Find(const std::string& effectiveToml) const;

  std::size_t Size() const { return mByScene.size(); }
  /// Every indexed run: its scene.toml text and its directory.
  const std::map<std::string, std::filesystem::path>& Runs() const { return mByScene; }

 private:
  std::map<std::string, std::filesystem::path> mByScene;  ///< scene.toml text -> run directory
};

/// Whether the run in `dir` may stand for another run of its scene: it completed, its build is
/// deterministic and its physics version is this build's.
bool ReusableRun(const std::filesystem::path& dir);

/// Copies the files of the finished run in `from` into `caseDir` (result.json last, so that an
/// interrupted copy is no finished case) and writes caseDir/reused_from.txt naming `from`.
/// Throws InputError when a file cannot be copied.
void AdoptFinishedRun(const std::filesystem::path& from, const std::filesystem::path& caseDir);

/// Where a case's run was taken from (its reused_from.txt), or empty when it ran itself.
std::optional<std::string> ReusedFrom(const std::filesystem::path& caseDir);

}  // namespace repose
