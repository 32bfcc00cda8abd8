#include "common/interrupt.h"

#include <csignal>

namespace repose {

namespace {

volatile std::sig_atomic_t gInterrupted = 0;
struct sigaction gPrevious {}, gPreviousTerm {};

extern "C" void OnInterrupt(int signal) { gInterrupted = signal; }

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
  // SIGTERM too: a batch stopping its children, or Slurm at a task's time limit, gets a clean stop
  // and a checkpoint to resume from.
  sigaction(SIGTERM, &action, &gPreviousTerm);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &gPrevious, nullptr);
  sigaction(SIGTERM, &gPreviousTerm, nullptr);
}

bool InterruptGuard::Requested() const { return gInterrupted != 0; }

int InterruptGuard::Signal() const { return static_cast<int>(gInterrupted); }

}  // namespace repose
