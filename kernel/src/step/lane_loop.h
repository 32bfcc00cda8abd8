#pragma once
/// Pieces shared by the sphere and the clump integrators, whose loops run cLanes bodies at a time
/// through DoubleW and the remainder through double, with the same expressions in every lane.

#include <cstdint>
#include <type_traits>

#include "simd/simd.h"

namespace dem {

/// Calls body(i, lane) for i = begin, begin + cLanes, ... with lane a DoubleW while cLanes
/// bodies remain, then for each remaining i with lane a double (the type selects the width).
template <class Body>
inline void ForLaneGroups(std::int64_t begin, std::int64_t end, Body&& body) {
  std::int64_t i = begin;
  for (; i + cLanes <= end; i += cLanes) body(i, DoubleW());
  for (; i < end; ++i) body(i, 0.0);
}

/// The largest squared move of a store's spheres since the last neighbour build (from refX/Y/Z),
/// folded in lane group by lane group, with the one rule of every drift: a NaN sticks, so the
/// caller's rebuild runs and reports the grain that blew up.
class MoveSinceBuild {
 public:
  /// Folds in the spheres at i (cLanes of them for DoubleW, one for double), now at x, y, z.
  template <class T, class Store>
  void Fold(const Store& s, std::int64_t i, const T& x, const T& y, const T& z) {
    const T dx = x - LoadLanes<T>(s.refX + i), dy = y - LoadLanes<T>(s.refY + i), dz = z - LoadLanes<T>(s.refZ + i);
    const T move2 = dx * dx + dy * dy + dz * dz;
    if constexpr (std::is_same_v<T, double>) mOne = Larger(mOne, move2);
    else mWide = Select((move2 > mWide) | (move2 != move2), move2, mWide);
  }

  /// The fold of one more move into the largest: a NaN sticks.
  static double Larger(double largest, double m) { return (m > largest || m != m) ? m : largest; }

  double Value() const {
    alignas(64) double lanes[cLanes];
    StoreW(lanes, mWide);
    double largest = mOne;
    for (double m : lanes) largest = Larger(largest, m);
    return largest;
  }

 private:
  DoubleW mWide = DoubleW(0.0);
  double mOne = 0.0;
};

}  // namespace dem
