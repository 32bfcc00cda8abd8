// The tangential history survives a rebuild: a pair found again gets its displacement back (its
// negative where the new list orients it the other way), across a re-sort of the slots; a new
// pair, or one whose history was zero, starts from zero. Checked on a hand-made list.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "contact/history_carry.h"
#include "contact/pair_list.h"

using namespace dem;

namespace {

struct Lists {
  std::vector<std::byte> block = std::vector<std::byte>(1 << 16);
  Arena arena{block.data(), block.size()};
  PairList before, after;
  HistoryCarry carry;
  Lists(std::int64_t spheres, std::int64_t pairs) {
    LayoutPairList(arena, pairs, false, before);
    LayoutPairList(arena, pairs, false, after);
    LayoutHistoryCarry(arena, spheres, pairs, 2, carry);
  }
};

void SetPair(PairList& l, std::int64_t p, std::int32_t a, std::int32_t b, double h = 0.0) {
  l.a[p] = a, l.b[p] = b;
  l.histX[p] = h, l.histY[p] = 2.0 * h, l.histZ[p] = -3.0 * h;
  l.count = std::max(l.count, p + 1);
}

void CheckHistory(const PairList& l, std::int64_t p, double h) {
  CHECK(l.histX[p] == h);
  CHECK(l.histY[p] == 2.0 * h);
  CHECK(l.histZ[p] == -3.0 * h);
}

}  // namespace

TEST_CASE("history carry: the same slots, pairs found again in another order and orientation", "[unit]") {
  Lists l(6, 8);
  SetPair(l.before, 0, 0, 1, 1.5);
  SetPair(l.before, 1, 3, 2, 0.25);
  SetPair(l.before, 2, 4, 5, 0.0);  // in range but not touching: nothing to carry
  SetPair(l.before, 3, 0, 5, -7.0);
  SaveHistory(l.before, nullptr, 6, l.carry);

  SetPair(l.after, 0, 5, 0);  // reversed: the displacement flips
  SetPair(l.after, 1, 1, 0);  // reversed
  SetPair(l.after, 2, 2, 3);  // reversed
  SetPair(l.after, 3, 4, 5);
  SetPair(l.after, 4, 1, 2);  // new
  for (std::int64_t p = 0; p < 5; ++p) l.after.histX[p] = l.after.histY[p] = l.after.histZ[p] = 99.0;
  RestoreHistory(l.after, l.carry);
  CheckHistory(l.after, 0, 7.0);
  CheckHistory(l.after, 1, -1.5);
  CheckHistory(l.after, 2, -0.25);
  CheckHistory(l.after, 3, 0.0);
  CheckHistory(l.after, 4, 0.0);
}

TEST_CASE("history carry: across a re-sort the history follows the spheres to their new slots", "[unit]") {
  Lists l(5, 4);
  SetPair(l.before, 0, 0, 4, 1.0);
  SetPair(l.before, 1, 1, 2, 2.0);
  SetPair(l.before, 2, 3, 0, 3.0);
  // New slot k takes old slot order[k]: old 0 -> 3, 1 -> 0, 2 -> 4, 3 -> 1, 4 -> 2.
  const std::int32_t order[5] = {1, 3, 4, 0, 2};
  SaveHistory(l.before, order, 5, l.carry);

  SetPair(l.after, 0, 3, 2);  // old (0, 4), same orientation
  SetPair(l.after, 1, 4, 0);  // old (1, 2) reversed
  SetPair(l.after, 2, 1, 3);  // old (3, 0), same orientation
  SetPair(l.after, 3, 0, 1);  // old (1, 3): new
  RestoreHistory(l.after, l.carry);
  CheckHistory(l.after, 0, 1.0);
  CheckHistory(l.after, 1, -2.0);
  CheckHistory(l.after, 2, 3.0);
  CheckHistory(l.after, 3, 0.0);

  // A segment of the list (as each work block restores its own) reads the same buckets.
  PairList tail = PairSegment(l.after, 2, 4);
  tail.histX[0] = 0.0;
  RestoreHistory(tail, l.carry);
  CheckHistory(l.after, 2, 3.0);
}

TEST_CASE("history carry: saved in two parts, the buckets are those of one", "[unit]") {
  constexpr std::int64_t cSpheres = 40, cPairs = 300;
  Lists one(cSpheres, cPairs), two(cSpheres, cPairs);
  std::int32_t order[cSpheres];
  for (std::int32_t k = 0; k < cSpheres; ++k) order[k] = (k * 17 + 5) % cSpheres;  // a permutation (17 and 40 coprime)
  for (std::int64_t p = 0; p < cPairs; ++p) {
    const auto a = static_cast<std::int32_t>((p * 7) % cSpheres), b = static_cast<std::int32_t>((p * 13 + 1) % cSpheres);
    const double h = p % 3 == 0 ? 0.0 : 0.5 + static_cast<double>(p);  // a third not touching
    SetPair(one.before, p, a, b, h);
    SetPair(two.before, p, a, b, h);
  }
  SaveHistory(one.before, order, cSpheres, one.carry);
  BeginSaveHistory(order, cSpheres, two.carry);
  const std::int64_t split = 123;
  CountHistoryPart(two.before, split, cPairs, cSpheres, 1, two.carry);  // the parts in any order
  CountHistoryPart(two.before, 0, split, cSpheres, 0, two.carry);
  PlaceHistoryBuckets(cSpheres, two.carry);
  CarryHistoryPart(two.before, split, cPairs, 1, two.carry);
  CarryHistoryPart(two.before, 0, split, 0, two.carry);
  for (std::int64_t k = 0; k <= cSpheres; ++k) REQUIRE(one.carry.start[k] == two.carry.start[k]);
  const std::int32_t saved = one.carry.start[cSpheres];
  CHECK(saved == 200);
  for (std::int32_t e = 0; e < saved; ++e) {
    CHECK(one.carry.partner[e] == two.carry.partner[e]);
    CHECK(one.carry.x[e] == two.carry.x[e]);
    CHECK(one.carry.y[e] == two.carry.y[e]);
    CHECK(one.carry.z[e] == two.carry.z[e]);
  }
}
