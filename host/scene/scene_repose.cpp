// [repose]: the paper's test (docs/design.md section 4). Every key has the paper's value as its default,
// so `[repose]` alone is the paper's scene given the paper's materials.

#include "scene/grain_sizes.h"
#include "scene/scene_sections.h"
#include "scene/toml_reader.h"

namespace repose::detail {

ReposeSettings ReadRepose(const toml::table& table, const dem::SceneDesc& scene) {
  TableReader reader(table, "repose");
  ReposeSettings settings;
  const auto number = [&](std::string_view key, double& ioValue) {
    ioValue = reader.Number(key).value_or(ioValue);
  };

  ReadGrainShape(reader, settings);
  if (settings.grainSpheres.empty()) {
    number("sphere_radius", settings.sphereRadius);
    CheckPositive(reader.KeyPath("sphere_radius"), settings.sphereRadius);
    number("d", settings.d);
    // d_max = 2R: the two spheres touch in one point; beyond that the grain would fall apart.
    const double dMax = 2.0 * settings.sphereRadius;
    if (!(settings.d >= 0.0 && settings.d <= dMax)) {
      Fail(reader.KeyPath("d"), "must be in [0, 2 x sphere_radius] = [0, " + FormatNumber(dMax) + "], got " +
                                    FormatNumber(settings.d));
    }
  }
  ReadGrainSizes(reader, settings);
  const double grainWidth = LargestGrainWidth(settings);
  number("cylinder_diameter", settings.cylinderDiameter);
  CheckPositive(reader.KeyPath("cylinder_diameter"), settings.cylinderDiameter);
  if (!(settings.cylinderDiameter > grainWidth)) {
    Fail(reader.KeyPath("cylinder_diameter"), "must be wider than one grain (" + FormatNumber(grainWidth) + " m), got " +
                                                  FormatNumber(settings.cylinderDiameter));
  }
  number("cylinder_height", settings.cylinderHeight);
  CheckPositive(reader.KeyPath("cylinder_height"), settings.cylinderHeight);

  const std::optional<double> totalMass = reader.Number("total_mass");
  const std::optional<std::int64_t> count = reader.Integer("count");
  if (totalMass && count) Fail(reader.KeyPath("count"), "give total_mass or count, not both");
  if (count) {
    if (*count < 1) Fail(reader.KeyPath("count"), "must be >= 1, got " + std::to_string(*count));
    settings.count = *count;
  } else {
    settings.totalMass = totalMass.value_or(settings.totalMass);
    CheckPositive(reader.KeyPath("total_mass"), settings.totalMass);
  }

  number("settle_time", settings.settleTime);
  CheckNonNegative(reader.KeyPath("settle_time"), settings.settleTime);
  number("lift_speed", settings.liftSpeed);
  CheckPositive(reader.KeyPath("lift_speed"), settings.liftSpeed);
  number("pile_gap_ratio", settings.pileGapRatio);
  CheckNonNegative(reader.KeyPath("pile_gap_ratio"), settings.pileGapRatio);
  number("scale", settings.scale);
  CheckPositive(reader.KeyPath("scale"), settings.scale);
  if (!(settings.cylinderDiameter * settings.scale > grainWidth)) {
    Fail(reader.KeyPath("scale"), "makes the tube narrower than one grain, got " + FormatNumber(settings.scale));
  }

  const auto material = [&](std::string_view key, std::string_view fallback) {
    const std::string name = reader.String(key).value_or(std::string(fallback));
    return MaterialIndex(scene, name, reader.KeyPath(key));
  };
  settings.grainMaterial = material("grain_material", "grain");
  settings.cylinderMaterial = material("cylinder_material", "steel");
  settings.floorMaterial = material("floor_material", "concrete");
  reader.RejectUnknown();
  return settings;
}

}  // namespace repose::detail
