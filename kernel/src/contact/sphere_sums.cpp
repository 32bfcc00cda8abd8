#include "contact/sphere_sums.h"

#include "simd/simd.h"

namespace dem {

namespace {

/// The store's sum arrays in row order: six, and rollSum seventh when the pass sums it.
struct SumColumns {
  double* column[7];
  int count;

  SumColumns(const ParticleStore& s, bool rolling)
      : column{s.forceX, s.forceY, s.forceZ, s.torqueX, s.torqueY, s.torqueZ, s.rollSum}, count(rolling ? 7 : 6) {
    DEM_ASSERT(!rolling || s.rollSum != nullptr);
  }
};

}  // namespace

void LayoutSphereSums(Arena& arena, std::int64_t spheres, SphereSums& outSums) {
  outSums.capacity = spheres;
  outSums.rows = arena.Allocate<double>(cSumsRow * spheres);
}

void LoadSphereSums(const ParticleStore& store, bool rolling, std::int64_t begin, std::int64_t end,
                    SphereSums& ioSums) {
  DEM_ASSERT(end <= ioSums.capacity);
  const SumColumns sums(store, rolling);
  const int count = sums.count;
  std::int64_t i = begin;
  for (; i + cLanes <= end; i += cLanes) {
    DoubleW columns[8];
    for (int c = 0; c < 8; ++c) columns[c] = c < count ? LoadW(sums.column[c] + i) : DoubleW(0.0);
    Row8 rows[cLanes];
    ColumnsToRows8(columns, rows);
    for (int k = 0; k < cLanes; ++k) StoreRow8(ioSums.rows + cSumsRow * (i + k), rows[k]);
  }
  for (; i < end; ++i)
    for (int c = 0; c < cSumsRow; ++c) ioSums.rows[cSumsRow * i + c] = c < count ? sums.column[c][i] : 0.0;
}

void ResetSphereSums(const ParticleStore& store, const Vec3& gravity, std::int64_t begin, std::int64_t end,
                     SphereSums& outSums) {
  DEM_ASSERT(end <= outSums.capacity);
  for (std::int64_t i = begin; i < end; ++i) {
    const double m = store.mass[i];
    double* row = outSums.rows + cSumsRow * i;
    row[0] = m * gravity.x, row[1] = m * gravity.y, row[2] = m * gravity.z;
    for (int c = 3; c < cSumsRow; ++c) row[c] = 0.0;
  }
}

void StoreSphereSums(const SphereSums& sums, bool rolling, std::int64_t begin, std::int64_t end,
                     ParticleStore& ioStore) {
  const SumColumns store(ioStore, rolling);
  const int count = store.count;
  std::int64_t i = begin;
  for (; i + cLanes <= end; i += cLanes) {
    Row8 rows[cLanes];
    for (int k = 0; k < cLanes; ++k) rows[k] = LoadRow8(sums.rows + cSumsRow * (i + k));
    DoubleW columns[8];
    RowsToColumns8(rows, columns);
    for (int c = 0; c < count; ++c) StoreW(store.column[c] + i, columns[c]);
  }
  for (; i < end; ++i)
    for (int c = 0; c < count; ++c) store.column[c][i] = sums.rows[cSumsRow * i + c];
}

}  // namespace dem
