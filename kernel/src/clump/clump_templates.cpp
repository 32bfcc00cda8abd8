#include "clump/clump_templates.h"

#include <algorithm>
#include <cstring>

namespace dem {

namespace {

/// FNV-1a over the values' bits; + 0.0 maps -0 to +0, which compare equal.
std::uint64_t KeyOf(const std::vector<ClumpSphere>& shape, int material) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&](std::uint64_t bits) {
    for (int k = 0; k < 8; ++k) h = (h ^ ((bits >> (8 * k)) & 0xff)) * 1099511628211ull;
  };
  const auto mixDouble = [&](double v) {
    const double value = v + 0.0;
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    mix(bits);
  };
  mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(material)));
  for (const ClumpSphere& s : shape) mixDouble(s.radius), mixDouble(s.offset.x), mixDouble(s.offset.y), mixDouble(s.offset.z);
  return h;
}

bool SameShape(const std::vector<ClumpSphere>& a, const std::vector<ClumpSphere>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](const ClumpSphere& p, const ClumpSphere& q) {
           return p.radius == q.radius && p.offset.x == q.offset.x && p.offset.y == q.offset.y && p.offset.z == q.offset.z;
         });
}

}  // namespace

std::size_t ClumpTemplates::Find(const std::vector<ClumpSphere>& shape, int material, std::uint64_t key) const {
  const auto [from, to] = mByKey.equal_range(key);
  for (auto it = from; it != to; ++it) {
    const Template& t = mTemplates[it->second];
    if (t.material == material && SameShape(t.shape, shape)) return it->second;
  }
  return mTemplates.size();
}

std::size_t ClumpTemplates::Add(const std::vector<ClumpSphere>& shape, int material, std::uint64_t key,
                                const MassProperties& props) {
  mTemplates.push_back({shape, material, props});
  mByKey.emplace(key, mTemplates.size() - 1);
  mSphereCount += shape.size();
  return mTemplates.size() - 1;
}

std::size_t ClumpTemplates::Register(const std::vector<ClumpSphere>& shape, int material, double density) {
  const std::uint64_t key = KeyOf(shape, material);
  const std::size_t found = Find(shape, material, key);
  return found < mTemplates.size() ? found : Add(shape, material, key, UnionMassProperties(shape, density));
}

std::size_t ClumpTemplates::RegisterShape(const std::vector<ClumpSphere>& shape, int material) {
  const std::uint64_t key = KeyOf(shape, material);
  const std::size_t found = Find(shape, material, key);
  return found < mTemplates.size() ? found : Add(shape, material, key, MassProperties{});
}

}  // namespace dem
