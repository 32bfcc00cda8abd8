// The sphere-sphere pair pass, scalar reference against the wide pass of this build (AVX2,
// AVX-512, or the 8-lane scalar struct in a SCALAR build), over 1k, 16k and 256k pairs of a
// settled-bed-like pair list: a jittered cubic packing of 3.8 mm grains in cell order, each
// sphere paired with its +x, +y, +z neighbours, the spacing tuned so 60% of the pairs touch
// (the rest are within the neighbour-list skin). Rolling friction on, no contact recording, as
// in the paper's scene. Double and float (simulation.precision = "float") contact laws; and
// BM_PairKernelWideAlike, the wide double pass on the same bed with one radius for all
// (the paper's scene is such: the pass then takes R*, m* and the law once). Reports pairs/s and time/pair (ns); `touching` is the touching fraction.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "contact/contact_pass.h"
#include "contact/material_table.h"
#include "contact/pair_list.h"
#include "contact/pair_pass_float.h"
#include "contact/pair_pass_wide.h"
#include "memory/arena.h"
#include "simd/simd.h"
#include "store/particle_store.h"
#include "store/kinematic_rows.h"

namespace {

using namespace dem;

constexpr double cRadius = 3.8e-3;  // the paper's grain (unit: m)
constexpr double cDt = 2.0e-5;      // about 0.25 of its Rayleigh time step (unit: s)

struct Bed {
  std::vector<std::byte> memory;
  ParticleStore store;
  PairList pairs;
  MaterialTable materials;
  double touching = 0.0;  ///< fraction of pairs in contact
};

/// alike: every grain the same radius (no 2% spread), so the alike-sphere pass runs
/// (ContactFeatures::alikeSpheres: R*, m* and the law once per pass).
void BuildBed(std::int64_t pairCount, bool alike, Bed& bed) {
  SceneDesc scene;
  scene.materials = {{"grain", 3.0e7, 0.31, 1180.0}};
  scene.interactions = {{0, 0, 0.1, 0.5, 0.01}};
  const int nx = 32, ny = 32;
  const int nz = static_cast<int>(pairCount / (3 * nx * ny)) + 2;
  const std::int64_t spheres = static_cast<std::int64_t>(nx) * ny * nz;

  auto layout = [&](Arena& arena) {
    LayoutParticleStore(arena, spheres, 0, true, false, false, bed.store);
    LayoutPairList(arena, pairCount, false, bed.pairs);
    LayoutMaterialTable(arena, scene, bed.materials);
  };
  Arena measure;
  layout(measure);
  bed.memory.assign(measure.Used() + 64, std::byte{0});
  const auto misalign = reinterpret_cast<std::uintptr_t>(bed.memory.data()) % 64;
  Arena arena(bed.memory.data() + (64 - misalign) % 64, measure.Used());
  layout(arena);

  ParticleStore& s = bed.store;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> jitter(static_cast<std::size_t>(3 * spheres));
  for (double& j : jitter) j = 0.05e-3 * unit(rng);
  for (std::int64_t i = 0; i < spheres; ++i) {
    const double spread = 0.02 * unit(rng);
    s.radius[i] = alike ? cRadius : cRadius * (1.0 + spread);
    s.mass[i] = 1180.0 * 4.0 / 3.0 * 3.14159265358979 * s.radius[i] * s.radius[i] * s.radius[i];
    s.invMass[i] = 1.0 / s.mass[i];
    s.velX[i] = 0.01 * unit(rng), s.velY[i] = 0.01 * unit(rng), s.velZ[i] = 0.01 * unit(rng);
    s.angX[i] = unit(rng), s.angY[i] = unit(rng), s.angZ[i] = unit(rng);
    s.id[i] = s.slotOf[i] = static_cast<std::int32_t>(i);
  }

  PairList& l = bed.pairs;
  l.count = 0;
  for (int z = 0; z < nz && l.count < pairCount; ++z)
    for (int y = 0; y < ny && l.count < pairCount; ++y)
      for (int x = 0; x < nx && l.count < pairCount; ++x) {
        const std::int32_t i = (z * ny + y) * nx + x;
        const std::int32_t next[3] = {x + 1 < nx ? i + 1 : -1, y + 1 < ny ? i + nx : -1, z + 1 < nz ? i + nx * ny : -1};
        for (std::int32_t j : next)
          if (j >= 0 && l.count < pairCount) l.a[l.count] = i, l.b[l.count] = j, ++l.count;
      }

  // Spacing by bisection so that 60% of the pairs touch.
  auto place = [&](double spacing) {
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
          const std::int64_t i = (z * ny + y) * nx + x;
          s.posX[i] = spacing * x + jitter[static_cast<std::size_t>(3 * i)];
          s.posY[i] = spacing * y + jitter[static_cast<std::size_t>(3 * i + 1)];
          s.posZ[i] = spacing * z + jitter[static_cast<std::size_t>(3 * i + 2)];
        }
    std::int64_t touching = 0;
    for (std::int64_t p = 0; p < l.count; ++p) {
      const std::int32_t i = l.a[p], j = l.b[p];
      const double dx = s.posX[j] - s.posX[i], dy = s.posY[j] - s.posY[i], dz = s.posZ[j] - s.posZ[i];
      const double sumR = s.radius[i] + s.radius[j];
      touching += dx * dx + dy * dy + dz * dz < sumR * sumR;
    }
    return static_cast<double>(touching) / static_cast<double>(l.count);
  };
  double lo = 1.9 * cRadius, hi = 2.1 * cRadius;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (place(mid) > 0.6 ? lo : hi) = mid;
  }
  bed.touching = place(0.5 * (lo + hi));
  PackKinematicRows(s, 0, s.count);  // the wide passes read the kinematics from the rows
}

template <bool kWide, bool kFloat, bool kAlike = false>
void PairKernel(benchmark::State& state) {
  Bed bed;
  BuildBed(state.range(0), kAlike, bed);
  const ContactFeatures features{.model = {.rolling = RollingLever::kSphere}, .floatPairs = kFloat, .alikeSpheres = kAlike};
  for (auto _ : state) {
    if constexpr (kWide && kFloat) ComputePairForcesFloatWide(bed.store, bed.pairs, bed.materials, cDt, features);
    else if constexpr (kWide) ComputePairForcesWide(bed.store, bed.pairs, bed.materials, cDt, features);
    else ComputePairForcesScalar(bed.store, bed.pairs, bed.materials, cDt, features);
    benchmark::ClobberMemory();
  }
  const auto pairs = static_cast<double>(bed.pairs.count);
  state.counters["pairs/s"] = benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  // Seconds per pair (CPU time), printed with an SI prefix, e.g. "95.2ns".
  state.counters["time/pair"] =
      benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["touching"] = bed.touching;
  state.counters["lanes"] = !kWide ? 1 : kFloat ? simd::cFloatWidth : cLanes;
  state.SetLabel(std::string(kWide ? cSimdName : "scalar reference") + (kFloat ? " float" : " double") +
                 (kAlike ? ", alike spheres" : ""));
}

void BM_PairKernelScalar(benchmark::State& state) { PairKernel<false, false>(state); }
void BM_PairKernelWide(benchmark::State& state) { PairKernel<true, false>(state); }
void BM_PairKernelFloatScalar(benchmark::State& state) { PairKernel<false, true>(state); }
void BM_PairKernelFloatWide(benchmark::State& state) { PairKernel<true, true>(state); }
void BM_PairKernelWideAlike(benchmark::State& state) { PairKernel<true, false, true>(state); }

BENCHMARK(BM_PairKernelScalar)->Arg(1 << 10)->Arg(1 << 14)->Arg(1 << 18);
BENCHMARK(BM_PairKernelWide)->Arg(1 << 10)->Arg(1 << 14)->Arg(1 << 18);
BENCHMARK(BM_PairKernelFloatScalar)->Arg(1 << 10)->Arg(1 << 14)->Arg(1 << 18);
BENCHMARK(BM_PairKernelFloatWide)->Arg(1 << 10)->Arg(1 << 14)->Arg(1 << 18);
BENCHMARK(BM_PairKernelWideAlike)->Arg(1 << 10)->Arg(1 << 14)->Arg(1 << 18);

}  // namespace

BENCHMARK_MAIN();
