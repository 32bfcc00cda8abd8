#include "scene/scene_overrides.h"

#include <cctype>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <utility>

#include "common/input_error.h"
#include "scene/toml_reader.h"

namespace repose::detail {

namespace {

/// One step of a key path: a table key, optionally followed by array indices ("bodies[2]").
struct PathStep {
  std::string key;                 ///< empty when the step is a bare index ("bodies.2")
  std::vector<std::size_t> index;  ///< indices applied after the key, in order
};

/// Keys that say the same thing two ways; setting one drops the other.
constexpr std::pair<std::string_view, std::string_view> cAlternatives[] = {
    {"dt", "dt_rayleigh_fraction"},
    {"total_mass", "count"},
    {"radius", "spheres"},
};

bool AllDigits(std::string_view text) {
  if (text.empty()) return false;
  for (const char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

std::vector<PathStep> SplitPath(const std::string& key, const std::string& setting) {
  const auto bad = [&] { Fail("--set " + setting, "KEY must be a dotted path like simulation.dt or bodies[0].radius"); };
  std::vector<PathStep> steps;
  std::size_t begin = 0;
  while (begin <= key.size()) {
    const std::size_t dot = key.find('.', begin);
    const std::string_view segment = std::string_view(key).substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
    if (segment.empty()) bad();
    PathStep step;
    if (AllDigits(segment)) {
      step.index.push_back(std::stoul(std::string(segment)));
    } else {
      const std::size_t bracket = segment.find('[');
      step.key = std::string(segment.substr(0, bracket));
      if (step.key.empty()) bad();
      std::size_t at = bracket;
      while (at != std::string_view::npos && at < segment.size()) {
        const std::size_t close = segment.find(']', at);
        if (segment[at] != '[' || close == std::string_view::npos) bad();
        const std::string_view digits = segment.substr(at + 1, close - at - 1);
        if (!AllDigits(digits)) bad();
        step.index.push_back(std::stoul(std::string(digits)));
        at = close + 1;
      }
    }
    steps.push_back(std::move(step));
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  return steps;
}

void DropAlternative(toml::table& table, std::string_view key) {
  for (const auto& [a, b] : cAlternatives) {
    if (key == a) table.erase(b);
    if (key == b) table.erase(a);
  }
}

/// Replaces element `index` of `array` (which must exist) with the value.
void SetElement(toml::array& array, std::size_t index, const toml::node& value, const std::string& path) {
  if (index >= array.size()) {
    Fail(path, "no such element (the array has " + std::to_string(array.size()) + ")");
  }
  array.replace(array.cbegin() + static_cast<std::ptrdiff_t>(index), value);
}

void ApplyOne(toml::table& root, const std::string& setting) {
  const std::size_t equals = setting.find('=');
  if (equals == std::string::npos || equals == 0) {
    Fail("--set " + setting, "expected KEY=VALUE, e.g. --set simulation.threads=1");
  }
  const std::string key = setting.substr(0, equals);
  const toml::table parsedValue = ParseOverrideValue(setting.substr(equals + 1));
  const toml::node& value = *parsedValue.get("v");
  const std::vector<PathStep> steps = SplitPath(key, setting);

  // Walk down: `table` is where the current step's key lives; `array` is set when the previous step
  // ended on an array and this step is a bare index into it.
  toml::table* table = &root;
  toml::array* array = nullptr;
  std::string path;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const PathStep& step = steps[s];
    const bool last = s + 1 == steps.size();
    toml::node* node = nullptr;
    if (!step.key.empty()) {
      if (table == nullptr) Fail(path, "is an array; index it, e.g. " + path + "[0]");
      path = JoinPath(path, step.key);
      if (last && step.index.empty()) {
        table->insert_or_assign(step.key, value);
        DropAlternative(*table, step.key);
        return;
      }
      node = table->get(step.key);
      if (node == nullptr) {
        if (!step.index.empty()) Fail(path, "is not in the scene, so it has no elements to set; set the whole value");
        node = table->insert_or_assign(step.key, toml::table{}).first->second.as_table();
      }
    } else {
      if (array == nullptr) Fail(path, "is not an array; cannot index it with ." + std::to_string(step.index[0]));
    }
    // Follow the indices of this step.
    for (std::size_t i = 0; i < step.index.size(); ++i) {
      toml::array* current = step.key.empty() && i == 0 ? array : (node != nullptr ? node->as_array() : nullptr);
      if (current == nullptr) Fail(path, "is not an array, got " + DescribeValue(*node));
      const std::size_t index = step.index[i];
      const std::string elementPath = IndexPath(path, index);
      if (last && i + 1 == step.index.size()) {
        SetElement(*current, index, value, elementPath);
        return;
      }
      if (index >= current->size()) {
        Fail(elementPath, "no such element (the scene has " + std::to_string(current->size()) + ")");
      }
      node = current->get(index);
      path = elementPath;
    }
    table = node->as_table();
    array = node->as_array();
    if (table == nullptr && array == nullptr) {
      Fail(path, "is a value, not a table, got " + DescribeValue(*node));
    }
  }
}

}  // namespace

toml::table ParseOverrideValue(const std::string& valueText) {
  // The value is TOML when it parses as the right-hand side of exactly one key.
  try {
    const std::string document = "v = " + valueText + "\n";
    toml::table parsed = toml::parse(std::string_view(document), std::string_view("--set"));
    if (parsed.size() == 1 && parsed.get("v") != nullptr) return parsed;
  } catch (const toml::parse_error&) {
    // Not TOML: try the forms TOML refuses but a shell user means as numbers (".5", "+1.", "1E3").
  }
  toml::table result;
  char* end = nullptr;
  const double number = std::strtod(valueText.c_str(), &end);
  if (!valueText.empty() && end == valueText.c_str() + valueText.size() &&
      !std::isspace(static_cast<unsigned char>(valueText[0]))) {
    result.insert_or_assign("v", number);
  } else {
    result.insert_or_assign("v", valueText);  // a bare word: cylinder, steel
  }
  return result;
}

void ApplyOverrides(toml::table& root, const std::vector<std::string>& overrides) {
  for (const std::string& setting : overrides) ApplyOne(root, setting);
}

}  // namespace repose::detail
