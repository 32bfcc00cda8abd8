#include "scene/toml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "common/input_error.h"

namespace repose::detail {

namespace {

/// Longest value text quoted in an error line; longer arrays are cut with "..." so the line stays one line.
constexpr std::size_t cMaxValueText = 80;

/// Edit distance, for "did you mean" suggestions on unknown keys.
std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string QuoteString(std::string_view text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += EscapeControl(std::string_view(&c, 1));
  }
  return quoted + "\"";
}

}  // namespace

void Fail(const std::string& path, const std::string& message) {
  throw InputError(path.empty() ? message : path + ": " + message);
}

std::string FormatNumber(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string DescribeValue(const toml::node& node) {
  if (const auto* s = node.as_string()) return QuoteString(s->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return FormatNumber(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (node.is_table()) return "a table";
  if (const auto* array = node.as_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < array->size(); ++i) {
      if (i > 0) text += ", ";
      text += DescribeValue(*array->get(i));
      if (text.size() > cMaxValueText) return text + ", ...]";
    }
    return text + "]";
  }
  std::ostringstream other;  // dates and times
  node.visit([&](const auto& concrete) { other << concrete; });
  return other.str();
}

std::string EscapeControl(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (byte < 0x20 || byte == 0x7f) {
      const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[byte >> 4];
      out += hex[byte & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

double SafeLength(const double* components, int count) {
  double largest = 0.0;
  for (int k = 0; k < count; ++k) largest = std::max(largest, std::fabs(components[k]));
  if (largest == 0.0) return 0.0;
  double sum = 0.0;
  for (int k = 0; k < count; ++k) sum += (components[k] / largest) * (components[k] / largest);
  return largest * std::sqrt(sum);
}

std::string JoinPath(std::string_view base, std::string_view key) {
  const std::string safeKey = EscapeControl(key);
  if (base.empty()) return safeKey;
  std::string path(base);
  path += '.';
  path += safeKey;
  return path;
}

std::string IndexPath(std::string_view base, std::size_t index) {
  return std::string(base) + "[" + std::to_string(index) + "]";
}

void CheckPositive(const std::string& path, double value) {
  if (!(value > 0.0)) Fail(path, "must be > 0, got " + FormatNumber(value));
}

void CheckNonNegative(const std::string& path, double value) {
  if (!(value >= 0.0)) Fail(path, "must be >= 0, got " + FormatNumber(value));
}

void CheckRange(const std::string& path, double value, double lo, double hi, std::string_view brackets) {
  const bool loOpen = brackets.size() == 2 && brackets[0] == '(';
  const bool hiOpen = brackets.size() == 2 && brackets[1] == ')';
  const bool aboveLo = loOpen ? value > lo : value >= lo;
  const bool belowHi = hiOpen ? value < hi : value <= hi;
  if (aboveLo && belowHi) return;
  Fail(path, std::string("must be in ") + (loOpen ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) +
                 (hiOpen ? ")" : "]") + ", got " + FormatNumber(value));
}

TableReader::TableReader(const toml::table& table, std::string path) : mTable(table), mPath(std::move(path)) {}

bool TableReader::Has(std::string_view key) { return Node(key) != nullptr; }

const toml::node* TableReader::Node(std::string_view key) {
  if (std::find(mAsked.begin(), mAsked.end(), key) == mAsked.end()) mAsked.emplace_back(key);
  return mTable.get(key);
}

std::optional<double> TableReader::Number(std::string_view key) {
  const toml::node* node = Node(key);
  if (node == nullptr) return std::nullopt;
  if (!node->is_number()) Fail(KeyPath(key), "must be a number, got " + DescribeValue(*node));
  const double value = node->value<double>().value_or(NAN);
  if (!std::isfinite(value)) Fail(KeyPath(key), "must be finite, got " + DescribeValue(*node));
  return value;
}

double TableReader::RequiredNumber(std::string_view key) {
  const std::optional<double> value = Number(key);
  if (!value) Missing(key);
  return *value;
}

std::optional<std::int64_t> TableReader::Integer(std::string_view key) {
  const toml::node* node = Node(key);
  if (node == nullptr) return std::nullopt;
  // A whole float (threads = 2.0, typed by a script) is accepted; 2.5 is not.
  if (const auto* f = node->as_floating_point()) {
    const double value = f->get();
    if (std::isfinite(value) && value == std::floor(value) && std::fabs(value) < 9.0e15) {
      return static_cast<std::int64_t>(value);
    }
  }
  if (!node->is_integer()) Fail(KeyPath(key), "must be an integer, got " + DescribeValue(*node));
  return node->as_integer()->get();
}

std::optional<std::string> TableReader::String(std::string_view key) {
  const toml::node* node = Node(key);
  if (node == nullptr) return std::nullopt;
  if (!node->is_string()) Fail(KeyPath(key), "must be a string, got " + DescribeValue(*node));
  return node->as_string()->get();
}

std::string TableReader::RequiredString(std::string_view key) {
  std::optional<std::string> value = String(key);
  if (!value) Missing(key);
  return *value;
}

std::optional<dem::Vec3> TableReader::Vector(std::string_view key) {
  const toml::node* node = Node(key);
  if (node == nullptr) return std::nullopt;
  const std::vector<double> v = NumberArray(*node, KeyPath(key), 3);
  return dem::Vec3{v[0], v[1], v[2]};
}

dem::Vec3 TableReader::RequiredVector(std::string_view key) {
  const std::optional<dem::Vec3> value = Vector(key);
  if (!value) Missing(key);
  return *value;
}

std::optional<dem::Quat> TableReader::Quaternion(std::string_view key) {
  const toml::node* node = Node(key);
  if (node == nullptr) return std::nullopt;
  const std::vector<double> q = NumberArray(*node, KeyPath(key), 4);
  return dem::Quat{q[0], q[1], q[2], q[3]};
}

const toml::table* TableReader::Table(std::string_view key) {
  const toml::node* node = Node(key);
  if (node == nullptr) return nullptr;
  if (!node->is_table()) Fail(KeyPath(key), "must be a table, got " + DescribeValue(*node));
  return node->as_table();
}

const toml::array* TableReader::Array(std::string_view key) {
  const toml::node* node = Node(key);
  if (node == nullptr) return nullptr;
  if (!node->is_array()) Fail(KeyPath(key), "must be an array, got " + DescribeValue(*node));
  return node->as_array();
}

void TableReader::Missing(std::string_view key) const { Fail(KeyPath(key), "missing key"); }

void TableReader::RejectUnknown(std::string_view hint) const {
  for (const auto& [key, node] : mTable) {
    const std::string_view name = key.str();
    if (std::find(mAsked.begin(), mAsked.end(), name) != mAsked.end()) continue;
    std::string message = "unknown key";
    if (!hint.empty()) {
      message += " (" + std::string(hint) + ")";
    } else {
      // Suggest the nearest key the converter knows, when it is close enough to be a typo.
      const std::string* best = nullptr;
      std::size_t bestDistance = std::max<std::size_t>(2, name.size() / 3) + 1;
      for (const std::string& known : mAsked) {
        const std::size_t distance = EditDistance(name, known);
        if (distance < bestDistance) {
          bestDistance = distance;
          best = &known;
        }
      }
      if (best != nullptr) message += " (did you mean \"" + *best + "\"?)";
    }
    Fail(KeyPath(name), message);
  }
}

std::vector<double> NumberArray(const toml::node& node, const std::string& path, std::size_t count) {
  const toml::array* array = node.as_array();
  const auto fail = [&] {
    Fail(path, "must be an array of " + std::to_string(count) + " numbers, got " + DescribeValue(node));
  };
  if (array == nullptr || array->size() != count) fail();
  std::vector<double> values;
  for (const toml::node& element : *array) {
    if (!element.is_number()) fail();
    const double value = element.value<double>().value_or(NAN);
    if (!std::isfinite(value)) fail();
    values.push_back(value);
  }
  return values;
}

}  // namespace repose::detail
