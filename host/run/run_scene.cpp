// The run loop. The world lives in one block from std::aligned_alloc, sized by the kernel for the
// scene's capacity; nothing is allocated while stepping. Steps go in chunks sized to take about
// cChunkSeconds of wall time, so that Ctrl-C and the progress line respond quickly without a call
// per step; a chunk ends where the next observer (run_observer.h) acts, and after it the observers
// act in their order until one of them ends the run.

#include "run/run_scene.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "dem/capacity.h"
#include "dem/world.h"
#include "common/files.h"
#include "common/input_error.h"
#include "common/interrupt.h"
#include "common/progress_line.h"
#include "common/text_format.h"
#include "repose/repose_protocol.h"
#include "report/pile_svg.h"
#include "report/result_json.h"
#include "run/checkpoint_writer.h"
#include "run/owned_world.h"
#include "run/fill_reading.h"
#include "run/front_reading.h"
#include "run/rest_stop.h"
#include "run/run_observer.h"
#include "run/setup_checks.h"
#include "run/step_schedule.h"
#include "run/trace_rows.h"
#include "run/vtk_snapshots.h"
#include "run/watchdog_guard.h"

namespace repose {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using Observers = std::vector<std::unique_ptr<RunObserver>>;

/// Target wall time of one chunk of steps (unit: s).
constexpr double cChunkSeconds = 0.05;

double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// CPU time of the process, all threads (unit: s): unlike wall time, barely moved by other work
/// on the machine, so batch commands can compare runs made while the machine was busy.
double ProcessCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1.0e-9 * static_cast<double>(now.tv_nsec);
}

/// The time the run has spent stepping, a resumed run's first part included.
struct RunClock {
  double stepSeconds = 0.0;  ///< wall time of the steps alone (unit: s)
  double cpuStart = 0.0;     ///< ProcessCpuSeconds() at the run's start, as if it had never stopped (unit: s)
  double CpuSeconds() const { return ProcessCpuSeconds() - cpuStart; }
};

/// Creates the output directory and writes scene.toml there. Files of an earlier run in the same
/// directory would pass for this run's if it dies before writing its own (or does not trace at
/// all), so they go first; a resumed run keeps its trace (cut back to the checkpoint by TraceRows)
/// and its snapshots.
fs::path PrepareOutDir(const SceneFile& file, const RunOptions& options) {
  const fs::path dir = options.outDir;
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) {
    throw InputError("--out " + options.outDir + ": cannot create the output directory (" +
                     (error ? error.message() : std::string("not a directory")) + ")");
  }
  fs::remove(dir / "result.json", error);
  if (!options.resume) fs::remove(dir / "trace.csv", error);
  WriteFileAtomically(dir / "scene.toml", file.effectiveToml);
  return dir;
}

/// The scene to build and its capacity, after the setup checks (docs/stability.md), all before
/// the world's block exists: a repose fill is sized against the memory before it is made. A
/// refusal is written down like a failure, so that a batch (a fidelity variant with too coarse a
/// step) records it rather than trying it again; then it is empty.
struct CheckedScene {
  dem::SceneDesc scene;
  dem::Capacity capacity;
};
std::optional<CheckedScene> CheckedSceneOf(const SceneFile& file, const fs::path& dir, RunReport& ioReport) {
  CheckedScene checked;
  try {
    if (file.repose) CheckReposeMemory(file);
    checked.scene = file.repose ? BuildReposeScene(file) : file.scene;
    CheckContacts(checked.scene);
    checked.capacity = dem::CapacityForScene(checked.scene);
    if (!file.repose) CheckMemory(checked.scene, checked.capacity, 0, "bodies");
  } catch (const InputError& error) {
    ioReport.end = ERunEnd::Refused;
    ioReport.failure = error.what();
    ioReport.files = {"scene.toml", "result.json"};
    WriteFileAtomically(dir / "result.json", ResultJsonText(ioReport, file));
    return std::nullopt;
  }
  ioReport.files.push_back("scene.toml");
  return checked;
}

/// Builds the world and notes its size and step in the report.
WorldPtr MakeWorld(const CheckedScene& checked, const SceneFile& file, RunReport& ioReport) {
  const Clock::time_point setupStart = Clock::now();
  ioReport.capacity = checked.capacity;
  WorldPtr world = CreateWorld(checked.scene, ioReport.capacity);
  ioReport.setupSeconds = SecondsSince(setupStart);
  ioReport.threads = world->Threads();
  ioReport.grains = world->BodyCount();
  ioReport.spheres = world->SphereCount();
  ioReport.walls = static_cast<std::int64_t>(checked.scene.walls.size());
  ioReport.arenaBytes = world->ArenaBytes();
  ioReport.dt = world->Dt();
  ioReport.plannedSteps = StepsForDuration(file.run.duration, ioReport.dt);
  return world;
}

/// The observers the scene asks for, in the order they act: the watchdog first, so that no file
/// gets a state it would refuse (a NaN, say); the checkpoint last, after every output of its step,
/// so that a resumed run starts exactly past them. The watchdog takes its energy budget from the
/// world, which must still be in its start state.
Observers MakeObservers(const RunContext& run, const dem::SceneDesc& scene, Checkpoint& checkpoint,
                        std::function<RunLoopState()> loopState) {
  const SceneFile& file = run.file;
  Observers observers;
  observers.push_back(std::make_unique<WatchdogGuard>(run, scene));
  if (file.output.traceInterval) observers.push_back(std::make_unique<TraceRows>(run, *file.output.traceInterval));
  std::vector<std::int64_t> snapshots = SnapshotSteps(file.output, file.run.duration, run.report.dt);
  if (!snapshots.empty()) observers.push_back(std::make_unique<VtkSnapshots>(run, std::move(snapshots), scene));
  if (file.repose) {
    observers.push_back(std::make_unique<FillReading>(run));
    observers.push_back(std::make_unique<FrontReading>(run));
  }
  // The repose test's tube is wall 1 (BuildReposeScene puts the floor and the tube first).
  if (file.run.restSpeed)
    observers.push_back(std::make_unique<RestStop>(run, file.repose ? std::optional<int>(1) : std::nullopt));
  observers.push_back(std::make_unique<CheckpointWriter>(run, checkpoint, std::move(loopState)));
  return observers;
}

/// The next chunk's steps: aim at cChunkSeconds, but at most double, so that one slow chunk cannot
/// start a runaway.
std::int64_t NextChunk(std::int64_t chunk, std::int64_t count, double chunkSeconds) {
  const double perStep = chunkSeconds / static_cast<double>(count);
  const double wanted = perStep > 0.0 ? cChunkSeconds / perStep : static_cast<double>(2 * chunk);
  return std::clamp<std::int64_t>(static_cast<std::int64_t>(wanted), 1, 2 * std::max(chunk, count));
}

/// After a chunk: every observer acts in turn, until one ends the run; true when one did.
bool ObserversEndRun(const Observers& observers, std::int64_t done) {
  const bool stateWritten =
      std::any_of(observers.begin(), observers.end(), [&](const auto& o) { return o->WritesStateAt(done); });
  for (const auto& o : observers) {
    if (o->Act(done, stateWritten)) return true;
  }
  return false;
}

/// Steps to the planned end in chunks, until Ctrl-C, a failed step or an observer ends the run.
void StepChunks(const RunContext& run, const Observers& observers, const InterruptGuard& interrupt, RunClock& ioClock,
                bool showProgress) {
  RunReport& report = run.report;
  ProgressLine progress(showProgress);
  std::int64_t chunk = 1;  // grows to about cChunkSeconds of work once the step rate is known
  while (run.Done() < report.plannedSteps) {
    if (interrupt.Requested()) {
      report.end = ERunEnd::Interrupted;
      report.stopSignal = interrupt.Signal();
      for (const auto& o : observers) o->Interrupted();
      break;
    }
    const std::int64_t done = run.Done();
    std::int64_t count = std::min(chunk, report.plannedSteps - done);
    for (const auto& o : observers) count = std::min(count, o->NextStep(done) - done);
    count = std::max<std::int64_t>(1, count);

    const Clock::time_point chunkStart = Clock::now();
    const dem::StepStatus status = run.world.Step(count);
    const double chunkSeconds = SecondsSince(chunkStart);
    ioClock.stepSeconds += chunkSeconds;
    if (!status.Ok()) {
      // The world stops at the step that failed: name it and its time, as the watchdog does.
      run.Fail("step", dem::Describe(status) + " at step " + std::to_string(run.Done()) + ", t = " +
                           FormatG(run.world.Time(), 6) + " s");
      break;
    }
    if (ObserversEndRun(observers, run.Done())) break;
    chunk = NextChunk(chunk, count, chunkSeconds);
    progress.Update(run.world.Time(), run.file.run.duration, run.Done(), report.plannedSteps, ioClock.stepSeconds);
  }
  progress.Finish();
}

std::uint64_t StateHash(const dem::World& world) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (std::int64_t id = 0; id < world.BodyCount(); ++id) {
    const dem::BodyState b = world.Body(id);
    const double values[] = {b.position.x, b.position.y, b.position.z, b.velocity.x, b.velocity.y, b.velocity.z,
                             b.angularVelocity.x, b.angularVelocity.y, b.angularVelocity.z};
    hash = Fnv1a64(values, sizeof values, hash);
  }
  return hash;
}

/// The repose test's measures of a completed run's pile (report.pile) and DIR/pile.svg.
void MeasureFinalPile(const RunContext& run) {
  const dem::World& world = run.world;
  const ReposeSettings& repose = *run.file.repose;
  MeasuredPile pile;
  char title[160];
  if (repose.grainSpheres.empty()) {
    std::snprintf(title, sizeof title, "The pile at t = %.3g s: d = %.3g mm, seed %llu", world.Time(), repose.d * 1000.0,
                  static_cast<unsigned long long>(run.file.run.seed));
  } else {
    std::snprintf(title, sizeof title, "The pile at t = %.3g s: a %zu-sphere grain, seed %llu", world.Time(),
                  repose.grainSpheres.size(), static_cast<unsigned long long>(run.file.run.seed));
  }
  run.report.pile = MeasurePile(world, repose, &pile);
  WriteFileAtomically(run.dir / "pile.svg", PileSvgText(pile.spheres, pile.inPile, pile.angles, title));
  run.report.files.push_back("pile.svg");
}

void FillEndState(const dem::World& world, RunReport& ioReport) {
  ioReport.stateHash = StateHash(world);
  ioReport.steps = world.StepCount();
  ioReport.simulated = world.Time();
  ioReport.peak = world.Peak();
  ioReport.neighbourRebuilds = world.NeighbourRebuilds();
  ioReport.kineticEnergy = world.KineticEnergy();
}

}  // namespace

RunReport RunScene(const SceneFile& file, const RunOptions& options) {
  const fs::path dir = PrepareOutDir(file, options);
  RunReport report;
  const std::optional<CheckedScene> checked = CheckedSceneOf(file, dir, report);
  if (!checked) return report;
  WorldPtr world = MakeWorld(*checked, file, report);
  const RunContext run{*world, file, dir, report, world->StepCount()};

  RunClock clock;
  Observers observers;
  const auto loopState = [&] {
    RunLoopState state;
    for (const auto& o : observers) o->Save(state);
    state.stepSeconds = clock.stepSeconds;
    state.cpuSeconds = clock.CpuSeconds();
    return state;
  };
  // The checkpoint's buffer is sized once for this world; a resumed run continues from its file
  // after the watchdog has taken its budget from the start state the world was made in.
  Checkpoint checkpoint(*world, file.checkpointToml);
  observers = MakeObservers(run, checked->scene, checkpoint, loopState);
  std::optional<RunLoopState> resumed;
  if (options.resume) {
    resumed = checkpoint.Read(dir / "checkpoint.bin", *world);
    report.resumedAtStep = world->StepCount();
  }
  for (const auto& o : observers) o->Start(resumed ? &*resumed : nullptr);

  InterruptGuard interrupt;
  clock.stepSeconds = resumed ? resumed->stepSeconds : 0.0;
  clock.cpuStart = ProcessCpuSeconds() - (resumed ? resumed->cpuSeconds : 0.0);
  StepChunks(run, observers, interrupt, clock, options.progress);
  for (const auto& o : observers) o->Finish();

  report.wallSeconds = clock.stepSeconds;
  report.cpuSeconds = clock.CpuSeconds();
  FillEndState(*world, report);
  if (file.repose && report.end == ERunEnd::Completed) MeasureFinalPile(run);
  report.files.push_back("result.json");
  WriteFileAtomically(dir / "result.json", ResultJsonText(report, file));
  return report;
}

}  // namespace repose
