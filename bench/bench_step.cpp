// World::Step on a settled bed of the paper's grains (R = 3.8 mm, paper materials, e = 0.1):
// BM_Step/<N> for about 2,000 and 20,000 spheres (200,000 with --dem_large), and feature
// variants on the same beds:
//   BM_Step_NoRolling   every rolling_friction = 0 (the kernel leaves the rolling code out)
//   BM_Step_Clumps      every body a one-sphere clump (the kernel's clump path); plain spheres
//                       must not be slower than this
//   BM_Step_MovingTube  the tube lifting at 0.11 m/s from t = 0 (the paper's lift)
//   BM_Step_Float       simulation.precision = "float" (the contact law in float lanes)
//   BM_Step_TwoThreads  the plain bed on two worker threads (same bits as one)
//   BM_Step_TwoSphere   a bed of the paper's longest grain instead (two spheres d = 2R apart, the
//                       Table 3 cases' clumps), as many spheres; _TwoThreads: on two threads.
//                       Its sphere-steps/s against BM_Step's is the cost of a clump sphere
//   BM_Step_Watchdog    the plain bed with the host's watchdog checked every cWatchdogEvery
//                       steps, as `repose run` does; `watchdog_%` is the checks' time over the
//                       steps' time, both timed inside each iteration (one iteration: 200 steps
//                       and a check), so the share holds on a busy machine too
// Each reports steps/s and sphere-steps/s, rates over wall-clock time (so the second thread of
// BM_Step_TwoThreads counts; on a busy machine every figure is a loaded one). One iteration is
// one step.
//
// The bed: dem::test::ColumnInCylinder (a jittered lattice, about 8 layers deep, in a tube whose
// radius grows with N) stepped until it is at rest, once per size, then cached as a SceneDesc
// with the settled positions and velocities; every benchmark builds its world from that, so it
// starts from a settled bed (contact springs start from zero and form in the warm-up steps).
// Settling (on two threads) took about 15 s of wall time for the 2,000 bed and 2 min for the 20,000
// one (capped at 0.3 s simulated, by then nearly at rest) on a busy 2-core EPYC. The 200,000 bed
// (--dem_large; 20 iterations a repetition) is instead 10 x 10 copies of a settled 2,000 bed from
// a square box, settled 0.05 s more (see TiledBed): about 6 min of setup there.
//
//   bench_step --benchmark_repetitions=3 --benchmark_report_aggregates_only=true --benchmark_format=json
//   bench_step --dem_large --benchmark_filter='BM_Step/200000'
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "dem/world.h"
#include "support/scenes.h"
#if defined(DEM_BENCH_HOST)
#include "run/watchdog.h"
#endif

namespace {

using namespace dem;

constexpr double cRadius = 0.0038;       // the paper's grain (unit: m)
constexpr double cPitch = 2.3 * cRadius;  // ColumnInCylinder's lattice pitch (unit: m)
constexpr int cLatticeLayers = 8;         // about this many lattice layers before settling
constexpr int cSettleThreads = 2;         // settling only; the benchmarks run on one thread
constexpr int cWarmupSteps = 50;          // per world, untimed: lets the contact springs form

/// Tube radius that holds `count` spheres of ColumnInCylinder's lattice in about cLatticeLayers layers.
double TubeRadiusFor(int count) {
  const double perLayer = static_cast<double>(count) / cLatticeLayers;
  return 1.2 * cRadius + std::sqrt(perLayer * cPitch * cPitch / std::numbers::pi) + 0.5 * cPitch;
}

double SphereMass() { return 1180.0 * 4.0 / 3.0 * std::numbers::pi * cRadius * cRadius * cRadius; }

/// Steps `scene` until the mean kinetic energy per sphere is below a small fraction of m g R
/// (a grain moving at about 3 mm/s), at least `minTime` and at most `maxTime` of simulated time,
/// and returns the scene with every body's settled state.
SceneDesc Settle(SceneDesc scene, double minTime, double maxTime, const char* what) {
  const auto start = std::chrono::steady_clock::now();
  const int threads = scene.threads;
  scene.threads = cSettleThreads;
  dem::test::OwnedWorld world(scene);
  const double restEnergy = 1.0e-4 * SphereMass() * 9.81 * cRadius * static_cast<double>(world->BodyCount());
  constexpr int cChunk = 250;
  while (world->Time() < maxTime) {
    const StepStatus status = world->Step(cChunk);
    if (!status.Ok()) {
      std::fprintf(stderr, "bench_step: settling %s failed: %s\n", what, Describe(status).c_str());
      std::exit(1);
    }
    if (world->Time() >= minTime && world->KineticEnergy() < restEnergy) break;
  }
  for (std::int64_t id = 0; id < world->BodyCount(); ++id) {
    const BodyState b = world->Body(id);
    BodyDesc& d = scene.bodies[static_cast<std::size_t>(id)];
    d.position = b.position;
    d.velocity = b.velocity;
    d.angularVelocity = b.angularVelocity;
    d.orientation = b.orientation;
  }
  scene.threads = threads;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "bench_step: settled %s: %lld spheres, %.3f s simulated (%lld steps), KE %.3g J (%.2g of rest), %.1f s wall\n",
               what, static_cast<long long>(world->SphereCount()), world->Time(), static_cast<long long>(world->StepCount()),
               world->KineticEnergy(), world->KineticEnergy() / restEnergy, seconds);
  return scene;
}

/// ColumnInCylinder's jittered lattice, but in a square box of four steel planes (side `side`,
/// centred on the axis) on the concrete floor: a bed that tiles.
SceneDesc LatticeInBox(int count, double side, std::uint32_t seed) {
  SceneDesc scene;
  dem::test::AddPaperMaterials(scene);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.1 * cRadius, 0.1 * cRadius);
  const double lo = -0.5 * side + 1.2 * cRadius;
  const int across = static_cast<int>(std::floor((side - 2.4 * cRadius) / cPitch)) + 1;
  for (int layer = 0; static_cast<int>(scene.bodies.size()) < count; ++layer)
    for (int a = 0; a < across && static_cast<int>(scene.bodies.size()) < count; ++a)
      for (int b = 0; b < across && static_cast<int>(scene.bodies.size()) < count; ++b) {
        BodyDesc body;
        body.material = 0;
        body.radius = cRadius;
        body.position = {lo + a * cPitch + jitter(rng), 1.2 * cRadius + layer * cPitch, lo + b * cPitch + jitter(rng)};
        scene.bodies.push_back(body);
      }
  WallDesc floor;
  floor.type = EWallType::Plane;
  floor.material = 2;
  scene.walls = {floor};
  for (const Vec3 n : {Vec3{1, 0, 0}, Vec3{-1, 0, 0}, Vec3{0, 0, 1}, Vec3{0, 0, -1}}) {
    WallDesc side_wall;
    side_wall.type = EWallType::Plane;
    side_wall.material = 1;
    side_wall.normal = n;
    side_wall.point = {-0.5 * side * n.x, 0.0, -0.5 * side * n.z};
    scene.walls.push_back(side_wall);
  }
  return scene;
}

/// The 200,000 bed, which ColumnInCylinder's loose lattice would take a quarter of an hour to
/// settle: a 2,000 bed settled in a box, tiled `tiles` x `tiles` into one box `tiles` times as wide
/// (the inner walls removed; the copies' flat wall faces meet, so nothing overlaps), then settled
/// briefly again. It has side walls where the others have the tube, so it runs only BM_Step.
SceneDesc TiledBed(int count, int tiles) {
  const int perTile = count / (tiles * tiles);
  const double side = std::sqrt(static_cast<double>(perTile) / cLatticeLayers) * cPitch + 2.4 * cRadius;
  const SceneDesc tile = Settle(LatticeInBox(perTile, side, 7), 0.15, 0.5, "box tile");
  SceneDesc scene = LatticeInBox(0, side * tiles, 7);
  scene.bodies.reserve(static_cast<std::size_t>(perTile) * tiles * tiles);
  for (int i = 0; i < tiles; ++i)
    for (int j = 0; j < tiles; ++j)
      for (BodyDesc b : tile.bodies) {
        b.position.x += (i - 0.5 * (tiles - 1)) * side;
        b.position.z += (j - 0.5 * (tiles - 1)) * side;
        scene.bodies.push_back(b);
      }
  return scene;
}

/// ColumnInCylinder's lattice and tube with every two neighbouring sites along z holding one
/// grain of two spheres d = 2R apart (about count / 2 grains), each turned a little about the
/// vertical (seeded), so that the settled bed is not a crystal of parallel grains.
SceneDesc TwoSphereColumn(int count, double tubeRadius, std::uint32_t seed) {
  SceneDesc scene = dem::test::ColumnInCylinder(count, tubeRadius, seed);
  std::vector<BodyDesc> sites;
  sites.swap(scene.bodies);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> turn(-0.15, 0.15);
  for (std::size_t k = 0; k + 1 < sites.size(); k += 2) {
    const BodyDesc& a = sites[k];
    const BodyDesc& b = sites[k + 1];
    // Sites of one row share a layer and x and lie a z pitch apart; a pair across rows would overlap others.
    if (std::abs(a.position.y - b.position.y) > 0.5 * cPitch || std::abs(a.position.x - b.position.x) > 0.5 * cPitch ||
        std::abs(b.position.z - a.position.z) > 1.5 * cPitch)
      continue;
    BodyDesc grain;
    grain.material = 0;
    grain.radius = 0.0;
    grain.position = {0.5 * (a.position.x + b.position.x), a.position.y, 0.5 * (a.position.z + b.position.z)};
    grain.spheres = {{{0.0, 0.0, -cRadius}, cRadius}, {{0.0, 0.0, cRadius}, cRadius}};
    const double half = 0.5 * turn(rng);
    grain.orientation = {std::cos(half), 0.0, std::sin(half), 0.0};
    scene.bodies.push_back(grain);
  }
  return scene;
}

enum class EBed { Spheres, TwoSphere };

/// The settled bed of about `count` spheres, built and settled on first use.
const SceneDesc& SettledBed(int count, EBed kind = EBed::Spheres) {
  static std::map<std::pair<int, EBed>, SceneDesc> cache;
  const auto found = cache.find({count, kind});
  if (found != cache.end()) return found->second;
  SceneDesc settled;
  const std::string what = (kind == EBed::TwoSphere ? "two-sphere bed " : "bed ") + std::to_string(count);
  if (kind == EBed::TwoSphere) {
    settled = Settle(TwoSphereColumn(count, TubeRadiusFor(count), 7), 0.15, count <= 5000 ? 0.5 : 0.3, what.c_str());
  } else if (count >= 100000) {
    settled = Settle(TiledBed(count, 10), 0.01, 0.05, what.c_str());
  } else {
    const double maxTime = count <= 5000 ? 0.5 : 0.3;
    settled = Settle(dem::test::ColumnInCylinder(count, TubeRadiusFor(count), 7), 0.15, maxTime, what.c_str());
  }
  return cache.emplace(std::pair{count, kind}, std::move(settled)).first->second;
}

enum class EVariant { Plain, NoRolling, Clumps, MovingTube, Float, TwoThreads, TwoSphere, TwoSphereTwoThreads };

EBed BedOf(EVariant variant) {
  return variant == EVariant::TwoSphere || variant == EVariant::TwoSphereTwoThreads ? EBed::TwoSphere : EBed::Spheres;
}

SceneDesc Variant(const SceneDesc& bed, EVariant variant) {
  SceneDesc scene = bed;
  scene.threads = 1;
  switch (variant) {
    case EVariant::Plain:
    case EVariant::TwoSphere:
      break;
    case EVariant::NoRolling:
      for (InteractionDesc& it : scene.interactions) it.rollingFriction = 0.0;
      break;
    case EVariant::Clumps:
      for (BodyDesc& b : scene.bodies) {
        b.spheres = {{{0.0, 0.0, 0.0}, b.radius}};
        b.radius = 0.0;
      }
      break;
    case EVariant::Float:
      scene.precision = EPrecision::Float;
      break;
    case EVariant::TwoThreads:
    case EVariant::TwoSphereTwoThreads:
      scene.threads = 2;
      break;
    case EVariant::MovingTube:
      for (WallDesc& w : scene.walls)
        if (w.type == EWallType::Cylinder) {
          w.moving = true;
          w.motion.start = 0.0;
          w.motion.velocity = {0.0, 0.11, 0.0};
        }
      break;
  }
  return scene;
}

void BM_StepVariant(benchmark::State& state, EVariant variant) {
  const SceneDesc scene = Variant(SettledBed(static_cast<int>(state.range(0)), BedOf(variant)), variant);
  dem::test::OwnedWorld world(scene);
  if (const StepStatus s = world->Step(cWarmupSteps); !s.Ok()) {
    state.SkipWithError(Describe(s).c_str());
    return;
  }
  for (auto _ : state) {
    const StepStatus s = world->Step(1);
    if (!s.Ok()) {
      state.SkipWithError(Describe(s).c_str());
      break;
    }
  }
  const double steps = static_cast<double>(state.iterations());
  const double spheres = static_cast<double>(world->SphereCount());
  state.counters["spheres"] = spheres;
  state.counters["steps/s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["sphere-steps/s"] = benchmark::Counter(steps * spheres, benchmark::Counter::kIsRate);
  state.counters["pairs_peak/sphere"] = static_cast<double>(world->Peak().pairs) / spheres;
}

#if defined(DEM_BENCH_HOST)
void BM_StepWatchdog(benchmark::State& state) {
  const SceneDesc scene = SettledBed(static_cast<int>(state.range(0)));
  dem::test::OwnedWorld world(scene);
  if (const StepStatus s = world->Step(cWarmupSteps); !s.Ok()) {
    state.SkipWithError(Describe(s).c_str());
    return;
  }
  repose::Watchdog watchdog(scene, *world);
  using Clock = std::chrono::steady_clock;
  double stepSeconds = 0.0, checkSeconds = 0.0;
  std::int64_t done = 0;
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    const StepStatus s = world->Step(repose::cWatchdogEvery);
    const Clock::time_point t1 = Clock::now();
    done += repose::cWatchdogEvery;
    benchmark::DoNotOptimize(watchdog.Check(*world, done));
    const Clock::time_point t2 = Clock::now();
    if (!s.Ok()) {
      state.SkipWithError(Describe(s).c_str());
      break;
    }
    stepSeconds += std::chrono::duration<double>(t1 - t0).count();
    checkSeconds += std::chrono::duration<double>(t2 - t1).count();
  }
  const double steps = static_cast<double>(state.iterations()) * static_cast<double>(repose::cWatchdogEvery);
  const double spheres = static_cast<double>(world->SphereCount());
  state.counters["spheres"] = spheres;
  state.counters["steps/s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["sphere-steps/s"] = benchmark::Counter(steps * spheres, benchmark::Counter::kIsRate);
  state.counters["watchdog_%"] = stepSeconds > 0.0 ? 100.0 * checkSeconds / stepSeconds : 0.0;
  state.counters["check_ms"] = 1e3 * checkSeconds / static_cast<double>(state.iterations());
}
#endif

void Register(const char* name, EVariant variant, const std::vector<int>& sizes) {
  for (int n : sizes) {
    benchmark::internal::Benchmark* b =
        benchmark::RegisterBenchmark(name, [variant](benchmark::State& s) { BM_StepVariant(s, variant); });
    // Wall-clock rates: the CPU time of the calling thread would leave out the second worker.
    b->Arg(n)->Unit(benchmark::kMillisecond)->UseRealTime();
    if (n >= 200000) b->Iterations(20);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // --dem_large adds BM_Step/200000 (its bed takes minutes to build); strip it before Google Benchmark sees it.
  bool large = false;
  int kept = 1;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--dem_large") == 0)
      large = true;
    else
      argv[kept++] = argv[k];
  }
  argc = kept;

  std::vector<int> sizes = {2000, 20000};
  std::vector<int> plainSizes = sizes;
  if (large) plainSizes.push_back(200000);
  Register("BM_Step", EVariant::Plain, plainSizes);
  Register("BM_Step_NoRolling", EVariant::NoRolling, sizes);
  Register("BM_Step_Clumps", EVariant::Clumps, sizes);
  Register("BM_Step_MovingTube", EVariant::MovingTube, sizes);
  Register("BM_Step_Float", EVariant::Float, sizes);
  Register("BM_Step_TwoThreads", EVariant::TwoThreads, plainSizes);
  Register("BM_Step_TwoSphere", EVariant::TwoSphere, sizes);
  Register("BM_Step_TwoSphereTwoThreads", EVariant::TwoSphereTwoThreads, sizes);
#if defined(DEM_BENCH_HOST)
  for (const int n : sizes) benchmark::RegisterBenchmark("BM_Step_Watchdog", BM_StepWatchdog)->Arg(n)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("dem_build", dem::BuildConfigString());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
