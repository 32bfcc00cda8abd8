#pragma once
/// Per-pair contact results kept in rows instead of added onto the spheres, so that the pairs
/// across the work blocks can be computed on every thread: each thread computes a part of them
/// into rows (ComputePairResultsWide), then each block adds the rows onto its own spheres' sums,
/// held in their 64-byte rows (sphere_sums.h).
///
/// A pair's results are two rows laid out as a sphere's sums: what sphere a takes (force, its
/// torque, its rolling size, 0) and what b takes (the negated force, its torque and rolling
/// size, 0), so one vector add puts a row onto a sphere.
///
/// Why the bits are those of the serial pass: ScatterPairRows visits the pairs in list order and
/// adds each row onto its spheres, element by element the additions the serial pass (RunScatter,
/// or the sums rows' OntoSumRows) makes, in the same order for every sphere; the rows hold the very
/// values that pass would have added (-1.0 * force is its negation).

#include <cstdint>

#include "contact/sphere_sums.h"
#include "memory/arena.h"

namespace dem {

struct PairRows {
  std::int64_t capacity = 0;
  std::uint8_t* touching = nullptr;  ///< 1 where the pair was in range and its rows hold its results
  double* onA = nullptr;             ///< pair p's row for sphere a at onA + cSumsRow * p (64-byte aligned)
  double* onB = nullptr;             ///< and for sphere b
};

void LayoutPairRows(Arena& arena, std::int64_t pairs, PairRows& outRows);

/// Rows [begin, end) as rows of their own (offset pointers), for a segment of the pair list.
PairRows PairRowsSegment(const PairRows& rows, std::int64_t begin);

/// Adds the rows of pairs [0, count) onto the sums (ioSums) of those of their spheres whose slots
/// lie in [slotBegin, slotEnd), in pair order: a gets its row onA, b its row onB.
void ScatterPairRows(SphereSums& ioSums, const std::int32_t* a, const std::int32_t* b, std::int64_t count,
                     const PairRows& rows, std::int64_t slotBegin, std::int64_t slotEnd);

}  // namespace dem
