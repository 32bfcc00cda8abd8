#include "calibrate/calibrate_options.h"

#include "batch/case_lists.h"
#include "common/input_error.h"

namespace repose {

CalibrateParam ParseRange(const std::string& key, const std::string& text, const std::string& option) {
  std::vector<double> numbers;
  const std::string what = " (give LO,HI for --param " + key + ")";
  for (const std::string& item : SplitCommaList(text, option, "0.002,0.05")) {
    numbers.push_back(ParseFiniteNumber(item, option, what.c_str()));
  }
  if (numbers.size() != 2) throw InputError(option + ": give LO,HI (two numbers), got \"" + text + "\"");
  if (!(numbers[0] < numbers[1])) throw InputError(option + ": LO must be below HI, got \"" + text + "\"");
  return {key, numbers[0], numbers[1]};
}

}  // namespace repose
