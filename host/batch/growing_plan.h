#pragma once
/// The plan of a batch that grows as it goes (a calibration asks for runs step by step): each case
/// once, by its name, so a step that asks again for a run already planned gets the same case.

#include <map>
#include <string>
#include <vector>

#include "batch/batch_case.h"

namespace repose {

class GrowingPlan {
 public:
  /// The index of the case `name`, planned now (as PlanRunCase plans it) if it is new.
  std::size_t Add(const std::string& scenePath, const std::vector<std::string>& overrides, const std::filesystem::path& casesDir,
                  const std::string& name, const std::string& label);
  const std::vector<BatchCase>& Cases() const { return mCases; }

 private:
  std::vector<BatchCase> mCases;
  std::map<std::string, std::size_t> mIndex;
};

}  // namespace repose
