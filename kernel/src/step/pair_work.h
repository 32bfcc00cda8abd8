#pragma once
/// Equal pair work for every block on more than one thread, without moving a bit.
///
/// The pair list holds one segment per block (pairs inside it) and then the pairs across blocks
/// (PartitionPairs). The segments follow the sphere blocks, not the work: a dense column's lower
/// block can hold three times the pairs of the upper one. So a block's pass adds only the head of
/// its segment onto its spheres directly and computes contact rows (pair_results.h) for an equal
/// share of the rest: every segment's tail and the pairs across, taken in list order. Each block
/// then adds its tail's rows and the crossing rows onto its own spheres in list order. A sphere
/// therefore takes its pairs in the order the serial pass takes them (its segment in list order,
/// then the pairs across), with the very values that pass adds: the bits do not depend on where
/// the heads end, only the balance does.

#include <algorithm>
#include <cstdint>

namespace dem {

template <int kBlocks>
struct PairWorkPlan {
  std::int64_t segmentEnd[kBlocks + 1] = {};  ///< as PartitionPairs gave them; the last ends the pairs across
  std::int64_t headEnd[kBlocks] = {};         ///< block k adds [its segment's start, headEnd[k]) directly
  std::int64_t rowShare[kBlocks + 1] = {};    ///< block k computes rows [rowShare[k], rowShare[k+1]) of the rest

  std::int64_t SegmentBegin(int k) const { return k == 0 ? 0 : segmentEnd[k - 1]; }

  /// Every segment whole, added directly, and no rows (one thread, or the float law).
  static PairWorkPlan Direct(const std::int64_t* segmentEnd) {
    PairWorkPlan plan;
    std::copy(segmentEnd, segmentEnd + kBlocks + 1, plan.segmentEnd);
    std::copy(segmentEnd, segmentEnd + kBlocks, plan.headEnd);
    return plan;
  }

  /// Heads of at most a block's fair share; the rest in rows, shared so that every block has
  /// its fair share in all (the last one takes what rounding leaves).
  static PairWorkPlan Balanced(const std::int64_t* segmentEnd) {
    PairWorkPlan plan = Direct(segmentEnd);
    const std::int64_t total = segmentEnd[kBlocks], fair = (total + kBlocks - 1) / kBlocks;
    std::int64_t heads = 0;
    for (int k = 0; k < kBlocks; ++k) {
      plan.headEnd[k] = plan.SegmentBegin(k) + std::min(segmentEnd[k] - plan.SegmentBegin(k), fair);
      heads += plan.headEnd[k] - plan.SegmentBegin(k);
    }
    const std::int64_t rest = total - heads;
    for (int k = 0; k < kBlocks; ++k) {
      const std::int64_t head = plan.headEnd[k] - plan.SegmentBegin(k);
      plan.rowShare[k + 1] = std::min(rest, plan.rowShare[k] + fair - head);
    }
    plan.rowShare[kBlocks] = rest;
    return plan;
  }

  /// Calls piece(begin, end) for the pair ranges that rows [from, to) of the rest cover, in
  /// list order (the rest: each segment's tail [headEnd[k], segmentEnd[k]), then the pairs across).
  template <class Piece>
  void ForRowPieces(std::int64_t from, std::int64_t to, Piece&& piece) const {
    std::int64_t at = 0;  // rows before the current range
    for (int k = 0; k <= kBlocks && from < to; ++k) {
      const std::int64_t begin = k < kBlocks ? headEnd[k] : segmentEnd[kBlocks - 1];
      const std::int64_t end = segmentEnd[k], size = end - begin;
      if (from < at + size) {
        const std::int64_t take = std::min(to, at + size) - from;
        piece(begin + (from - at), begin + (from - at) + take);
        from += take;
      }
      at += size;
    }
  }
};

}  // namespace dem
