#pragma once
/// A scene's step as lists of stages (stage.h, StepPlan), chosen once when its world is set up
/// from the kind of its bodies, its contact law, its walls and its thread count; the step loop
/// runs the lists (the order of a step: step_pipeline.cpp).

#include <cstdint>

#include "dem/step_status.h"
#include "step/stage.h"

namespace dem {

/// The plan of `world`'s scene: the kind its layout chose (world.plan's clumps and rowsAreState)
/// and the lists for it, its law and its walls, its workers started.
StepPlan PlanSteps(const WorldImpl& world);

/// Runs `stage`: a parallel one over the work blocks up to its barrier, or one on the caller. The
/// Neighbours stage reports a failed rebuild into ioStatus.
void RunStage(WorldImpl& world, EStage stage, StepStatus& ioStatus);

/// Runs the stages of `list` in order; returns what they reported.
template <int N>
StepStatus RunStages(WorldImpl& world, const StageList<N>& list) {
  StepStatus status;
  for (EStage stage : list) RunStage(world, stage, status);
  return status;
}

/// `count` steps (World::Step).
StepStatus AdvanceSteps(WorldImpl& world, std::int64_t count);

}  // namespace dem
