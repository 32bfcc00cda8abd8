#include "report/machine.h"

#include <fstream>

namespace repose {

std::string MachineDescription() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  int processors = 0;
  while (std::getline(in, line)) {
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.pop_back();
    if (key == "processor") ++processors;
    if (key == "model name" && model.empty()) {
      model = line.substr(colon + 1);
      model.erase(0, model.find_first_not_of(' '));
    }
  }
  if (model.empty()) model = "unknown CPU";
  return processors > 0 ? model + " (" + std::to_string(processors) + " logical cores)" : model;
}

}  // namespace repose
