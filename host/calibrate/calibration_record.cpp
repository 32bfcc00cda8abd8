#include "calibrate/calibration_record.h"

#include <cmath>

#include "common/text_format.h"

namespace repose {

const char* FidelityName(EFidelity f) { return f == EFidelity::Cheap ? "cheap" : "full"; }

bool SearchedInLog(const CalibrateParam& p) {
  SearchSettings s;
  s.lo = p.lo, s.hi = p.hi;
  return LogScale(s);
}

double OwnMean(const CalibrationAnswer& a) {
  double sum = 0.0;
  for (const double v : a.ownAnglesDeg) sum += v;
  return a.ownAnglesDeg.empty() ? NAN : sum / static_cast<double>(a.ownAnglesDeg.size());
}

std::string AnswerCommand(const CalibrateOptions& o, const CalibrationAnswer& a, const std::optional<double>& secondary) {
  std::string set;
  for (const std::string& s : o.overrides) set += " --set " + s;
  set += " --set " + o.params[0].key + "=" + FormatG(a.value, 6);
  if (secondary) set += " --set " + o.params[1].key + "=" + FormatG(*secondary, 6);
  return "repose run" + std::string(o.scenePath.empty() ? "" : " " + o.scenePath) + set;
}

}  // namespace repose
