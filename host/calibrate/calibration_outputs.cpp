#include "calibrate/calibration_outputs.h"

#include <filesystem>

#include "calibrate/calibration_json.h"
#include "calibrate/calibration_plots.h"
#include "calibrate/calibration_report.h"
#include "common/files.h"
#include "common/text_format.h"
#include "report/machine.h"

namespace repose {

namespace fs = std::filesystem;

CalibrationFiles::CalibrationFiles(const CalibrateOptions& options, std::optional<CheapFidelity> cheap, std::string calibratedToml)
    : mOptions(options), mCheap(std::move(cheap)), mCalibratedToml(std::move(calibratedToml)), mMachine(MachineDescription()) {}

std::string CalibrationFiles::Describe(const CaseResult& result) const {
  return result.failed ? "broke (" + result.failure + ")" : Format("alpha %.3f deg", result.alphaDeg);
}

void CalibrationFiles::Write(const BatchState& state) {
  const fs::path dir(mOptions.outDir);
  WriteFileAtomically(dir / "calibration.json", CalibrationJson(mOptions, mCheap, mKeys, mCurves, state, mMachine));
  WriteFileAtomically(dir / "curve.svg", CurveSvg(mOptions, mCurves));
  if (mOptions.params.size() == 2) WriteFileAtomically(dir / "iso.svg", IsoSvg(mOptions, mCurves));
  WriteFileAtomically(dir / "report.md", CalibrationReport(mOptions, mCheap, mKeys, mCurves, state, mMachine));
  if (!mCalibratedToml.empty()) WriteFileAtomically(dir / "calibrated.toml", mCalibratedToml);
}

}  // namespace repose
