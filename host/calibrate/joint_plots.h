#pragma once
/// The joint calibration's plots: region.svg (the 95% and 68% regions over every run, with each
/// target's iso-line) and maps.svg (each measurement's fitted surface over the two ranges).

#include <optional>
#include <string>
#include <vector>

#include "calibrate/calibrate_options.h"
#include "calibrate/joint_search.h"

namespace repose {

struct JointPlotData {
  const CalibrateOptions* options = nullptr;
  std::array<bool, 2> log{};
  const std::vector<JointRun>* runs = nullptr;
  const JointAnswer* answer = nullptr;   ///< none before the search ends
  const JointModel* global = nullptr;    ///< the fit of every run; none before it can be made
  const JointRegion* globalRegion = nullptr;
};

std::string RegionSvg(const JointPlotData& d);
std::string MapsSvg(const JointPlotData& d);

}  // namespace repose
