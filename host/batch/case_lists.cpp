#include "batch/case_lists.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "common/input_error.h"
#include "common/text_format.h"

namespace repose {

std::vector<std::string> SplitCommaList(const std::string& text, const std::string& option, const char* example) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (item.empty()) throw InputError(option + ": empty item in \"" + text + "\"; expected a list like " + example);
    items.push_back(item);
    if (comma == std::string::npos) return items;
    begin = comma + 1;
  }
}

double ParseFiniteNumber(const std::string& item, const std::string& option, const char* what) {
  char* end = nullptr;
  const double value = std::strtod(item.c_str(), &end);
  if (end != item.c_str() + item.size() || !std::isfinite(value)) {
    throw InputError(option + ": not a number" + what + ", got \"" + item + "\"");
  }
  return value;
}

std::vector<double> ParseDListMm(const std::string& text, const std::string& option) {
  std::vector<double> values;
  for (const std::string& item : SplitCommaList(text, option, "0,1,7.6 (mm)")) {
    const double value = ParseFiniteNumber(item, option, " of mm");
    if (value < 0.0) throw InputError(option + ": d must be >= 0 mm, got " + item);
    // The case directory and --set repose.d carry 6 significant digits; keep exactly those.
    values.push_back(std::strtod(FormatG(value, 6).c_str(), nullptr));
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

std::vector<std::uint64_t> ParseSeedList(const std::string& text, const std::string& option) {
  std::vector<std::uint64_t> values;
  for (const std::string& item : SplitCommaList(text, option, "1,2,3")) {
    const bool digits = std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; });
    errno = 0;
    const unsigned long long value = digits ? std::strtoull(item.c_str(), nullptr, 10) : 0;
    if (!digits || errno == ERANGE) throw InputError(option + ": not a non-negative integer seed, got \"" + item + "\"");
    values.push_back(value);
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

std::vector<double> ParseNumberList(const std::string& text, const std::string& option) {
  std::vector<double> values;
  for (const std::string& item : SplitCommaList(text, option, "0.4,0.6")) {
    const double value = ParseFiniteNumber(item, option, "");
    if (!(value > 0.0)) throw InputError(option + ": must be > 0, got " + item);
    values.push_back(value);
  }
  return values;
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string temporaries.
std::string CaseDirName(CaseGroup dMm, std::uint64_t seed) {
  std::string name(dMm ? "d" : "grain");
  if (dMm) name += FormatG(*dMm, 6);
  name += "_s";
  name += std::to_string(seed);
  return name;
}

std::string DSeedLabel(CaseGroup dMm, std::uint64_t seed) {
  std::string label(dMm ? "d = " : "own grain, seed ");
  if (dMm) {
    label += FormatG(*dMm, 6);
    label += " mm, seed ";
  }
  label += std::to_string(seed);
  return label;
}

std::string DOverride(double dMm) {
  std::string setting("repose.d=");
  setting += FormatG(dMm / 1000.0, 15);
  return setting;
}

std::vector<std::string> GroupOverrides(CaseGroup dMm) {
  if (!dMm) return {};
  return {DOverride(*dMm)};
}

std::vector<CaseGroup> CaseGroups(const std::vector<double>& dMm, bool dGiven, bool ownGrain, const std::string& sceneName) {
  if (!ownGrain) return std::vector<CaseGroup>(dMm.begin(), dMm.end());
  if (dGiven) {
    throw InputError("--d: sets repose.d, the two-sphere grain's centre distance, but " + sceneName +
                     " gives its own grain ([repose.grain]); leave out --d: its seeds are the one case group");
  }
  return {CaseGroup{}};
}

std::string JoinNumbers(const std::vector<double>& values) {
  std::string text;
  for (const double v : values) {
    if (!text.empty()) text += ',';
    text += FormatG(v, 6);
  }
  return text;
}

std::string JoinSeeds(const std::vector<std::uint64_t>& seeds) {
  std::string text;
  for (const std::uint64_t s : seeds) {
    if (!text.empty()) text += ',';
    text += std::to_string(s);
  }
  return text;
}

}  // namespace repose
