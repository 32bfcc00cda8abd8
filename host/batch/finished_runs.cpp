#include "batch/finished_runs.h"

#include <nlohmann/json.hpp>

#include "common/files.h"
#include "common/input_error.h"
#include "dem/physics_version.h"

namespace repose {

namespace fs = std::filesystem;

namespace {

constexpr const char* cReusedFromFile = "reused_from.txt";

}  // namespace

bool ReusableRun(const fs::path& dir) {
  std::error_code error;
  if (!fs::is_regular_file(dir / "result.json", error) || !fs::is_regular_file(dir / "scene.toml", error)) return false;
  try {
    const nlohmann::json result = nlohmann::json::parse(ReadWholeFile(dir / "result.json"));
    // Results written before the stamp are version 1: no golden hash moved between 2026-12-13
    // (df65d35), before the first committed batch ran, and the stamp's introduction.
    return result.value("end", std::string()) == "completed" &&
           result.value("build", std::string()).find("deterministic=on") != std::string::npos &&
           result.value("physics_version", 1) == dem::cPhysicsVersion;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

FinishedRuns::FinishedRuns(const std::vector<fs::path>& dirs) {
  for (const fs::path& dir : dirs) {
    std::error_code error;
    if (!fs::is_directory(dir, error)) throw InputError("--reuse " + dir.string() + ": no such directory");
    Add(dir);
  }
}

void FinishedRuns::Add(const fs::path& dir) {
  std::error_code error;
  for (fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, error), end;
       !error && it != end; it.increment(error)) {
    if (it->path().filename() != "scene.toml") continue;
    const fs::path runDir = it->path().parent_path();
    if (ReusableRun(runDir)) mByScene.emplace(ReadWholeFile(it->path()), runDir);
  }
}

std::optional<fs::path> FinishedRuns::Find(const std::string& effectiveToml) const {
  const auto found = mByScene.find(effectiveToml);
  if (found == mByScene.end()) return std::nullopt;
  return found->second;
}

void AdoptFinishedRun(const fs::path& from, const fs::path& caseDir) {
  std::error_code error;
  fs::create_directories(caseDir, error);
  const auto copy = [&](const fs::path& file) {
    fs::copy_file(file, caseDir / file.filename(), fs::copy_options::overwrite_existing, error);
    if (error) throw InputError(caseDir.string() + ": cannot copy " + file.string() + " (" + error.message() + ")");
  };
  fs::remove(caseDir / "result.json", error);
  // The run's own files (a VTK series in a folder stays where it is: the report links no frame).
  for (const fs::directory_entry& entry : fs::directory_iterator(from, error)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || name == "result.json" || name == cReusedFromFile || name.rfind("checkpoint.bin", 0) == 0) continue;
    copy(entry.path());
  }
  if (error) throw InputError(from.string() + ": cannot list (" + error.message() + ")");
  fs::remove(caseDir / "checkpoint.bin", error);
  // Relative, so that a committed batch names its source wherever it is cloned.
  const fs::path source = fs::absolute(from).lexically_normal().lexically_relative(fs::absolute(caseDir).lexically_normal());
  WriteFileAtomically(caseDir / cReusedFromFile, (source.empty() ? from : source).string() + "\n");
  copy(from / "result.json");
}

std::optional<std::string> ReusedFrom(const fs::path& caseDir) {
  std::error_code error;
  if (!fs::is_regular_file(caseDir / cReusedFromFile, error)) return std::nullopt;
  std::string text = ReadWholeFile(caseDir / cReusedFromFile);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

}  // namespace repose
