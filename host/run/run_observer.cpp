#include "run/run_observer.h"

#include "dem/world.h"

namespace repose {

std::int64_t RunContext::Done() const { return world.StepCount() - firstStep; }

void RunContext::Fail(std::string quantity, std::string text) const {
  report.end = ERunEnd::Failed;
  report.failureQuantity = std::move(quantity);
  report.failure = std::move(text);
}

}  // namespace repose
