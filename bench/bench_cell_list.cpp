// The neighbour search: BuildCellList (cell keys, radix sort, runs) and FindPairs (half-shell
// walk over the runs) on N = 2,000, 20,000 and 200,000 spheres of the paper's grain (R = 3.8 mm
// +- 2%), placed as a random close packing would fill a box: a jittered cubic lattice at the
// pitch of a settled bed (2 R), stored in lattice order (the store is cell-sorted in a run, so
// this is the warm case the kernel sees after its first re-sort). Skin 0.2 R, as the kernel's
// default. Reports time/sphere for each phase; `pairs/sphere` is what FindPairs returns.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "grid/cell_list.h"
#include "memory/arena.h"

namespace {

using namespace dem;

constexpr double cRadius = 3.8e-3;  // (unit: m)
constexpr double cSkin = 0.2 * cRadius;

struct Spheres {
  std::vector<double> x, y, z, radius;
  std::vector<std::int32_t> ids;
  std::vector<std::byte> memory;
  CellList cells;
  std::vector<std::int32_t> pairA, pairB;
  double* place = nullptr;  ///< x, y, z, R per sphere: the rows FindPairs reads (ParticleStore::placeRows)
};

void Build(std::int64_t count, Spheres& s) {
  const auto side = static_cast<std::int64_t>(std::ceil(std::cbrt(static_cast<double>(count))));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double pitch = 2.0 * cRadius;
  for (std::int64_t k = 0; k < count; ++k) {
    const std::int64_t ix = k % side, iy = k / side % side, iz = k / (side * side);
    s.x.push_back(pitch * static_cast<double>(ix) + 0.1 * cRadius * unit(rng));
    s.y.push_back(pitch * static_cast<double>(iz) + 0.1 * cRadius * unit(rng));
    s.z.push_back(pitch * static_cast<double>(iy) + 0.1 * cRadius * unit(rng));
    s.radius.push_back(cRadius * (1.0 + 0.02 * unit(rng)));
    s.ids.push_back(static_cast<std::int32_t>(k));
  }
  Arena measure;
  LayoutCellList(measure, count, count, s.cells);
  measure.Allocate<double>(4 * count);
  s.memory.assign(measure.Used() + 64, std::byte{0});
  const auto misalign = reinterpret_cast<std::uintptr_t>(s.memory.data()) % 64;
  Arena arena(s.memory.data() + (64 - misalign) % 64, measure.Used());
  LayoutCellList(arena, count, count, s.cells);
  s.place = arena.Allocate<double>(4 * count);
  for (std::int64_t k = 0; k < count; ++k) {
    const auto u = static_cast<std::size_t>(k);
    s.place[4 * k] = s.x[u], s.place[4 * k + 1] = s.y[u], s.place[4 * k + 2] = s.z[u], s.place[4 * k + 3] = s.radius[u];
  }
  s.cells.cellSize = 2.0 * 1.02 * cRadius + cSkin;
  s.pairA.resize(static_cast<std::size_t>(16 * count));
  s.pairB.resize(s.pairA.size());
}

void SetPerSphere(benchmark::State& state, std::int64_t count) {
  const auto n = static_cast<double>(count);
  state.counters["spheres/s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["time/sphere"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_CellListBuild(benchmark::State& state) {
  Spheres s;
  Build(state.range(0), s);
  for (auto _ : state) {
    const StepStatus status = BuildCellList(s.x.data(), s.y.data(), s.z.data(), s.ids.data(), state.range(0), s.cells);
    if (!status.Ok()) state.SkipWithError("BuildCellList failed");
    benchmark::ClobberMemory();
  }
  SetPerSphere(state, state.range(0));
  state.counters["cells"] = static_cast<double>(s.cells.cellCount);
}

void BM_FindPairs(benchmark::State& state) {
  Spheres s;
  Build(state.range(0), s);
  if (!BuildCellList(s.x.data(), s.y.data(), s.z.data(), s.ids.data(), state.range(0), s.cells).Ok()) {
    state.SkipWithError("BuildCellList failed");
    return;
  }
  std::int64_t found = 0;
  for (auto _ : state) {
    found = FindPairs(s.cells, s.place, nullptr, cSkin, s.pairA.data(), s.pairB.data(),
                      static_cast<std::int64_t>(s.pairA.size()));
    benchmark::DoNotOptimize(found);
  }
  SetPerSphere(state, state.range(0));
  state.counters["pairs/sphere"] = static_cast<double>(found) / static_cast<double>(state.range(0));
}

BENCHMARK(BM_CellListBuild)->Arg(2000)->Arg(20000)->Arg(200000);
BENCHMARK(BM_FindPairs)->Arg(2000)->Arg(20000)->Arg(200000);

}  // namespace

BENCHMARK_MAIN();
