#pragma once
/// What `repose calibrate` writes after every run: calibration.json (the value, its interval, every
/// run), calibrated.toml (the scene with the value set), curve.svg (the angle against the
/// parameter; with two parameters also iso.svg, the iso-angle curve) and report.md.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "batch/batch_runner.h"
#include "calibrate/calibrate_options.h"
#include "calibrate/calibration_search.h"
#include "calibrate/cheap_fidelity.h"

namespace repose {

/// One planned run of the calibration.
struct CalibrationRunKey {
  std::size_t curve = 0;  ///< which search: 0 for one parameter, the iso point for two
  double value = 0.0;     ///< of the first parameter
  EFidelity fidelity = EFidelity::Full;
  std::uint64_t seed = 0;
  std::string phase;      ///< "grid", "refine", "confirm"
};

/// One search: the whole calibration with one parameter, one point of the iso curve with two.
struct CurveSearch {
  std::optional<double> secondary;           ///< the second parameter's value, with two
  std::vector<CalibrationPoint> history;     ///< the values run so far
  std::optional<CalibrationAnswer> answer;
  std::string error;                         ///< why the search could not give the target
  double targetDeg = 0.0;
};

class CalibrationFiles final : public BatchReport {
 public:
  CalibrationFiles(const CalibrateOptions& options, std::optional<CheapFidelity> cheap, std::string calibratedToml);

  std::vector<CalibrationRunKey>& Keys() { return mKeys; }
  std::vector<CurveSearch>& Curves() { return mCurves; }
  void SetCalibratedToml(std::string toml) { mCalibratedToml = std::move(toml); }

  void Write(const BatchState& state) override;
  std::string Describe(const CaseResult& result) const override;

 private:
  const CalibrateOptions& mOptions;
  std::optional<CheapFidelity> mCheap;
  std::string mCalibratedToml;
  std::vector<CalibrationRunKey> mKeys;
  std::vector<CurveSearch> mCurves;
  std::string mMachine;
};

}  // namespace repose
