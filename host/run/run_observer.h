#pragma once
/// What the run loop (run_scene.cpp) asks of each thing that watches a run: the watchdog, trace
/// rows, ParaView snapshots, the repose test's fill reading, the rest stop and checkpoints. Each one
/// says when it acts next, what it does then, what it keeps in a checkpoint and takes back from
/// one, and what it does when the run ends. Observers read the world and never write it, so they
/// cannot change a run's bits; they act in the order RunScene lists them, so that the watchdog
/// sees a state before any file gets it and a checkpoint comes after every output of its step.

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>

#include "report/run_report.h"
#include "run/checkpoint.h"
#include "scene/scene_file.h"

namespace dem {
class World;
}

namespace repose {

/// NextStep() of an observer that has nothing more to do.
inline constexpr std::int64_t cNever = std::numeric_limits<std::int64_t>::max();

/// What every observer of one run shares.
struct RunContext {
  dem::World& world;
  const SceneFile& file;
  std::filesystem::path dir;  ///< the output directory
  RunReport& report;          ///< what the run found, filled in by the loop and the observers
  std::int64_t firstStep;     ///< the world's step count when it was made

  /// Steps from the start of the run (a resumed run counts from its first run's start).
  std::int64_t Done() const;
  /// Ends the run as failed: what failed ("step", or the watchdog's quantity) and one line on it.
  void Fail(std::string quantity, std::string text) const;
};

/// One observer of the run loop. Every step number counts from the start of the run.
class RunObserver {
 public:
  virtual ~RunObserver() = default;

  /// At the start of the run, or of its continuation from the checkpoint state `resumed`.
  virtual void Start(const RunLoopState* resumed) = 0;
  /// The next step after `done` at which it acts (cNever: none); no chunk of steps runs past it.
  virtual std::int64_t NextStep(std::int64_t done) const = 0;
  /// Whether it writes the world's state to a file at step `done`.
  virtual bool WritesStateAt(std::int64_t /*done*/) const { return false; }
  /// After each chunk, at step `done`; `stateWritten`: some observer writes the state at this step.
  /// True ends the run here.
  virtual bool Act(std::int64_t done, bool stateWritten) = 0;
  /// Its part of the run loop's state, for a checkpoint (Start takes it back).
  virtual void Save(RunLoopState& /*out*/) {}
  /// When SIGINT or SIGTERM stops the run.
  virtual void Interrupted() {}
  /// After the last step, before result.json is written.
  virtual void Finish() {}
};

}  // namespace repose
