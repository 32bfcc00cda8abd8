#pragma once
/// What a step reports besides the new state: bits for every capacity that ran out and every
/// grain that left the region the kernel can index, with the value that would have been needed.

#include <cstdint>
#include <string>

#include "dem/vec3.h"

namespace dem {

enum EStepStatus : std::uint32_t {
  cStepOk = 0,
  /// More sphere pairs within cutoff than Capacity::maxPairs: raise maxPairs to `needed`.
  cStepPairsFull = 1u << 0,
  /// More occupied cells than Capacity::maxCells: raise maxCells to `needed`.
  cStepCellsFull = 1u << 1,
  /// A sphere's position is not finite or is beyond the indexable domain (|coordinate| > 1e6 cells);
  /// `body` and `where` say which and where. Nothing raises this: the scene blew up or lost a grain.
  cStepParticleLeftDomain = 1u << 2,
};

struct StepStatus {
  std::uint32_t bits = cStepOk;
  std::int64_t needed = 0;  ///< for a *Full bit: the count that was required
  std::int64_t body = -1;   ///< for ParticleLeftDomain: the stable body id
  Vec3 where;               ///< for ParticleLeftDomain: its position (unit: m)

  bool Ok() const { return bits == cStepOk; }
};

/// One line for a human: which capacity ran out and the value needed, or which grain left and where.
std::string Describe(const StepStatus& status);

}  // namespace dem
