#include "common/interrupt.h"

#include <csignal>

namespace repose {

namespace {

volatile std::sig_atomic_t gInterrupted = 0;
struct sigaction gPrevious {};

extern "C" void OnInterrupt(int /*signal*/) { gInterrupted = 1; }

}  // namespace

InterruptGuard::InterruptGuard() {
  gInterrupted = 0;
  struct sigaction action {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: the handler fires once; a second Ctrl-C gets the default action and kills the
  // program, for when writing the results itself hangs.
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &gPrevious);
}

InterruptGuard::~InterruptGuard() { sigaction(SIGINT, &gPrevious, nullptr); }

bool InterruptGuard::Requested() const { return gInterrupted != 0; }

}  // namespace repose
