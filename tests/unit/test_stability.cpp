// The stability guards (docs/stability.md) on the four unstable cases of docs/stability.md, through the binary as a
// user meets them, plus the paper's scene that they must accept: two spheres of the grain
// (G = 3e7 Pa, R = 4 mm) over a concrete floor, each run a fraction of a second.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_repose.h"

#include "common/exit_codes.h"
#include "repose/repose_protocol.h"
#include "run/owned_world.h"
#include "run/setup_checks.h"
#include "run/watchdog.h"
#include "scene/scene_file.h"

namespace {

using namespace repose::test;

/// Two grains, 3 cm and 4 cm above the floor, and a soft material for the sinking case.
const char* const cTwoSpheres = R"(
[simulation]
duration = 0.2
threads = 1

[materials.grain]
shear_modulus = 3.0e7
poisson = 0.31
density = 1180.0

[materials.soft]
shear_modulus = 1.0e3
poisson = 0.31
density = 1180.0

[materials.concrete]
shear_modulus = 1.0e6
poisson = 0.2
density = 2400.0

[[interactions]]
materials = ["grain", "grain"]
restitution = 0.1
static_friction = 0.2

[[interactions]]
materials = ["grain", "soft"]
restitution = 0.1
static_friction = 0.2

[[interactions]]
materials = ["soft", "soft"]
restitution = 0.1
static_friction = 0.2

[[interactions]]
materials = ["grain", "concrete"]
restitution = 0.1
static_friction = 0.53

[[interactions]]
materials = ["soft", "concrete"]
restitution = 0.1
static_friction = 0.53

[[bodies]]
material = "grain"
radius = 0.004
position = [0.0, 0.03, 0.0]

[[bodies]]
material = "grain"
radius = 0.004
position = [0.0, 0.04, 0.0]

[[walls]]
type = "plane"
material = "concrete"
normal = [0.0, 1.0, 0.0]
)";

struct Scene {
  TempDir dir;
  std::string path;
  explicit Scene(const std::string& name) : dir(name), path(Quote(dir.path / "scene.toml")) {
    WriteText(dir.path / "scene.toml", cTwoSpheres);
  }
  Outcome Run(const std::string& sets) const {
    return RunRepose("run " + path + " --no-progress --out " + Quote(dir.path / "out") + " " + sets, dir.path);
  }
  nlohmann::json Result() const { return nlohmann::json::parse(ReadText(dir.path / "out" / "result.json")); }
};

bool Has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// A world's scene built by hand, past the checks a scene file gets: the grain material, one pair,
/// and a grain (R = 4 mm) at each position.
dem::SceneDesc GrainsAt(std::initializer_list<dem::Vec3> positions, double restitution) {
  dem::SceneDesc scene;
  scene.materials.push_back({"grain", 3.0e7, 0.31, 1180.0});
  dem::InteractionDesc pair;
  pair.materialA = pair.materialB = 0;
  pair.restitution = restitution;
  scene.interactions.push_back(pair);
  for (const dem::Vec3& p : positions) {
    dem::BodyDesc b;
    b.material = 0;
    b.radius = 0.004;
    b.position = p;
    scene.bodies.push_back(b);
  }
  return scene;
}

}  // namespace

TEST_CASE("the two-sphere scene runs clean: the watchdog checks and passes", "[host][stability]") {
  const Scene scene("stable");
  const Outcome outcome = scene.Run("");
  INFO(outcome.err);
  REQUIRE(outcome.exitCode == repose::cExitOk);
  const nlohmann::json result = scene.Result();
  CHECK(result["failed"] == false);
  CHECK(result["failure_quantity"].is_null());
  CHECK(result["watchdog_checks"].get<int>() >= result["steps"].get<int>() / repose::cWatchdogEvery);
}

TEST_CASE("an explicit dt above the Rayleigh step is a setup error naming simulation.dt", "[host][stability]") {
  const Scene scene("dt");
  const Outcome outcome = scene.Run("--set simulation.dt=1e-3");
  CHECK(outcome.exitCode == repose::cExitBadInput);
  CHECK(LineCount(outcome.err) == 1);
  CHECK(Has(outcome.err, "simulation.dt: must be <= the Rayleigh step"));
  CHECK(Has(outcome.err, "T_R = 8.5e-05 s"));
  CHECK(Has(outcome.err, "got 0.001 s"));
  CHECK_FALSE(repose::test::fs::exists(scene.dir.path / "out" / "result.json"));
  // Below it (and resolving the contacts, 4 steps each) the scene is accepted.
  CHECK(scene.Run("--set simulation.dt=5e-5").exitCode == repose::cExitOk);
}

TEST_CASE("a step too long for the fastest impact is a setup error naming the step key", "[host][stability]") {
  const Scene scene("impact");
  // Thrown at the floor at 30 m/s, a grain's contact lasts about 1.2e-4 s: the Rayleigh step
  // (8.5e-5 s) resolves it in under 2 steps.
  const Outcome outcome = scene.Run("--set simulation.dt_rayleigh_fraction=1 --set 'bodies[0].velocity=[0,-30,0]'");
  CHECK(outcome.exitCode == repose::cExitBadInput);
  CHECK(LineCount(outcome.err) == 1);
  CHECK(Has(outcome.err, "simulation.dt_rayleigh_fraction: 1 (dt 8.5e-05 s) resolves the Hertz contact"));
  CHECK(Has(outcome.err, "it needs at least 4"));
  // The paper's fraction resolves the step, and the depth check refuses what is left: at 30 m/s
  // the grain would sink about 1.2 R into the soft concrete floor (G = 1e6 Pa).
  const Outcome paperStep = scene.Run("--set 'bodies[0].velocity=[0,-30,0]'");
  CHECK(paperStep.exitCode == repose::cExitBadInput);
  CHECK_FALSE(Has(paperStep.err, "simulation.dt_rayleigh_fraction"));
  CHECK(Has(paperStep.err, "materials.concrete.shear_modulus: the Hertz contact grain-concrete (body-wall)"));
  CHECK(scene.Run("--set 'bodies[0].velocity=[0,-3,0]'").exitCode == repose::cExitOk);
}

TEST_CASE("spheres placed 1 mm apart are a setup error naming both; allowed, the watchdog stops them", "[host][stability]") {
  const Scene scene("overlap");
  const std::string apart = "--set 'bodies[1].position=[0.0,0.031,0.0]' --set output.trace_interval=1e-4";
  const Outcome refused = scene.Run(apart);
  CHECK(refused.exitCode == repose::cExitBadInput);
  CHECK(LineCount(refused.err) == 1);
  CHECK(Has(refused.err, "bodies[1].position: starts overlapping bodies[0] by 0.007 m = 1.75 x the smaller radius"));
  CHECK(Has(refused.err, "simulation.allow_initial_overlap"));

  const Outcome allowed = scene.Run(apart + " --set simulation.allow_initial_overlap=true");
  CHECK(allowed.exitCode == repose::cExitRunFailed);
  const nlohmann::json result = scene.Result();
  CHECK(result["failed"] == true);
  CHECK(result["failure_quantity"] == "speed");
  CHECK(Has(result["failure"].get<std::string>(), "watchdog: speed of body"));
  CHECK(Has(allowed.out, "watchdog: speed of body"));
  // Every file written stays numbers only.
  const std::string trace = ReadText(scene.dir.path / "out" / "trace.csv");
  CHECK_FALSE(trace.empty());
  for (const char* bad : {"nan", "inf"}) {
    CHECK_FALSE(Has(trace, bad));
    CHECK_FALSE(Has(ReadText(scene.dir.path / "out" / "result.json"), bad));
  }
}

TEST_CASE("a soft grain a falling one would go through is a setup error naming its shear modulus", "[host][stability]") {
  const Scene scene("soft");
  const Outcome outcome =
      scene.Run("--set 'bodies[0].material=\"soft\"' --set 'bodies[0].position=[0,0.004,0]' --set simulation.duration=0.5");
  CHECK(outcome.exitCode == repose::cExitBadInput);
  CHECK(LineCount(outcome.err) == 1);
  CHECK(Has(outcome.err, "materials.soft.shear_modulus: the Hertz contact grain-soft (body-body) at the fastest impact"));
  CHECK(Has(outcome.err, "x the smaller radius; Hertz's law holds to 0.5 x"));
  CHECK(Has(outcome.err, "it needs E* >= "));
  const nlohmann::json result = scene.Result();
  CHECK(result["end"] == "refused");
}

TEST_CASE("a contact deeper than half the radius stops the run on its overlap, naming both bodies", "[host][stability]") {
  // Built by hand, as no scene file passes the setup checks with such a contact: the upper sphere
  // sunk 0.6 R into the lower one.
  const dem::SceneDesc scene = GrainsAt({{0.0, 0.0, 0.0}, {0.0, 0.0056, 0.0}}, 0.1);
  const repose::WorldPtr world = repose::CreateWorld(scene, dem::CapacityForScene(scene));
  repose::Watchdog watchdog(scene, *world);
  const std::optional<repose::WatchdogFailure> failure = watchdog.Check(*world, 0);
  REQUIRE(failure);
  CHECK(failure->quantity == "overlap");
  CHECK(Has(failure->text, "watchdog: overlap of body 0 and body 1 is 0.0024 m = 0.6 x the smaller radius, above 0.5 x"));
  CHECK(Has(failure->text, " at step 0, t = 0 s"));
}

TEST_CASE("an overlap released without gravity is spring energy, not energy made: the run completes", "[host][stability]") {
  const Scene scene("energy");
  // 2% of R overlap (allowed on purpose) and no gravity: the start state's kinetic and potential
  // budget is zero, and the released spring energy (World::ElasticEnergy) is what moves them.
  const Outcome outcome = scene.Run("--set 'bodies[1].position=[0.0,0.0379,0.0]' --set 'bodies[0].position=[0.0,0.03,0.0]' "
                                    "--set 'simulation.gravity=[0,0,0]' --set simulation.allow_initial_overlap=true");
  INFO(outcome.err);
  CHECK(outcome.exitCode == repose::cExitOk);
  CHECK(scene.Result()["end"] == "completed");
}

TEST_CASE("energy made by a step far too long for the contact stops the run on the energy", "[host][stability]") {
  // Built by hand, as the setup checks refuse such a step: two grains meeting head-on at 1 m/s,
  // elastic, without gravity, at 1.5 Rayleigh steps (about 2 steps per contact: the rebound comes
  // out faster than it went in).
  dem::SceneDesc scene = GrainsAt({{-0.004, 0.0, 0.0}, {0.004, 0.0, 0.0}}, 1.0);
  scene.gravity = {0.0, 0.0, 0.0};
  scene.bodies[0].velocity = {0.5, 0.0, 0.0};
  scene.bodies[1].velocity = {-0.5, 0.0, 0.0};
  scene.dt = 1.5 * dem::RayleighTimeStep(scene);
  const repose::WorldPtr world = repose::CreateWorld(scene, dem::CapacityForScene(scene));
  const double start = world->KineticEnergy();
  repose::Watchdog watchdog(scene, *world);
  REQUIRE(world->Step(40).Ok());
  INFO("kinetic energy " << world->KineticEnergy() << " J, from " << start << " J");
  const std::optional<repose::WatchdogFailure> failure = watchdog.Check(*world, 40);
  REQUIRE(failure);
  CHECK(failure->quantity == "energy");
  CHECK(Has(failure->text, "watchdog: total energy (kinetic + gravity) rose by"));
}

namespace {

/// A plane of the grain material through `point` facing `normal`, moving at `velocity` from t = 0
/// (standing when velocity is zero).
dem::WallDesc Plane(dem::Vec3 point, dem::Vec3 normal, dem::Vec3 velocity) {
  dem::WallDesc w;
  w.material = 0;
  w.point = point;
  w.normal = normal;
  w.moving = velocity.x != 0.0 || velocity.y != 0.0 || velocity.z != 0.0;
  w.motion.velocity = velocity;
  return w;
}

double GravityPotential(const dem::SceneDesc& scene, const dem::World& world) {
  double energy = 0.0;
  for (std::int64_t b = 0; b < world.BodyCount(); ++b) {
    const dem::BodyState s = world.Body(b);
    energy -= s.mass * (scene.gravity.x * s.position.x + scene.gravity.y * s.position.y + scene.gravity.z * s.position.z);
  }
  return energy;
}

/// Kinetic, gravity and normal spring energy (unit: J).
double TotalEnergy(const dem::SceneDesc& scene, const dem::World& world) {
  return world.KineticEnergy() + GravityPotential(scene, world) + world.ElasticEnergy();
}

/// The lift-and-throw bound on the walls' work, which a squeeze exceeds: lifting every body at the
/// wall speed for time t and throwing it once at twice that speed (unit: J).
double LiftAndThrow(const dem::SceneDesc& scene, const dem::World& world, double speed) {
  double mass = 0.0;
  for (std::int64_t b = 0; b < world.BodyCount(); ++b) mass += world.Body(b).mass;
  const double g = std::sqrt(scene.gravity.x * scene.gravity.x + scene.gravity.y * scene.gravity.y +
                             scene.gravity.z * scene.gravity.z);
  return mass * (g * speed * world.Time() + 2.0 * speed * speed);
}

}  // namespace

TEST_CASE("a closing wall that throws a grain against the floor: the wall's work is what the grain gains", "[host][stability]") {
  // Elastic and frictionless, without gravity: a grain at rest between the floor and a ceiling
  // closing at 0.5 m/s. Each throw off the ceiling adds twice its speed (the grain leaves at 2 m/s
  // by the end), far above the lift-and-throw allowance, and all of it is the wall's work.
  dem::SceneDesc scene = GrainsAt({{0.0, 0.006, 0.0}}, 1.0);
  scene.gravity = {0.0, 0.0, 0.0};
  const double speed = 0.5;
  scene.walls.push_back(Plane({0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 0.0}));
  scene.walls.push_back(Plane({0.0, 0.012, 0.0}, {0.0, -1.0, 0.0}, {0.0, -speed, 0.0}));
  const repose::WorldPtr world = repose::CreateWorld(scene, dem::CapacityForScene(scene));
  const double start = TotalEnergy(scene, *world);
  CHECK(world->WallWork() == 0.0);
  repose::Watchdog watchdog(scene, *world);
  // Until the free space has closed from 4 mm to 0.4 mm: the second throw leaves at 2 m/s (the
  // speed guard's ceiling, 4 x the wall's speed; a third throw would pass it).
  const auto steps = static_cast<std::int64_t>(0.0036 / speed / world->Dt());
  double fastest = 0.0;  // the largest kinetic energy of the run (unit: J)
  for (std::int64_t done = 1; done <= steps; ++done) {
    REQUIRE(world->Step(1).Ok());
    const std::optional<repose::WatchdogFailure> failure = watchdog.CheckEnergy(*world, done);
    INFO(failure.value_or(repose::WatchdogFailure{}).text);
    REQUIRE(!failure);
    fastest = std::max(fastest, world->KineticEnergy());
  }
  const double gained = TotalEnergy(scene, *world) - start, work = world->WallWork();
  const double allowance = (1.0 + repose::cEnergyMargin) * LiftAndThrow(scene, *world, speed);
  INFO("gained " << gained << " J, wall work " << work << " J, largest kinetic " << fastest << " J, lift and throw "
                 << allowance << " J with its margin");
  CHECK(fastest > allowance);  // a guard on the lift-and-throw bound stops this sound run
  CHECK(work > 0.0);
  CHECK(std::abs(gained - work) <= 0.02 * work);
}

TEST_CASE("a bed squeezed by a closing wall passes the energy guard, which counts the wall's work", "[host][stability]") {
  // A column of four grains on the floor under gravity, damped and with friction, and a ceiling
  // closing on it at 0.05 m/s from touching its top: the wall's work goes into the springs (a
  // hundred times the lift-and-throw allowance) and the damping, never more than it put in.
  dem::SceneDesc scene = GrainsAt({{0.0, 0.004, 0.0}, {0.0, 0.012, 0.0}, {0.0, 0.020, 0.0}, {0.0, 0.028, 0.0}}, 0.3);
  scene.interactions[0].staticFriction = 0.3;
  const double speed = 0.05;
  scene.walls.push_back(Plane({0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 0.0}));
  scene.walls.push_back(Plane({0.0, 0.032, 0.0}, {0.0, -1.0, 0.0}, {0.0, -speed, 0.0}));
  const repose::WorldPtr world = repose::CreateWorld(scene, dem::CapacityForScene(scene));
  const double start = TotalEnergy(scene, *world);
  repose::Watchdog watchdog(scene, *world);
  // Until the ceiling has come down 1.6 mm: about 0.3 mm = 0.08 R of overlap at each of the five contacts.
  const auto steps = static_cast<std::int64_t>(0.0016 / speed / world->Dt());
  for (std::int64_t done = 1; done <= steps; ++done) {
    REQUIRE(world->Step(1).Ok());
    const std::optional<repose::WatchdogFailure> failure =
        done == watchdog.NextCheck() ? watchdog.Check(*world, done) : watchdog.CheckEnergy(*world, done);
    INFO(failure.value_or(repose::WatchdogFailure{}).text);
    REQUIRE(!failure);
  }
  const double gained = TotalEnergy(scene, *world) - start, work = world->WallWork();
  INFO("gained " << gained << " J, wall work " << work << " J, lift and throw " << LiftAndThrow(scene, *world, speed) << " J");
  CHECK(work > 100.0 * LiftAndThrow(scene, *world, speed));
  CHECK(gained <= work);
  CHECK(gained >= 0.9 * work);
}

TEST_CASE("the walls' work is the same on two threads and continues across a checkpoint", "[host][stability]") {
  dem::SceneDesc scene = GrainsAt({{0.0, 0.004, 0.0}, {0.0, 0.012, 0.0}, {0.0, 0.020, 0.0}, {0.0, 0.028, 0.0}}, 0.3);
  scene.walls.push_back(Plane({0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 0.0}));
  scene.walls.push_back(Plane({0.0, 0.032, 0.0}, {0.0, -1.0, 0.0}, {0.001, -0.05, 0.0}));
  const repose::WorldPtr one = repose::CreateWorld(scene, dem::CapacityForScene(scene));
  REQUIRE(one->Step(1000).Ok());
  const double work = one->WallWork();
  CHECK(work > 0.0);
  scene.threads = 2;
  const repose::WorldPtr two = repose::CreateWorld(scene, dem::CapacityForScene(scene));
  REQUIRE(two->Step(400).Ok());
  std::vector<std::byte> image(two->StateBytes());
  two->SaveState(image.data(), image.size());
  const repose::WorldPtr resumed = repose::CreateWorld(scene, dem::CapacityForScene(scene));
  resumed->RestoreState(image.data(), image.size());
  REQUIRE(two->Step(600).Ok());
  REQUIRE(resumed->Step(600).Ok());
  CHECK(two->WallWork() == work);
  CHECK(resumed->WallWork() == work);
}

TEST_CASE("a repose fill too large for the memory is a setup error naming the count and the bytes", "[host][stability]") {
  TempDir dir("memory");
  const Outcome outcome = RunRepose("run --no-progress --set repose.count=2000000000 --out " + Quote(dir.path / "out"), dir.path);
  CHECK(outcome.exitCode == repose::cExitBadInput);
  CHECK(LineCount(outcome.err) == 1);
  CHECK(Has(outcome.err, "repose.count: the scene needs about"));
  CHECK(Has(outcome.err, "max_spheres = 2000000000"));
  CHECK(Has(outcome.err, "available (MemAvailable)"));
}

TEST_CASE("the paper's scene passes every setup check unchanged", "[host][stability]") {
  const repose::SceneFile file = repose::ParseSceneText(repose::DefaultSceneText(), "paper_repose.toml");
  const dem::SceneDesc scene = repose::BuildReposeScene(file);
  CHECK_NOTHROW(repose::CheckReposeMemory(file));
  CHECK_NOTHROW(repose::CheckContacts(scene));
  const repose::SceneSpeeds speeds = repose::EstimateSpeeds(scene);
  CHECK(speeds.height == Approx(0.75).epsilon(0.01));  // the fill reaches the top of the tube
  CHECK(speeds.wall == Approx(0.11));
  // The longest grain (d = 7.6 mm) too.
  const repose::SceneFile clumps =
      repose::ParseSceneText(repose::DefaultSceneText(), "paper_repose.toml", {"repose.d=0.0076"});
  CHECK_NOTHROW(repose::CheckContacts(repose::BuildReposeScene(clumps)));
  // And the fidelity ladder's softest grain, whose contacts are the deepest the map runs.
  const repose::SceneFile soft = repose::ParseSceneText(repose::DefaultSceneText(), "paper_repose.toml",
                                                        {"repose.d=0.0076", "materials.grain.shear_modulus=1e6"});
  CHECK_NOTHROW(repose::CheckContacts(repose::BuildReposeScene(soft)));
}
