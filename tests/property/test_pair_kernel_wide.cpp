// The wide pair pass (PairPassWide over this build's DoubleW) gives the scalar reference pass's
// bits: forces, torques, rollSum, history and the recorded contact diagnostics, over 10^5
// random pairs near contact, for every feature set (both rolling levers, alike spheres or not), over two passes (the second one starts from
// the history the first one wrote), and for every tail length. The lane operations themselves
// are checked against lane_math.h on special values (signed zeros, NaN, infinities, denormals).
//
// Bitwise equality is promised for DEM_DETERMINISTIC builds only (no FMA contraction anywhere).
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "contact/contact_pass.h"
#include "contact/material_table.h"
#include "contact/pair_list.h"
#include "contact/pair_pass_float.h"
#include "contact/pair_pass_wide.h"
#include "memory/arena.h"
#include "simd/lane_math.h"
#include "simd/simd.h"
#include "store/particle_store.h"
#include "store/kinematic_rows.h"

using namespace dem;

namespace {

/// Three materials with different E, nu and density, and all six pairs with different e, mu, mu_r.
SceneDesc ThreeMaterials() {
  SceneDesc scene;
  scene.materials = {{"grain", 3.0e7, 0.31, 1180.0}, {"steel", 7.9e10, 0.30, 7800.0}, {"rubber", 1.0e6, 0.49, 1100.0}};
  scene.interactions = {{0, 0, 0.10, 0.50, 0.010}, {0, 1, 0.35, 0.20, 0.020}, {0, 2, 0.80, 0.90, 0.005},
                        {1, 1, 0.95, 0.15, 0.001}, {1, 2, 0.50, 0.60, 0.030}, {2, 2, 0.25, 1.10, 0.000}};
  return scene;
}

/// A store, a pair list and a material table in one arena block.
struct Fixture {
  std::vector<std::byte> memory;
  ParticleStore store;
  PairList pairs;
  MaterialTable materials;
  SphereSums sums;  ///< for the pass that sums in rows (ComputePairForcesInRows)
};

struct PairSpec {
  std::int32_t a, b;
};

/// Builds a reproducible scene: a jittered lattice of `lattice`^3 spheres with all 26-neighbour
/// pairs (spheres shared by many pairs, overlaps from deep to none), plus `isolated` pairs of
/// their own with controlled overlaps around zero (small, tiny, exactly zero, negative, deep).
/// Pairs are shuffled and randomly oriented; every pair gets random history. `alike` gives every
/// sphere one radius and material (SpheresAlike), the scenes the alike-sphere passes serve.
void Build(std::uint64_t seed, int lattice, std::int64_t isolated, bool alike, Fixture& f) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), u01(0.0, 1.0);
  const SceneDesc scene = ThreeMaterials();
  const std::int64_t spheres = static_cast<std::int64_t>(lattice) * lattice * lattice + 2 * isolated;

  std::vector<PairSpec> specs;
  auto at = [lattice](int x, int y, int z) { return static_cast<std::int32_t>((z * lattice + y) * lattice + x); };
  for (int z = 0; z < lattice; ++z)
    for (int y = 0; y < lattice; ++y)
      for (int x = 0; x < lattice; ++x)
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int nx = x + dx, ny = y + dy, nz = z + dz;
              if (nx < 0 || ny < 0 || nz < 0 || nx >= lattice || ny >= lattice || nz >= lattice) continue;
              if (at(nx, ny, nz) > at(x, y, z)) specs.push_back({at(x, y, z), at(nx, ny, nz)});
            }
  const auto latticeSpheres = static_cast<std::int32_t>(lattice * lattice * lattice);
  for (std::int64_t k = 0; k < isolated; ++k)
    specs.push_back({static_cast<std::int32_t>(latticeSpheres + 2 * k), static_cast<std::int32_t>(latticeSpheres + 2 * k + 1)});
  const auto pairCount = static_cast<std::int64_t>(specs.size());

  auto layout = [&](Arena& arena) {
    LayoutParticleStore(arena, spheres, 0, true, true, false, f.store, true);
    LayoutPairList(arena, pairCount, true, f.pairs);
    LayoutMaterialTable(arena, scene, f.materials);
    LayoutSphereSums(arena, spheres, f.sums);
  };
  Arena measure;
  layout(measure);
  f.memory.assign(measure.Used() + 64, std::byte{0});
  const auto misalign = reinterpret_cast<std::uintptr_t>(f.memory.data()) % 64;
  Arena arena(f.memory.data() + (64 - misalign) % 64, measure.Used());
  layout(arena);

  ParticleStore& s = f.store;
  // One whose sum has a double just below its square with the sum as its square root, so the
  // rounding case below exists (3 mm has none).
  const double alikeRadius = 2.7e-3;
  auto radius = [&] {
    const double r = 1.0e-3 + 4.0e-3 * u01(rng);
    return alike ? alikeRadius : r;
  };
  // Velocities and spins; some exactly zero, some negative zero.
  auto speed = [&](double scale) {
    const double r = u01(rng);
    if (r < 0.05) return 0.0;
    if (r < 0.08) return -0.0;
    return scale * unit(rng);
  };
  auto setSphere = [&](std::int64_t i, double x, double y, double z, double r) {
    s.posX[i] = x, s.posY[i] = y, s.posZ[i] = z;
    s.radius[i] = r;
    s.material[i] = std::uniform_int_distribution<std::int32_t>(0, 2)(rng);
    if (alike) s.material[i] = 1;
    const double density = scene.materials[static_cast<std::size_t>(s.material[i])].density;
    s.mass[i] = density * 4.0 / 3.0 * 3.14159265358979 * r * r * r;
    s.invMass[i] = 1.0 / s.mass[i];
    s.velX[i] = speed(0.5), s.velY[i] = speed(0.5), s.velZ[i] = speed(0.5);
    s.angX[i] = speed(50.0), s.angY[i] = speed(50.0), s.angZ[i] = speed(50.0);
    // Forces already hold something (gravity, other passes); some start at -0.0, where adding a
    // +0.0 would show.
    const bool negZero = u01(rng) < 0.05;
    s.forceX[i] = negZero ? -0.0 : unit(rng), s.forceY[i] = negZero ? -0.0 : unit(rng);
    s.forceZ[i] = negZero ? -0.0 : unit(rng);
    s.torqueX[i] = 1e-3 * unit(rng), s.torqueY[i] = 1e-3 * unit(rng), s.torqueZ[i] = negZero ? -0.0 : 1e-3 * unit(rng);
    s.rollSum[i] = negZero ? 0.0 : 1e-3 * u01(rng);
    // Offsets from a body's centre of mass (body-lever rolling): some lone spheres (zero), the
    // others up to a grain's half length.
    const bool lone = u01(rng) < 0.2;
    s.comOffX[i] = lone ? 0.0 : 4e-3 * unit(rng), s.comOffY[i] = lone ? 0.0 : 4e-3 * unit(rng);
    s.comOffZ[i] = lone ? 0.0 : 4e-3 * unit(rng);
    s.id[i] = static_cast<std::int32_t>(i), s.slotOf[i] = static_cast<std::int32_t>(i);
  };

  const double spacing = 4.5e-3;
  for (int z = 0; z < lattice; ++z)
    for (int y = 0; y < lattice; ++y)
      for (int x = 0; x < lattice; ++x)
        setSphere(at(x, y, z), spacing * x + 0.6e-3 * unit(rng), spacing * y + 0.6e-3 * unit(rng),
                  spacing * z + 0.6e-3 * unit(rng), radius());

  for (std::int64_t k = 0; k < isolated; ++k) {
    const std::int64_t i = latticeSpheres + 2 * k, j = i + 1;
    const double kind = u01(rng);
    if (kind < 0.06) {
      // Axis-aligned on a dyadic grid, so the arithmetic is exact: overlap exactly zero (out of
      // range: dist2 == sumR^2), or one grid unit either side.
      const double unitLength = std::ldexp(1.0, -20);
      double ri = unitLength * std::uniform_int_distribution<int>(1049, 5243)(rng);
      double rj = unitLength * std::uniform_int_distribution<int>(1049, 5243)(rng);
      if (alike) ri = rj = alikeRadius;
      const double x0 = unitLength * std::uniform_int_distribution<int>(0, 1 << 20)(rng);
      const int offset = std::uniform_int_distribution<int>(-1, 1)(rng);
      setSphere(i, x0, 0.5, -0.25, ri);
      setSphere(j, x0 + ri + rj + offset * unitLength, 0.5, -0.25, rj);
      continue;
    }
    const double ri = radius(), rj = radius(), sumR = ri + rj;
    double fraction;  // overlap as a fraction of ri + rj
    if (kind < 0.45) fraction = 0.02 * u01(rng);
    else if (kind < 0.60) fraction = -0.02 * u01(rng);
    else if (kind < 0.70) fraction = 0.0;
    else if (kind < 0.80) fraction = 4e-16 * unit(rng);
    else if (kind < 0.90) fraction = 0.02 + 0.28 * u01(rng);
    else fraction = 0.1 * unit(rng);
    double ux = unit(rng), uy = unit(rng), uz = unit(rng);
    const double len = std::sqrt(ux * ux + uy * uy + uz * uz) + 1e-12;
    ux /= len, uy /= len, uz /= len;
    const double dist = sumR * (1.0 - fraction);
    const double x0 = 0.2 * unit(rng), y0 = 0.2 * unit(rng), z0 = 0.2 * unit(rng);
    setSphere(i, x0, y0, z0, ri);
    setSphere(j, x0 + dist * ux, y0 + dist * uy, z0 + dist * uz, rj);
    if (kind >= 0.60 && kind < 0.65) {
      // Look for the rounding case the scalar pass still scatters: dist2 < sumR^2 (in range)
      // while sqrt(dist2) == sumR (dn == 0). Nudge the direction until the pass's own
      // expressions land there (a few tries).
      for (int attempt = 0; attempt < 400; ++attempt) {
        const double dx = s.posX[j] - s.posX[i], dy = s.posY[j] - s.posY[i], dz = s.posZ[j] - s.posZ[i];
        const double dist2 = dx * dx + dy * dy + dz * dz;
        if (dist2 < sumR * sumR && std::sqrt(dist2) == sumR) break;
        const double vx = ux + 1e-3 * unit(rng), vy = uy + 1e-3 * unit(rng), vz = uz + 1e-3 * unit(rng);
        const double vlen = std::sqrt(vx * vx + vy * vy + vz * vz);
        s.posX[j] = x0 + sumR * (vx / vlen), s.posY[j] = y0 + sumR * (vy / vlen), s.posZ[j] = z0 + sumR * (vz / vlen);
      }
    }
  }

  // Shuffle, orient at random, and give every pair a history: mostly a random vector of random
  // length (so it is rescaled into the tangent plane), some zero (of either sign), some along the
  // line of centres.
  for (std::int64_t p = pairCount - 1; p > 0; --p)
    std::swap(specs[static_cast<std::size_t>(p)],
              specs[static_cast<std::size_t>(std::uniform_int_distribution<std::int64_t>(0, p)(rng))]);
  PairList& l = f.pairs;
  l.count = pairCount;
  s.count = spheres;
  for (std::int64_t p = 0; p < pairCount; ++p) {
    PairSpec spec = specs[static_cast<std::size_t>(p)];
    if (u01(rng) < 0.5) std::swap(spec.a, spec.b);
    l.a[p] = spec.a, l.b[p] = spec.b;
    const double kind = u01(rng);
    if (kind < 0.04) {
      l.histX[p] = l.histY[p] = l.histZ[p] = 0.0;
    } else if (kind < 0.05) {
      // Zeros of either sign: an out-of-range pass writes +0 over the negative ones.
      l.histX[p] = -0.0, l.histY[p] = u01(rng) < 0.5 ? -0.0 : 0.0, l.histZ[p] = 0.0;
    } else if (kind < 0.08) {
      const double scale = 1e-3 * u01(rng);
      l.histX[p] = scale * (s.posX[spec.b] - s.posX[spec.a]);
      l.histY[p] = scale * (s.posY[spec.b] - s.posY[spec.a]);
      l.histZ[p] = scale * (s.posZ[spec.b] - s.posZ[spec.a]);
    } else {
      const double length = std::pow(10.0, -8.0 + 5.0 * u01(rng));
      l.histX[p] = length * unit(rng), l.histY[p] = length * unit(rng), l.histZ[p] = length * unit(rng);
    }
    l.overlap[p] = l.normalForce[p] = l.tangentialForce[p] = 1234.5;  // stale values
  }
  PackKinematicRows(s, 0, s.count);  // the wide passes read the kinematics from the rows
}

std::string Hex(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "%a (%016llx)", x, static_cast<unsigned long long>(std::bit_cast<std::uint64_t>(x)));
  return text;
}

/// First index where the two arrays differ in any bit, or -1.
std::int64_t FirstDifference(const double* x, const double* y, std::int64_t n) {
  for (std::int64_t k = 0; k < n; ++k)
    if (std::bit_cast<std::uint64_t>(x[k]) != std::bit_cast<std::uint64_t>(y[k])) return k;
  return -1;
}

void RequireSameBits(const char* name, const double* scalar, const double* wide, std::int64_t n) {
  const std::int64_t k = FirstDifference(scalar, wide, n);
  INFO(name << "[" << k << "]: scalar " << (k >= 0 ? Hex(scalar[k]) : "") << ", wide "
            << (k >= 0 ? Hex(wide[k]) : ""));
  REQUIRE(k == -1);
}

void RequireSameResults(const Fixture& ref, const Fixture& wide, bool record) {
  const ParticleStore &a = ref.store, &b = wide.store;
  const std::int64_t n = a.count, m = ref.pairs.count;
  RequireSameBits("forceX", a.forceX, b.forceX, n);
  RequireSameBits("forceY", a.forceY, b.forceY, n);
  RequireSameBits("forceZ", a.forceZ, b.forceZ, n);
  RequireSameBits("torqueX", a.torqueX, b.torqueX, n);
  RequireSameBits("torqueY", a.torqueY, b.torqueY, n);
  RequireSameBits("torqueZ", a.torqueZ, b.torqueZ, n);
  RequireSameBits("rollSum", a.rollSum, b.rollSum, n);
  RequireSameBits("histX", ref.pairs.histX, wide.pairs.histX, m);
  RequireSameBits("histY", ref.pairs.histY, wide.pairs.histY, m);
  RequireSameBits("histZ", ref.pairs.histZ, wide.pairs.histZ, m);
  if (record) {
    RequireSameBits("overlap", ref.pairs.overlap, wide.pairs.overlap, m);
    RequireSameBits("normalForce", ref.pairs.normalForce, wide.pairs.normalForce, m);
    RequireSameBits("tangentialForce", ref.pairs.tangentialForce, wide.pairs.tangentialForce, m);
  }
}

constexpr double cDt = 2.0e-5;

/// The wide pass of the features' precision (ComputePairForcesScalar picks its reference alike);
/// inRows: the double pass summing in rows (sphere_sums.h) over all of the fixture's spheres.
void ComputeWide(Fixture& f, ContactFeatures features, bool inRows) {
  if (features.floatPairs) ComputePairForcesFloatWide(f.store, f.pairs, f.materials, cDt, features);
  else if (inRows) ComputePairForcesInRows(f.store, f.pairs, f.materials, cDt, features, f.sums, 0, f.store.count);
  else ComputePairForcesWide(f.store, f.pairs, f.materials, cDt, features);
}

/// The features of a test case: model 0 EDEM's rolling with the sphere lever, 1 with the body
/// lever, 2 LIGGGHTS's relative spin, 3 the sphere lever with the other normal forces (rolling
/// from the total, Coulomb from the elastic part, the end-of-step damper); no rolling code at all
/// without `rolling`.
ContactFeatures FeaturesOf(bool rolling, bool record, bool floatPairs, int model, bool alike) {
  using L = RollingLever;
  ContactFeatures f;
  f.model.rolling = !rolling ? L::kNone : model == 1 ? L::kBody : model == 2 ? L::kRelative : L::kSphere;
  if (model == 3) {
    f.model.rollingNormal = ENormalForce::Total;
    f.model.coulombNormal = ENormalForce::Elastic;
    f.model.damping = EDampingStep::EndOfStep;
  }
  f.recordContacts = record, f.floatPairs = floatPairs, f.alikeSpheres = alike;
  return f;
}

}  // namespace

#if defined(DEM_DETERMINISTIC)

TEST_CASE("wide pair pass equals the scalar pass bitwise on 1e5 random pairs", "[contact][simd][heavy]") {
  const bool floatPairs = GENERATE(false, true);
  const bool rolling = GENERATE(false, true);
  const bool record = GENERATE(false, true);
  // Rolling: 0 EDEM's model with the sphere lever, 1 with the body lever, 2 LIGGGHTS's relative
  // spin; 3 the sphere lever with the other normal forces (rolling from the total, Coulomb from the
  // elastic part, the end-of-step damper).
  const int model = GENERATE(0, 1, 2, 3);
  const bool alike = GENERATE(false, true);
  const std::uint64_t seed = GENERATE(20240611u, 7u);
  CAPTURE(cSimdName, cLanes, floatPairs, rolling, record, model, alike, seed);
  if (model != 0 && (floatPairs || !rolling)) return;  // a double rolling-scene variant only
  if (model >= 2 && seed != 20240611u) return;       // one seed is enough for the later models
  // 14^3 lattice spheres give 30628 pairs; 69375 isolated pairs make 100003 (not a multiple of
  // the lane count, so there is a tail batch).
  Fixture ref, wide;
  Build(seed, 14, 69375, alike, ref);
  Build(seed, 14, 69375, alike, wide);
  REQUIRE(ref.pairs.count == 100003);
  REQUIRE(SpheresAlike(ref.store) == alike);
  const ContactFeatures features = FeaturesOf(rolling, record, floatPairs, model, alike);

  // The scene covers what it should: both sides of the range test, and the rounding case where
  // a pair is in range (dist2 < sumR^2) with dn == 0, which the scalar pass still scatters.
  std::int64_t inRange = 0, zeroOverlapInRange = 0;
  for (std::int64_t p = 0; p < ref.pairs.count; ++p) {
    const ParticleStore& s = ref.store;
    const std::int32_t i = ref.pairs.a[p], j = ref.pairs.b[p];
    const double dx = s.posX[j] - s.posX[i], dy = s.posY[j] - s.posY[i], dz = s.posZ[j] - s.posZ[i];
    const double sumR = s.radius[i] + s.radius[j], dist2 = dx * dx + dy * dy + dz * dz;
    if (dist2 < sumR * sumR) {
      ++inRange;
      zeroOverlapInRange += std::sqrt(dist2) == sumR;
    }
  }
  CAPTURE(inRange, zeroOverlapInRange);
  REQUIRE(inRange > 40000);
  REQUIRE(ref.pairs.count - inRange > 20000);
  REQUIRE(zeroOverlapInRange > 0);

  // The second pass sums in rows, from the sums the first left (the lattice's shared spheres
  // take many pairs each, in a shuffled order: runs of one first sphere come and go).
  for (int pass = 0; pass < 2; ++pass) {
    CAPTURE(pass);
    ComputePairForcesScalar(ref.store, ref.pairs, ref.materials, cDt, features);
    ComputeWide(wide, features, pass == 1);
    RequireSameResults(ref, wide, record);
  }

  if (record) {
    // Both Coulomb branches were taken: sliding contacts sit on |Ft| = mu |Fn|, sticking ones below
    // (|Fn| the Hertz part alone where the Coulomb limit takes it).
    std::int64_t sliding = 0, sticking = 0;
    for (std::int64_t p = 0; p < ref.pairs.count; ++p) {
      const std::int32_t i = ref.pairs.a[p], j = ref.pairs.b[p];
      const PairParams& law = ref.materials.Pair(ref.store.material[i], ref.store.material[j]);
      const double ri = ref.store.radius[i], rj = ref.store.radius[j], dn = ref.pairs.overlap[p];
      const double elastic = 4.0 / 3.0 * law.eStar * std::sqrt(ri * rj / (ri + rj) * dn) * dn;
      const double fn = model == 3 ? elastic : ref.pairs.normalForce[p], ft = ref.pairs.tangentialForce[p];
      if (!(dn > 0.0) || !(fn > 0.0)) continue;
      // float results carry a few float roundings of |Ft| = mu |Fn|
      const double tolerance = floatPairs ? 1e-5 : 1e-9;
      if (std::fabs(ft - law.muS * fn) <= tolerance * law.muS * fn) ++sliding;
      else ++sticking;
    }
    CAPTURE(sliding, sticking);
    REQUIRE(sliding > 1000);
    REQUIRE(sticking > 1000);
  }
}

TEST_CASE("wide pair pass equals the scalar pass bitwise for every tail length", "[contact][simd]") {
  const bool floatPairs = GENERATE(false, true);
  const bool rolling = GENERATE(false, true);
  const bool record = GENERATE(false, true);
  const int model = GENERATE(0, 1, 2, 3);  // as FeaturesOf
  const bool alike = GENERATE(false, true);
  const bool inRows = GENERATE(false, true);
  CAPTURE(cSimdName, cLanes, floatPairs, rolling, record, model, alike, inRows);
  if (model != 0 && (floatPairs || !rolling)) return;  // a double rolling-scene variant only
  if (inRows && floatPairs) return;                     // the float law has no rows
  // 27 lattice spheres (158 pairs) and 40 isolated pairs.
  for (std::int64_t count = 0; count <= 3 * simd::cFloatWidth + 1; ++count) {
    CAPTURE(count);
    Fixture ref, wide;
    Build(99u + static_cast<std::uint64_t>(count), 3, 40, alike, ref);
    Build(99u + static_cast<std::uint64_t>(count), 3, 40, alike, wide);
    ref.pairs.count = wide.pairs.count = count;
    const ContactFeatures features = FeaturesOf(rolling, record, floatPairs, model, alike);
    ComputePairForcesScalar(ref.store, ref.pairs, ref.materials, cDt, features);
    ComputeWide(wide, features, inRows);
    RequireSameResults(ref, wide, record);
    // Pairs past the count are untouched.
    const std::int64_t all = 158 + 40;
    RequireSameBits("histX past count", ref.pairs.histX + count, wide.pairs.histX + count, all - count);
    if (record) RequireSameBits("overlap past count", ref.pairs.overlap + count, wide.pairs.overlap + count, all - count);
  }
}

#endif  // DEM_DETERMINISTIC

TEST_CASE("wide lane operations equal lane_math.h bitwise on special values", "[simd]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double den = std::numeric_limits<double>::denorm_min();
  const std::vector<double> values{0.0,   -0.0, 1.0,  -1.0, 1e-300, -1e-300, den,  -den,   2.5,
                                   -3.75, inf,  -inf, nan,  -nan,   1e300,   0.1, 7e-310, -0.1};
  std::vector<std::pair<double, double>> cases;
  for (double a : values)
    for (double b : values) cases.push_back({a, b});
  while (cases.size() % cLanes != 0) cases.push_back({1.0, 2.0});

  auto same = [](double x, double y) { return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y); };
  // Arithmetic: the same bits, except that a NaN result only has to be a NaN (its payload
  // depends on operand order, which the compiler may swap for + and *).
  auto sameOrNan = [&](double x, double y) { return same(x, y) || (std::isnan(x) && std::isnan(y)); };

  for (std::size_t base = 0; base < cases.size(); base += cLanes) {
    alignas(64) double a[cLanes], b[cLanes], out[16][cLanes];
    for (int k = 0; k < cLanes; ++k) a[k] = cases[base + k].first, b[k] = cases[base + k].second;
    const DoubleW wa = LoadW(a), wb = LoadW(b);
    StoreW(out[0], Max(wa, wb));
    StoreW(out[1], Min(wa, wb));
    StoreW(out[2], Select(wa > wb, wa, wb));
    StoreW(out[3], Select(wa < wb, wa, wb));
    StoreW(out[4], Select(wa >= wb, wa, wb));
    StoreW(out[5], Select(wa <= wb, wa, wb));
    StoreW(out[6], Select(wa == wb, wa, wb));
    StoreW(out[7], Select(wa != wb, wa, wb));
    StoreW(out[8], -wa);
    StoreW(out[9], wa + wb);
    StoreW(out[10], wa - wb);
    StoreW(out[11], wa * wb);
    StoreW(out[12], wa / wb);
    StoreW(out[13], Sqrt(wa));
    StoreW(out[14], MulAddW(wa, wb, wa));
    const unsigned gt = MaskBitsW(wa > wb), both = MaskBitsW((wa > wb) | (wa < wb)), tail = MaskBitsW(TailMaskW(3));
    for (int k = 0; k < cLanes; ++k) {
      const double x = a[k], y = b[k];
      CAPTURE(Hex(x), Hex(y), k);
      CHECK(same(out[0][k], dem::Max(x, y)));
      CHECK(same(out[1][k], dem::Min(x, y)));
      CHECK(same(out[2][k], x > y ? x : y));
      CHECK(same(out[3][k], x < y ? x : y));
      CHECK(same(out[4][k], x >= y ? x : y));
      CHECK(same(out[5][k], x <= y ? x : y));
      CHECK(same(out[6][k], x == y ? x : y));
      CHECK(same(out[7][k], x != y ? x : y));
      CHECK(same(out[8][k], -x));
      CHECK(sameOrNan(out[9][k], x + y));
      CHECK(sameOrNan(out[10][k], x - y));
      CHECK(sameOrNan(out[11][k], x * y));
      CHECK(sameOrNan(out[12][k], x / y));
      CHECK(sameOrNan(out[13][k], dem::Sqrt(x)));
      const double product = x * y;
      CHECK(sameOrNan(out[14][k], product + x));
      CHECK(((gt >> k & 1u) != 0) == (x > y));
      CHECK(((both >> k & 1u) != 0) == (x > y || x < y));
      CHECK(((tail >> k & 1u) != 0) == (k < 3));
    }
  }
  CHECK(AllZeroW(DoubleW(0.0)));
  CHECK(AllZeroW(DoubleW(-0.0)));
  CHECK(!AllZeroW(DoubleW(1e-320)));
  CHECK(AllZeroW(DoubleW(1.0) < DoubleW(0.0)));
  CHECK(AnyW(TailMaskW(1)));
  CHECK(!AnyW(TailMaskW(0)));
  // Bit patterns: only +0.0 has none set.
  CHECK(NonZeroBitsW(DoubleW(0.0)) == 0u);
  CHECK(NonZeroBitsW(DoubleW(-0.0)) == (1u << cLanes) - 1u);
  CHECK(NonZeroBitsW(DoubleW(std::numeric_limits<double>::quiet_NaN())) == (1u << cLanes) - 1u);
  CHECK(NonZeroBitsW(BitOrW(DoubleW(0.0), DoubleW(1e-320))) == (1u << cLanes) - 1u);
  CHECK(NonZeroBitsW(BitOrW(DoubleW(0.0), DoubleW(0.0))) == 0u);
}

TEST_CASE("wide float lane operations equal plain float bitwise on special values", "[simd]") {
  constexpr int cW = simd::cFloatWidth;
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float den = std::numeric_limits<float>::denorm_min();
  const std::vector<float> values{0.0f, -0.0f, 1.0f, -1.0f, 1e-30f, den, -den, 2.5f, -3.75f, inf, -inf, nan, 1e30f, 0.1f};
  std::vector<std::pair<float, float>> cases;
  for (float a : values)
    for (float b : values) cases.push_back({a, b});
  while (cases.size() % cW != 0) cases.push_back({1.0f, 2.0f});
  auto same = [](float x, float y) { return std::bit_cast<std::uint32_t>(x) == std::bit_cast<std::uint32_t>(y); };
  auto sameOrNan = [&](float x, float y) { return same(x, y) || (std::isnan(x) && std::isnan(y)); };
  for (std::size_t base = 0; base < cases.size(); base += cW) {
    alignas(64) float a[cW], b[cW], out[10][cW];
    for (int k = 0; k < cW; ++k) a[k] = cases[base + k].first, b[k] = cases[base + k].second;
    const simd::FloatW wa = LoadW(a), wb = LoadW(b);
    StoreW(out[0], Max(wa, wb));
    StoreW(out[1], Min(wa, wb));
    StoreW(out[2], Select((wa > wb) & (wb > simd::FloatW(-1.0f)), wa, wb));
    StoreW(out[3], -wa);
    StoreW(out[4], wa + wb);
    StoreW(out[5], wa - wb);
    StoreW(out[6], wa * wb);
    StoreW(out[7], wa / wb);
    StoreW(out[8], Sqrt(wa));
    const unsigned lt = MaskBitsW(wa < wb), tail = MaskBitsW(simd::TailMaskFW(3));
    for (int k = 0; k < cW; ++k) {
      const float x = a[k], y = b[k];
      CAPTURE(x, y, k);
      CHECK(same(out[0][k], dem::Max(x, y)));
      CHECK(same(out[1][k], dem::Min(x, y)));
      CHECK(same(out[2][k], x > y && y > -1.0f ? x : y));
      CHECK(same(out[3][k], -x));
      CHECK(sameOrNan(out[4][k], x + y));
      CHECK(sameOrNan(out[5][k], x - y));
      CHECK(sameOrNan(out[6][k], x * y));
      CHECK(sameOrNan(out[7][k], x / y));
      CHECK(sameOrNan(out[8][k], dem::Sqrt(x)));
      CHECK(((lt >> k & 1u) != 0) == (x < y));
      CHECK(((tail >> k & 1u) != 0) == (k < 3));
    }
  }
  CHECK(AllZeroW(simd::TailMaskFW(0)));
  CHECK(!AllZeroW(simd::TailMaskFW(cW)));
}

TEST_CASE("GatherW and GatherIntW read base[index] per lane", "[simd]") {
  std::vector<double> data(64);
  std::vector<std::int32_t> ints(64);
  for (int k = 0; k < 64; ++k) data[static_cast<std::size_t>(k)] = 0.5 * k - 3.0, ints[static_cast<std::size_t>(k)] = 7 * k;
  alignas(64) std::int32_t index[cLanes];
  for (int k = 0; k < cLanes; ++k) index[k] = (37 * k + 11) % 64;
  alignas(64) double out[cLanes];
  StoreW(out, GatherW(data.data(), LoadIntW(index)));
  const IntW gathered = GatherIntW(ints.data(), LoadIntW(index)) * IntW(2) + IntW(1);
  alignas(64) double fromInts[cLanes];
  // Turn the int lanes into doubles through a gather on a table of k -> k.
  std::vector<double> identity(1024);
  for (int k = 0; k < 1024; ++k) identity[static_cast<std::size_t>(k)] = k;
  StoreW(fromInts, GatherW(identity.data(), gathered));
  for (int k = 0; k < cLanes; ++k) {
    CHECK(out[k] == data[static_cast<std::size_t>(index[k])]);
    CHECK(fromInts[k] == 2.0 * ints[static_cast<std::size_t>(index[k])] + 1.0);
  }
}

TEST_CASE("ColumnsToRows8 and RowsToColumns8 transpose eight columns of cLanes lanes", "[simd]") {
  alignas(64) double values[8][cLanes];
  for (int c = 0; c < 8; ++c)
    for (int k = 0; k < cLanes; ++k) values[c][k] = 100.0 * c + k + 0.25;
  DoubleW columns[8];
  for (int c = 0; c < 8; ++c) columns[c] = LoadW(values[c]);
  Row8 rows[cLanes];
  ColumnsToRows8(columns, rows);
  alignas(64) double row[8], one[8];
  for (int c = 0; c < 8; ++c) one[c] = 1.0;
  for (int k = 0; k < cLanes; ++k) {
    StoreRow8(row, rows[k] + LoadRow8(one));
    for (int c = 0; c < 8; ++c) CHECK(row[c] == values[c][k] + 1.0);
  }
  DoubleW back[8];
  RowsToColumns8(rows, back);
  for (int c = 0; c < 8; ++c) {
    alignas(64) double lanes[cLanes];
    StoreW(lanes, back[c]);
    for (int k = 0; k < cLanes; ++k) CHECK(lanes[k] == values[c][k]);
  }
}

TEST_CASE("CompressStoreW and CompressStoreIntW store the chosen lanes in lane order", "[simd]") {
  alignas(64) double values[cLanes];
  alignas(64) std::int32_t ints[cLanes];
  for (int k = 0; k < cLanes; ++k) values[k] = 1.5 * k - 2.0, ints[k] = 10 * k + 3;
  for (unsigned bits = 0; bits < (1u << cLanes); ++bits) {
    CAPTURE(bits);
    alignas(64) double out[cLanes];
    alignas(64) std::int32_t outInts[cLanes], index[cLanes];
    CompressStoreW(out, LoadW(values), bits);
    CompressStoreIntW(outInts, LoadIntW(ints), bits);
    CompressStoreIntW(index, LaneIndexW(100), bits);
    int to = 0;
    for (int k = 0; k < cLanes; ++k) {
      if (!(bits >> k & 1u)) continue;
      CHECK(out[to] == values[k]);
      CHECK(outInts[to] == ints[k]);
      CHECK(index[to] == 100 + k);
      ++to;
    }
  }
}
