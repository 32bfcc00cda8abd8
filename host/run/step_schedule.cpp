#include "run/step_schedule.h"

#include <algorithm>
#include <cmath>

namespace repose {

std::int64_t StepsForDuration(double duration, double dt) {
  // A relative slack of 1e-9 absorbs the rounding of duration / dt without ever skipping a real step.
  const double exact = duration / dt;
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(exact * (1.0 - 1.0e-9))));
}

std::int64_t StepAtTime(double t, double dt) { return t == 0.0 ? std::int64_t{0} : StepsForDuration(t, dt); }

}  // namespace repose
