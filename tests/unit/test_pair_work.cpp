// The balanced pair work of two threads: every pair is computed exactly once, directly (a head of
// its block's segment) or as a row, and each block gets its fair share of pairs.
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "step/pair_work.h"

using namespace dem;

namespace {

/// How often each pair of [0, segmentEnd[2]) is computed under the plan, and each block's load.
void CheckPlan(const std::int64_t (&segmentEnd)[3]) {
  const auto plan = PairWorkPlan<2>::Balanced(segmentEnd);
  std::vector<int> times(static_cast<std::size_t>(segmentEnd[2]), 0);
  std::int64_t load[2] = {};
  for (int k = 0; k < 2; ++k) {
    for (std::int64_t p = plan.SegmentBegin(k); p < plan.headEnd[k]; ++p) ++times[static_cast<std::size_t>(p)];
    load[k] += plan.headEnd[k] - plan.SegmentBegin(k);
    plan.ForRowPieces(plan.rowShare[k], plan.rowShare[k + 1], [&](std::int64_t begin, std::int64_t end) {
      CHECK(begin < end);
      for (std::int64_t p = begin; p < end; ++p) ++times[static_cast<std::size_t>(p)];
      load[k] += end - begin;
    });
  }
  for (int t : times) CHECK(t == 1);
  const std::int64_t fair = (segmentEnd[2] + 1) / 2;
  CHECK(load[0] == fair);
  CHECK(load[0] + load[1] == segmentEnd[2]);
}

}  // namespace

TEST_CASE("balanced pair work computes every pair once and gives each block its share", "[unit]") {
  CheckPlan({13000, 17000, 17500});  // a dense lower block: its tail goes to block 1 as rows
  CheckPlan({4000, 17000, 17500});   // the upper block the larger one
  CheckPlan({5000, 10000, 10001});   // balanced already: rows are the pairs across only
  CheckPlan({0, 0, 7});              // only pairs across
  CheckPlan({9, 9, 9});              // one block holds every pair
  CheckPlan({0, 0, 0});
}

TEST_CASE("the direct plan adds every segment whole and has no rows", "[unit]") {
  const std::int64_t segmentEnd[3] = {13000, 17000, 17500};
  const auto plan = PairWorkPlan<2>::Direct(segmentEnd);
  CHECK(plan.headEnd[0] == 13000);
  CHECK(plan.headEnd[1] == 17000);
  CHECK(plan.rowShare[2] == 0);
}
