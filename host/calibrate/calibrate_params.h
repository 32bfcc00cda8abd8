#pragma once
/// The scene keys a calibration sets: their --set text, their short and directory-safe names, their
/// toml++ path, the check that each is a parameter of the scene, and their values read back from a
/// finished run's scene.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/calibrate_options.h"

namespace repose {

/// "KEY=VALUE" with 6 significant digits: the value searched is the value run.
std::string Override(const std::string& key, double value);
/// "interactions.0.rolling_friction" -> "rolling_friction": for labels.
std::string ShortKey(const std::string& key);
/// A directory-safe form of a key: brackets, slashes and spaces become dots.
std::string DirKey(std::string key);
/// "interactions.0.rolling_friction" -> "interactions[0].rolling_friction": a toml++ path.
std::string TomlPath(const std::string& key);
/// The checks every calibration makes of its options: the CPU budget, the seeds, the jobs, and no
/// seed set by --set or --param. Throws InputError.
void CheckRunOptions(const CalibrateOptions& o);
/// Each --param must be a scene key that takes both ends of its range. Throws InputError.
void CheckParamKeys(const CalibrateOptions& o);

/// A finished run (one under --reuse) as a point of a calibration: its scene's value of each
/// parameter, in their order, and its seed.
struct ReusedPoint {
  std::vector<double> values;
  std::uint64_t seed = 0;
};
/// The point of a finished run's scene text. None when the text is not TOML, a parameter or the
/// seed is missing, the seed is negative, or a value lies outside its parameter's range: no run of
/// the calibration could have that scene.
std::optional<ReusedPoint> ReadReusedPoint(const std::string& sceneText, const std::vector<CalibrateParam>& params);

}  // namespace repose
