#pragma once
/// Host-internal: typed, path-aware reading of one TOML table, for the scene converters.
/// Includes toml++, so only host .cpp files include it (never a header that tests include).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "dem/vec3.h"

namespace repose::detail {

/// Throws InputError("<path>: <message>").
[[noreturn]] void Fail(const std::string& path, const std::string& message);

/// Shortest text that reads back as the same double ("-0.001", "2.5", "1e-05").
std::string FormatNumber(double value);

/// A TOML value as it would be written in the file: 1.5, "stell", [0, 1, 0], a table.
std::string DescribeValue(const toml::node& node);

/// "<base>.<key>", or just "<key>" at the top level.
std::string JoinPath(std::string_view base, std::string_view key);

/// Text from the file made safe for a one-line message: control characters (and NUL) as \n, \r,
/// \t or \xNN, so a key or name can neither split nor cut the line.
std::string EscapeControl(std::string_view text);

/// Length of a vector of `count` finite components without overflow or underflow (the largest
/// component is factored out first).
double SafeLength(const double* components, int count);

/// "<base>[index]".
std::string IndexPath(std::string_view base, std::size_t index);

/// Range checks that fail with "<path>: must be ..., got <value>".
void CheckPositive(const std::string& path, double value);
void CheckNonNegative(const std::string& path, double value);
/// lo <= value < hi, or lo < value <= hi, etc., as the brackets say; e.g. CheckRange(p, e, 0, 1, "(]").
void CheckRange(const std::string& path, double value, double lo, double hi, std::string_view brackets);

/// Reads the keys of one table by name, remembering which it was asked for, so that RejectUnknown
/// can report any key the converter did not use (a typo) and suggest the nearest known one.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string path);

  const std::string& Path() const { return mPath; }
  std::string KeyPath(std::string_view key) const { return JoinPath(mPath, key); }
  bool Has(std::string_view key);

  /// The raw node, or nullptr when the key is absent.
  const toml::node* Node(std::string_view key);

  std::optional<double> Number(std::string_view key);  ///< integer or float, finite
  double RequiredNumber(std::string_view key);
  std::optional<std::int64_t> Integer(std::string_view key);
  std::optional<std::string> String(std::string_view key);
  std::string RequiredString(std::string_view key);
  std::optional<dem::Vec3> Vector(std::string_view key);  ///< [x, y, z]
  dem::Vec3 RequiredVector(std::string_view key);
  std::optional<dem::Quat> Quaternion(std::string_view key);  ///< [w, x, y, z]
  const toml::table* Table(std::string_view key);
  const toml::array* Array(std::string_view key);

  /// Fails with "<path>.<key>: missing key".
  [[noreturn]] void Missing(std::string_view key) const;

  /// Fails on the first key that was never asked for: "<path>.<key>: unknown key (did you mean ...)".
  /// `hint` replaces the suggestion when given (e.g. which keys a cylinder wall takes).
  void RejectUnknown(std::string_view hint = {}) const;

 private:
  const toml::table& mTable;
  std::string mPath;
  std::vector<std::string> mAsked;
};

/// Reads an array of exactly `count` finite numbers at `path` (fails naming `path` otherwise).
std::vector<double> NumberArray(const toml::node& node, const std::string& path, std::size_t count);

}  // namespace repose::detail
