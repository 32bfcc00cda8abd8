// Placeholder for the repose protocol: the run loop and scene parsing are in place, the fill and the
// angle are the next step. Replacing these two functions is all it takes.

#include "repose_protocol.h"

#include "input_error.h"

namespace repose {

dem::SceneDesc BuildReposeScene(const SceneFile& /*file*/) {
  throw InputError("repose protocol not implemented yet (run a scene with [[bodies]] instead)");
}

PileMeasure MeasurePile(const dem::World& /*world*/, const ReposeSettings& /*settings*/) { return {}; }

}  // namespace repose
