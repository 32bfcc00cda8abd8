// The run loop. The world lives in one block from std::aligned_alloc, sized by the kernel for the
// scene's capacity; nothing is allocated while stepping. Steps go in chunks sized to take about
// cChunkSeconds of wall time, so that Ctrl-C and the progress line respond quickly without a call
// per step, and chunks end exactly on trace times.

#include "run/run_scene.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>

#include "dem/capacity.h"
#include "dem/world.h"
#include "common/files.h"
#include "common/input_error.h"
#include "common/interrupt.h"
#include "common/progress_line.h"
#include "common/text_format.h"
#include "repose/repose_protocol.h"
#include "run/checkpoint.h"
#include "run/owned_world.h"
#include "run/rest_stop.h"
#include "run/setup_checks.h"
#include "run/watchdog.h"
#include "report/pile_svg.h"
#include "report/result_json.h"
#include "report/trace_writer.h"
#include "report/vtk_series.h"

namespace repose {

namespace {

using Clock = std::chrono::steady_clock;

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

/// When trace rows (or checkpoints) are due: the first step at or after each multiple of the
/// interval, so that their spacing averages to the interval even when dt does not divide it (and
/// an interval below dt gives every step).
class IntervalSchedule {
 public:
  IntervalSchedule(double interval, double dt) : mInterval(interval), mDt(dt) { Advance(0); }
  /// Steps from the start of the run to the next row.
  std::int64_t Next() const { return mNext; }
  /// Moves the schedule past `done` steps.
  void Advance(std::int64_t done) {
    while (mNext <= done) mNext = StepsForDuration(static_cast<double>(++mIndex) * mInterval, mDt);
  }

 private:
  double mInterval;
  double mDt;
  std::int64_t mIndex = 0;
  std::int64_t mNext = 0;
};

std::filesystem::path PrepareOutDir(const std::string& outDir) {
  std::error_code error;
  std::filesystem::create_directories(outDir, error);
  if (error || !std::filesystem::is_directory(outDir)) {
    throw InputError("--out " + outDir + ": cannot create the output directory (" +
                     (error ? error.message() : std::string("not a directory")) + ")");
  }
  return outDir;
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

void FillEndState(const dem::World& world, RunReport& ioReport) {
  ioReport.stateHash = StateHash(world);
  ioReport.steps = world.StepCount();
  ioReport.simulated = world.Time();
  ioReport.peak = world.Peak();
  ioReport.neighbourRebuilds = world.NeighbourRebuilds();
  ioReport.kineticEnergy = world.KineticEnergy();
}

}  // namespace

std::int64_t StepsForDuration(double duration, double dt) {
  // A relative slack of 1e-9 absorbs the rounding of duration / dt without ever skipping a real step.
  const double exact = duration / dt;
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(exact * (1.0 - 1.0e-9))));
}

RunReport RunScene(const SceneFile& file, const RunOptions& options) {
  const std::filesystem::path dir = PrepareOutDir(options.outDir);
  // Files of an earlier run in the same directory would pass for this run's if it dies before
  // writing its own (or does not trace at all), so they go first.
  // A resumed run keeps its trace (cut back to the checkpoint below) and its snapshots.
  std::error_code ignored;
  std::filesystem::remove(dir / "result.json", ignored);
  if (!options.resume) std::filesystem::remove(dir / "trace.csv", ignored);
  WriteFileAtomically(dir / "scene.toml", file.effectiveToml);

  RunReport report;
  // Setup checks (docs/stability.md), all before the world's block exists: a repose fill is sized
  // against the memory before it is made. A refusal is written down like a failure, so that a
  // batch (a fidelity variant with too coarse a step) records it rather than trying it again.
  dem::SceneDesc scene;
  dem::Capacity capacity;
  try {
    if (file.repose) CheckReposeMemory(file);
    scene = file.repose ? BuildReposeScene(file) : file.scene;
    CheckContacts(scene);
    capacity = dem::CapacityForScene(scene);
    if (!file.repose) CheckMemory(scene, capacity, 0, "bodies");
  } catch (const InputError& error) {
    report.end = ERunEnd::Refused;
    report.failure = error.what();
    report.files = {"scene.toml", "result.json"};
    WriteFileAtomically(dir / "result.json", ResultJsonText(report, file));
    return report;
  }
  report.files.push_back("scene.toml");
  const Clock::time_point setupStart = Clock::now();
  report.capacity = capacity;
  WorldPtr world = CreateWorld(scene, report.capacity);
  report.setupSeconds = SecondsSince(setupStart);
  report.threads = world->Threads();
  report.grains = world->BodyCount();
  report.spheres = world->SphereCount();
  report.walls = static_cast<std::int64_t>(scene.walls.size());
  report.arenaBytes = world->ArenaBytes();
  report.dt = world->Dt();
  report.plannedSteps = StepsForDuration(file.run.duration, report.dt);

  // The checkpoint's buffer, sized once for this world; a resumed run continues from its file here,
  // after the watchdog below has taken its budget from the start state the world was made in.
  Checkpoint checkpoint(*world, file.checkpointToml);
  const std::int64_t firstStep = world->StepCount();
  Watchdog watchdog(scene, *world);
  std::optional<RunLoopState> resumed;
  if (options.resume) resumed = checkpoint.Read(dir / "checkpoint.bin", *world);

  std::optional<TraceWriter> trace;
  std::optional<IntervalSchedule> schedule;
  std::int64_t lastTraced = resumed ? resumed->lastTraced : -1;  // step of the last trace rows
  const auto writeTrace = [&] {
    trace->Write(*world);
    lastTraced = world->StepCount();
  };
  if (file.output.traceInterval) {
    report.files.push_back("trace.csv");
    schedule.emplace(*file.output.traceInterval, report.dt);
    if (resumed) {
      trace.emplace(dir / "trace.csv", resumed->traceBytes);
      schedule->Advance(world->StepCount() - firstStep);
    } else {
      trace.emplace(dir / "trace.csv");
      writeTrace();  // t = 0
    }
  }

  // VTK snapshots at the first step at or after each requested time.
  // ParaView snapshots at the first step at or after each requested time and each interval.
  std::vector<std::int64_t> vtkSteps;
  const auto stepAt = [&](double t) { return t == 0.0 ? std::int64_t{0} : StepsForDuration(t, report.dt); };
  for (const double t : file.output.vtkTimes) vtkSteps.push_back(stepAt(t));
  if (file.output.vtkInterval) {
    for (std::int64_t k = 0; static_cast<double>(k) * *file.output.vtkInterval <= file.run.duration * (1.0 + 1e-12); ++k)
      vtkSteps.push_back(stepAt(static_cast<double>(k) * *file.output.vtkInterval));
  }
  std::sort(vtkSteps.begin(), vtkSteps.end());
  vtkSteps.erase(std::unique(vtkSteps.begin(), vtkSteps.end()), vtkSteps.end());
  std::optional<VtkSeries> vtk;
  if (!vtkSteps.empty()) {
    vtk.emplace(dir, scene);
    report.files.push_back("run.pvd");
  }
  std::size_t vtkNext = 0;
  if (resumed) {
    // The snapshots up to the checkpoint were written by the run this one continues.
    for (; vtkNext < vtkSteps.size() && vtkSteps[vtkNext] <= world->StepCount() - firstStep; ++vtkNext)
      vtk->Adopt(static_cast<int>(vtkNext), static_cast<double>(firstStep + vtkSteps[vtkNext]) * report.dt);
  }
  const auto writeDueSnapshots = [&] {
    for (; vtkNext < vtkSteps.size() && world->StepCount() - firstStep >= vtkSteps[vtkNext]; ++vtkNext) {
      for (std::string& name : vtk->Write(static_cast<int>(vtkNext), *world)) report.files.push_back(std::move(name));
    }
  };
  writeDueSnapshots();

  // The repose test's fill is read at the first step at or after settle_time, the moment the tube
  // starts to lift; a run resumed past that step has no reading.
  std::optional<std::int64_t> fillStep;
  if (file.repose) fillStep = stepAt(file.repose->settleTime);
  const auto readFillIfDue = [&] {
    if (!fillStep || world->StepCount() - firstStep != *fillStep) return;
    report.fill = MeasureFillInTube(*world, *file.repose);
    fillStep.reset();
  };
  readFillIfDue();

  // The repose test's tube is wall 1 (BuildReposeScene puts the floor and the tube first).
  std::optional<RestStop> rest;
  if (file.run.restSpeed) rest.emplace(file.run, report.dt, file.repose ? std::optional<int>(1) : std::nullopt, *world);
  if (resumed) {
    if (rest) rest->Restore(*resumed);
    watchdog.Resume(world->StepCount() - firstStep, resumed->watchdogChecks);
    report.watchdogSeconds = resumed->watchdogSeconds;
    report.resumedAtStep = world->StepCount();
  }
  const auto fail = [&](std::string quantity, std::string text) {
    report.end = ERunEnd::Failed;
    report.failureQuantity = std::move(quantity);
    report.failure = std::move(text);
  };
  // The watchdog at its regular steps and before any output is written, so no file gets a state it
  // would refuse (a NaN, say). True when it stopped the run.
  const auto watchdogStops = [&](bool outputDue) {
    const std::int64_t done = world->StepCount() - firstStep;
    if (done != watchdog.NextCheck() && !outputDue) return false;
    const Clock::time_point checkStart = Clock::now();
    std::optional<WatchdogFailure> failure = watchdog.Check(*world, done);
    report.watchdogSeconds += SecondsSince(checkStart);
    if (failure) fail(failure->quantity, failure->text);
    return failure.has_value();
  };

  InterruptGuard interrupt;
  const double cpuStart = ProcessCpuSeconds() - (resumed ? resumed->cpuSeconds : 0.0);
  ProgressLine progress(options.progress);
  std::int64_t chunk = 1;  // grows to about cChunkSeconds of work once the step rate is known
  double stepSeconds = resumed ? resumed->stepSeconds : 0.0;

  // Checkpoints at their simulated and wall intervals, and when the run is stopped.
  std::optional<IntervalSchedule> checkpoints;
  if (file.output.checkpointInterval) {
    checkpoints.emplace(*file.output.checkpointInterval, report.dt);
    checkpoints->Advance(world->StepCount() - firstStep);
  }
  Clock::time_point lastCheckpoint = Clock::now();
  const auto writeCheckpoint = [&] {
    RunLoopState loop;
    if (rest) rest->Save(loop);
    loop.watchdogChecks = watchdog.Checks();
    loop.stepSeconds = stepSeconds;
    loop.cpuSeconds = ProcessCpuSeconds() - cpuStart;
    loop.watchdogSeconds = report.watchdogSeconds;
    loop.traceBytes = trace ? trace->FlushedBytes() : 0;
    loop.lastTraced = lastTraced;
    checkpoint.Write(dir, *world, loop);
    ++report.checkpointsWritten;
    report.checkpointSeconds += checkpoint.LastWriteSeconds();
    lastCheckpoint = Clock::now();
  };

  while (world->StepCount() - firstStep < report.plannedSteps) {
    if (interrupt.Requested()) {
      report.end = ERunEnd::Interrupted;
      report.stopSignal = interrupt.Signal();
      writeCheckpoint();
      break;
    }
    const std::int64_t done = world->StepCount() - firstStep;
    std::int64_t count = std::min(chunk, report.plannedSteps - done);
    if (schedule) count = std::min(count, schedule->Next() - done);
    if (vtkNext < vtkSteps.size()) count = std::max<std::int64_t>(1, std::min(count, vtkSteps[vtkNext] - done));
    if (rest) count = std::min(count, rest->NextCheck() - done);
    if (checkpoints) count = std::min(count, checkpoints->Next() - done);
    if (fillStep && *fillStep > done) count = std::min(count, *fillStep - done);
    count = std::min(count, watchdog.NextCheck() - done);

    const Clock::time_point chunkStart = Clock::now();
    const dem::StepStatus status = world->Step(count);
    const double chunkSeconds = SecondsSince(chunkStart);
    stepSeconds += chunkSeconds;
    if (!status.Ok()) {
      // The world stops at the step that failed: name it and its time, as the watchdog does.
      fail("step", dem::Describe(status) + " at step " + std::to_string(world->StepCount() - firstStep) + ", t = " +
                       FormatG(world->Time(), 6) + " s");
      break;
    }
    const std::int64_t now = world->StepCount() - firstStep;
    const bool outputDue =
        (vtkNext < vtkSteps.size() && now >= vtkSteps[vtkNext]) || (schedule && now == schedule->Next());
    if (watchdogStops(outputDue)) break;
    readFillIfDue();
    writeDueSnapshots();
    if (schedule && world->StepCount() - firstStep == schedule->Next()) {
      writeTrace();
      schedule->Advance(schedule->Next());
    }
    if (rest && world->StepCount() - firstStep == rest->NextCheck() && rest->Check(*world, rest->NextCheck())) {
      report.stoppedAtRest = true;
      break;
    }
    // After every output of this step, so that a resumed run starts exactly past them.
    const bool checkpointDue = checkpoints && world->StepCount() - firstStep == checkpoints->Next();
    if (checkpointDue) checkpoints->Advance(checkpoints->Next());
    if (world->StepCount() - firstStep < report.plannedSteps &&
        (checkpointDue || (file.output.checkpointWallInterval &&
                           SecondsSince(lastCheckpoint) >= *file.output.checkpointWallInterval))) {
      writeCheckpoint();
    }

    // Next chunk: aim at cChunkSeconds, but at most double, so one slow chunk cannot start a runaway.
    const double perStep = chunkSeconds / static_cast<double>(count);
    const double wanted = perStep > 0.0 ? cChunkSeconds / perStep : static_cast<double>(2 * chunk);
    chunk = std::clamp<std::int64_t>(static_cast<std::int64_t>(wanted), 1, 2 * std::max(chunk, count));
    progress.Update(world->Time(), file.run.duration, world->StepCount() - firstStep, report.plannedSteps, stepSeconds);
  }
  progress.Finish();
  // A run that reached its end is checked there too, whatever the step count.
  if (report.end == ERunEnd::Completed && world->StepCount() - firstStep != watchdog.NextCheck() - cWatchdogEvery)
    watchdogStops(true);
  report.watchdogChecks = watchdog.Checks();
  // The last state is always traced: the end of the run, the moment of a failure or of Ctrl-C;
  // unless it is not finite (trace.csv holds numbers only).
  if (trace && lastTraced != world->StepCount() && Watchdog::StateFinite(*world)) writeTrace();
  trace.reset();  // closes and flushes trace.csv before result.json says the run is done

  // Only a stopped run can be continued; a finished or failed one leaves no checkpoint behind.
  if (report.end != ERunEnd::Interrupted) std::filesystem::remove(dir / "checkpoint.bin", ignored);
  else report.files.push_back("checkpoint.bin");
  report.checkpointBytes = checkpoint.Bytes();
  report.wallSeconds = stepSeconds;
  report.cpuSeconds = ProcessCpuSeconds() - cpuStart;
  if (rest) report.restRmsSpeed = rest->LastRmsSpeed();
  FillEndState(*world, report);
  if (file.repose && report.end == ERunEnd::Completed) {
    MeasuredPile pile;
    char title[160];
    std::snprintf(title, sizeof title, "The pile at t = %.3g s: d = %.3g mm, seed %llu", world->Time(),
                  file.repose->d * 1000.0, static_cast<unsigned long long>(file.run.seed));
    report.pile = MeasurePile(*world, *file.repose, &pile);
    WriteFileAtomically(dir / "pile.svg", PileSvgText(pile.spheres, pile.inPile, pile.angles, title));
    report.files.push_back("pile.svg");
  }
  report.files.push_back("result.json");
  WriteFileAtomically(dir / "result.json", ResultJsonText(report, file));
  return report;
}

}  // namespace repose
