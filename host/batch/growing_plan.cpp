#include "batch/growing_plan.h"

namespace repose {

std::size_t GrowingPlan::Add(const std::string& scenePath, const std::vector<std::string>& overrides,
                             const std::filesystem::path& casesDir, const std::string& name, const std::string& label) {
  const auto known = mIndex.find(name);
  if (known != mIndex.end()) return known->second;
  mIndex[name] = mCases.size();
  mCases.push_back(PlanRunCase(scenePath, overrides, casesDir, name, label));
  return mCases.size() - 1;
}

}  // namespace repose
