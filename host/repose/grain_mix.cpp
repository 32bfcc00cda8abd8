#include "repose/grain_mix.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "dem/clump_volume.h"
#include "repose/seeded_random.h"
#include "scene/grain_sizes.h"

namespace repose {

namespace {

/// Splits `total` by `weights` (summing to 1): the floors, then one more for the largest remainders
/// (the lower class first on a tie).
std::vector<std::int64_t> SplitByLargestRemainder(std::int64_t total, const std::vector<double>& weights) {
  std::vector<std::int64_t> counts(weights.size());
  std::vector<double> remainder(weights.size());
  std::int64_t given = 0;
  for (std::size_t k = 0; k < weights.size(); ++k) {
    const double exact = static_cast<double>(total) * weights[k];
    counts[k] = static_cast<std::int64_t>(std::floor(exact));
    remainder[k] = exact - static_cast<double>(counts[k]);
    given += counts[k];
  }
  std::vector<std::size_t> byRemainder(weights.size());
  std::iota(byRemainder.begin(), byRemainder.end(), std::size_t{0});
  std::stable_sort(byRemainder.begin(), byRemainder.end(),
                   [&](std::size_t a, std::size_t b) { return remainder[a] > remainder[b]; });
  for (std::size_t i = 0; given < total; i = (i + 1) % byRemainder.size(), ++given) ++counts[byRemainder[i]];
  return counts;
}

/// Shares of the number of grains: as given, or from shares of the mass (fewer of the heavy ones).
std::vector<double> NumberShares(const SizeClasses& sizes, const std::vector<GrainShape>& shapes) {
  std::vector<double> shares;
  double sum = 0.0;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    shares.push_back(sizes.byMass ? sizes.classes[k].share / shapes[k].volume : sizes.classes[k].share);
    sum += shares.back();
  }
  for (double& s : shares) s /= sum;
  return shares;
}

}  // namespace

std::int64_t GrainMix::Total() const { return std::accumulate(counts.begin(), counts.end(), std::int64_t{0}); }

GrainMix ReposeGrainMix(const SceneFile& file) {
  const ReposeSettings& s = *file.repose;
  const std::vector<dem::ClumpSphere> grain = GrainTemplate(s);
  const double volume = dem::UnionVolume(grain);  // once: a scaled union's volume goes as the cube
  const SizeClasses sizes = GrainSizeClasses(s);
  GrainMix mix;
  for (const SizeClass& c : sizes.classes) {
    mix.shapes.push_back(c.scale == 1.0 ? GrainShape{grain, volume}
                                        : GrainShape{Scaled(grain, c.scale), volume * c.scale * c.scale * c.scale});
  }
  const std::vector<double> numberShares = NumberShares(sizes, mix.shapes);
  if (s.count > 0) {
    mix.counts = SplitByLargestRemainder(s.count, numberShares);
    return mix;
  }
  const double density = file.scene.materials[static_cast<std::size_t>(s.grainMaterial)].density;
  const double mass = s.totalMass * s.scale * s.scale * s.scale;
  double meanVolume = 0.0;  // per grain, over the number shares
  for (std::size_t k = 0; k < mix.shapes.size(); ++k) meanVolume += numberShares[k] * mix.shapes[k].volume;
  const double grainMass = density * meanVolume;
  mix.counts = SplitByLargestRemainder(std::max<std::int64_t>(1, std::llround(mass / grainMass)), numberShares);
  return mix;
}

std::vector<std::int32_t> PlacementOrder(const GrainMix& mix, std::uint64_t seed) {
  std::vector<std::int32_t> order;
  order.reserve(static_cast<std::size_t>(mix.Total()));
  for (std::size_t k = 0; k < mix.counts.size(); ++k) order.insert(order.end(), static_cast<std::size_t>(mix.counts[k]), static_cast<std::int32_t>(k));
  if (mix.shapes.size() < 2) return order;
  // Fisher-Yates on a stream of its own (the fill's stream of the same seed draws the positions).
  SeededRandom random(seed ^ 0xA24BAED4963EE407ull);
  for (std::size_t i = order.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(random.NextBits() % i);
    std::swap(order[i - 1], order[j]);
  }
  return order;
}

}  // namespace repose
