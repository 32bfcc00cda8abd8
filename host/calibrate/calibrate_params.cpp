#include "calibrate/calibrate_params.h"

#include <algorithm>

#include "batch/batch_case.h"
#include "common/input_error.h"
#include "common/text_format.h"
#include "scene/scene_file.h"

namespace repose {

std::string Override(const std::string& key, double value) { return key + "=" + FormatG(value, 6); }

std::string ShortKey(const std::string& key) {
  const std::size_t dot = key.find_last_of('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

std::string DirKey(std::string key) {
  for (char& c : key)
    if (c == '[' || c == ']' || c == '/' || c == ' ') c = '.';
  return key;
}

std::string TomlPath(const std::string& key) {
  std::string path;
  std::size_t begin = 0;
  while (begin <= key.size()) {
    const std::size_t dot = std::min(key.find('.', begin), key.size());
    const std::string part = key.substr(begin, dot - begin);
    const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    path += index ? "[" + part + "]" : (path.empty() ? "" : ".") + part;
    begin = dot + 1;
  }
  return path;
}

void CheckParamKeys(const CalibrateOptions& o) {
  for (const CalibrateParam& p : o.params) {
    std::vector<std::string> lo = o.overrides, hi = o.overrides;
    lo.push_back(Override(p.key, p.lo));
    hi.push_back(Override(p.key, p.hi));
    if (ParseBatchScene(o.scenePath, lo).effectiveToml == ParseBatchScene(o.scenePath, hi).effectiveToml) {
      throw InputError("--param " + p.key + ": setting it to " + FormatG(p.lo, 6) + " and " + FormatG(p.hi, 6) +
                       " gives the same scene; it is not a parameter of this scene");
    }
  }
}

}  // namespace repose
