#include "fidelity/fidelity_text.h"

#include <algorithm>
#include <cmath>

#include "batch/case_lists.h"
#include "common/text_format.h"

namespace repose {

namespace {

const auto F = Format;

}  // namespace

std::string Joined(const std::vector<std::string>& items, const char* sep) {
  std::string text;
  for (const std::string& item : items) {
    if (!text.empty()) text += sep;
    text += item;
  }
  return text;
}

std::string RunCommand(const FidelityOptions& options, const FidelityVariant& v) {
  std::string command = "repose run";
  if (!options.scenePath.empty()) command += " " + options.scenePath;
  // The variant's own value of a key replaces the user's (it was derived from it).
  std::vector<std::string> sets;
  for (const std::string& user : options.overrides) {
    const std::string key = user.substr(0, user.find('=') + 1);
    if (std::none_of(v.sets.begin(), v.sets.end(), [&](const std::string& own) { return own.rfind(key, 0) == 0; })) {
      sets.push_back(user);
    }
  }
  sets.insert(sets.end(), v.sets.begin(), v.sets.end());
  if (!sets.empty()) {
    command += ' ';  // appended apart: GCC 12 warns (-Wrestrict, a false alarm) on " " + text here
    command += SetsText(sets);
  }
  if (v.dScale != 1.0) command += " --set repose.d=<" + FormatG(v.dScale, 6) + " x d>";
  return command;
}

/// "0.42" for a finite bound, "none" when no seed scatter was measured (one seed).
std::string GroupText(const FidelityOptions& options, double dMm) {
  if (options.ownGrain) return "the own grain";
  std::string text("d = ");
  text += FormatG(dMm, 6);
  text += " mm";
  return text;
}

std::string BoundText(double bound) { return std::isfinite(bound) ? F("%.2f", bound) : std::string("none"); }

std::string ErrorText(const FidelityPoint& p, bool oneSeedForm, bool reference) {
  if (p.Broke()) return "broke (" + std::to_string(p.failed) + " failed)";
  std::string text;
  if (!reference) {
    text = F("%+.2f", p.errorDeg) + " ± " + F("%.2f", p.seErrorDeg);
    if (p.withinScatter) text += " (within seed scatter)";
    if (oneSeedForm) text += ", worst run " + F("%+.2f", p.worstSingleDeg);
  } else {
    text = "worst run " + F("%+.2f", p.worstSingleDeg) + " against its other seeds";
  }
  return text + "; bound " + BoundText(p.boundDeg);
}

}  // namespace repose
