#pragma once
/// The neighbour rebuild: the cell list, a re-sort of the store into cell order every
/// SceneDesc::resortEvery rebuilds, the pair list in its segments, the pairs' tangential history
/// carried over and the walls' candidates. Its parallel stages (stage.h) each give the serial
/// result: the arrays permute independently, the cell ranges' pair lists join into FindPairs'
/// list, and each pair looks its history up on its own; the cell list and the buckets of the
/// history carry are laid out on the caller.

#include "dem/step_status.h"
#include "step/stage.h"

namespace dem {

/// Rebuilds `world`'s neighbours from its spheres' positions; reports a cell list or pair list
/// that ran out.
StepStatus RebuildNeighbours(WorldImpl& world);

/// The rebuild's parallel stages, one block each (RunStageBlock).
void UnpackRowsBlock(WorldImpl& world, const WorkBlock& block);
void CountHistoryBlock(WorldImpl& world, const WorkBlock& block);
void CarryHistoryBlock(WorldImpl& world, const WorkBlock& block);
void PermuteArraysBlock(WorldImpl& world, const WorkBlock& block);
void PackRowsBlock(WorldImpl& world, const WorkBlock& block);
void FindPairsBlock(WorldImpl& world, const WorkBlock& block);
void PlacePairsBlock(WorldImpl& world, const WorkBlock& block);
void RebuildTailBlock(WorldImpl& world, const WorkBlock& block);

}  // namespace dem
