// fuzz_cell_list: random sphere sets through BuildCellList and FindPairs, against brute force.
//
// The bytes decode into 1-200 spheres: a largest radius and a spread of radii below it, a skin,
// a cell size of one to three cutoffs, and positions from one of four layouts (uniform in a box
// of 0.1 to 1000 cells per axis; a lattice of quarter cells, so many centres sit exactly on cell
// faces; a few far-apart clusters, up to and past the 2^20-cell limit of an axis; a coarse grid
// with many coincident centres), all around an offset of up to 1e3 cell sizes. Optionally the
// spheres belong to clumps (owner), and the pair and cell capacities may be short.
//
// Checked, per input:
//  - BuildCellList fails with ParticleLeftDomain exactly when an axis spans 2^20 cells or more,
//    and with CellsFull (needed = the cell count a big enough list then finds) when short of cells;
//  - the sorted list is consistent: order is a permutation, keys ascend, ties keep slot order,
//    cell runs cover the spheres, and each sphere's key is the cell that holds its centre;
//  - FindPairs finds exactly the brute-force set (|x_a - x_b| < r_a + r_b + skin, never a sphere
//    with itself or with its own clump), no pair twice; with a short capacity it still counts them
//    all and writes the same first pairs; after re-sorting the store by cell, the same set again.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "fuzz_support.h"
#include "grid/cell_list.h"
#include "memory/arena.h"
#include "store/particle_store.h"
#include "store/kinematic_rows.h"

using namespace dem;

namespace {

constexpr const char* cTarget = "fuzz_cell_list";
/// DEM_FUZZ_VERBOSE=1 prints a line per input (for triage: `fuzz_cell_list FILE...`).
const bool cVerbose = std::getenv("DEM_FUZZ_VERBOSE") != nullptr;
constexpr int cMaxSpheres = 200;
constexpr double cMaxCellsPerAxis = 1 << 20;  // cell_list.cpp's limit

/// Pairs as sorted keys (lower id) << 32 | (higher id): a sorted vector, not a std::set, because
/// the harness is instrumented too and dense inputs have tens of thousands of pairs.
using PairSet = std::vector<std::uint64_t>;

std::uint64_t Key(std::int32_t a, std::int32_t b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return lo << 32 | hi;
}

struct Case {
  std::vector<double> x, y, z, radius;
  std::vector<std::int32_t> owner;  // empty: no clumps
  double skin = 0.0;
  double cellSize = 0.0;
  std::int64_t cellCapacity = 0;
  std::int64_t pairCapacity = -1;  // -1: room for all
};

Case Decode(fuzz::ByteReader& in) {
  Case c;
  const int n = 1 + in.U16() % cMaxSpheres;
  const double rMax = in.Log8(1.0e-4, 1.0e-1);
  const double rMin = rMax * in.Log8(0.05, 1.0);
  c.skin = rMax * 0.5 * in.Unit8();
  const double cutoff = 2.0 * rMax + c.skin;
  const std::uint8_t widen = in.U8();
  c.cellSize = widen < 128 ? cutoff : cutoff * (1.0 + 2.0 * (widen - 128) / 127.0);
  const double offset = c.cellSize * 1.0e3 * in.Signed8();

  const int layout = in.Below(4);
  const double spread[3] = {c.cellSize * in.Log8(0.1, 1000.0), c.cellSize * in.Log8(0.1, 1000.0),
                            c.cellSize * in.Log8(0.1, 1000.0)};
  const int clusters = 1 + in.Below(4);
  std::vector<double> centre(3 * static_cast<std::size_t>(clusters));
  for (double& v : centre) {
    // Far apart: up to 1.25 x 2^20 cells either way, so some inputs exceed the axis limit.
    v = c.cellSize * std::ldexp(in.Signed8(), 20) * (1.0 + 0.25 * in.Unit8());
  }
  for (int k = 0; k < n; ++k) {
    double p[3];
    for (int a = 0; a < 3; ++a) {
      switch (layout) {
        case 0: p[a] = spread[a] * in.Unit16(); break;
        case 1: p[a] = 0.25 * c.cellSize * (in.U8() % 32); break;
        case 2: p[a] = centre[static_cast<std::size_t>(3 * (k % clusters) + a)] + 2.0 * c.cellSize * in.Signed8(); break;
        default: p[a] = c.cellSize * (in.U8() % 8) * 0.5; break;
      }
      p[a] += offset;
    }
    c.x.push_back(p[0]), c.y.push_back(p[1]), c.z.push_back(p[2]);
    c.radius.push_back(rMin + (rMax - rMin) * in.Unit8());
  }
  const std::uint8_t clumps = in.U8();
  if (clumps >= 192) {
    const int size = 2 + clumps % 3;  // 2-4 spheres a clump, consecutive slots
    for (int k = 0; k < n; ++k) c.owner.push_back(k / size);
  }
  const std::uint8_t cells = in.U8();
  c.cellCapacity = cells < 224 ? n : std::max<std::int64_t>(1, n * (cells - 224) / 32);
  const std::uint8_t pairs = in.U8();
  if (pairs >= 224) c.pairCapacity = pairs - 224;
  return c;
}

PairSet BruteForce(const Case& c) {
  PairSet pairs;
  const auto n = static_cast<std::int32_t>(c.x.size());
  for (std::int32_t a = 0; a < n; ++a)
    for (std::int32_t b = a + 1; b < n; ++b) {
      if (!c.owner.empty() && c.owner[static_cast<std::size_t>(a)] == c.owner[static_cast<std::size_t>(b)]) continue;
      const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
      const double dx = c.x[ub] - c.x[ua], dy = c.y[ub] - c.y[ua], dz = c.z[ub] - c.z[ua];
      const double reach = c.radius[ua] + c.radius[ub] + c.skin;
      if (dx * dx + dy * dy + dz * dz < reach * reach) pairs.push_back(Key(a, b));  // ascending
    }
  return pairs;
}

/// Cell list, store and pair buffers for one Case.
struct Fixture {
  Fixture(const Case& c, std::int64_t cellCapacity) : block(Bytes(c, cellCapacity)) {
    Arena arena(block.Data(), block.Size());
    Layout(arena, c, cellCapacity);
    const auto n = static_cast<std::int64_t>(c.x.size());
    for (std::int64_t k = 0; k < n; ++k) {
      const auto u = static_cast<std::size_t>(k);
      store.posX[k] = c.x[u], store.posY[k] = c.y[u], store.posZ[k] = c.z[u];
      store.radius[k] = c.radius[u];
      store.id[k] = store.slotOf[k] = static_cast<std::int32_t>(k);
      if (!c.owner.empty()) store.owner[k] = c.owner[u];
    }
    PackKinematicRows(store, 0, n);  // FindPairs reads positions and radii from the place rows
    list.cellSize = c.cellSize;
  }
  void Layout(Arena& arena, const Case& c, std::int64_t cellCapacity) {
    const auto n = static_cast<std::int64_t>(c.x.size());
    LayoutParticleStore(arena, n, 0, false, false, !c.owner.empty(), store);
    LayoutCellList(arena, n, cellCapacity, list);
    scratch = arena.Allocate<std::uint64_t>(store.capacity);
  }
  std::size_t Bytes(const Case& c, std::int64_t cellCapacity) {
    Arena measure;
    Layout(measure, c, cellCapacity);
    return measure.Used();
  }

  fuzz::AlignedBlock block;
  ParticleStore store;
  CellList list;
  std::uint64_t* scratch = nullptr;
};

/// The pairs FindPairs writes, as (lower id, higher id); fails on a pair found twice.
PairSet Found(const Fixture& f, const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b, std::int64_t count) {
  PairSet pairs;
  for (std::int64_t p = 0; p < count; ++p) {
    const std::int32_t sa = a[static_cast<std::size_t>(p)], sb = b[static_cast<std::size_t>(p)];
    FUZZ_CHECK(cTarget, sa >= 0 && sa < f.store.count && sb >= 0 && sb < f.store.count && sa != sb,
               "pair %lld: slots %d, %d", static_cast<long long>(p), sa, sb);
    pairs.push_back(Key(f.store.id[sa], f.store.id[sb]));
  }
  std::sort(pairs.begin(), pairs.end());
  const auto twice = std::adjacent_find(pairs.begin(), pairs.end());
  FUZZ_CHECK(cTarget, twice == pairs.end(), "pair (%llu, %llu) found twice",
             twice == pairs.end() ? 0ull : static_cast<unsigned long long>(*twice >> 32),
             twice == pairs.end() ? 0ull : static_cast<unsigned long long>(*twice & 0xffffffffu));
  return pairs;
}

/// FindPairs on the fixture's current list; checks the set and the short-capacity behaviour.
void CheckPairs(const Case& c, const Fixture& f, const PairSet& expected, const char* when) {
  const ParticleStore& s = f.store;
  const auto total = static_cast<std::int64_t>(expected.size());
  std::vector<std::int32_t> a(expected.size() + 1), b(expected.size() + 1);
  const std::int64_t found = FindPairs(f.list, s.placeRows, s.owner, c.skin, a.data(), b.data(),
                                       static_cast<std::int64_t>(a.size()));
  FUZZ_CHECK(cTarget, found == total, "%s: FindPairs counts %lld pairs, brute force %lld", when,
             static_cast<long long>(found), static_cast<long long>(total));
  const PairSet pairs = Found(f, a, b, found);
  if (pairs != expected) {
    // Same count, so some pair is missed and another one found that is out of reach.
    const auto miss = std::mismatch(expected.begin(), expected.end(), pairs.begin());
    FUZZ_CHECK(cTarget, false, "%s: pairs differ: brute force has (%llu, %llu) where FindPairs has (%llu, %llu)", when,
               static_cast<unsigned long long>(*miss.first >> 32), static_cast<unsigned long long>(*miss.first & 0xffffffffu),
               static_cast<unsigned long long>(*miss.second >> 32), static_cast<unsigned long long>(*miss.second & 0xffffffffu));
  }
  if (c.pairCapacity >= 0 && c.pairCapacity < total) {
    std::vector<std::int32_t> shortA(static_cast<std::size_t>(c.pairCapacity) + 1, -7), shortB(shortA);
    const std::int64_t counted = FindPairs(f.list, s.placeRows, s.owner, c.skin, shortA.data(),
                                           shortB.data(), c.pairCapacity);
    FUZZ_CHECK(cTarget, counted == total, "%s: short capacity %lld: counted %lld of %lld", when,
               static_cast<long long>(c.pairCapacity), static_cast<long long>(counted), static_cast<long long>(total));
    for (std::int64_t p = 0; p < c.pairCapacity; ++p) {
      const auto u = static_cast<std::size_t>(p);
      FUZZ_CHECK(cTarget, shortA[u] == a[u] && shortB[u] == b[u], "%s: short capacity: pair %lld differs", when,
                 static_cast<long long>(p));
    }
    const auto past = static_cast<std::size_t>(c.pairCapacity);
    FUZZ_CHECK(cTarget, shortA[past] == -7 && shortB[past] == -7, "%s: wrote past the capacity", when);
  }
}

/// The sorted list's own invariants after a successful build over slots in `store` order.
void CheckList(const Fixture& f, bool identityBefore) {
  const CellList& l = f.list;
  const ParticleStore& s = f.store;
  const std::int64_t n = s.count;
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  for (std::int64_t k = 0; k < n; ++k) {
    const std::int32_t slot = l.order[k];
    FUZZ_CHECK(cTarget, slot >= 0 && slot < n && !seen[static_cast<std::size_t>(slot)], "order[%lld] = %d",
               static_cast<long long>(k), slot);
    seen[static_cast<std::size_t>(slot)] = 1;
    if (k > 0) {
      FUZZ_CHECK(cTarget, l.sphereKey[k - 1] <= l.sphereKey[k], "keys not ascending at %lld", static_cast<long long>(k));
      if (identityBefore && l.sphereKey[k - 1] == l.sphereKey[k]) {
        FUZZ_CHECK(cTarget, l.order[k - 1] < slot, "tie at %lld not in slot order (not stable)", static_cast<long long>(k));
      }
    }
    // The key names the cell that holds the centre (up to rounding at the faces).
    const std::uint64_t key = l.sphereKey[k];
    const auto nx = static_cast<std::uint64_t>(l.nx), nz = static_cast<std::uint64_t>(l.nz);
    const double cell[3] = {static_cast<double>(key % nx), static_cast<double>(key / nx / nz),
                            static_cast<double>(key / nx % nz)};
    const double pos[3] = {(s.posX[slot] - l.minX) / l.cellSize, (s.posY[slot] - l.minY) / l.cellSize,
                           (s.posZ[slot] - l.minZ) / l.cellSize};
    FUZZ_CHECK(cTarget, key / nx / nz < static_cast<std::uint64_t>(l.ny), "key %llu beyond ny %lld",
               static_cast<unsigned long long>(key), static_cast<long long>(l.ny));
    for (int a = 0; a < 3; ++a) {
      const double slack = 1e-9 * (1.0 + std::fabs(pos[a]));
      FUZZ_CHECK(cTarget, pos[a] >= cell[a] - slack && pos[a] < cell[a] + 1.0 + slack,
                 "sphere %d: coordinate %d is %.17g cells, key says cell %.0f", slot, a, pos[a], cell[a]);
    }
  }
  FUZZ_CHECK(cTarget, l.cellCount >= 1 && l.cellCount <= l.capacityCells && l.cellStart[0] == 0 &&
                          l.cellStart[l.cellCount] == n,
             "cells: count %lld of %lld, start %d, end %d", static_cast<long long>(l.cellCount),
             static_cast<long long>(l.capacityCells), l.cellStart[0], l.cellStart[l.cellCount]);
  for (std::int64_t c = 0; c < l.cellCount; ++c) {
    FUZZ_CHECK(cTarget, l.cellStart[c] < l.cellStart[c + 1], "cell %lld empty", static_cast<long long>(c));
    if (c > 0) FUZZ_CHECK(cTarget, l.cellKey[c - 1] < l.cellKey[c], "cell keys not ascending at %lld", static_cast<long long>(c));
    for (std::int32_t k = l.cellStart[c]; k < l.cellStart[c + 1]; ++k)
      FUZZ_CHECK(cTarget, l.sphereKey[k] == l.cellKey[c], "sphere %d outside its cell run", k);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const Case c = Decode(in);
  const auto n = static_cast<std::int64_t>(c.x.size());

  // Expected outcome of the build: out of the domain when an axis spans 2^20 cells or more.
  double lo[3] = {c.x[0], c.y[0], c.z[0]}, hi[3] = {c.x[0], c.y[0], c.z[0]};
  for (std::size_t k = 0; k < c.x.size(); ++k) {
    const double p[3] = {c.x[k], c.y[k], c.z[k]};
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  }
  bool tooWide = false;
  for (int a = 0; a < 3; ++a) tooWide = tooWide || (hi[a] - lo[a]) * (1.0 / c.cellSize) >= cMaxCellsPerAxis;

  Fixture f(c, c.cellCapacity);
  const StepStatus status = BuildCellList(f.store.posX, f.store.posY, f.store.posZ, f.store.id, n, f.list);
  if (cVerbose) {
    std::fprintf(stderr, "case: %lld spheres, cell %.17g m, skin %.17g m, span %.6g x %.6g x %.6g cells, %s, capacity %lld "
                 "cells, %lld pairs; status bits %u (needed %lld), %lld cells\n", static_cast<long long>(n), c.cellSize,
                 c.skin, (hi[0] - lo[0]) / c.cellSize, (hi[1] - lo[1]) / c.cellSize, (hi[2] - lo[2]) / c.cellSize,
                 c.owner.empty() ? "no clumps" : "clumps", static_cast<long long>(c.cellCapacity),
                 static_cast<long long>(c.pairCapacity), status.bits, static_cast<long long>(status.needed),
                 static_cast<long long>(f.list.cellCount));
  }
  if (tooWide) {
    FUZZ_CHECK(cTarget, status.bits == cStepParticleLeftDomain && status.body >= 0 && status.body < n,
               "spread beyond 2^20 cells: status bits %u, body %lld", status.bits, static_cast<long long>(status.body));
    return 0;
  }
  FUZZ_CHECK(cTarget, status.Ok() || status.bits == cStepCellsFull, "build failed: bits %u", status.bits);

  Fixture* built = &f;
  std::unique_ptr<Fixture> roomy;
  if (status.bits == cStepCellsFull) {
    FUZZ_CHECK(cTarget, status.needed > c.cellCapacity, "CellsFull with needed %lld <= capacity %lld",
               static_cast<long long>(status.needed), static_cast<long long>(c.cellCapacity));
    roomy = std::make_unique<Fixture>(c, n);
    ParticleStore& s = roomy->store;
    const StepStatus again = BuildCellList(s.posX, s.posY, s.posZ, s.id, n, roomy->list);
    FUZZ_CHECK(cTarget, again.Ok() && roomy->list.cellCount == status.needed,
               "with room: bits %u, %lld cells; CellsFull said %lld", again.bits,
               static_cast<long long>(roomy->list.cellCount), static_cast<long long>(status.needed));
    built = roomy.get();
  }
  CheckList(*built, true);
  const PairSet expected = BruteForce(c);
  if (cVerbose) std::fprintf(stderr, "  %zu pairs in reach\n", expected.size());
  CheckPairs(c, *built, expected, "first build");

  // Re-sort the store by cell (what the world does), rebuild, and find the same pairs by id.
  PermuteParticleStore(built->store, built->list.order, built->scratch);
  PackKinematicRows(built->store, 0, n);  // the rows are not permuted (as the world re-packs them)
  for (std::int64_t k = 0; k < n; ++k)
    FUZZ_CHECK(cTarget, built->store.slotOf[built->store.id[k]] == k, "slotOf wrong after the re-sort at %lld",
               static_cast<long long>(k));
  const StepStatus resorted =
      BuildCellList(built->store.posX, built->store.posY, built->store.posZ, built->store.id, n, built->list);
  FUZZ_CHECK(cTarget, resorted.Ok(), "rebuild after the re-sort: bits %u", resorted.bits);
  CheckList(*built, true);
  CheckPairs(c, *built, expected, "after the re-sort");
  return 0;
}
