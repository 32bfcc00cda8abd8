// [repose.grain] and [repose.size]: the user's own grain and its size distribution
// (docs/repose-test.md, "The grain and its sizes").

#include <cmath>
#include <string>

#include "scene/grain_sizes.h"
#include "scene/scene_sections.h"
#include "scene/toml_reader.h"

namespace repose::detail {

namespace {

/// An array of numbers at `path` (1 to `most` entries), each finite.
std::vector<double> Numbers(const toml::array& array, const std::string& path, std::size_t least, std::size_t most) {
  if (array.size() < least || array.size() > most) {
    Fail(path, "must list " + std::to_string(least) + " to " + std::to_string(most) + " numbers, got " +
                   std::to_string(array.size()));
  }
  std::vector<double> values;
  for (std::size_t k = 0; k < array.size(); ++k) {
    const std::optional<double> v = array.get(k)->value<double>();
    if (!array.get(k)->is_number() || !v || !std::isfinite(*v))
      Fail(IndexPath(path, k), "must be a number, got " + DescribeValue(*array.get(k)));
    values.push_back(*v);
  }
  return values;
}

void ReadSieve(TableReader& reader, GrainSizeSpec& size) {
  const toml::array* sieve = reader.Array("sieve_mm");
  const toml::array* fraction = reader.Array("mass_fraction");
  if (sieve == nullptr) reader.Missing("sieve_mm");
  if (fraction == nullptr) reader.Missing("mass_fraction");
  const auto most = static_cast<std::size_t>(cMaxSizeClasses);
  size.sieveMm = Numbers(*sieve, reader.KeyPath("sieve_mm"), 2, most + 1);
  for (std::size_t k = 0; k < size.sieveMm.size(); ++k) {
    if (!(size.sieveMm[k] > (k == 0 ? 0.0 : size.sieveMm[k - 1])))
      Fail(IndexPath(reader.KeyPath("sieve_mm"), k), "apertures must be > 0 and ascending, got " + FormatNumber(size.sieveMm[k]));
  }
  size.massFraction = Numbers(*fraction, reader.KeyPath("mass_fraction"), size.sieveMm.size() - 1, size.sieveMm.size() - 1);
  double total = 0.0;
  for (std::size_t k = 0; k < size.massFraction.size(); ++k) {
    CheckNonNegative(IndexPath(reader.KeyPath("mass_fraction"), k), size.massFraction[k]);
    total += size.massFraction[k];
  }
  // A lab's table rounds each class; its sum may miss 1 by a few thousandths, never by more.
  if (!(std::fabs(total - 1.0) <= 0.01))
    Fail(reader.KeyPath("mass_fraction"), "must sum to 1 (within 0.01), got " + FormatNumber(total));
}

void ReadScaleBounds(TableReader& reader, GrainSizeSpec& size, bool required) {
  const auto bound = [&](std::string_view key, double& out) {
    const std::optional<double> v = reader.Number(key);
    if (!v && required) reader.Missing(key);
    if (v) CheckPositive(reader.KeyPath(key), *v), out = *v;
  };
  bound("min", size.min);
  bound("max", size.max);
  if (size.min > 0.0 && size.max > 0.0 && !(size.max > size.min))
    Fail(reader.KeyPath("max"), "must be > min (" + FormatNumber(size.min) + "), got " + FormatNumber(size.max));
  const std::optional<std::int64_t> classes = reader.Integer("classes");
  if (classes && (*classes < 1 || *classes > cMaxSizeClasses))
    Fail(reader.KeyPath("classes"), "must be in [1, " + std::to_string(cMaxSizeClasses) + "], got " + std::to_string(*classes));
  if (classes) size.classes = static_cast<int>(*classes);
}

}  // namespace

void ReadGrainShape(TableReader& reader, ReposeSettings& ioSettings) {
  const toml::table* grain = reader.Table("grain");
  if (grain == nullptr) return;
  for (const char* twoSphereKey : {"d", "sphere_radius"}) {
    if (reader.Has(twoSphereKey))
      Fail(reader.KeyPath(twoSphereKey), "belongs to the two-sphere grain; this scene's grain is repose.grain.spheres (give one)");
  }
  TableReader grainReader(*grain, reader.KeyPath("grain"));
  const toml::array* spheres = grainReader.Array("spheres");
  if (spheres == nullptr) grainReader.Missing("spheres");
  if (spheres->size() > cMaxGrainSpheres) {
    Fail(grainReader.KeyPath("spheres"), "holds at most " + std::to_string(cMaxGrainSpheres) + " spheres, got " +
                                             std::to_string(spheres->size()));
  }
  ioSettings.grainSpheres = ReadClumpSpheres(*spheres, grainReader.KeyPath("spheres"));
  grainReader.RejectUnknown();
}

void ReadGrainSizes(TableReader& reader, ReposeSettings& ioSettings) {
  const toml::table* table = reader.Table("size");
  if (table == nullptr) return;
  TableReader sizeReader(*table, reader.KeyPath("size"));
  GrainSizeSpec& size = ioSettings.size;
  const std::string kind = sizeReader.RequiredString("distribution");
  // A misspelt key is the likelier fault than a missing one: name it first.
  const std::string_view takes = kind == "sieve"     ? "a sieve distribution takes sieve_mm and mass_fraction"
                                 : kind == "uniform" ? "a uniform distribution takes min, max and classes"
                                                     : "a lognormal distribution takes median, spread, min, max and classes";
  const auto keysOf = [&]() -> std::vector<const char*> {
    if (kind == "sieve") return {"sieve_mm", "mass_fraction"};
    if (kind == "uniform") return {"min", "max", "classes"};
    return {"median", "spread", "min", "max", "classes"};
  };
  for (const char* key : keysOf()) sizeReader.Has(key);
  if (kind == "sieve" || kind == "uniform" || kind == "lognormal") sizeReader.RejectUnknown(takes);
  if (kind == "sieve") {
    size.kind = GrainSizeSpec::EKind::Sieve;
    ReadSieve(sizeReader, size);
  } else if (kind == "uniform") {
    size.kind = GrainSizeSpec::EKind::Uniform;
    ReadScaleBounds(sizeReader, size, true);
  } else if (kind == "lognormal") {
    size.kind = GrainSizeSpec::EKind::Lognormal;
    size.median = sizeReader.Number("median").value_or(size.median);
    CheckPositive(sizeReader.KeyPath("median"), size.median);
    const std::optional<double> spread = sizeReader.Number("spread");
    if (!spread) sizeReader.Missing("spread");
    CheckPositive(sizeReader.KeyPath("spread"), *spread);
    size.spread = *spread;
    ReadScaleBounds(sizeReader, size, false);
  } else {
    Fail(sizeReader.KeyPath("distribution"), "must be \"sieve\", \"uniform\" or \"lognormal\", got \"" + EscapeControl(kind) + "\"");
  }
}

}  // namespace repose::detail
