#pragma once
/// Host-internal: `--set KEY=VALUE` applied to a parsed scene table before it is converted.
/// Includes toml++, so only host .cpp files include it.

#include <string>
#include <vector>

#include <toml++/toml.h>

namespace repose::detail {

/// Applies each "KEY=VALUE" in order. KEY is a dotted path (`repose.d`, `materials.grain.density`);
/// array elements are `bodies[0].radius` or `bodies.0.radius`. Missing tables on the way are created
/// (the converter then rejects names it does not know, as for the file). VALUE is read as a TOML
/// value (number, bool, "string", [array], {inline table}); anything else is taken as a plain string.
/// Setting one of a pair of alternatives (dt / dt_rayleigh_fraction, total_mass / count,
/// radius / spheres) removes the other from the same table, so an override can switch between them.
/// Throws InputError naming the key.
void ApplyOverrides(toml::table& root, const std::vector<std::string>& overrides);

/// The node an override value text stands for (see ApplyOverrides).
toml::table ParseOverrideValue(const std::string& valueText);

}  // namespace repose::detail
