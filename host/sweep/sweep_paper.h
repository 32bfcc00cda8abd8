#pragma once
/// The paper's Table 3 (27 runs: d = 0 .. 7 mm and 7.6 mm, three repetitions each) and the fit it
/// prints. The table is tests/data/paper_table3.csv, embedded in the program at configure time, so
/// the sweep can compare against it without the paper's files.

#include <string_view>
#include <vector>

#include "sweep/sweep_table.h"

namespace repose {

/// The quadratic the paper prints beside Table 3 (rounded; refitting its table gives a2 = -12.213,
/// a1 = 28.051, a0 = 5.7117, R^2 = 0.99277).
struct PaperPrintedFit {
  static constexpr double a2 = -12.214;  ///< (unit: deg)
  static constexpr double a1 = 28.052;   ///< (unit: deg)
  static constexpr double a0 = 5.7117;   ///< (unit: deg)
  static constexpr double r2 = 0.9928;   ///< (unit: 1)
};

/// The embedded CSV text (columns d_mm,d_over_dmax,alpha_x_deg,alpha_z_deg,alpha_mean_deg,repetition).
std::string_view PaperTable3Text();

/// d_max of the paper's grains: two spheres of radius 3.8 mm touching (unit: mm).
inline constexpr double cPaperDmaxMm = 7.6;

/// The paper's 27 rows, parsed once, with dOverDmax = d / 7.6 mm exactly. The table prints it
/// rounded (0.132 for 1 mm), but the paper's fit was made from the exact ratio: only that
/// reproduces its coefficients (the rounded column gives a0 = 5.7084, not 5.7117).
const std::vector<Table3Row>& PaperTable3Rows();

}  // namespace repose
