#pragma once
/// What a joint calibration writes after every run: calibration.json (the two values, their joint
/// region, the sensitivity of every measurement, every run), calibrated.toml (the scene with both
/// values set), region.svg (the region over every run, with each target's iso-line), maps.svg
/// (each measurement's fitted surface over the two ranges: the sensitivity map) and report.md.

#include <string>

#include "batch/batch_runner.h"
#include "calibrate/calibrate_options.h"
#include "calibrate/joint_search.h"

namespace repose {

/// The fit of every run as the maps show it: the grid's surface, and its Jacobian where the
/// answer is (or the ranges' centre before there is one).
struct JointSensitivity {
  bool fitted = false;
  Point2 at{};                              ///< in u
  std::vector<double> sd;                   ///< one run's sd of each measurement
  std::vector<std::array<double, 2>> perU;  ///< d m_i / d u_j
  std::vector<std::array<double, 2>> scaled;  ///< ... x the range of u_j / sd_i: sds over the range
  JointSeparation separation;               ///< of the first two measurements, for a 3-run lab mean
};

class JointFiles final : public BatchReport {
 public:
  explicit JointFiles(const CalibrateOptions& options);

  /// Takes the search's runs, answer and maps as they are now; `error`: why it cannot go on.
  void Update(const JointSearch& search, const std::string& error);
  const std::string& Error() const { return mError; }
  void SetCalibratedToml(std::string toml) { mCalibratedToml = std::move(toml); }

  void Write(const BatchState& state) override;
  std::string Describe(const CaseResult& result) const override;

 private:
  const CalibrateOptions& mOptions;
  std::vector<JointRun> mRuns;
  std::optional<JointAnswer> mAnswer;
  std::optional<JointModel> mGlobal;
  JointSensitivity mSensitivity;
  JointRegion mGlobalRegion;
  std::array<bool, 2> mLog{};
  std::string mError;
  std::string mCalibratedToml;
  std::string mMachine;
};

/// One line: both values, their 95% ranges, and whether the targets fix them.
std::string JointAnswerLine(const CalibrateOptions& o, const JointAnswer& a);

}  // namespace repose
