#pragma once
/// One case of a batch command (sweep, fidelity, calibration): a `repose run` command line, the
/// scene it will run, and what its result.json says once it has run.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace repose {

struct SceneFile;

struct BatchCase {
  std::string name;               ///< directory under DIR/cases
  std::string label;              ///< for progress lines: "d = 7.6 mm, seed 2"
  std::filesystem::path dir;      ///< DIR/cases/<name>
  std::vector<std::string> args;  ///< `repose run ...` arguments
  std::string effectiveToml;      ///< the scene the case runs, as `repose run` writes scene.toml
};

/// What a finished case's result.json says.
struct CaseResult {
  bool failed = false;                 ///< the run ended "failed" (its physics, not its process) or "refused"
  bool refused = false;                ///< its setup checks refused the scene: nothing was stepped
  std::string failure;                 ///< why, when failed
  double alphaXDeg = 0.0, alphaZDeg = 0.0, alphaDeg = 0.0;  ///< (unit: deg); 0 when failed
  std::optional<double> alphaFitDeg;   ///< (unit: deg)
  std::optional<std::int64_t> excludedGrains;
  std::optional<double> bulkDensity;        ///< bulk_density_kg_m3: the fill before the lift (unit: kg/m^3)
  std::optional<double> fillHeight;         ///< fill_height_m (unit: m)
  std::optional<double> fillMass;           ///< fill_mass_kg (unit: kg)
  std::optional<double> pileTopHeight;      ///< pile_top_height_m (unit: m)
  std::optional<double> footprintDiameter;  ///< pile_footprint_diameter_m (unit: m)
  std::optional<double> strayShare;         ///< stray_share (unit: 1)
  std::optional<double> wallSeconds;   ///< stepping time (unit: s)
  std::optional<double> cpuSeconds;    ///< its CPU time (unit: s)
  double steps = 0.0;
  double sphereSteps = 0.0;            ///< spheres x steps: cost without the machine
  double simulatedSeconds = 0.0;       ///< (unit: s)
  bool stoppedAtRest = false;
  std::optional<std::string> reusedFrom;  ///< the finished run it was taken from (finished_runs.h), if any
  std::map<std::string, double> numbers;  ///< every number at the top of result.json, by its key (a joint calibration's measurements)
};

/// A case that runs `repose run [scenePath] --set <overrides>... --out <casesDir/name> --no-progress`.
/// The scene is parsed here exactly as the case will parse it (bad input fails before anything
/// runs); `outFile` gets it when not null. Throws InputError.
BatchCase PlanRunCase(const std::string& scenePath, const std::vector<std::string>& overrides,
                      const std::filesystem::path& casesDir, std::string name, std::string label,
                      SceneFile* outFile = nullptr);

/// The scene file, or the paper's scene when `scenePath` is empty. Throws InputError.
SceneFile ParseBatchScene(const std::string& scenePath, const std::vector<std::string>& overrides);

/// The batch overrides every case gets, in order: threads=1 first (so that a user's --set
/// simulation.threads=N still wins), the user's, then the case's own (so that they are the
/// batch's).
std::vector<std::string> CaseOverrides(const std::vector<std::string>& user, const std::vector<std::string>& own);

/// Refuses a --set of a key the batch sets itself: repose.d (use --d) and simulation.seed (use --seeds).
void RejectBatchKeys(const std::vector<std::string>& overrides, const std::string& noun);

/// The case's result from its result.json, or empty (with `outWhy`) when it has none that counts:
/// a completed run with a pile angle, or, with `failedRunsCount`, a run whose physics failed.
std::optional<CaseResult> ReadCaseResult(const BatchCase& batchCase, bool failedRunsCount, std::string& outWhy);

}  // namespace repose
