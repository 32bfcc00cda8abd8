#pragma once
/// What `repose calibrate` writes after every run: calibration.json (the value, its interval, every
/// run), calibrated.toml (the scene with the value set), curve.svg (the angle against the
/// parameter; with two parameters also iso.svg, the iso-angle curve) and report.md.

#include <optional>
#include <string>
#include <vector>

#include "batch/batch_runner.h"
#include "calibrate/calibrate_options.h"
#include "calibrate/calibration_record.h"
#include "calibrate/cheap_fidelity.h"

namespace repose {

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
